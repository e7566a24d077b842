// Reading accessor data (glTF 2.0 section 3.6). Only for accessors the validator (gltf_validate.cpp) has
// already checked: every range, stride and sparse index here is known to be inside its buffer.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "gltf/tinygltf_config.h"

namespace lampa::gltf {

int componentSize(int componentType);  // bytes; 0 for an unknown component type
int componentCount(int type);          // 1..16; 0 for an unknown type
// Bytes of one element, with the column padding glTF requires for 1- and 2-byte matrices.
uint64_t elementSize(int componentType, int type);
// Bytes between elements: the bufferView's byteStride, else the element size.
uint64_t elementStride(const tinygltf::Model& model, const tinygltf::Accessor& accessor);

// Raw component values (not normalized) of every element, sparse substitution applied:
// count * componentCount doubles. An accessor without a bufferView reads as zeros (then sparse).
std::vector<double> readAccessorRaw(const tinygltf::Model& model, int accessor);

// Elements [first, first + count) of a non-sparse accessor with a bufferView, as readAccessorRaw gives them,
// into `out` (count x components doubles).
void readAccessorRange(const tinygltf::Model& model, int accessor, uint64_t first, uint64_t count, double* out);

// f(e, v) for each element e of the accessor in order, v its components as readAccessorRaw gives them, without
// holding the whole accessor (the validator's scans: a chunk of elements at a time).
template <class F>
void forEachElement(const tinygltf::Model& model, int accessor, F&& f) {
    const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
    const uint64_t nc = uint64_t(componentCount(a.type));
    if (a.sparse.isSparse || a.bufferView < 0) {
        const std::vector<double> v = readAccessorRaw(model, accessor);
        for (uint64_t e = 0; e < a.count; ++e) f(e, v.data() + e * nc);
        return;
    }
    constexpr uint64_t kChunk = 256;
    double chunk[kChunk * 16];  // 16: a MAT4's components, the most an element has
    for (uint64_t first = 0; first < a.count; first += kChunk) {
        const uint64_t n = std::min<uint64_t>(kChunk, a.count - first);
        readAccessorRange(model, accessor, first, n, chunk);
        for (uint64_t e = 0; e < n; ++e) f(first + e, chunk + e * nc);
    }
}

// The sparse indices of an accessor, as stored (not checked here).
std::vector<uint64_t> readSparseIndices(const tinygltf::Model& model, const tinygltf::Accessor& accessor);

// glTF's normalized-integer to float rules (section 3.11): unsigned c / (2^n - 1), signed max(c / (2^(n-1) - 1), -1).
double normalizedValue(double raw, int componentType);

}  // namespace lampa::gltf
