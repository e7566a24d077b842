// The enum tables (gl_enums.h). GL values are GL/gl.h's (GL 2.1 spec, table 6.x "Get value" types);
// written out here so that engine/gl needs no GL header.
#include "gl/gl_enums.h"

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

}  // namespace lampa
