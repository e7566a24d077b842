// Every GL enum lampa models, with its GL name and value: ONE table per enum, read in both directions
// (enum -> name for files and UIs, name -> enum for the extension and the state file, GL value -> enum for
// the trace importer). Names are GL's without the "GL_" prefix ("FRONT_AND_BACK"), as
// docs/LAMPA_fixed_function.md and the state file spell them.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace lampa {

enum class Face : uint8_t { Front, Back, FrontAndBack };
// glCullFace; None means GL_CULL_FACE is disabled.
enum class CullMode : uint8_t { None, Front, Back, FrontAndBack };
enum class FrontFace : uint8_t { CCW, CW };
enum class ShadeModel : uint8_t { Smooth, Flat };
enum class ColorControl : uint8_t { SingleColor, SeparateSpecular };
// glColorMaterial modes. None means GL_COLOR_MATERIAL is disabled.
enum class ColorMaterialMode : uint8_t { None, Emission, Ambient, Diffuse, Specular, AmbientAndDiffuse };

// kGlOff: the entry is lampa's "switched off" (glDisable), which has no GL enum of its own.
inline constexpr uint32_t kGlOff = 0;

template <typename E>
struct GlEnumEntry {
    E value;
    const char* name;  // without "GL_"
    uint32_t gl;       // the GL enum value (GL/gl.h), or kGlOff
};

// The table of one enum type, in declaration order.
template <typename E>
std::span<const GlEnumEntry<E>> glEnumTable();

template <> std::span<const GlEnumEntry<Face>> glEnumTable<Face>();
template <> std::span<const GlEnumEntry<CullMode>> glEnumTable<CullMode>();
template <> std::span<const GlEnumEntry<FrontFace>> glEnumTable<FrontFace>();
template <> std::span<const GlEnumEntry<ShadeModel>> glEnumTable<ShadeModel>();
template <> std::span<const GlEnumEntry<ColorControl>> glEnumTable<ColorControl>();
template <> std::span<const GlEnumEntry<ColorMaterialMode>> glEnumTable<ColorMaterialMode>();

// Enum -> name ("FRONT_AND_BACK").
template <typename E>
const char* toString(E value) {
    for (const GlEnumEntry<E>& e : glEnumTable<E>())
        if (e.value == value) return e.name;
    return "?";
}
// Name -> enum; `withOff` false refuses the "NONE" entry (where a file says "off" by leaving a field out).
template <typename E>
std::optional<E> enumFromName(std::string_view name, bool withOff = true) {
    for (const GlEnumEntry<E>& e : glEnumTable<E>())
        if (name == e.name && (withOff || e.gl != kGlOff)) return e.value;
    return std::nullopt;
}
// GL value -> enum (never the "off" entry: GL has no enum for it).
template <typename E>
std::optional<E> enumFromGl(uint64_t gl) {
    for (const GlEnumEntry<E>& e : glEnumTable<E>())
        if (e.gl != kGlOff && e.gl == gl) return e.value;
    return std::nullopt;
}
// Enum -> GL value (kGlOff for the "off" entry).
template <typename E>
uint32_t toGl(E value) {
    for (const GlEnumEntry<E>& e : glEnumTable<E>())
        if (e.value == value) return e.gl;
    return kGlOff;
}
// "A, B, C": the accepted names, for messages.
template <typename E>
std::string enumNames(bool withOff = true) {
    std::string out;
    for (const GlEnumEntry<E>& e : glEnumTable<E>())
        if (withOff || e.gl != kGlOff) out += std::string(out.empty() ? "" : ", ") + e.name;
    return out;
}

}  // namespace lampa
