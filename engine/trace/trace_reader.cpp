// The trace grammar (apitrace docs/FORMAT.markdown "Grammar", "Calls", "Values", "Backtraces"), with every
// length, count, id and depth checked against ReadLimits before it is used.
#include "trace/trace_reader.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "io/error.h"

namespace lampa::trace {

namespace {
// Event tags (FORMAT "event").
constexpr int kEventEnter = 0x00, kEventLeave = 0x01;
// call_detail tags.
constexpr int kDetailEnd = 0x00, kDetailArg = 0x01, kDetailRet = 0x02, kDetailThread = 0x03,
              kDetailBacktrace = 0x04, kDetailFlags = 0x05;
// value tags.
constexpr int kTypeNull = 0x00, kTypeFalse = 0x01, kTypeTrue = 0x02, kTypeSInt = 0x03, kTypeUInt = 0x04,
              kTypeFloat = 0x05, kTypeDouble = 0x06, kTypeString = 0x07, kTypeBlob = 0x08, kTypeEnum = 0x09,
              kTypeBitmask = 0x0a, kTypeArray = 0x0b, kTypeStruct = 0x0c, kTypeOpaque = 0x0d, kTypeRepr = 0x0e,
              kTypeWString = 0x0f;
// frame_detail tags.
constexpr int kFrameEnd = 0x00, kFrameModule = 0x01, kFrameFunction = 0x02, kFrameFilename = 0x03,
              kFrameLine = 0x04, kFrameOffset = 0x05;
// The flags detail's FLAG_FAKE (trace_format.hpp).
constexpr uint64_t kFileFlagFake = 1;
}  // namespace

struct TraceReader::Parse {
    TraceReader& r;
    SnappyStream& s;
    const ReadLimits& lim;
    Call* call = nullptr;  // the call being read, for messages and memory accounting

    explicit Parse(TraceReader& reader) : r(reader), s(*reader.stream_), lim(reader.limits_) {}

    [[noreturn]] void fail(const std::string& what) const {
        if (call && call->sig)
            s.fail("call " + std::to_string(call->no) + " " + call->sig->name + ": " + what);
        if (call) s.fail("call " + std::to_string(call->no) + ": " + what);
        s.fail(what);
    }

    int byte(const char* what) {
        const int c = s.get();
        if (c < 0) fail(std::string("truncated ") + what);
        return c;
    }

    // Exactly n bytes (a float, double, string or blob body); the end of the stream names the call.
    void bytes(uint8_t* out, size_t n, const char* what) {
        if (!s.read(out, n)) fail(std::string("truncated ") + what);
    }

    // uint: 7 bits per byte, least significant first, high bit set on every byte but the last.
    uint64_t uint(const char* what) {
        uint64_t v = 0;
        for (unsigned shift = 0;; shift += 7) {
            const int c = byte(what);
            if (shift == 63 && (c & 0x7e)) fail(std::string(what) + ": variable-length integer over 64 bits");
            v |= uint64_t(c & 0x7f) << shift;
            if (!(c & 0x80)) return v;
            if (shift == 63) fail(std::string(what) + ": variable-length integer over 64 bits");
        }
    }

    uint64_t bounded(const char* what, uint64_t max) {
        const uint64_t v = uint(what);
        if (v > max) fail(std::string(what) + " " + std::to_string(v) + " exceeds the limit of " + std::to_string(max));
        return v;
    }

    // The -uint of tag 0x03, as apitrace computes it (two's complement wrap for magnitudes over 2^63).
    static int64_t negate(uint64_t u) { return int64_t(uint64_t(0) - u); }

    // A sint as enum signatures and enum values carry it: a SInt (0x03) or UInt (0x04) value tag, then uint.
    int64_t typedSInt(const char* what) {
        const int t = byte(what);
        if (t == kTypeSInt) return negate(uint(what));
        if (t == kTypeUInt) return int64_t(uint(what));
        fail(std::string(what) + ": expected an integer (tag 3 or 4), found tag " + std::to_string(t));
    }

    void charge(uint64_t bytes) {
        if (!call) return;
        call->memoryCost += bytes;
        if (call->memoryCost > lim.maxCallBytes)
            fail("the call holds more than " + std::to_string(lim.maxCallBytes) + " bytes (ReadLimits::maxCallBytes)");
        if (call->memoryCost + r.pendingBytes_ > lim.maxPendingBytes)
            fail("unfinished calls hold more than " + std::to_string(lim.maxPendingBytes) + " bytes");
    }

    // string = count byte*; the trailing zero is implied.
    std::string string(const char* what, uint64_t max) {
        const uint64_t n = bounded(what, max);
        std::string out(size_t(n), '\0');
        if (n) bytes(reinterpret_cast<uint8_t*>(out.data()), size_t(n), what);
        return out;
    }
    std::string sigString(const char* what) {
        std::string v = string(what, lim.maxStringBytes);
        r.signatureBytes_ += v.size() + 32;
        if (r.signatureBytes_ > lim.maxSignatureBytes)
            fail("signatures hold more than " + std::to_string(lim.maxSignatureBytes) + " bytes");
        return v;
    }
    template <class Map>
    void checkSignatureCount(const Map& m, const char* what) {
        if (m.size() >= lim.maxSignatures)
            fail(std::string("more than ") + std::to_string(lim.maxSignatures) + " " + what + " signatures");
    }

    // call_sig = id function_name count arg_name* (first occurrence) | id
    std::shared_ptr<const FunctionSig> functionSig() {
        const uint64_t id = uint("function signature id");
        if (auto it = r.functions_.find(id); it != r.functions_.end()) return it->second;
        checkSignatureCount(r.functions_, "function");
        auto sig = std::make_shared<FunctionSig>();
        sig->id = id;
        sig->name = sigString("function name");
        const uint64_t n = bounded("argument count", lim.maxMembers);
        for (uint64_t i = 0; i < n; ++i) sig->argNames.push_back(sigString("argument name"));
        return r.functions_[id] = std::move(sig);
    }

    // enum_sig = id count (name value)+ (version >= 3); id name value (version < 3: one pair, apitrace's
    // parse_old_enum_sig; the value is the enum's value); id (follow-on).
    std::shared_ptr<const EnumSig> enumSig() {
        const uint64_t id = uint("enum signature id");
        if (auto it = r.enums_.find(id); it != r.enums_.end()) return it->second;
        checkSignatureCount(r.enums_, "enum");
        auto sig = std::make_shared<EnumSig>();
        sig->id = id;
        const uint64_t n = r.version_ >= 3 ? bounded("enum value count", lim.maxEnumValues) : 1;
        for (uint64_t i = 0; i < n; ++i) {
            std::string name = sigString("enum name");
            sig->values.emplace_back(std::move(name), typedSInt("enum signature value"));
        }
        return r.enums_[id] = std::move(sig);
    }

    // bitmask_sig = id count (name uint)+ | id
    std::shared_ptr<const BitmaskSig> bitmaskSig() {
        const uint64_t id = uint("bitmask signature id");
        if (auto it = r.bitmasks_.find(id); it != r.bitmasks_.end()) return it->second;
        checkSignatureCount(r.bitmasks_, "bitmask");
        auto sig = std::make_shared<BitmaskSig>();
        sig->id = id;
        const uint64_t n = bounded("bitmask flag count", lim.maxEnumValues);
        for (uint64_t i = 0; i < n; ++i) {
            std::string name = sigString("bitmask flag name");
            sig->flags.emplace_back(std::move(name), uint("bitmask flag value"));
        }
        return r.bitmasks_[id] = std::move(sig);
    }

    // struct_sig = id struct_name count member_name* | id
    std::shared_ptr<const StructSig> structSig() {
        const uint64_t id = uint("struct signature id");
        if (auto it = r.structs_.find(id); it != r.structs_.end()) return it->second;
        checkSignatureCount(r.structs_, "struct");
        auto sig = std::make_shared<StructSig>();
        sig->id = id;
        sig->name = sigString("struct name");
        const uint64_t n = bounded("struct member count", lim.maxMembers);
        for (uint64_t i = 0; i < n; ++i) sig->memberNames.push_back(sigString("struct member name"));
        return r.structs_[id] = std::move(sig);
    }

    template <class T>
    T fixed(const char* what) {
        uint8_t b[sizeof(T)];
        bytes(b, sizeof b, what);
        // float and double are stored little endian (the tracer writes host memory; apitrace runs on LE hosts).
        std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t> bits = 0;
        for (size_t i = sizeof(T); i-- > 0;) bits = (bits << 8) | b[i];
        return std::bit_cast<T>(bits);
    }

    Value value(uint32_t depth) {
        if (depth > lim.maxDepth) fail("values nested deeper than " + std::to_string(lim.maxDepth));
        charge(sizeof(Value));
        Value v;
        const int tag = byte("value");
        switch (tag) {
            case kTypeNull: break;
            case kTypeFalse: v.data = false; break;
            case kTypeTrue: v.data = true; break;
            case kTypeSInt: v.data = negate(uint("sint")); break;
            case kTypeUInt: v.data = uint("uint"); break;
            case kTypeFloat: v.data = fixed<float>("float"); break;
            case kTypeDouble: v.data = fixed<double>("double"); break;
            case kTypeString: {
                StringValue sv;
                sv.bytes = string("string length", lim.maxStringBytes);
                charge(sv.bytes.size());
                v.data = std::move(sv);
                break;
            }
            case kTypeBlob: {
                const uint64_t n = bounded("blob length", lim.maxBlobBytes);
                charge(n);
                BlobValue b;
                // Read in pieces of at most one chunk, the vector growing as the bytes arrive: a length the
                // file does not hold costs only what is there (a 500 MiB blob declared in a 60-byte trace
                // was allocated, 567 MB RSS, before the end of the file was found).
                for (uint64_t done = 0; done < n;) {
                    const size_t piece = size_t(std::min<uint64_t>(n - done, uint64_t(1) << 20));
                    b.bytes.resize(size_t(done) + piece);
                    bytes(b.bytes.data() + done, piece, "blob");
                    done += piece;
                }
                v.data = std::move(b);
                break;
            }
            case kTypeEnum: {
                EnumValue e;
                e.sig = enumSig();
                // version >= 3: enum_sig value; before, the signature's single pair is the value.
                e.value = r.version_ >= 3 ? typedSInt("enum value") : e.sig->values.front().second;
                v.data = std::move(e);
                break;
            }
            case kTypeBitmask: {
                BitmaskValue b;
                b.sig = bitmaskSig();
                b.value = uint("bitmask value");
                v.data = std::move(b);
                break;
            }
            case kTypeArray: {
                const uint64_t n = bounded("array length", lim.maxArrayLength);
                ArrayValue a;
                // Reserve only what a small array needs: the length is not trusted until the elements are read.
                a.elements.reserve(size_t(std::min<uint64_t>(n, 256)));
                for (uint64_t i = 0; i < n; ++i) a.elements.push_back(value(depth + 1));
                v.data = std::move(a);
                break;
            }
            case kTypeStruct: {
                StructValue sv;
                sv.sig = structSig();
                // One value per member of the signature.
                sv.members.reserve(sv.sig->memberNames.size());
                for (size_t i = 0; i < sv.sig->memberNames.size(); ++i) sv.members.push_back(value(depth + 1));
                v.data = std::move(sv);
                break;
            }
            case kTypeOpaque: v.data = OpaqueValue{uint("opaque pointer")}; break;
            case kTypeRepr: {
                ReprValue rv;
                rv.humanAndMachine.push_back(value(depth + 1));
                rv.humanAndMachine.push_back(value(depth + 1));
                v.data = std::move(rv);
                break;
            }
            case kTypeWString: {
                // wstring = count uint*
                const uint64_t n = bounded("wstring length", lim.maxStringBytes);
                WStringValue w;
                w.chars.reserve(size_t(std::min<uint64_t>(n, 256)));
                charge(n * sizeof(char32_t));
                for (uint64_t i = 0; i < n; ++i) {
                    const uint64_t c = uint("wstring character");
                    if (c > 0xffffffffu) fail("wstring character " + std::to_string(c) + " over 32 bits");
                    w.chars.push_back(char32_t(c));
                }
                v.data = std::move(w);
                break;
            }
            default: fail("unknown value type tag " + std::to_string(tag));
        }
        return v;
    }

    // frame = id frame_detail+ (first occurrence) | id
    std::shared_ptr<const StackFrame> stackFrame() {
        const uint64_t id = uint("backtrace frame id");
        if (auto it = r.frames_.find(id); it != r.frames_.end()) return it->second;
        checkSignatureCount(r.frames_, "backtrace frame");
        auto f = std::make_shared<StackFrame>();
        f->id = id;
        for (;;) {
            const int t = byte("backtrace frame detail");
            if (t == kFrameEnd) break;
            switch (t) {
                case kFrameModule: f->module = sigString("backtrace module"); break;
                case kFrameFunction: f->function = sigString("backtrace function"); break;
                case kFrameFilename: f->filename = sigString("backtrace file name"); break;
                case kFrameLine: f->lineNumber = uint("backtrace line"), f->hasLineNumber = true; break;
                case kFrameOffset: f->offset = uint("backtrace offset"), f->hasOffset = true; break;
                default: fail("unknown backtrace frame detail tag " + std::to_string(t));
            }
        }
        return r.frames_[id] = std::move(f);
    }

    // call_detail* up to the 0x00 terminator.
    void details(Call& c) {
        for (;;) {
            const int t = byte("call detail");
            switch (t) {
                case kDetailEnd: return;
                case kDetailArg: {
                    const uint64_t i = bounded("argument number", lim.maxMembers);
                    Value v = value(0);
                    if (i >= c.args.size()) c.args.resize(size_t(i) + 1);
                    c.args[size_t(i)] = std::move(v);
                    break;
                }
                case kDetailRet:
                    c.ret = value(0);
                    c.hasRet = true;
                    break;
                case kDetailThread: c.thread = uint("thread number"); break;  // version < 4
                case kDetailBacktrace: {
                    const uint64_t n = bounded("backtrace frame count", lim.maxMembers);
                    c.backtrace.clear();
                    for (uint64_t i = 0; i < n; ++i) c.backtrace.push_back(stackFrame());
                    charge(n * sizeof(void*) * 2);
                    break;
                }
                case kDetailFlags:
                    if (uint("call flags") & kFileFlagFake) c.flags |= call_flag::kFake;
                    break;
                default: fail("unknown call detail tag " + std::to_string(t));
            }
        }
    }

    // 0x00 thread_no call_sig call_detail+ (version >= 4) | 0x00 call_sig call_detail+
    void enter() {
        if (r.pending_.size() >= lim.maxPendingCalls)
            fail("more than " + std::to_string(lim.maxPendingCalls) + " calls entered and not left");
        Call c;
        c.fileOffset = s.position().offset - 1;
        c.no = r.nextCallNo_;
        call = &c;
        if (r.version_ >= 4) c.thread = uint("thread number");
        c.sig = functionSig();
        c.args.resize(c.sig->argNames.size());
        charge(c.args.size() * sizeof(Value));
        details(c);
        call = nullptr;
        ++r.nextCallNo_;
        r.pendingBytes_ += c.memoryCost;
        r.pending_.emplace(c.no, std::move(c));
    }

    // 0x01 call_no call_detail+. A leave for a call that was never entered (or left twice) is an error:
    // apitrace skips it only after seeking into the middle of a trace, which lampa never does.
    Call leave() {
        const uint64_t no = uint("call number");
        auto it = r.pending_.find(no);
        if (it == r.pending_.end()) fail("leave event for call " + std::to_string(no) + ", which is not open");
        Call c = std::move(it->second);
        r.pending_.erase(it);
        r.pendingBytes_ -= c.memoryCost;
        call = &c;
        try {
            details(c);
        } catch (const InputError&) {
            // Cut inside the leave event (see next()): the call stays entered and comes out incomplete.
            if (s.endedAtChunkBoundary()) {
                r.pendingBytes_ += c.memoryCost;
                r.pending_.emplace(c.no, std::move(c));
            }
            throw;
        }
        call = nullptr;
        return c;
    }

    // header = version_no semantic_version_no properties (version >= 6) | version_no
    void header() {
        const uint64_t v = uint("trace version");
        r.version_ = v;
        if (v > kMaxTraceVersion)
            fail("unsupported trace format version " + std::to_string(v) + " (lampa reads 0.." +
                 std::to_string(kMaxTraceVersion) + ")");
        r.semanticVersion_ = v;
        if (v >= 6) {
            r.semanticVersion_ = uint("semantic version");
            if (r.semanticVersion_ > v)
                fail("semantic version " + std::to_string(r.semanticVersion_) + " over the trace version");
            // properties = property+; property = name value | empty_string (terminator)
            for (;;) {
                std::string name = string("property name", lim.maxStringBytes);
                if (name.empty()) break;
                if (r.properties_.size() >= lim.maxProperties) fail("too many header properties");
                std::string value = string("property value", lim.maxStringBytes);
                r.signatureBytes_ += name.size() + value.size();
                if (r.signatureBytes_ > lim.maxSignatureBytes) fail("header properties too large");
                r.properties_.emplace_back(std::move(name), std::move(value));
            }
        }
    }
};

TraceReader::TraceReader(std::unique_ptr<RawInput> input, std::string name, const ReadLimits& limits)
    : stream_(std::make_unique<SnappyStream>(std::move(input), std::move(name), limits.maxChunkBytes)),
      limits_(limits) {
    Parse(*this).header();
}

TraceReader::TraceReader(TraceReader&&) noexcept = default;
TraceReader& TraceReader::operator=(TraceReader&&) noexcept = default;
TraceReader::~TraceReader() = default;

TraceReader TraceReader::openFile(const std::string& path, const ReadLimits& limits) {
    return TraceReader(openTraceFile(path, limits.maxFileBytes), path, limits);
}

TraceReader TraceReader::fromMemory(std::span<const uint8_t> bytes, std::string name, const ReadLimits& limits) {
    return TraceReader(memoryInput(bytes), std::move(name), limits);
}

std::optional<Call> TraceReader::next() {
    Parse p(*this);
    while (!atEnd_) {
        const int ev = stream_->get();
        if (ev < 0) {
            atEnd_ = true;  // the end of the file at an event boundary: a complete trace
            break;
        }
        try {
            if (ev == kEventEnter) {
                p.enter();
            } else if (ev == kEventLeave) {
                return p.leave();
            } else {
                p.fail("unknown event tag " + std::to_string(ev));
            }
        } catch (const InputError& e) {
            // The file ends at a chunk boundary inside an event: the program was stopped (killed, crashed)
            // after apitrace wrote a full chunk and before its next flush. Like apitrace's parser, keep what
            // came before: the event is dropped, the calls still open come out incomplete, and
            // truncatedTail() says where. A cut anywhere else (inside a chunk) stays an error.
            if (!stream_->endedAtChunkBoundary()) throw;
            truncatedTail_ = e.what();
            atEnd_ = true;
        }
    }
    if (pending_.empty()) return std::nullopt;
    // Calls the trace entered but never left (the program was stopped inside them), in call order.
    Call c = std::move(pending_.begin()->second);
    pending_.erase(pending_.begin());
    pendingBytes_ -= c.memoryCost;
    c.flags |= call_flag::kIncomplete;
    return c;
}

}  // namespace lampa::trace
