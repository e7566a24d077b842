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
// glMatrixMode.
enum class MatrixMode : uint8_t { Modelview, Projection, Texture };
// glPolygonMode, per face.
enum class PolygonMode : uint8_t { Point, Line, Fill };
// glDepthFunc, glAlphaFunc, glStencilFunc (GL 2.1 sections 4.1.4-4.1.6).
enum class CompareFunc : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
// glStencilOp (GL 2.1 section 4.1.5).
enum class StencilOp : uint8_t { Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap };
// glBlendFunc(Separate) factors (GL 2.1 table 4.2); SrcAlphaSaturate is a source factor only.
enum class BlendFactor : uint8_t {
    Zero, One, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor, SrcAlpha, OneMinusSrcAlpha, DstAlpha,
    OneMinusDstAlpha, ConstantColor, OneMinusConstantColor, ConstantAlpha, OneMinusConstantAlpha, SrcAlphaSaturate
};
// glBlendEquation(Separate) (GL 2.1 section 4.1.8).
enum class BlendEquation : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };
// glLogicOp (GL 2.1 table 4.3).
enum class LogicOp : uint8_t {
    Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or, Nor, Equiv, Invert, OrReverse, CopyInverted,
    OrInverted, Nand, Set
};
// glFog(GL_FOG_MODE) (GL 2.1 section 3.10).
enum class FogMode : uint8_t { Linear, Exp, Exp2 };

// Texturing (GL 2.1 section 3.8). glTexParameter(GL_TEXTURE_WRAP_S / _T) (section 3.8.7): a lampa Texture
// samples the first three; GL_CLAMP and GL_CLAMP_TO_BORDER are for the trace importer to resolve or refuse
// (glTF's samplers allow only the first three).
enum class TexWrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat, Clamp, ClampToBorder };
// GL_TEXTURE_MAG_FILTER (section 3.8.9), and the filter within one level of a minification filter.
enum class TexFilter : uint8_t { Nearest, Linear };
// GL_TEXTURE_MIN_FILTER (section 3.8.8, table 3.20): within a level, then between levels (*_MIPMAP_*).
enum class TexMinFilter : uint8_t {
    Nearest, Linear, NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear
};
// glBindTexture / glTexImage / glTexParameter targets the importer names (sections 3.8.1, 3.8.11).
enum class TexTarget : uint8_t { Texture1D, Texture2D, Texture3D, CubeMap, Proxy2D };
// glTexEnv(GL_TEXTURE_ENV_MODE) (section 3.8.13, table 3.22; ADD and COMBINE: GL 1.3).
enum class TexEnvMode : uint8_t { Modulate, Decal, Blend, Replace, Add, Combine };
// GL 1.3 GL_COMBINE (section 3.8.13, tables 3.24-3.25): GL_COMBINE_RGB / _ALPHA's function, GL_SOURCEn_RGB / _ALPHA's
// source and GL_OPERANDn_RGB / _ALPHA's operand of a unit's combiner.
enum class CombineFunc : uint8_t { Replace, Modulate, Add, AddSigned, Interpolate, Subtract, Dot3Rgb, Dot3Rgba };
enum class CombineSource : uint8_t { Texture, Constant, PrimaryColor, Previous };
enum class CombineOperand : uint8_t { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };
// glTexGen(GL_TEXTURE_GEN_MODE) (section 2.12.4; NORMAL_MAP and REFLECTION_MAP: GL 1.3).
enum class TexGenMode : uint8_t { ObjectLinear, EyeLinear, SphereMap, NormalMap, ReflectionMap };
// glTexImage's format (section 3.6.4, table 3.6; BGR and BGRA: GL 1.2).
enum class PixelFormat : uint8_t { Red, Green, Blue, Alpha, Rgb, Rgba, Bgr, Bgra, Luminance, LuminanceAlpha };
// glTexImage's internalformat (section 3.8.1, tables 3.15-3.16): the base formats and the sized formats
// the importer accepts (8 bits per component) or names in a refusal.
enum class InternalFormat : uint8_t {
    Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba, Alpha8, Luminance8, Luminance8Alpha8, Intensity8, Rgb8,
    Rgba8, R3G3B2, Rgb5, Rgba4, Rgb5A1, Alpha4, Luminance4, Luminance4Alpha4, Luminance6Alpha2, Intensity4, Rgb4, Rgba2
};
// The data types of pixels (table 3.5) and of vertex arrays and indices (sections 2.8, table 2.2).
enum class DataType : uint8_t { Byte, UnsignedByte, Short, UnsignedShort, Int, UnsignedInt, Float };
// glBegin / glDrawElements modes (GL 2.1 section 2.6.1).
enum class PrimitiveMode : uint8_t {
    Points, Lines, LineLoop, LineStrip, Triangles, TriangleStrip, TriangleFan, Quads, QuadStrip, Polygon
};

// kGlOff: the entry is lampa's "switched off" (glDisable), which has no GL enum of its own (a value no GL enum
// has: GL_ZERO and GL_POINTS are 0).
inline constexpr uint32_t kGlOff = 0xFFFFFFFFu;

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
template <> std::span<const GlEnumEntry<MatrixMode>> glEnumTable<MatrixMode>();
template <> std::span<const GlEnumEntry<PolygonMode>> glEnumTable<PolygonMode>();
template <> std::span<const GlEnumEntry<CompareFunc>> glEnumTable<CompareFunc>();
template <> std::span<const GlEnumEntry<StencilOp>> glEnumTable<StencilOp>();
template <> std::span<const GlEnumEntry<BlendFactor>> glEnumTable<BlendFactor>();
template <> std::span<const GlEnumEntry<BlendEquation>> glEnumTable<BlendEquation>();
template <> std::span<const GlEnumEntry<LogicOp>> glEnumTable<LogicOp>();
template <> std::span<const GlEnumEntry<FogMode>> glEnumTable<FogMode>();
template <> std::span<const GlEnumEntry<TexWrap>> glEnumTable<TexWrap>();
template <> std::span<const GlEnumEntry<TexFilter>> glEnumTable<TexFilter>();
template <> std::span<const GlEnumEntry<TexMinFilter>> glEnumTable<TexMinFilter>();
template <> std::span<const GlEnumEntry<TexTarget>> glEnumTable<TexTarget>();
template <> std::span<const GlEnumEntry<TexEnvMode>> glEnumTable<TexEnvMode>();
template <> std::span<const GlEnumEntry<CombineFunc>> glEnumTable<CombineFunc>();
template <> std::span<const GlEnumEntry<CombineSource>> glEnumTable<CombineSource>();
template <> std::span<const GlEnumEntry<CombineOperand>> glEnumTable<CombineOperand>();
template <> std::span<const GlEnumEntry<TexGenMode>> glEnumTable<TexGenMode>();
template <> std::span<const GlEnumEntry<PixelFormat>> glEnumTable<PixelFormat>();
template <> std::span<const GlEnumEntry<InternalFormat>> glEnumTable<InternalFormat>();
template <> std::span<const GlEnumEntry<DataType>> glEnumTable<DataType>();
template <> std::span<const GlEnumEntry<PrimitiveMode>> glEnumTable<PrimitiveMode>();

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

// The name (without "GL_") of a GL value lampa passes or names, whatever its parameter: the tables above,
// then the capabilities and parameter names no lampa enum holds (glEnable's caps, glLight's, glTexParameter's
// and glPixelStore's pnames, ...). For text where only the value is known (export-gl's C); nullptr for a
// value none names. Where GL gives one value several names the first table wins (0: ZERO, not POINTS).
const char* glName(uint32_t gl);

}  // namespace lampa
