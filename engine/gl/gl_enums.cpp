// The enum tables (gl_enums.h). GL values are GL/gl.h's (GL 2.1 spec, table 6.x "Get value" types);
// written out here so that engine/gl needs no GL header.
#include "gl/gl_enums.h"

#include "gl/gl_groups.h"

namespace lampa {
namespace {

constexpr uint32_t kGlFront = 0x0404, kGlBack = 0x0405, kGlFrontAndBack = 0x0408;

constexpr GlEnumEntry<Face> kFaces[] = {
    {Face::Front, "FRONT", kGlFront}, {Face::Back, "BACK", kGlBack}, {Face::FrontAndBack, "FRONT_AND_BACK", kGlFrontAndBack}};
// glCullFace takes the face names; NONE is glDisable(GL_CULL_FACE).
constexpr GlEnumEntry<CullMode> kCullModes[] = {{CullMode::None, "NONE", kGlOff},
                                                {CullMode::Front, "FRONT", kGlFront},
                                                {CullMode::Back, "BACK", kGlBack},
                                                {CullMode::FrontAndBack, "FRONT_AND_BACK", kGlFrontAndBack}};
constexpr GlEnumEntry<FrontFace> kFrontFaces[] = {{FrontFace::CCW, "CCW", 0x0901}, {FrontFace::CW, "CW", 0x0900}};
constexpr GlEnumEntry<ShadeModel> kShadeModels[] = {{ShadeModel::Smooth, "SMOOTH", 0x1D01}, {ShadeModel::Flat, "FLAT", 0x1D00}};
// GL_LIGHT_MODEL_COLOR_CONTROL (GL 1.2).
constexpr GlEnumEntry<ColorControl> kColorControls[] = {{ColorControl::SingleColor, "SINGLE_COLOR", 0x81F9},
                                                        {ColorControl::SeparateSpecular, "SEPARATE_SPECULAR_COLOR", 0x81FA}};
// glColorMaterial's mode; NONE is glDisable(GL_COLOR_MATERIAL).
constexpr GlEnumEntry<ColorMaterialMode> kColorMaterialModes[] = {
    {ColorMaterialMode::None, "NONE", kGlOff},
    {ColorMaterialMode::Emission, "EMISSION", 0x1600},
    {ColorMaterialMode::Ambient, "AMBIENT", 0x1200},
    {ColorMaterialMode::Diffuse, "DIFFUSE", 0x1201},
    {ColorMaterialMode::Specular, "SPECULAR", 0x1202},
    {ColorMaterialMode::AmbientAndDiffuse, "AMBIENT_AND_DIFFUSE", 0x1602}};

constexpr GlEnumEntry<MatrixMode> kMatrixModes[] = {
    {MatrixMode::Modelview, "MODELVIEW", 0x1700}, {MatrixMode::Projection, "PROJECTION", 0x1701}, {MatrixMode::Texture, "TEXTURE", 0x1702}};
constexpr GlEnumEntry<PolygonMode> kPolygonModes[] = {
    {PolygonMode::Point, "POINT", 0x1B00}, {PolygonMode::Line, "LINE", 0x1B01}, {PolygonMode::Fill, "FILL", 0x1B02}};
constexpr GlEnumEntry<CompareFunc> kCompareFuncs[] = {
    {CompareFunc::Never, "NEVER", 0x0200}, {CompareFunc::Less, "LESS", 0x0201}, {CompareFunc::Equal, "EQUAL", 0x0202},
    {CompareFunc::LessEqual, "LEQUAL", 0x0203}, {CompareFunc::Greater, "GREATER", 0x0204},
    {CompareFunc::NotEqual, "NOTEQUAL", 0x0205}, {CompareFunc::GreaterEqual, "GEQUAL", 0x0206},
    {CompareFunc::Always, "ALWAYS", 0x0207}};
// GL_INCR_WRAP / GL_DECR_WRAP: GL 1.4.
constexpr GlEnumEntry<StencilOp> kStencilOps[] = {
    {StencilOp::Keep, "KEEP", 0x1E00}, {StencilOp::Zero, "ZERO", 0}, {StencilOp::Replace, "REPLACE", 0x1E01},
    {StencilOp::Incr, "INCR", 0x1E02}, {StencilOp::Decr, "DECR", 0x1E03}, {StencilOp::Invert, "INVERT", 0x150A},
    {StencilOp::IncrWrap, "INCR_WRAP", 0x8507}, {StencilOp::DecrWrap, "DECR_WRAP", 0x8508}};
// The constant-colour factors: GL 1.4 (ARB_imaging before it).
constexpr GlEnumEntry<BlendFactor> kBlendFactors[] = {
    {BlendFactor::Zero, "ZERO", 0}, {BlendFactor::One, "ONE", 1},
    {BlendFactor::SrcColor, "SRC_COLOR", 0x0300}, {BlendFactor::OneMinusSrcColor, "ONE_MINUS_SRC_COLOR", 0x0301},
    {BlendFactor::DstColor, "DST_COLOR", 0x0306}, {BlendFactor::OneMinusDstColor, "ONE_MINUS_DST_COLOR", 0x0307},
    {BlendFactor::SrcAlpha, "SRC_ALPHA", 0x0302}, {BlendFactor::OneMinusSrcAlpha, "ONE_MINUS_SRC_ALPHA", 0x0303},
    {BlendFactor::DstAlpha, "DST_ALPHA", 0x0304}, {BlendFactor::OneMinusDstAlpha, "ONE_MINUS_DST_ALPHA", 0x0305},
    {BlendFactor::ConstantColor, "CONSTANT_COLOR", 0x8001},
    {BlendFactor::OneMinusConstantColor, "ONE_MINUS_CONSTANT_COLOR", 0x8002},
    {BlendFactor::ConstantAlpha, "CONSTANT_ALPHA", 0x8003},
    {BlendFactor::OneMinusConstantAlpha, "ONE_MINUS_CONSTANT_ALPHA", 0x8004},
    {BlendFactor::SrcAlphaSaturate, "SRC_ALPHA_SATURATE", 0x0308}};
constexpr GlEnumEntry<BlendEquation> kBlendEquations[] = {
    {BlendEquation::Add, "FUNC_ADD", 0x8006}, {BlendEquation::Subtract, "FUNC_SUBTRACT", 0x800A},
    {BlendEquation::ReverseSubtract, "FUNC_REVERSE_SUBTRACT", 0x800B}, {BlendEquation::Min, "MIN", 0x8007},
    {BlendEquation::Max, "MAX", 0x8008}};
constexpr GlEnumEntry<LogicOp> kLogicOps[] = {
    {LogicOp::Clear, "CLEAR", 0x1500}, {LogicOp::And, "AND", 0x1501}, {LogicOp::AndReverse, "AND_REVERSE", 0x1502},
    {LogicOp::Copy, "COPY", 0x1503}, {LogicOp::AndInverted, "AND_INVERTED", 0x1504}, {LogicOp::Noop, "NOOP", 0x1505},
    {LogicOp::Xor, "XOR", 0x1506}, {LogicOp::Or, "OR", 0x1507}, {LogicOp::Nor, "NOR", 0x1508},
    {LogicOp::Equiv, "EQUIV", 0x1509}, {LogicOp::Invert, "INVERT", 0x150A}, {LogicOp::OrReverse, "OR_REVERSE", 0x150B},
    {LogicOp::CopyInverted, "COPY_INVERTED", 0x150C}, {LogicOp::OrInverted, "OR_INVERTED", 0x150D},
    {LogicOp::Nand, "NAND", 0x150E}, {LogicOp::Set, "SET", 0x150F}};
constexpr GlEnumEntry<FogMode> kFogModes[] = {
    {FogMode::Linear, "LINEAR", 0x2601}, {FogMode::Exp, "EXP", 0x0800}, {FogMode::Exp2, "EXP2", 0x0801}};

// Texturing (GL 2.1 section 3.8). GL_CLAMP_TO_EDGE: GL 1.2; GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT: GL 1.3, 1.4.
constexpr GlEnumEntry<TexWrap> kTexWraps[] = {
    {TexWrap::Repeat, "REPEAT", 0x2901}, {TexWrap::ClampToEdge, "CLAMP_TO_EDGE", 0x812F},
    {TexWrap::MirroredRepeat, "MIRRORED_REPEAT", 0x8370}, {TexWrap::Clamp, "CLAMP", 0x2900},
    {TexWrap::ClampToBorder, "CLAMP_TO_BORDER", 0x812D}};
constexpr GlEnumEntry<TexFilter> kTexFilters[] = {{TexFilter::Nearest, "NEAREST", 0x2600}, {TexFilter::Linear, "LINEAR", 0x2601}};
constexpr GlEnumEntry<TexMinFilter> kTexMinFilters[] = {
    {TexMinFilter::Nearest, "NEAREST", 0x2600}, {TexMinFilter::Linear, "LINEAR", 0x2601},
    {TexMinFilter::NearestMipmapNearest, "NEAREST_MIPMAP_NEAREST", 0x2700},
    {TexMinFilter::LinearMipmapNearest, "LINEAR_MIPMAP_NEAREST", 0x2701},
    {TexMinFilter::NearestMipmapLinear, "NEAREST_MIPMAP_LINEAR", 0x2702},
    {TexMinFilter::LinearMipmapLinear, "LINEAR_MIPMAP_LINEAR", 0x2703}};
constexpr GlEnumEntry<TexTarget> kTexTargets[] = {
    {TexTarget::Texture1D, "TEXTURE_1D", 0x0DE0}, {TexTarget::Texture2D, "TEXTURE_2D", 0x0DE1},
    {TexTarget::Texture3D, "TEXTURE_3D", 0x806F}, {TexTarget::CubeMap, "TEXTURE_CUBE_MAP", 0x8513},
    {TexTarget::Proxy2D, "PROXY_TEXTURE_2D", 0x8064}};
constexpr GlEnumEntry<TexEnvMode> kTexEnvModes[] = {
    {TexEnvMode::Modulate, "MODULATE", 0x2100}, {TexEnvMode::Decal, "DECAL", 0x2101},
    {TexEnvMode::Blend, "BLEND", 0x0BE2},       {TexEnvMode::Replace, "REPLACE", 0x1E01},
    {TexEnvMode::Add, "ADD", 0x0104},           {TexEnvMode::Combine, "COMBINE", 0x8570}};
constexpr GlEnumEntry<CombineFunc> kCombineFuncs[] = {
    {CombineFunc::Replace, "REPLACE", 0x1E01},        {CombineFunc::Modulate, "MODULATE", 0x2100},
    {CombineFunc::Add, "ADD", 0x0104},                {CombineFunc::AddSigned, "ADD_SIGNED", 0x8574},
    {CombineFunc::Interpolate, "INTERPOLATE", 0x8575}, {CombineFunc::Subtract, "SUBTRACT", 0x84E7},
    {CombineFunc::Dot3Rgb, "DOT3_RGB", 0x86AE},       {CombineFunc::Dot3Rgba, "DOT3_RGBA", 0x86AF}};
constexpr GlEnumEntry<CombineSource> kCombineSources[] = {
    {CombineSource::Texture, "TEXTURE", 0x1702}, {CombineSource::Constant, "CONSTANT", 0x8576},
    {CombineSource::PrimaryColor, "PRIMARY_COLOR", 0x8577}, {CombineSource::Previous, "PREVIOUS", 0x8578}};
constexpr GlEnumEntry<CombineOperand> kCombineOperands[] = {
    {CombineOperand::SrcColor, "SRC_COLOR", 0x0300}, {CombineOperand::OneMinusSrcColor, "ONE_MINUS_SRC_COLOR", 0x0301},
    {CombineOperand::SrcAlpha, "SRC_ALPHA", 0x0302}, {CombineOperand::OneMinusSrcAlpha, "ONE_MINUS_SRC_ALPHA", 0x0303}};
constexpr GlEnumEntry<TexGenMode> kTexGenModes[] = {
    {TexGenMode::ObjectLinear, "OBJECT_LINEAR", 0x2401}, {TexGenMode::EyeLinear, "EYE_LINEAR", 0x2400},
    {TexGenMode::SphereMap, "SPHERE_MAP", 0x2402},       {TexGenMode::NormalMap, "NORMAL_MAP", 0x8511},
    {TexGenMode::ReflectionMap, "REFLECTION_MAP", 0x8512}};
constexpr GlEnumEntry<PixelFormat> kPixelFormats[] = {
    {PixelFormat::Red, "RED", 0x1903}, {PixelFormat::Green, "GREEN", 0x1904}, {PixelFormat::Blue, "BLUE", 0x1905},
    {PixelFormat::Alpha, "ALPHA", 0x1906}, {PixelFormat::Rgb, "RGB", 0x1907}, {PixelFormat::Rgba, "RGBA", 0x1908},
    {PixelFormat::Bgr, "BGR", 0x80E0}, {PixelFormat::Bgra, "BGRA", 0x80E1},
    {PixelFormat::Luminance, "LUMINANCE", 0x1909}, {PixelFormat::LuminanceAlpha, "LUMINANCE_ALPHA", 0x190A}};
constexpr GlEnumEntry<InternalFormat> kInternalFormats[] = {
    {InternalFormat::Alpha, "ALPHA", 0x1906}, {InternalFormat::Luminance, "LUMINANCE", 0x1909},
    {InternalFormat::LuminanceAlpha, "LUMINANCE_ALPHA", 0x190A}, {InternalFormat::Intensity, "INTENSITY", 0x8049},
    {InternalFormat::Rgb, "RGB", 0x1907}, {InternalFormat::Rgba, "RGBA", 0x1908},
    {InternalFormat::Alpha8, "ALPHA8", 0x803C}, {InternalFormat::Luminance8, "LUMINANCE8", 0x8040},
    {InternalFormat::Luminance8Alpha8, "LUMINANCE8_ALPHA8", 0x8045}, {InternalFormat::Intensity8, "INTENSITY8", 0x804B},
    {InternalFormat::Rgb8, "RGB8", 0x8051}, {InternalFormat::Rgba8, "RGBA8", 0x8058},
    {InternalFormat::R3G3B2, "R3_G3_B2", 0x2A10}, {InternalFormat::Rgb5, "RGB5", 0x8050},
    {InternalFormat::Rgba4, "RGBA4", 0x8056}, {InternalFormat::Rgb5A1, "RGB5_A1", 0x8057},
    {InternalFormat::Alpha4, "ALPHA4", 0x803B}, {InternalFormat::Luminance4, "LUMINANCE4", 0x803F},
    {InternalFormat::Luminance4Alpha4, "LUMINANCE4_ALPHA4", 0x8043},
    {InternalFormat::Luminance6Alpha2, "LUMINANCE6_ALPHA2", 0x8044}, {InternalFormat::Intensity4, "INTENSITY4", 0x804A},
    {InternalFormat::Rgb4, "RGB4", 0x804F}, {InternalFormat::Rgba2, "RGBA2", 0x8055}};
constexpr GlEnumEntry<DataType> kDataTypes[] = {
    {DataType::Byte, "BYTE", 0x1400}, {DataType::UnsignedByte, "UNSIGNED_BYTE", 0x1401},
    {DataType::Short, "SHORT", 0x1402}, {DataType::UnsignedShort, "UNSIGNED_SHORT", 0x1403},
    {DataType::Int, "INT", 0x1404}, {DataType::UnsignedInt, "UNSIGNED_INT", 0x1405}, {DataType::Float, "FLOAT", 0x1406}};
constexpr GlEnumEntry<PrimitiveMode> kPrimitiveModes[] = {
    {PrimitiveMode::Points, "POINTS", 0}, {PrimitiveMode::Lines, "LINES", 1}, {PrimitiveMode::LineLoop, "LINE_LOOP", 2},
    {PrimitiveMode::LineStrip, "LINE_STRIP", 3}, {PrimitiveMode::Triangles, "TRIANGLES", 4},
    {PrimitiveMode::TriangleStrip, "TRIANGLE_STRIP", 5}, {PrimitiveMode::TriangleFan, "TRIANGLE_FAN", 6},
    {PrimitiveMode::Quads, "QUADS", 7}, {PrimitiveMode::QuadStrip, "QUAD_STRIP", 8}, {PrimitiveMode::Polygon, "POLYGON", 9}};

// GL values lampa passes or names that no lampa enum holds, for glName (GL 2.1 tables 6.x name them).
struct GlName {
    uint32_t gl;
    const char* name;
};
constexpr GlName kOtherNames[] = {
    // glEnableClientState's arrays and the one array type no DataType holds (GL 2.1 section 2.8); glEnable's
    // capabilities are gl_groups.cpp's table
    {0x140A, "DOUBLE"}, {0x8074, "VERTEX_ARRAY"},
    {0x8075, "NORMAL_ARRAY"}, {0x8076, "COLOR_ARRAY"}, {0x8078, "TEXTURE_COORD_ARRAY"},
    // glLight, glLightModel, glMaterial pnames (GL 2.1 section 2.14.1, table 2.10)
    {0x1203, "POSITION"}, {0x1204, "SPOT_DIRECTION"}, {0x1205, "SPOT_EXPONENT"}, {0x1206, "SPOT_CUTOFF"},
    {0x1207, "CONSTANT_ATTENUATION"}, {0x1208, "LINEAR_ATTENUATION"}, {0x1209, "QUADRATIC_ATTENUATION"},
    {0x0B53, "LIGHT_MODEL_AMBIENT"}, {0x0B51, "LIGHT_MODEL_LOCAL_VIEWER"}, {0x0B52, "LIGHT_MODEL_TWO_SIDE"},
    {0x81F8, "LIGHT_MODEL_COLOR_CONTROL"}, {0x1601, "SHININESS"},
    // glPixelStore, glTexParameter, glTexEnv pnames and targets (GL 2.1 sections 3.6.1, 3.8.4, 3.8.13)
    {0x0CF5, "UNPACK_ALIGNMENT"}, {0x0D05, "PACK_ALIGNMENT"}, {0x813C, "TEXTURE_BASE_LEVEL"},
    {0x813D, "TEXTURE_MAX_LEVEL"}, {0x2800, "TEXTURE_MAG_FILTER"}, {0x2801, "TEXTURE_MIN_FILTER"},
    {0x2802, "TEXTURE_WRAP_S"}, {0x2803, "TEXTURE_WRAP_T"}, {0x2300, "TEXTURE_ENV"}, {0x2200, "TEXTURE_ENV_MODE"},
    {0x8501, "TEXTURE_LOD_BIAS"}, {0x2201, "TEXTURE_ENV_COLOR"},
    // GL_COMBINE's pnames (GL 1.3; GL 2.1 table 3.24-3.25); the operands are BlendFactor's names
    {0x8571, "COMBINE_RGB"}, {0x8572, "COMBINE_ALPHA"}, {0x8573, "RGB_SCALE"}, {0x0D1C, "ALPHA_SCALE"},
    {0x8580, "SOURCE0_RGB"}, {0x8581, "SOURCE1_RGB"}, {0x8582, "SOURCE2_RGB"}, {0x8588, "SOURCE0_ALPHA"},
    {0x8589, "SOURCE1_ALPHA"}, {0x858A, "SOURCE2_ALPHA"}, {0x8590, "OPERAND0_RGB"}, {0x8591, "OPERAND1_RGB"},
    {0x8592, "OPERAND2_RGB"}, {0x8598, "OPERAND0_ALPHA"}, {0x8599, "OPERAND1_ALPHA"}, {0x859A, "OPERAND2_ALPHA"},
    // glFog pnames (GL 2.1 section 3.10, table 6.10)
    {0x0B61, "FOG_INDEX"}, {0x0B62, "FOG_DENSITY"}, {0x0B63, "FOG_START"}, {0x0B64, "FOG_END"}, {0x0B65, "FOG_MODE"},
    {0x0B66, "FOG_COLOR"}, {0x8450, "FOG_COORD_SRC"}, {0x8451, "FOG_COORD"}, {0x8452, "FRAGMENT_DEPTH"},
    // glTexGen coordinates and pnames (GL 2.1 section 2.12.4)
    {0x2000, "S"}, {0x2001, "T"}, {0x2002, "R"}, {0x2003, "Q"}, {0x2500, "TEXTURE_GEN_MODE"},
    {0x2501, "OBJECT_PLANE"}, {0x2502, "EYE_PLANE"}};

template <typename E>
const char* nameIn(uint32_t gl) {
    for (const GlEnumEntry<E>& e : glEnumTable<E>())
        if (e.gl == gl) return e.name;
    return nullptr;
}

}  // namespace

template <> std::span<const GlEnumEntry<Face>> glEnumTable<Face>() { return kFaces; }
template <> std::span<const GlEnumEntry<CullMode>> glEnumTable<CullMode>() { return kCullModes; }
template <> std::span<const GlEnumEntry<FrontFace>> glEnumTable<FrontFace>() { return kFrontFaces; }
template <> std::span<const GlEnumEntry<ShadeModel>> glEnumTable<ShadeModel>() { return kShadeModels; }
template <> std::span<const GlEnumEntry<ColorControl>> glEnumTable<ColorControl>() { return kColorControls; }
template <> std::span<const GlEnumEntry<ColorMaterialMode>> glEnumTable<ColorMaterialMode>() { return kColorMaterialModes; }
template <> std::span<const GlEnumEntry<MatrixMode>> glEnumTable<MatrixMode>() { return kMatrixModes; }
template <> std::span<const GlEnumEntry<PolygonMode>> glEnumTable<PolygonMode>() { return kPolygonModes; }
template <> std::span<const GlEnumEntry<CompareFunc>> glEnumTable<CompareFunc>() { return kCompareFuncs; }
template <> std::span<const GlEnumEntry<StencilOp>> glEnumTable<StencilOp>() { return kStencilOps; }
template <> std::span<const GlEnumEntry<BlendFactor>> glEnumTable<BlendFactor>() { return kBlendFactors; }
template <> std::span<const GlEnumEntry<BlendEquation>> glEnumTable<BlendEquation>() { return kBlendEquations; }
template <> std::span<const GlEnumEntry<LogicOp>> glEnumTable<LogicOp>() { return kLogicOps; }
template <> std::span<const GlEnumEntry<FogMode>> glEnumTable<FogMode>() { return kFogModes; }
template <> std::span<const GlEnumEntry<TexWrap>> glEnumTable<TexWrap>() { return kTexWraps; }
template <> std::span<const GlEnumEntry<TexFilter>> glEnumTable<TexFilter>() { return kTexFilters; }
template <> std::span<const GlEnumEntry<TexMinFilter>> glEnumTable<TexMinFilter>() { return kTexMinFilters; }
template <> std::span<const GlEnumEntry<TexTarget>> glEnumTable<TexTarget>() { return kTexTargets; }
template <> std::span<const GlEnumEntry<TexEnvMode>> glEnumTable<TexEnvMode>() { return kTexEnvModes; }
template <> std::span<const GlEnumEntry<CombineFunc>> glEnumTable<CombineFunc>() { return kCombineFuncs; }
template <> std::span<const GlEnumEntry<CombineSource>> glEnumTable<CombineSource>() { return kCombineSources; }
template <> std::span<const GlEnumEntry<CombineOperand>> glEnumTable<CombineOperand>() { return kCombineOperands; }
template <> std::span<const GlEnumEntry<TexGenMode>> glEnumTable<TexGenMode>() { return kTexGenModes; }
template <> std::span<const GlEnumEntry<PixelFormat>> glEnumTable<PixelFormat>() { return kPixelFormats; }
template <> std::span<const GlEnumEntry<InternalFormat>> glEnumTable<InternalFormat>() { return kInternalFormats; }
template <> std::span<const GlEnumEntry<DataType>> glEnumTable<DataType>() { return kDataTypes; }
template <> std::span<const GlEnumEntry<PrimitiveMode>> glEnumTable<PrimitiveMode>() { return kPrimitiveModes; }

const char* glName(uint32_t gl) {
    if (gl == kGlOff) return nullptr;
    // The typed tables first (the order settles shared values: 0 and 1 are ZERO and ONE), then the others.
    for (const auto find : {nameIn<Face>, nameIn<FrontFace>, nameIn<ShadeModel>, nameIn<ColorControl>,
                            nameIn<ColorMaterialMode>, nameIn<MatrixMode>, nameIn<PolygonMode>, nameIn<CompareFunc>,
                            nameIn<StencilOp>, nameIn<BlendFactor>, nameIn<BlendEquation>, nameIn<LogicOp>,
                            nameIn<FogMode>, nameIn<TexWrap>, nameIn<TexMinFilter>, nameIn<TexTarget>,
                            nameIn<TexEnvMode>, nameIn<CombineFunc>, nameIn<CombineSource>, nameIn<TexGenMode>, nameIn<PixelFormat>, nameIn<InternalFormat>, nameIn<DataType>,
                            nameIn<PrimitiveMode>})
        if (const char* n = find(gl)) return n;
    if (const Capability* c = findCapability(gl)) return c->name;
    for (const GlName& n : kOtherNames)
        if (n.gl == gl) return n.name;
    return nullptr;
}

}  // namespace lampa
