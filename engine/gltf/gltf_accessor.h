// Reading accessor data (glTF 2.0 section 3.6). Only for accessors the validator (gltf_validate.cpp) has
// already checked: every range, stride and sparse index here is known to be inside its buffer.
#pragma once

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

// The sparse indices of an accessor, as stored (not checked here).
std::vector<uint64_t> readSparseIndices(const tinygltf::Model& model, const tinygltf::Accessor& accessor);

// glTF's normalized-integer to float rules (section 3.11): unsigned c / (2^n - 1), signed max(c / (2^(n-1) - 1), -1).
double normalizedValue(double raw, int componentType);

}  // namespace lampa::gltf
