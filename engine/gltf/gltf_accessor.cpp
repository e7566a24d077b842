#include "gltf/gltf_accessor.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace lampa::gltf {
namespace {

// count elements of component type T, each `cols` columns of `rows` components, from `base` on (element e at
// e * stride, column c at c * colStride), as doubles (every glTF component type converts exactly). One loop per type:
// the loaders read every accessor through here (validation and conversion), so no per-component dispatch.
template <class T>
void readTyped(const unsigned char* base, uint64_t stride, int cols, int rows, uint64_t colStride, uint64_t count,
               double* out) {
    for (uint64_t e = 0; e < count; ++e) {
        const unsigned char* element = base + e * stride;
        for (int c = 0; c < cols; ++c)
            for (int r = 0; r < rows; ++r) {
                T v;
                std::memcpy(&v, element + uint64_t(c) * colStride + uint64_t(r) * sizeof(T), sizeof(T));
                *out++ = double(v);
            }
    }
}

// Column layout of one element: rows per column and the byte distance between columns.
void columns(int componentType, int type, int& cols, int& rows, uint64_t& colStride) {
    const int cs = componentSize(componentType);
    cols = 1;
    rows = componentCount(type);
    if (type == TINYGLTF_TYPE_MAT2 || type == TINYGLTF_TYPE_MAT3 || type == TINYGLTF_TYPE_MAT4) {
        cols = type == TINYGLTF_TYPE_MAT2 ? 2 : type == TINYGLTF_TYPE_MAT3 ? 3 : 4;
        rows = cols;
    }
    colStride = (uint64_t(rows) * cs + 3) / 4 * 4;  // matrix columns start on 4-byte boundaries
    if (cols == 1) colStride = uint64_t(rows) * cs;
}

void readElements(const tinygltf::Model& model, int viewIndex, uint64_t byteOffset, uint64_t stride,
                  int componentType, int type, uint64_t count, double* out) {
    const tinygltf::BufferView& view = model.bufferViews[size_t(viewIndex)];
    const unsigned char* base = model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + byteOffset;
    int cols = 0, rows = 0;
    uint64_t colStride = 0;
    columns(componentType, type, cols, rows, colStride);
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return readTyped<int8_t>(base, stride, cols, rows, colStride, count, out);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return readTyped<uint8_t>(base, stride, cols, rows, colStride, count, out);
        case TINYGLTF_COMPONENT_TYPE_SHORT: return readTyped<int16_t>(base, stride, cols, rows, colStride, count, out);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return readTyped<uint16_t>(base, stride, cols, rows, colStride, count, out);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return readTyped<uint32_t>(base, stride, cols, rows, colStride, count, out);
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return readTyped<float>(base, stride, cols, rows, colStride, count, out);
        default: std::fill(out, out + count * uint64_t(cols) * uint64_t(rows), 0.0);  // not a glTF type: zeros, as before
    }
}

}  // namespace

int componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // includes 5124 (INT) and 5130 (DOUBLE): not glTF 2.0 component types
    }
}

int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

uint64_t elementSize(int componentType, int type) {
    int cols = 0, rows = 0;
    uint64_t colStride = 0;
    columns(componentType, type, cols, rows, colStride);
    return uint64_t(cols) * colStride;
}

uint64_t elementStride(const tinygltf::Model& model, const tinygltf::Accessor& a) {
    if (a.bufferView >= 0 && model.bufferViews[size_t(a.bufferView)].byteStride != 0)
        return model.bufferViews[size_t(a.bufferView)].byteStride;
    return elementSize(a.componentType, a.type);
}

std::vector<uint64_t> readSparseIndices(const tinygltf::Model& model, const tinygltf::Accessor& a) {
    const uint64_t n = uint64_t(a.sparse.count);
    std::vector<double> raw(n);
    const int ct = a.sparse.indices.componentType;
    readElements(model, a.sparse.indices.bufferView, uint64_t(a.sparse.indices.byteOffset), uint64_t(componentSize(ct)),
                 ct, TINYGLTF_TYPE_SCALAR, n, raw.data());
    std::vector<uint64_t> out(n);
    for (uint64_t i = 0; i < n; ++i) out[i] = uint64_t(raw[i]);
    return out;
}

void readAccessorRange(const tinygltf::Model& model, int index, uint64_t first, uint64_t count, double* out) {
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    const uint64_t stride = elementStride(model, a);
    readElements(model, a.bufferView, a.byteOffset + first * stride, stride, a.componentType, a.type, count, out);
}

std::vector<double> readAccessorRaw(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    const uint64_t nc = uint64_t(componentCount(a.type));
    std::vector<double> out(a.count * nc, 0.0);
    if (a.bufferView >= 0)
        readElements(model, a.bufferView, a.byteOffset, elementStride(model, a), a.componentType, a.type, a.count,
                     out.data());
    if (a.sparse.isSparse) {
        const std::vector<uint64_t> idx = readSparseIndices(model, a);
        std::vector<double> values(idx.size() * nc);
        readElements(model, a.sparse.values.bufferView, uint64_t(a.sparse.values.byteOffset),
                     elementSize(a.componentType, a.type), a.componentType, a.type, idx.size(), values.data());
        for (size_t i = 0; i < idx.size(); ++i)
            std::copy(values.begin() + std::ptrdiff_t(i * nc), values.begin() + std::ptrdiff_t((i + 1) * nc),
                      out.begin() + std::ptrdiff_t(idx[i] * nc));
    }
    return out;
}

double normalizedValue(double raw, int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return std::max(raw / 127.0, -1.0);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return raw / 255.0;
        case TINYGLTF_COMPONENT_TYPE_SHORT: return std::max(raw / 32767.0, -1.0);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return raw / 65535.0;
        default: return raw;
    }
}

}  // namespace lampa::gltf
