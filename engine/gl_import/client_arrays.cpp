// Client vertex arrays (GL 2.1 section 2.8) as apitrace records them (client_arrays.h): gl*Pointer,
// glEnableClientState / glDisableClientState, glDrawArrays, glDrawElements, glDrawRangeElements,
// glArrayElement, glClientActiveTexture(GL_TEXTURE0); glBindBuffer of buffer 0; and the refusal of GL 1.5+
// buffer objects and GL 2.0 shaders, which --skip-unsupported never skips (the rest of the frame would not
// mean what the program drew). An array draw becomes the glBegin/glEnd it is equivalent to (GL 2.1 section
// 2.8: DrawArrays is ArrayElement of first..first+count-1 between Begin and End), so it is assembled and
// checked by GlMachine::end like any other draw.
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <span>

#include "io/error.h"
#include "gl_import/gl_machine.h"

namespace lampa::gl_import {
namespace {

// Bytes of one component of a GL data type; 0 for a type that is none of them.
size_t typeBytes(uint64_t type) {
    switch (type) {
        case GL_BYTE:
        case GL_UNSIGNED_BYTE: return 1;
        case GL_SHORT:
        case GL_UNSIGNED_SHORT: return 2;
        case GL_INT:
        case GL_UNSIGNED_INT:
        case GL_FLOAT: return 4;
        case GL_DOUBLE: return 8;
        default: return 0;
    }
}

// "GL_FLOAT", for messages (gl/gl_enums.h glName); "?" for a value GL does not name as a type.
std::string typeName(uint64_t type) {
    const char* n = type <= UINT32_MAX ? glName(uint32_t(type)) : nullptr;
    return n && typeBytes(type) ? std::string("GL_") + n : "?";
}

// One component as stored (little-endian host memory, as the tracer copied it), as a double.
double component(const uint8_t* p, uint64_t type) {
    switch (type) {
        case GL_BYTE: return double(int8_t(p[0]));
        case GL_UNSIGNED_BYTE: return double(p[0]);
        case GL_SHORT: { int16_t v; std::memcpy(&v, p, 2); return double(v); }
        case GL_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return double(v); }
        case GL_INT: { int32_t v; std::memcpy(&v, p, 4); return double(v); }
        case GL_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return double(v); }
        case GL_FLOAT: { float v; std::memcpy(&v, p, 4); return double(v); }
        default: { double v; std::memcpy(&v, p, 8); return v; }  // GL_DOUBLE
    }
}

// GL 2.1 table 2.9: colour and normal arrays of integer types are normalised, vertex arrays are not. Mesa
// 22.3 hands arrays to gallium as UNORM / SNORM vertex formats, which llvmpipe fetches as c * (1 / (2^n - 1))
// (unsigned) and max(c / (2^(n-1) - 1), -1) (signed) -- not the (2c + 1) / (2^n - 1) of glColor / glNormal
// with integer arguments, nor glColor4ub's c / 255 (gl_machine_state.cpp convertComponent). Measured:
// tests/trace_programs/trace_arrays.c (GL_BYTE and GL_SHORT normals; GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT and
// GL_SHORT colours): GL_UNSIGNED_BYTE as c / 255.0f is off in 3 pixels (one channel by 1), c * (1 / 255.0f) in 0.
float normalised(double c, uint64_t type) {
    switch (type) {
        case GL_UNSIGNED_BYTE: return float(c) * (1.0f / 255.0f);
        case GL_UNSIGNED_SHORT: return float(c) / 65535.0f;
        case GL_UNSIGNED_INT: return float(c / 4294967295.0);
        case GL_BYTE: return std::max(float(c) / 127.0f, -1.0f);
        case GL_SHORT: return std::max(float(c) / 32767.0f, -1.0f);
        case GL_INT: return std::max(float(c / 2147483647.0), -1.0f);
        default: return float(c);  // GL_FLOAT, GL_DOUBLE: converted to float as they are
    }
}

// The same component read element by element, as glArrayElement does and as Mesa 22.3 reads every array draw
// compiled into a display list (vbo_save_api.c: _mesa_array_element per element): through the
// glNormal3bv / glColor4ubv conversions (convertComponent), not the vertex fetch above. Measured:
// tests/trace_programs/trace_arrays.c `lists` (GL_BYTE normals compiled into list 4: normalised() is off by one
// in 404 pixels).
float asCallComponent(double c, uint64_t type) {
    switch (type) {
        case GL_UNSIGNED_BYTE: return convertComponent(ArgType::UByte, c);
        case GL_UNSIGNED_SHORT: return convertComponent(ArgType::UShort, c);
        case GL_UNSIGNED_INT: return convertComponent(ArgType::UInt, c);
        case GL_BYTE: return convertComponent(ArgType::Byte, c);
        case GL_SHORT: return convertComponent(ArgType::Short, c);
        case GL_INT: return convertComponent(ArgType::Int, c);
        default: return float(c);
    }
}

// The switch of glEnableClientState's argument; nullptr for an array that is not one (GL_INVALID_ENUM).
bool* clientSwitch(ClientArrays& a, uint64_t array) {
    switch (array) {
        case GL_VERTEX_ARRAY: return &a.vertex.enabled;
        case GL_NORMAL_ARRAY: return &a.normal.enabled;
        case GL_COLOR_ARRAY: return &a.color.enabled;
        case GL_TEXTURE_COORD_ARRAY: return &a.activeTexCoord().enabled;  // glClientActiveTexture's unit
        case GL_FOG_COORD_ARRAY: return &a.fogCoord.enabled;
        case GL_SECONDARY_COLOR_ARRAY: return &a.otherEnabled[0];
        case GL_EDGE_FLAG_ARRAY: return &a.otherEnabled[1];
        case GL_INDEX_ARRAY: return &a.otherEnabled[2];
        default: return nullptr;
    }
}
constexpr const char* kOtherArrayNames[3] = {"GL_SECONDARY_COLOR_ARRAY", "GL_EDGE_FLAG_ARRAY", "GL_INDEX_ARRAY"};

// Element i of array `a` as doubles; fails naming the call when the trace does not hold it.
template <class Fail>
std::array<double, 4> fetch(const ClientArray& a, uint64_t i, const char* what, Fail&& fail) {
    const size_t size = typeBytes(a.type);
    const uint64_t stride = a.stride ? uint64_t(a.stride) : size * uint64_t(a.size);  // 0: tightly packed
    if (i > std::numeric_limits<uint32_t>::max()) fail(std::string(what) + " element " + std::to_string(i) + " is past 2^32 - 1");
    const uint64_t bytes = a.bytes ? a.bytes->size() : 0;
    if (a.offset > bytes) fail(std::string(what) + " array's buffer offset " + std::to_string(a.offset) + " is past its " + std::to_string(bytes) + " bytes");
    const uint64_t offset = a.offset + i * stride;  // < 2^48 + 2^32 * 2^31: no overflow
    if (!a.bytes || offset + size * uint64_t(a.size) > bytes)
        fail(std::string(what) + " element " + std::to_string(i) + " (bytes " + std::to_string(offset) + ".." +
             std::to_string(offset + size * uint64_t(a.size)) + ") is past the " + std::to_string(bytes) +
             " bytes the trace holds for it" + (a.bytes ? " (pointer call " + std::to_string(a.pointerCall) + ")" : ""));
    std::array<double, 4> v{0, 0, 0, 1};
    for (int k = 0; k < a.size; ++k) v[size_t(k)] = component(a.bytes->data() + offset + size_t(k) * size, a.type);
    return v;
}

}  // namespace

void GlMachine::onUseProgram(const Context& c) {
    if (c.call.args.at(0).toUInt() != 0)  // never skipped: the frame would not mean what the program drew
        throw InputError(trace_ + ": call " + std::to_string(c.call.no) + " " + c.call.name() + ": shaders (GL 2.0): not supported");
}

// GL 1.5 buffer objects (GL 2.1 section 2.9) as the source of vertex arrays and indices: glBindBuffer of
// GL_ARRAY_BUFFER (the gl*Pointer calls then take an offset into it, section 2.9.1) and GL_ELEMENT_ARRAY_BUFFER
// (glDrawElements' indices an offset into it, 2.9.2); glBufferData defines a buffer's bytes (null data: zeros,
// llvmpipe's fresh memory), glBufferSubData replaces some; a draw reads them as they are at the draw. Buffer 0
// unbinds: client memory again. glMapBuffer / glMapBufferRange as apitrace records them: the returned pointer,
// then one fake memcpy(dest, blob, n) per write into the mapping, before glUnmapBuffer (or
// glFlushMappedBufferRange); the importer writes each into the buffer's bytes. Other targets (pixel buffers) are
// refused by name.
void GlMachine::onBindBuffer(const Context& c) {
    const uint64_t target = c.call.args.at(0).toUInt(), buffer = c.call.args.at(1).toUInt();
    if (target == GL_ARRAY_BUFFER) arrays_.arrayBuffer = buffer;
    else if (target == GL_ELEMENT_ARRAY_BUFFER) arrays_.elementArrayBuffer = buffer;
    else if (buffer != 0) fail(c.call, "buffer target " + typeName(target) + ": not supported");
}

std::shared_ptr<std::vector<uint8_t>>& GlMachine::boundBuffer(const trace::Call& call) {
    const uint64_t target = call.args.at(0).toUInt();
    const uint64_t name = target == GL_ARRAY_BUFFER ? arrays_.arrayBuffer : target == GL_ELEMENT_ARRAY_BUFFER ? arrays_.elementArrayBuffer : 0;
    if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) fail(call, "buffer target " + typeName(target) + ": not supported");
    if (name == 0) fail(call, "no buffer bound to the target (GL_INVALID_OPERATION)");
    return buffers_[name];
}

void GlMachine::onBufferData(const Context& c) {
    // glBufferData(target, size, data, usage)
    std::shared_ptr<std::vector<uint8_t>>& b = boundBuffer(c.call);
    const int64_t size = c.call.args.at(1).toSInt();
    if (size < 0) fail(c.call, "a negative size (GL_INVALID_VALUE)");
    const trace::Value& data = c.call.args.at(2);
    const bool blob = data.kind() == trace::ValueKind::Blob;
    if (blob && data.asBlob().size() < uint64_t(size))
        fail(c.call, "the data blob holds " + std::to_string(data.asBlob().size()) + " bytes, the size is " + std::to_string(size));
    const uint64_t held = bufferBytes_ - (b ? b->size() : 0);
    if (uint64_t(size) > kMaxBufferBytes - held)
        fail(c.call, "buffers of more than " + std::to_string(kMaxBufferBytes >> 20) + " MiB in all: not supported");
    // A new store (GL: the old one is gone, its mapping with it), so that nothing else holds these bytes.
    mappings_.erase(c.call.args.at(0).toUInt() == GL_ARRAY_BUFFER ? arrays_.arrayBuffer : arrays_.elementArrayBuffer);
    auto bytes = std::make_shared<std::vector<uint8_t>>(size_t(size), uint8_t(0));
    if (blob) std::copy_n(data.asBlob().begin(), size_t(size), bytes->begin());
    bufferBytes_ = held + uint64_t(size);
    b = std::move(bytes);
}

void GlMachine::onBufferSubData(const Context& c) {
    // glBufferSubData(target, offset, size, data)
    std::shared_ptr<std::vector<uint8_t>>& b = boundBuffer(c.call);
    const int64_t offset = c.call.args.at(1).toSInt(), size = c.call.args.at(2).toSInt();
    const trace::Value& data = c.call.args.at(3);
    if (!b || offset < 0 || size < 0 || uint64_t(offset) > b->size() || uint64_t(size) > b->size() - uint64_t(offset))
        fail(c.call, "a range outside the buffer's data (GL_INVALID_VALUE)");
    if (data.kind() != trace::ValueKind::Blob || data.asBlob().size() < uint64_t(size))
        fail(c.call, "the data is not in the trace");
    std::copy_n(data.asBlob().begin(), size_t(size), b->begin() + offset);
}

// glMapBuffer(target, access) maps the whole buffer; glMapBufferRange(target, offset, length, access) a range
// (GL 2.1 section 2.9, GL 3.0's range form). The pointer is the call's return value; a failed map (NULL) maps
// nothing. Mapping a mapped buffer is GL_INVALID_OPERATION.
void GlMachine::onMapBuffer(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t name = call.args.at(0).toUInt() == GL_ARRAY_BUFFER ? arrays_.arrayBuffer : arrays_.elementArrayBuffer;
    std::shared_ptr<std::vector<uint8_t>>& b = boundBuffer(call);
    if (!b) fail(call, "a buffer without data (GL_INVALID_OPERATION)");
    if (mappings_.count(name)) fail(call, "the buffer is mapped already (GL_INVALID_OPERATION)");
    if (!call.hasRet || call.ret.isNull()) return;
    BufferMapping m{.pointer = call.ret.toUInt(), .offset = 0, .length = b->size(), .write = true};
    if (call.name() == "glMapBufferRange") {
        const int64_t offset = call.args.at(1).toSInt(), length = call.args.at(2).toSInt();
        if (offset < 0 || length < 0 || uint64_t(offset) > b->size() || uint64_t(length) > b->size() - uint64_t(offset))
            fail(call, "a range outside the buffer's data (GL_INVALID_VALUE)");
        m.offset = uint64_t(offset);
        m.length = uint64_t(length);
        m.write = (call.args.at(3).toUInt() & GL_MAP_WRITE_BIT) != 0;
    } else {
        m.write = call.args.at(1).toUInt() != GL_READ_ONLY;
    }
    mappings_[name] = m;
}

void GlMachine::onUnmapBuffer(const Context& c) {
    const uint64_t name = c.call.args.at(0).toUInt() == GL_ARRAY_BUFFER ? arrays_.arrayBuffer : arrays_.elementArrayBuffer;
    boundBuffer(c.call);
    if (!mappings_.erase(name)) fail(c.call, "the buffer is not mapped (GL_INVALID_OPERATION)");
}

// memcpy(dest, src, n): apitrace's fake call for bytes the program wrote into a mapping (`src` the blob of them).
// They land in the buffer mapped at `dest`; anywhere else, or into a read-only mapping, is refused.
void GlMachine::onMemcpy(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t dest = call.args.at(0).toUInt(), n = call.args.at(2).toUInt();
    const trace::Value& src = call.args.at(1);
    if (src.kind() != trace::ValueKind::Blob || src.asBlob().size() < n) fail(call, "the bytes are not in the trace");
    for (auto& [name, m] : mappings_) {
        if (dest < m.pointer || dest - m.pointer > m.length || n > m.length - (dest - m.pointer)) continue;
        if (!m.write) fail(call, "a write into a buffer mapped GL_READ_ONLY: not supported");
        std::vector<uint8_t>& bytes = *buffers_.at(name);
        std::copy_n(src.asBlob().begin(), size_t(n), bytes.begin() + ptrdiff_t(m.offset + (dest - m.pointer)));
        return;
    }
    fail(call, "a copy into memory that no mapped buffer holds: not supported");
}

void GlMachine::onDeleteBuffers(const Context& c) {
    // glDeleteBuffers(n, names): a bound one is unbound (GL 2.1 section 2.9); the arrays that took it keep the name
    // and read nothing from then on.
    const trace::Value& names = c.call.args.at(1);
    if (names.kind() != trace::ValueKind::Array) return;
    for (const trace::Value& v : names.asArray()) {
        const uint64_t name = v.toUInt();
        if (name == 0) continue;
        if (const auto it = buffers_.find(name); it != buffers_.end()) {
            if (it->second) bufferBytes_ -= it->second->size();
            buffers_.erase(it);
        }
        mappings_.erase(name);  // deleting a mapped buffer unmaps it (GL 2.1 section 2.9)
        if (arrays_.arrayBuffer == name) arrays_.arrayBuffer = 0;
        if (arrays_.elementArrayBuffer == name) arrays_.elementArrayBuffer = 0;
    }
}

void GlMachine::bindArrayBuffers(const trace::Call& call) {
    // Drawing from a mapped buffer is GL_INVALID_OPERATION (GL 2.1 section 2.9.3): Mesa draws nothing.
    if (arrays_.elementArrayBuffer != 0 && mappings_.count(arrays_.elementArrayBuffer))
        fail(call, "indices from a mapped buffer (GL_INVALID_OPERATION)");
    std::vector<ClientArray*> all = {&arrays_.vertex, &arrays_.normal, &arrays_.color, &arrays_.texCoord, &arrays_.fogCoord};
    for (ClientArray& u : arrays_.unitTexCoord) all.push_back(&u);
    for (ClientArray* a : all) {
        if (a->buffer == 0) continue;
        if (a->enabled && mappings_.count(a->buffer)) fail(call, "an array in a mapped buffer (GL_INVALID_OPERATION)");
        const auto it = buffers_.find(a->buffer);
        a->bytes = it == buffers_.end() ? nullptr : it->second;
    }
}

void GlMachine::onEnableClientState(const Context& c) { setClientState(c.call, true); }
void GlMachine::onDisableClientState(const Context& c) { setClientState(c.call, false); }

void GlMachine::setClientState(const trace::Call& call, bool on) {
    bool* s = clientSwitch(arrays_, call.args.at(0).toUInt());
    if (!s) fail(call, "not a client array (GL_INVALID_ENUM)");
    *s = on;
}

// glClientActiveTexture(GL_TEXTURE0 + i) (GL 1.3): the unit whose coordinate array the calls below name; a unit
// past llvmpipe's 8 is GL_INVALID_ENUM (no effect).
void GlMachine::onClientActiveTexture(const Context& c) {
    const uint64_t unit = c.call.args.at(0).toUInt();
    if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + kMaxTextureUnits) return rejected(c.call, "GL_INVALID_ENUM");
    arrays_.clientActive = size_t(unit - GL_TEXTURE0);
}

// gl*Pointer(size, type, stride, pointer); glNormalPointer has no size (3). GL 2.1 section 2.8, table 2.4, and
// Mesa's validate_array: the sizes and types each array takes.
namespace {
bool shortIntFloatDouble(uint64_t t) { return t == GL_SHORT || t == GL_INT || t == GL_FLOAT || t == GL_DOUBLE; }
}  // namespace

void GlMachine::onVertexPointer(const Context& c) {
    const auto& a = c.call.args;
    const uint64_t type = a.at(1).toUInt();
    arrayPointer(c.call, arrays_.vertex, int(a.at(0).toSInt()), type, a.at(2).toSInt(), 3, shortIntFloatDouble(type), 2);
}
void GlMachine::onNormalPointer(const Context& c) {
    const auto& a = c.call.args;
    const uint64_t type = a.at(0).toUInt();
    arrayPointer(c.call, arrays_.normal, 3, type, a.at(1).toSInt(), 2, type == GL_BYTE || shortIntFloatDouble(type), 3);
}
void GlMachine::onColorPointer(const Context& c) {
    const auto& a = c.call.args;
    const uint64_t type = a.at(1).toUInt();
    arrayPointer(c.call, arrays_.color, int(a.at(0).toSInt()), type, a.at(2).toSInt(), 3, typeBytes(type) != 0, 3);
}
void GlMachine::onTexCoordPointer(const Context& c) {
    const auto& a = c.call.args;
    const uint64_t type = a.at(1).toUInt();
    arrayPointer(c.call, arrays_.activeTexCoord(), int(a.at(0).toSInt()), type, a.at(2).toSInt(), 3, shortIntFloatDouble(type), 1);
}
// glFogCoordPointer(type, stride, pointer) (GL 1.4): one GL_FLOAT or GL_DOUBLE a vertex.
void GlMachine::onFogCoordPointer(const Context& c) {
    const auto& a = c.call.args;
    const uint64_t type = a.at(0).toUInt();
    arrayPointer(c.call, arrays_.fogCoord, 1, type, a.at(1).toSInt(), 2, type == GL_FLOAT || type == GL_DOUBLE, 1);
}

void GlMachine::onArrayElement(const Context& c) {
    bindArrayBuffers(c.call);
    const int64_t i = c.call.args.at(0).toSInt();
    if (i < 0) fail(c.call, "a negative element (GL_INVALID_VALUE)");
    arrayVertex(c.call, uint64_t(i), true);
}

void GlMachine::onDrawArrays(const Context& c) {
    const trace::Call& call = c.call;
    bindArrayBuffers(call);
    const auto arg = [&](size_t i) -> const trace::Value& { return call.args.at(i); };
    const int64_t first = arg(1).toSInt(), count = arg(2).toSInt();
    if (first < 0 || count < 0) fail(call, "a negative first or count (GL_INVALID_VALUE)");
    if (first > std::numeric_limits<int32_t>::max()) fail(call, "first past the GLint range");
    if (uint64_t(count) > limits_.maxFrameVertices)  // before the elements are listed
        overBudget(call, std::to_string(count) + " vertices in one draw", &ImportLimits::maxFrameVertices);
    // The last element first: a draw past the bytes the trace holds fails before anything is built.
    const auto failHere = [&](const std::string& w) { fail(call, w); };
    if (count > 0 && arrays_.vertex.enabled) {
        const uint64_t last = uint64_t(first + count - 1);
        fetch(arrays_.vertex, last, "vertex", failHere);
        if (arrays_.normal.enabled) fetch(arrays_.normal, last, "normal", failHere);
        if (arrays_.color.enabled) fetch(arrays_.color, last, "colour", failHere);
        if (arrays_.texCoord.enabled) fetch(arrays_.texCoord, last, "texture coordinate", failHere);
        for (const ClientArray& u : arrays_.unitTexCoord)
            if (u.enabled) fetch(u, last, "texture coordinate", failHere);
        if (arrays_.fogCoord.enabled) fetch(arrays_.fogCoord, last, "fog coordinate", failHere);
    }
    std::vector<uint64_t> elements(static_cast<size_t>(count));
    for (size_t k = 0; k < elements.size(); ++k) elements[k] = uint64_t(first) + k;
    arrayDraw(call, arg(0).toUInt(), elements, false);
}

void GlMachine::onDrawElements(const Context& c) { drawElements(c.call, 1); }
void GlMachine::onDrawRangeElements(const Context& c) { drawElements(c.call, 3); }

void GlMachine::drawElements(const trace::Call& call, size_t at) {
    bindArrayBuffers(call);
    const auto arg = [&](size_t i) -> const trace::Value& { return call.args.at(i); };
    if (at == 3 && arg(2).toUInt() < arg(1).toUInt()) fail(call, "end < start (GL_INVALID_VALUE)");
    const int64_t count = arg(at).toSInt();
    const uint64_t type = arg(at + 1).toUInt();
    if (count < 0) fail(call, "a negative count (GL_INVALID_VALUE)");
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
        fail(call, "indices not GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT (GL_INVALID_ENUM)");
    if (uint64_t(count) > limits_.maxFrameVertices)  // before the elements are listed
        overBudget(call, std::to_string(count) + " vertices in one draw", &ImportLimits::maxFrameVertices);
    const trace::Value& v = arg(at + 2);
    // With an element array buffer bound the indices argument is an offset into it (GL 2.1 section 2.9.2).
    std::shared_ptr<const std::vector<uint8_t>> fromBuffer;
    uint64_t start = 0;
    if (arrays_.elementArrayBuffer != 0) {
        const auto it = buffers_.find(arrays_.elementArrayBuffer);
        if (it == buffers_.end() || !it->second) fail(call, "the element array buffer has no data");
        fromBuffer = it->second;
        start = v.isNull() ? 0 : v.toUInt();
        if (start > fromBuffer->size()) fail(call, "the indices' offset is past the element array buffer's " + std::to_string(fromBuffer->size()) + " bytes");
    } else if (v.kind() != trace::ValueKind::Blob) {
        fail(call, "the indices are not in the trace (no blob)");
    }
    const std::vector<uint8_t>& whole = fromBuffer ? *fromBuffer : v.asBlob();
    const std::span<const uint8_t> b(whole.data() + start, whole.size() - start);
    const size_t size = typeBytes(type);
    if (b.size() / size < uint64_t(count))
        fail(call, "reads " + std::to_string(count) + " indices (" + std::to_string(uint64_t(count) * size) +
                       " bytes) but the trace holds " + std::to_string(b.size()) + " bytes of them");
    std::vector<uint64_t> elements(static_cast<size_t>(count));
    for (size_t k = 0; k < elements.size(); ++k) elements[k] = uint64_t(component(b.data() + k * size, type));
    arrayDraw(call, arg(0).toUInt(), elements, true);
}

void GlMachine::arrayPointer(const trace::Call& call, ClientArray& a, int size, uint64_t type, int64_t stride,
                             size_t pointerArg, bool typeOk, int minSize) {
    // A bad size or type is a GL error that changes nothing: refused as malformed input.
    if (!typeOk) fail(call, "type " + typeName(type) + " (GL_INVALID_ENUM)");
    if (size < minSize || size > 4) fail(call, "size " + std::to_string(size) + " (GL_INVALID_VALUE)");
    if (stride < 0 || stride > std::numeric_limits<int32_t>::max()) fail(call, "a negative stride (GL_INVALID_VALUE)");
    const trace::Value& p = call.args.at(pointerArg);
    a.size = size;
    a.type = type;
    a.stride = stride;
    a.pointerCall = call.no;
    // The fake calls apitrace writes before a draw carry the array's bytes; any other pointer (one the program
    // set that no draw read, NULL) holds none. With an array buffer bound, the pointer is an offset into it.
    a.buffer = arrays_.arrayBuffer;
    a.offset = 0;
    if (a.buffer != 0) {
        a.offset = std::min<uint64_t>(p.isNull() ? 0 : p.toUInt(), uint64_t(1) << 48);  // NULL: offset 0
        a.bytes.reset();
    } else if (p.kind() == trace::ValueKind::Blob) {
        a.bytes = std::make_shared<const std::vector<uint8_t>>(p.asBlob());
    } else {
        a.bytes.reset();
    }
}


void GlMachine::arrayVertex(const trace::Call& call, uint64_t i, bool asCalls) {
    // GL 2.1 section 2.8, ArrayElement: each enabled array's element as if by glNormal / glColor, then glVertex
    // when the vertex array is enabled. Like those calls it sets the current normal and colour. asCalls: the
    // components converted as those calls convert them (asCallComponent), else as the vertex fetch does.
    const auto failHere = [&](const std::string& w) { fail(call, w); };
    const auto component = [asCalls](double c, uint64_t type) {
        return asCalls ? asCallComponent(c, type) : normalised(c, type);
    };
    for (size_t k = 0; k < 3; ++k)
        if (arrays_.otherEnabled[k]) fail(call, std::string(kOtherArrayNames[k]) + ": not supported");
    if (arrays_.normal.enabled) {
        const auto v = fetch(arrays_.normal, i, "normal", failHere);
        state_.current.normal = glm::vec3(component(v[0], arrays_.normal.type), component(v[1], arrays_.normal.type),
                                          component(v[2], arrays_.normal.type));
    }
    if (arrays_.color.enabled) {
        const auto v = fetch(arrays_.color, i, "colour", failHere);
        glm::vec4 c(1.0f);  // size 3: alpha 1
        for (int k = 0; k < arrays_.color.size; ++k) c[k] = component(v[size_t(k)], arrays_.color.type);
        state_.current.color = c;  // unclamped, as for glColor
        colorMaterialTrack();
    }
    if (arrays_.texCoord.enabled) {
        // As glTexCoord (table 2.9: texture coordinates are not normalised): missing t is 0, q must be 1.
        const auto t = fetch(arrays_.texCoord, i, "texture coordinate", failHere);
        const int n = arrays_.texCoord.size;
        if (n == 4 && float(t[3]) != 1.0f) fail(call, "a texture coordinate q other than 1: not supported");
        glm::vec4 tc(0, 0, 0, 1);
        for (int k = 0; k < n; ++k) tc[k] = float(t[size_t(k)]);
        state_.current.texCoord = tc;
    }
    for (size_t u = 0; u < arrays_.unitTexCoord.size(); ++u) {  // units 1 .. 7 the same way (GL 1.3)
        const ClientArray& a = arrays_.unitTexCoord[u];
        if (!a.enabled) continue;
        const auto t = fetch(a, i, "texture coordinate", failHere);
        glm::vec4 tc(0, 0, 0, 1);
        for (int k = 0; k < a.size; ++k) tc[k] = float(t[size_t(k)]);
        setUnitTexCoord(call, u + 1, tc);
    }
    if (arrays_.fogCoord.enabled) state_.current.fogCoord = float(fetch(arrays_.fogCoord, i, "fog coordinate", failHere)[0]);
    if (begun_) {  // between glBegin and glEnd the enabled arrays' attributes are per-vertex ones (vbo_format.h)
        const uint8_t attributes = (arrays_.normal.enabled ? kAttribNormal : 0) | (arrays_.color.enabled ? kAttribColor : 0) |
                                   (arrays_.texCoord.enabled ? kAttribTexCoord : 0) | (arrays_.fogCoord.enabled ? kAttribFogCoord : 0);
        vbo_.attribute(attributes, true, inList());
    }
    if (!arrays_.vertex.enabled) return;
    const auto v = fetch(arrays_.vertex, i, "vertex", failHere);
    // Vertex coordinates are not normalised (table 2.9); w must be 1 as for glVertex4.
    if (arrays_.vertex.size == 4 && float(v[3]) != 1.0f) fail(call, "a vertex w other than 1: not supported");
    // Outside glBegin/glEnd its glVertex draws nothing (emitVertex, as glVertex).
    emitVertex(call, glm::vec3(float(v[0]), float(v[1]), float(v[2])));
}

void GlMachine::arrayDraw(const trace::Call& call, uint64_t glMode, const std::vector<uint64_t>& elements, bool indexed) {
    const auto mode = primitiveMode(glMode);
    if (!mode) fail(call, "not a primitive mode (GL_INVALID_ENUM)");
    // Mesa 22.3 (compatibility profile): without the vertex array enabled a draw draws nothing.
    if (!arrays_.vertex.enabled || elements.empty()) return;
    // GL 2.1 section 2.8: DrawArrays / DrawElements draw as Begin(mode), ArrayElement(each), End -- except that
    // the current normal and colour are left as they were (Mesa leaves them; GL says they are undefined), also
    // when a list runs the draw (Mesa compiles it with no_current_update). Compiled into a list, Mesa reads the
    // arrays element by element (asCallComponent); GL_COMPILE_AND_EXECUTE then runs the compiled vertices as
    // immediate glColor / glNormal / glVertex calls, which do set the current values and the colour-material
    // material (measured: trace_arrays lists, the triangle after list 4).
    const bool listed = defining_.has_value() || !executingLists_.empty();
    const bool keepsCurrent = defining_.has_value() && compileAndExecute_;
    const CurrentGroup saved = state_.current;
    const MaterialFaces savedMaterial = state_.lighting.material;  // colour material follows the array colours only per vertex
    // An array draw is a primitive of its own, whose per-vertex attributes are its enabled arrays (vbo_format.h).
    vbo_.flush(inList());
    beginPrimitive(call, *mode);
    try {
        for (uint64_t e : elements) arrayVertex(call, e, listed);
    } catch (...) {
        begun_.reset();
        state_.current = saved;
        state_.lighting.material = savedMaterial;
        throw;
    }
    if (!keepsCurrent) {
        state_.current = saved;
        state_.lighting.material = savedMaterial;
    }
    end(call, indexed);
    vbo_.flush(inList());
}

}  // namespace lampa::gl_import
