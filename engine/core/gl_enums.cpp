// The enum tables (gl_enums.h). GL values are GL/gl.h's (GL 2.1 spec, table 6.x "Get value" types);
// written out here so that engine/core needs no GL header.
#include "core/gl_enums.h"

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

}  // namespace

template <> std::span<const GlEnumEntry<Face>> glEnumTable<Face>() { return kFaces; }
template <> std::span<const GlEnumEntry<CullMode>> glEnumTable<CullMode>() { return kCullModes; }
template <> std::span<const GlEnumEntry<FrontFace>> glEnumTable<FrontFace>() { return kFrontFaces; }
template <> std::span<const GlEnumEntry<ShadeModel>> glEnumTable<ShadeModel>() { return kShadeModels; }
template <> std::span<const GlEnumEntry<ColorControl>> glEnumTable<ColorControl>() { return kColorControls; }
template <> std::span<const GlEnumEntry<ColorMaterialMode>> glEnumTable<ColorMaterialMode>() { return kColorMaterialModes; }

}  // namespace lampa
