// Mutations of a trace at the level of its structure (trace_mutator.h): calls (drop, duplicate, swap, move,
// rename, insert a made-up call, cut the trace short), typed values (edge values per type, GL enums, wrong
// types, blob and array lengths), the header and the chunking; the uncompressed stream and the container
// bytes for the rest. What it writes has its enum signatures cut to the values in use (trace_model.h).
#include "fuzz/trace_mutator.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "fuzz/trace_model.h"

namespace lampa::fuzz {
namespace {

using trace::Call;
using trace::Value;
using trace::ValueKind;

// Function names the GL machine dispatches on (engine/gl_import/*.cpp): a renamed or made-up call with one of
// these reaches its handler; the window-system ones create the context and end frames.
constexpr const char* kFunctions[] = {
    "glXCreateContext", "glXMakeCurrent", "glXSwapBuffers", "glXCreateNewContext", "eglCreateContext",
    "eglSwapBuffers", "glBegin", "glEnd", "glVertex2f", "glVertex3f", "glVertex3fv", "glVertex4f", "glVertex3d",
    "glVertex2i", "glVertex3s", "glNormal3f", "glNormal3fv", "glNormal3b", "glNormal3d", "glColor3f", "glColor4f",
    "glColor4ub", "glColor3ubv", "glColor4fv", "glColor3d", "glTexCoord2f", "glTexCoord2fv", "glTexCoord1f",
    "glTexCoord4f", "glLightfv", "glLightf", "glLighti", "glLightiv", "glLightModelfv", "glLightModeli",
    "glLightModelf", "glMaterialfv", "glMaterialf", "glMateriali", "glMaterialiv", "glColorMaterial",
    "glMatrixMode", "glLoadIdentity", "glLoadMatrixf", "glLoadMatrixd", "glMultMatrixf", "glMultMatrixd",
    "glPushMatrix", "glPopMatrix", "glTranslatef", "glTranslated", "glRotatef", "glRotated", "glScalef",
    "glScaled", "glFrustum", "glOrtho", "glViewport", "glEnable", "glDisable", "glShadeModel", "glFrontFace",
    "glCullFace", "glPolygonMode", "glDepthFunc", "glDepthMask", "glClear", "glClearColor", "glClearDepth",
    "glNewList", "glEndList", "glCallList", "glCallLists", "glGenLists", "glDeleteLists", "glListBase",
    "glGenTextures", "glBindTexture", "glTexImage2D", "glTexParameteri", "glTexParameterf", "glTexParameteriv",
    "glTexEnvi", "glTexEnvf", "glTexEnvfv", "glPixelStorei", "glDeleteTextures", "glEnableClientState",
    "glDisableClientState", "glVertexPointer", "glNormalPointer", "glColorPointer", "glTexCoordPointer",
    "glInterleavedArrays", "glDrawArrays", "glDrawElements", "glDrawRangeElements", "glArrayElement",
    "glClientActiveTexture", "glBindBuffer", "glGenBuffers", "glBufferData", "glPushAttrib", "glPopAttrib",
    "glPushClientAttrib", "glPopClientAttrib", "glBlendFunc", "glAlphaFunc", "glHint", "glScissor", "glFinish",
    "glGetFloatv", "glLineWidth", "glUseProgram", "glFogfv", "glStencilFunc", "glStencilOp", "glStencilMask",
    "glClearStencil", "glPolygonOffset", "glDepthRange", "glLogicOp", "glRenderMode", "glLineStipple",
    "glPointSize", "glBlendFuncSeparate", "glBlendEquation", "glColorMask", "glRectf"};

// GL 1.x enum values the machine checks (GL 2.1's gl.h): primitive modes, lights and their parameters, faces,
// matrix modes, list modes, capabilities, types, texture and array state, attribute bits.
constexpr uint64_t kGlEnums[] = {
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 0x4000, 0x4001, 0x4007, 0x4008, 0x0B50, 0x1200, 0x1201, 0x1202, 0x1203, 0x1204,
    0x1205, 0x1206, 0x1207, 0x1208, 0x1209, 0x1600, 0x1601, 0x1602, 0x1603, 0x0404, 0x0405, 0x0408, 0x1700, 0x1701,
    0x1702, 0x1300, 0x1301, 0x0DE1, 0x0DE0, 0x1908, 0x1907, 0x1909, 0x190A, 0x1406, 0x1400, 0x1401, 0x1402, 0x1403,
    0x1404, 0x1405, 0x140A, 0x8074, 0x8075, 0x8076, 0x8078, 0x0B57, 0x0BA1, 0x803A, 0x0B44, 0x0B71, 0x0BE2, 0x0B60,
    0x0BC0, 0x0C11, 0x0C60, 0x1D00, 0x1D01, 0x0900, 0x0901, 0x0B53, 0x0B51, 0x0B52, 0x81F8, 0x81FA, 0x2801, 0x2800,
    0x2802, 0x2803, 0x2600, 0x2601, 0x2700, 0x2703, 0x2901, 0x2900, 0x812F, 0x2100, 0x2101, 0x1E01, 0x2200, 0x2300,
    0x0CF5, 0x0CF2, 0x1B00, 0x1B01, 0x1B02, 0x4000, 0x0100, 0x000FFFFF, 0xFFFFFFFF, 0x0040, 0x2000, 0x1000, 0x0001,
    0x8892, 0x8893, 0x0201, 0x0203, 0x0207, 0x2A21, 0x2A23, 0x2A25, 0x2A2C, 0x84C0, 0x84C1, 0x0B54, 0x0B55,
    // 1.2 state: stencil test and operations, polygon offset, logic op, smooth lines, render modes.
    0x0B90, 0x1E00, 0x1E02, 0x1E03, 0x150A, 0x8507, 0x8508, 0x8037, 0x2A02, 0x0BF2, 0x1506, 0x150F, 0x0B20,
    0x1C00, 0x1C01, 0x1C02};

constexpr uint64_t kIntEdges[] = {0,          1,           2,          3,          4,          7,
                                  8,          16,          255,        256,        65535,      65536,
                                  0x7fffffff, 0x80000000,  0xffffffff, 0x100000000, 1ull << 53, 0x7fffffffffffffff,
                                  0x8000000000000000, 0xffffffffffffffff};

constexpr double kFloatEdges[] = {0.0,     -0.0,    1.0,     -1.0,   0.5,      2.0,     90.0,   180.0, 360.0,
                                  128.0,   1e-7,    1e7,     16777217.0, 2147483648.0, double(FLT_MAX), -double(FLT_MAX),
                                  double(FLT_MIN), double(std::numeric_limits<float>::denorm_min()), 1e39, DBL_MAX,
                                  std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::quiet_NaN()};

class Mutator {
public:
    Mutator(TraceModel& m, unsigned seed, const ByteMutator& bytes) : m_(m), rng_(seed), bytes_(bytes) {
        for (const Call& c : m_.calls) collectEnums(c);
    }

    size_t pick(size_t n) { return n ? size_t(rng_() % n) : 0; }
    bool chance(unsigned oneIn) { return rng_() % oneIn == 0; }

    // One structural change; false when the model has nothing it applies to.
    bool mutate() {
        auto& calls = m_.calls;
        switch (pick(13)) {
            case 0:  // drop a call
                if (calls.empty()) return false;
                calls.erase(calls.begin() + long(pick(calls.size())));
                return true;
            case 1: {  // duplicate a call in place, or a run of calls (a frame again)
                if (calls.empty()) return false;
                const size_t at = pick(calls.size()), n = std::min(calls.size() - at, 1 + pick(chance(4) ? 64 : 2));
                std::vector<Call> run(calls.begin() + long(at), calls.begin() + long(at + n));
                calls.insert(calls.begin() + long(at + n), run.begin(), run.end());
                return true;
            }
            case 2:  // swap two calls
                if (calls.size() < 2) return false;
                std::swap(calls[pick(calls.size())], calls[pick(calls.size())]);
                return true;
            case 3: {  // copy a call to another place (a draw call before its state, a swap in a glBegin)
                if (calls.empty()) return false;
                Call c = calls[pick(calls.size())];
                calls.insert(calls.begin() + long(pick(calls.size() + 1)), std::move(c));
                return true;
            }
            case 4: {  // rename a call: its arguments reach another handler
                if (calls.empty()) return false;
                Call& c = calls[pick(calls.size())];
                auto sig = std::make_shared<trace::FunctionSig>(*c.sig);
                sig->name = functionName();
                c.sig = std::move(sig);
                return true;
            }
            case 5:  // insert a made-up call
                calls.insert(calls.begin() + long(pick(calls.size() + 1)), madeUpCall());
                return true;
            case 6:
            case 7:
            case 8: {  // one value of one call: an edge value of its type, a GL enum, another type
                Value* v = someValue();
                if (!v) return false;
                if (chance(4)) retype(*v);
                else mutateValue(*v);
                return true;
            }
            case 9: {  // an argument more or fewer; the return value; the fake and incomplete flags; the thread
                if (calls.empty()) return false;
                Call& c = calls[pick(calls.size())];
                switch (pick(6)) {
                    case 0: c.args.push_back(randomValue()); break;
                    case 1:
                        if (c.args.empty()) return false;
                        c.args.pop_back();
                        break;
                    case 2: c.hasRet = !c.hasRet, c.ret = randomValue(); break;
                    case 3: c.flags ^= trace::call_flag::kFake; break;
                    case 4: c.flags ^= trace::call_flag::kIncomplete; break;
                    default: c.thread = chance(2) ? 0 : kIntEdges[pick(std::size(kIntEdges))]; break;
                }
                return true;
            }
            case 10:  // the header
                if (chance(2)) m_.semanticVersion = pick(7);
                else if (!m_.properties.empty() && chance(2)) m_.properties.pop_back();
                else m_.properties.emplace_back(chance(2) ? "process.name" : "x", std::string(pick(300), 'p'));
                return true;
            case 11:  // the trace cut after a call (a capture stopped early): later calls dropped
                if (calls.size() < 2) return false;
                calls.resize(1 + pick(calls.size() - 1));
                return true;
            default: {  // a call's arguments shuffled (a glLightfv with its pname and params swapped)
                if (calls.empty()) return false;
                Call& c = calls[pick(calls.size())];
                if (c.args.size() < 2) return false;
                std::swap(c.args[pick(c.args.size())], c.args[pick(c.args.size())]);
                return true;
            }
        }
    }

private:
    void collectEnums(const Call& c) {
        for (const Value& v : c.args) collectEnums(v, 0);
    }
    void collectEnums(const Value& v, int depth) {
        if (depth > 4 || enums_.size() > 4096) return;
        if (v.kind() == ValueKind::Enum) {
            enums_.insert(uint64_t(v.asEnum().value));
            if (!enumSig_) enumSig_ = v.asEnum().sig;
        } else if (v.kind() == ValueKind::Array) {
            for (const Value& e : v.asArray()) collectEnums(e, depth + 1);
        }
    }

    std::string functionName() {
        // Half the time a name the trace already has (its own vocabulary), else one the machine handles.
        if (!m_.calls.empty() && chance(2)) return m_.calls[pick(m_.calls.size())].name();
        return kFunctions[pick(std::size(kFunctions))];
    }

    uint64_t glEnum() {
        if (!enums_.empty() && chance(2)) return *std::next(enums_.begin(), long(pick(enums_.size())));
        return kGlEnums[pick(std::size(kGlEnums))];
    }

    double floatEdge() {
        if (chance(3)) return double(int(pick(21)) - 10) * 0.25;
        return kFloatEdges[pick(std::size(kFloatEdges))];
    }

    uint64_t intEdge() {
        switch (pick(4)) {
            case 0: return glEnum();
            case 1: return pick(40);
            default: return kIntEdges[pick(std::size(kIntEdges))];
        }
    }

    // A value of a random kind, mostly the kinds GL arguments have.
    Value randomValue(int depth = 0) {
        Value v;
        switch (pick(depth > 1 ? 8 : 10)) {
            case 0: v.data = uint64_t(intEdge()); break;
            case 1: v.data = -int64_t(pick(1000)) - 1; break;
            case 2: v.data = float(floatEdge()); break;
            case 3: v.data = floatEdge(); break;
            case 4:
                if (enumSig_) v.data = trace::EnumValue{enumSig_, int64_t(glEnum())};
                else v.data = uint64_t(glEnum());
                break;
            case 5: v.data = trace::BlobValue{std::vector<uint8_t>(pick(4) * 16, uint8_t(pick(256)))}; break;
            case 6: v.data = trace::OpaqueValue{chance(2) ? 0 : 0x1000 + pick(4096)}; break;
            case 7: break;  // null
            default: {
                trace::ArrayValue a;
                const size_t n = chance(3) ? 16 : 1 + pick(4);
                for (size_t i = 0; i < n; ++i) a.elements.push_back(randomValue(depth + 1));
                v.data = std::move(a);
                break;
            }
        }
        return v;
    }

    Call madeUpCall() {
        Call c;
        auto sig = std::make_shared<trace::FunctionSig>();
        sig->name = functionName();
        const size_t n = pick(5);
        for (size_t i = 0; i < n; ++i) {
            sig->argNames.push_back(std::string(1, char('a' + i)));
            c.args.push_back(randomValue());
        }
        c.sig = std::move(sig);
        return c;
    }

    // A value somewhere in a random call (its args, its return value, inside arrays, structs and reprs).
    Value* someValue() {
        if (m_.calls.empty()) return nullptr;
        Call& c = m_.calls[pick(m_.calls.size())];
        std::vector<Value*> all;
        for (Value& a : c.args) collect(a, all, 0);
        if (c.hasRet) collect(c.ret, all, 0);
        return all.empty() ? nullptr : all[pick(all.size())];
    }
    static void collect(Value& v, std::vector<Value*>& out, int depth) {
        if (out.size() > 100000) return;
        out.push_back(&v);
        if (depth > 8) return;
        if (auto* a = std::get_if<trace::ArrayValue>(&v.data))
            for (Value& e : a->elements) collect(e, out, depth + 1);
        else if (auto* s = std::get_if<trace::StructValue>(&v.data))
            for (Value& e : s->members) collect(e, out, depth + 1);
        else if (auto* r = std::get_if<trace::ReprValue>(&v.data))
            for (Value& e : r->humanAndMachine) collect(e, out, depth + 1);
    }

    // libFuzzer's byte mutations of a string or blob body, at most `cap` bytes of it and 16 more.
    void mutateBytes(std::string& s, size_t cap) {
        const size_t used = std::min(std::max<size_t>(s.size(), 1), cap);
        s.resize(used + 16, '\0');
        s.resize(bytes_(reinterpret_cast<uint8_t*>(s.data()), used, s.size()));
    }

    void mutateValue(Value& v) {
        switch (v.kind()) {
            case ValueKind::Bool: v.data = !v.asBool(); break;
            case ValueKind::SInt:
                v.data = chance(2) ? -int64_t(pick(1u << 20)) : int64_t(uint64_t(0) - intEdge());  // wraps, never overflows
                break;
            case ValueKind::UInt: v.data = chance(4) ? std::get<uint64_t>(v.data) + pick(3) - 1 : intEdge(); break;
            case ValueKind::Float: v.data = float(floatEdge()); break;
            case ValueKind::Double: v.data = floatEdge(); break;
            case ValueKind::String: {
                std::string s = v.asString();
                if (chance(4)) s = chance(2) ? std::string() : std::string(pick(5000), 'A');
                else mutateBytes(s, 4096);
                v.data = trace::StringValue{std::move(s)};
                break;
            }
            case ValueKind::Blob: {  // its length first: a pointer's data shorter or longer than the draw reads
                std::vector<uint8_t> b = v.asBlob();
                switch (pick(5)) {
                    case 0: b.clear(); break;
                    case 1: b.resize(b.size() / 2); break;
                    case 2: b.resize(std::min<size_t>(b.size() * 2 + 1, 1 << 18), uint8_t(pick(256))); break;
                    case 3: b.resize(b.size() ? b.size() - 1 : 3, 0xff); break;
                    default: {
                        std::string s(b.begin(), b.end());
                        mutateBytes(s, 1 << 18);
                        b.assign(s.begin(), s.end());
                    }
                }
                v.data = trace::BlobValue{std::move(b)};
                break;
            }
            case ValueKind::Enum: {
                trace::EnumValue e = v.asEnum();
                if (!e.sig->values.empty() && chance(2)) e.value = e.sig->values[pick(e.sig->values.size())].second;
                else e.value = chance(4) ? -1 - int64_t(pick(4)) : int64_t(glEnum());
                v.data = std::move(e);
                break;
            }
            case ValueKind::Bitmask: {
                trace::BitmaskValue b = v.asBitmask();
                b.value = chance(2) ? b.value ^ (uint64_t(1) << pick(64)) : intEdge();
                v.data = std::move(b);
                break;
            }
            case ValueKind::Array: {  // its length: an element dropped, repeated, or the array emptied or grown
                std::vector<Value> a = v.asArray();
                switch (pick(5)) {
                    case 0: a.clear(); break;
                    case 1:
                        if (!a.empty()) a.erase(a.begin() + long(pick(a.size())));
                        break;
                    case 2:
                        if (!a.empty()) a.insert(a.begin() + long(pick(a.size())), a[pick(a.size())]);
                        break;
                    case 3: a.resize(std::min<size_t>(a.size() * 2 + 1, 4096), a.empty() ? randomValue(2) : a.back()); break;
                    default: a.push_back(randomValue(2)); break;
                }
                v.data = trace::ArrayValue{std::move(a)};
                break;
            }
            case ValueKind::Opaque: v.data = trace::OpaqueValue{chance(2) ? 0 : intEdge()}; break;
            case ValueKind::WString: {
                std::u32string w = v.asWString();
                if (w.empty() || chance(2)) w.push_back(char32_t(chance(2) ? 0xFFFF : 0xD800));
                else w[pick(w.size())] = char32_t(pick(0x110000));
                v.data = trace::WStringValue{std::move(w)};
                break;
            }
            default: v = randomValue(); break;
        }
    }

    // The same argument under another type tag: a float where an int goes, an enum as a plain uint, an array
    // as a blob of its bytes, anything as null.
    void retype(Value& v) {
        Value out;
        switch (v.kind()) {
            case ValueKind::Float:
            case ValueKind::Double:
                if (chance(2)) out.data = v.kind() == ValueKind::Float ? Value{double(v.asFloat())}.data : Value{float(v.asDouble())}.data;
                else out.data = uint64_t(std::isfinite(v.toDouble()) && v.toDouble() >= 0 && v.toDouble() < 1e18 ? uint64_t(v.toDouble()) : 0);
                break;
            case ValueKind::UInt:
            case ValueKind::SInt:
            case ValueKind::Enum:
            case ValueKind::Bitmask:
                switch (pick(5)) {
                    case 0: out.data = float(double(v.toSInt())); break;
                    case 1: out.data = double(v.toSInt()); break;
                    case 2: out.data = v.kind() == ValueKind::UInt ? Value{int64_t(v.toSInt())}.data : Value{v.toUInt()}.data; break;
                    case 3:
                        if (enumSig_) out.data = trace::EnumValue{enumSig_, v.toSInt()};
                        else out.data = trace::OpaqueValue{v.toUInt()};
                        break;
                    default: out.data = trace::ArrayValue{{v}}; break;
                }
                break;
            case ValueKind::Array: {
                if (chance(2)) {
                    std::vector<uint8_t> b;
                    for (const Value& e : v.asArray()) {
                        const float f = e.kind() == ValueKind::Float ? e.asFloat() : 0.0f;
                        uint8_t raw[4];
                        std::memcpy(raw, &f, 4);
                        b.insert(b.end(), raw, raw + 4);
                    }
                    out.data = trace::BlobValue{std::move(b)};
                } else if (!v.asArray().empty()) {
                    out = v.asArray().front();
                }
                break;
            }
            case ValueKind::Blob: {
                trace::ArrayValue a;
                for (size_t i = 0; i < v.asBlob().size() && i < 64; ++i) a.elements.push_back(Value{uint64_t(v.asBlob()[i])});
                out.data = chance(2) ? Value{std::move(a)}.data : Value{trace::OpaqueValue{0x1000}}.data;
                break;
            }
            default: out = randomValue(); break;
        }
        if (chance(8)) out = Value{};
        v = std::move(out);
    }

    TraceModel& m_;
    std::minstd_rand rng_;
    const ByteMutator& bytes_;
    std::set<uint64_t> enums_;                    // every enum value the trace uses
    std::shared_ptr<const trace::EnumSig> enumSig_;  // one of its enum signatures, for values made enums
};

// The uncompressed stream mutated byte-wise and compressed again: the grammar's checks, past the container.
size_t mutateStream(uint8_t* data, size_t size, size_t maxSize, std::minstd_rand& rng, const ByteMutator& bytes) {
    std::optional<std::string> raw = uncompressedStream(std::span<const uint8_t>(data, size));
    if (!raw) return bytes(data, size, maxSize);
    const size_t used = raw->size();
    raw->resize(used + std::min<size_t>(used, 4096) + 16);
    raw->resize(bytes(reinterpret_cast<uint8_t*>(raw->data()), used, raw->size()));
    const std::string out = snappyContainer(*raw, rng() % 4 == 0 ? 1 + rng() % 4096 : size_t(1) << 20);
    if (out.size() > maxSize) return bytes(data, size, maxSize);
    std::memcpy(data, out.data(), out.size());
    return out.size();
}

}  // namespace

size_t mutateTrace(uint8_t* data, size_t size, size_t maxSize, unsigned seed, const ByteMutator& bytes) {
    std::minstd_rand rng(seed);
    const unsigned kind = rng() % 16;
    if (kind == 0) return bytes(data, size, maxSize);                      // the container's bytes
    if (kind <= 3) return mutateStream(data, size, maxSize, rng, bytes);  // the uncompressed stream
    std::optional<TraceModel> model = parseTrace(std::span<const uint8_t>(data, size));
    if (!model) return mutateStream(data, size, maxSize, rng, bytes);
    Mutator m(*model, unsigned(rng()), bytes);
    const unsigned changes = 1 + rng() % 3;
    for (unsigned i = 0, tries = 0; i < changes && tries < 16; ++tries)
        if (m.mutate()) ++i;
    cutEnumSignatures(*model);
    // Mostly apitrace's 1 MiB chunks; sometimes small ones, so that chunk boundaries fall inside events.
    const std::string out = writeTrace(*model, rng() % 8 == 0 ? 1 + rng() % 2048 : size_t(1) << 20);
    if (out.size() > maxSize) return bytes(data, size, maxSize);
    std::memcpy(data, out.data(), out.size());
    return out.size();
}

size_t crossOverTraces(const uint8_t* a, size_t aSize, const uint8_t* b, size_t bSize, uint8_t* out, size_t maxOut,
                       unsigned seed) {
    std::optional<TraceModel> first = parseTrace(std::span<const uint8_t>(a, aSize));
    std::optional<TraceModel> second = parseTrace(std::span<const uint8_t>(b, bSize));
    if (!first || !second) return 0;
    std::minstd_rand rng(seed);
    auto& calls = first->calls;
    auto& other = second->calls;
    // A prefix of the first (its context and state), then a run of the second's calls, then the first's rest.
    const size_t cut = calls.empty() ? 0 : rng() % (calls.size() + 1);
    const size_t from = other.empty() ? 0 : rng() % other.size();
    const size_t n = other.empty() ? 0 : 1 + rng() % (other.size() - from);
    calls.insert(calls.begin() + long(cut), other.begin() + long(from), other.begin() + long(from + n));
    if (rng() % 2) calls.resize(cut + n);
    cutEnumSignatures(*first);
    const std::string bytes = writeTrace(*first);
    if (bytes.size() > maxOut) return 0;
    std::memcpy(out, bytes.data(), bytes.size());
    return bytes.size();
}

}  // namespace lampa::fuzz
