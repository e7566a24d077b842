// Reading a trace into a TraceModel and writing it back (trace_model.h). The encoding is apitrace's
// (docs/FORMAT.markdown, "Grammar"), the same that engine/trace/trace_reader.cpp decodes.
#include "fuzz/trace_model.h"

#include <bit>
#include <map>

#include <snappy.h>

#include "io/error.h"

namespace lampa::fuzz {
namespace {

using trace::Value;
using trace::ValueKind;

// Signatures are numbered per kind, in order of first use (the reader keys them by id, not by content).
class Writer {
public:
    std::string out;

    void byte(int b) { out += char(uint8_t(b)); }
    // uint: 7 bits a byte, least significant first, the high bit on every byte but the last.
    void uint(uint64_t v) {
        do {
            uint8_t b = v & 0x7f;
            v >>= 7;
            if (v) b |= 0x80;
            out += char(b);
        } while (v);
    }
    void str(std::string_view s) {
        uint(s.size());
        out.append(s.data(), s.size());
    }
    template <class T>
    void fixed(T v) {  // floats and doubles little endian, as the tracer writes host memory
        const auto bits = std::bit_cast<std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>(v);
        for (size_t i = 0; i < sizeof(T); ++i) byte(int(bits >> (8 * i)) & 0xff);
    }
    // A sint as enum signatures and values carry it: tag 0x03 and the magnitude of a negative, else 0x04.
    void typedSInt(int64_t v) {
        if (v < 0) {
            byte(0x03);
            uint(uint64_t(0) - uint64_t(v));
        } else {
            byte(0x04);
            uint(uint64_t(v));
        }
    }

    // First use: id and the signature in full; later uses: the id alone.
    bool firstUse(std::map<const void*, uint64_t>& ids, const void* sig) {
        const auto [it, fresh] = ids.emplace(sig, ids.size());
        uint(it->second);
        return fresh;
    }

    void functionSig(const trace::FunctionSig& s) {
        if (!firstUse(functions_, &s)) return;
        str(s.name);
        uint(s.argNames.size());
        for (const std::string& a : s.argNames) str(a);
    }

    void value(const Value& v) {
        byte(tagOf(v));
        switch (v.kind()) {
            case ValueKind::Null:
            case ValueKind::Bool: break;
            case ValueKind::SInt: uint(uint64_t(0) - uint64_t(std::get<int64_t>(v.data))); break;
            case ValueKind::UInt: uint(std::get<uint64_t>(v.data)); break;
            case ValueKind::Float: fixed(v.asFloat()); break;
            case ValueKind::Double: fixed(v.asDouble()); break;
            case ValueKind::String: str(v.asString()); break;
            case ValueKind::Blob:
                uint(v.asBlob().size());
                out.append(reinterpret_cast<const char*>(v.asBlob().data()), v.asBlob().size());
                break;
            case ValueKind::Enum: {
                const trace::EnumValue& e = v.asEnum();
                if (firstUse(enums_, e.sig.get())) {
                    uint(e.sig->values.size());
                    for (const auto& [name, value] : e.sig->values) {
                        str(name);
                        typedSInt(value);
                    }
                }
                typedSInt(e.value);
                break;
            }
            case ValueKind::Bitmask: {
                const trace::BitmaskValue& b = v.asBitmask();
                if (firstUse(bitmasks_, b.sig.get())) {
                    uint(b.sig->flags.size());
                    for (const auto& [name, value] : b.sig->flags) {
                        str(name);
                        uint(value);
                    }
                }
                uint(b.value);
                break;
            }
            case ValueKind::Array:
                uint(v.asArray().size());
                for (const Value& e : v.asArray()) value(e);
                break;
            case ValueKind::Struct: {
                // The reader takes one value per member of the signature: the count is the signature's.
                const trace::StructValue& s = v.asStruct();
                if (firstUse(structs_, s.sig.get())) {
                    str(s.sig->name);
                    uint(s.sig->memberNames.size());
                    for (const std::string& m : s.sig->memberNames) str(m);
                }
                for (size_t i = 0; i < s.sig->memberNames.size(); ++i) value(i < s.members.size() ? s.members[i] : Value{});
                break;
            }
            case ValueKind::Opaque: uint(v.asOpaque()); break;
            case ValueKind::Repr:
                for (const Value& e : std::get<trace::ReprValue>(v.data).humanAndMachine) value(e);
                for (size_t i = std::get<trace::ReprValue>(v.data).humanAndMachine.size(); i < 2; ++i) value(Value{});
                break;
            case ValueKind::WString:
                uint(v.asWString().size());
                for (char32_t c : v.asWString()) uint(uint64_t(c));
                break;
        }
    }

private:
    // The format's type tags (FORMAT "value"): false and true are two tags for one kind.
    static int tagOf(const Value& v) {
        if (v.kind() == ValueKind::Bool) return v.asBool() ? 0x02 : 0x01;
        if (v.kind() == ValueKind::Null) return 0x00;
        return int(v.kind()) + 1;
    }

    std::map<const void*, uint64_t> functions_, enums_, bitmasks_, structs_;
};

}  // namespace

trace::ReadLimits fuzzReadLimits() {
    trace::ReadLimits limits;
    limits.maxChunkBytes = 4 << 20;
    limits.maxBlobBytes = 16 << 20;
    limits.maxCallBytes = 64 << 20;
    limits.maxPendingBytes = 64 << 20;
    limits.maxSignatureBytes = 16 << 20;
    return limits;
}

std::optional<TraceModel> parseTrace(std::span<const uint8_t> bytes) {
    TraceModel m;
    std::optional<trace::TraceReader> reader;
    try {
        reader.emplace(trace::TraceReader::fromMemory(bytes, "mutator", fuzzReadLimits()));
    } catch (const InputError&) {
        return std::nullopt;
    }
    m.semanticVersion = std::min<uint64_t>(reader->semanticVersion(), 6);
    m.properties = reader->properties();
    try {
        while (auto call = reader->next()) m.calls.push_back(std::move(*call));
    } catch (const InputError&) {
        // A malformed tail: the calls before it are the model.
    }
    return m;
}

namespace {

// Every enum value in v (arrays, structs, reprs; the reader bounds their nesting).
void enumValues(trace::Value& v, std::vector<trace::EnumValue*>& out) {
    if (auto* e = std::get_if<trace::EnumValue>(&v.data)) out.push_back(e);
    else if (auto* a = std::get_if<trace::ArrayValue>(&v.data))
        for (trace::Value& x : a->elements) enumValues(x, out);
    else if (auto* s = std::get_if<trace::StructValue>(&v.data))
        for (trace::Value& x : s->members) enumValues(x, out);
    else if (auto* r = std::get_if<trace::ReprValue>(&v.data))
        for (trace::Value& x : r->humanAndMachine) enumValues(x, out);
}

}  // namespace

void cutEnumSignatures(TraceModel& model) {
    std::vector<trace::EnumValue*> all;
    for (trace::Call& c : model.calls) {
        for (trace::Value& a : c.args) enumValues(a, all);
        enumValues(c.ret, all);
    }
    // Old signature -> its cut copy (the old ones stay alive until every value points at the new ones).
    std::map<const trace::EnumSig*, std::pair<std::shared_ptr<const trace::EnumSig>, std::shared_ptr<trace::EnumSig>>> cut;
    for (trace::EnumValue* e : all) {
        if (!e->sig) continue;
        auto [it, fresh] = cut.try_emplace(e->sig.get());
        if (fresh) {
            it->second.first = e->sig;
            it->second.second = std::make_shared<trace::EnumSig>();
            it->second.second->id = e->sig->id;
        }
        trace::EnumSig& small = *it->second.second;
        const std::string_view name = e->sig->nameOf(e->value);
        if (!name.empty() && small.nameOf(e->value).empty()) small.values.emplace_back(name, e->value);
    }
    for (trace::EnumValue* e : all)
        if (e->sig) e->sig = cut.at(e->sig.get()).second;
}

std::string writeTrace(const TraceModel& model, size_t chunkBytes) {
    Writer w;
    // header = version_no semantic_version_no properties; properties end with an empty name.
    w.uint(6);
    w.uint(std::min<uint64_t>(model.semanticVersion, 6));
    for (const auto& [name, value] : model.properties) {
        if (name.empty()) continue;
        w.str(name);
        w.str(value);
    }
    w.str("");
    for (size_t no = 0; no < model.calls.size(); ++no) {
        const trace::Call& c = model.calls[no];
        if (!c.sig) continue;
        // enter = 0x00 thread_no call_sig call_detail*; details: 0x01 arg_no value, 0x05 flags, 0x00 end.
        w.byte(0x00);
        w.uint(c.thread);
        w.functionSig(*c.sig);
        for (size_t i = 0; i < c.args.size(); ++i) {
            w.byte(0x01);
            w.uint(i);
            w.value(c.args[i]);
        }
        if (c.flags & trace::call_flag::kFake) {
            w.byte(0x05);
            w.uint(1);
        }
        w.byte(0x00);
        if (c.flags & trace::call_flag::kIncomplete) continue;
        // leave = 0x01 call_no call_detail*; 0x02 ret value.
        w.byte(0x01);
        w.uint(no);
        if (c.hasRet) {
            w.byte(0x02);
            w.value(c.ret);
        }
        w.byte(0x00);
    }
    return snappyContainer(w.out, chunkBytes);
}

std::optional<std::string> uncompressedStream(std::span<const uint8_t> bytes) {
    if (bytes.size() < 2 || bytes[0] != 'a' || bytes[1] != 't') return std::nullopt;
    std::string raw;
    size_t at = 2;
    while (at + 4 <= bytes.size()) {
        const uint32_t n = uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 |
                           uint32_t(bytes[at + 3]) << 24;
        at += 4;
        if (n > bytes.size() - at) break;
        const char* chunk = reinterpret_cast<const char*>(bytes.data() + at);
        size_t length = 0;
        if (!snappy::GetUncompressedLength(chunk, n, &length) || length > fuzzReadLimits().maxChunkBytes) break;
        std::string part;
        if (!snappy::Uncompress(chunk, n, &part)) break;
        raw += part;
        at += n;
    }
    if (raw.empty()) return std::nullopt;
    return raw;
}

std::string snappyContainer(const std::string& raw, size_t chunkBytes) {
    std::string out = "at";
    chunkBytes = std::max<size_t>(chunkBytes, 1);
    for (size_t pos = 0; pos < raw.size(); pos += chunkBytes) {
        std::string c;
        snappy::Compress(raw.data() + pos, std::min(chunkBytes, raw.size() - pos), &c);
        const uint32_t n = uint32_t(c.size());
        for (int i = 0; i < 4; ++i) out += char(uint8_t(n >> (8 * i)));
        out += c;
    }
    return out;
}

}  // namespace lampa::fuzz
