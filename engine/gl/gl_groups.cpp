// The glEnable capabilities (gl_groups.h): GL values from GL 2.1's gl.h.
#include "gl/gl_groups.h"

namespace lampa {
namespace {

using Use = Capability::Use;

template <size_t I>
bool& lightSwitch(GlGroups& g) { return g.lighting.lights[I].enabled; }
template <size_t I>
bool& clipPlaneSwitch(GlGroups& g) { return g.transform.clipPlaneEnabled[I]; }
template <size_t I>
bool& texGenSwitch(GlGroups& g) { return g.texGen.coord[I].enabled; }

// In GL value order; no two entries share a value (test GlGroups.CapabilitiesAreDistinctAndNamed).
constexpr Capability kCapabilities[] = {
    {0x0B10, "POINT_SMOOTH", Use::Drawn, [](GlGroups& g) -> bool& { return g.point.smooth; }},
    {0x0B20, "LINE_SMOOTH", Use::Drawn, [](GlGroups& g) -> bool& { return g.line.smooth; }},
    {0x0B24, "LINE_STIPPLE", Use::Drawn, [](GlGroups& g) -> bool& { return g.line.stipple; }},
    {0x0B41, "POLYGON_SMOOTH", Use::Refused, [](GlGroups& g) -> bool& { return g.polygon.smooth; }},
    {0x0B42, "POLYGON_STIPPLE", Use::Refused, [](GlGroups& g) -> bool& { return g.polygon.stipple; }},
    {0x0B44, "CULL_FACE", Use::Drawn, [](GlGroups& g) -> bool& { return g.polygon.cullEnabled; }},
    {0x0B50, "LIGHTING", Use::Drawn, [](GlGroups& g) -> bool& { return g.lighting.enabled; }},
    {0x0B57, "COLOR_MATERIAL", Use::Drawn,
     [](GlGroups& g) -> bool& { return g.lighting.colorMaterial.enabled; }},
    {0x0B60, "FOG", Use::Drawn, [](GlGroups& g) -> bool& { return g.fog.enabled; }},
    {0x0B71, "DEPTH_TEST", Use::Drawn, [](GlGroups& g) -> bool& { return g.depth.test; }},
    {0x0B90, "STENCIL_TEST", Use::Drawn, [](GlGroups& g) -> bool& { return g.stencil.test; }},
    {0x0BA1, "NORMALIZE", Use::Drawn, [](GlGroups& g) -> bool& { return g.transform.normalize; }},
    {0x0BC0, "ALPHA_TEST", Use::Drawn, [](GlGroups& g) -> bool& { return g.color.alphaTest; }},
    {0x0BD0, "DITHER", Use::NoEffect, [](GlGroups& g) -> bool& { return g.color.dither; }},
    {0x0BE2, "BLEND", Use::Drawn, [](GlGroups& g) -> bool& { return g.color.blend.enabled; }},
    {0x0BF2, "COLOR_LOGIC_OP", Use::Drawn, [](GlGroups& g) -> bool& { return g.color.logic.enabled; }},
    // Drawn: lampa draws with it on (LAMPA_fixed_function 1.2 "scissor").
    {0x0C11, "SCISSOR_TEST", Use::Drawn, [](GlGroups& g) -> bool& { return g.scissor.test; }},
    // Drawn for s, t, r and q (LAMPA_fixed_function 1.2 "texGen").
    {0x0C60, "TEXTURE_GEN_S", Use::Drawn, texGenSwitch<0>},
    {0x0C61, "TEXTURE_GEN_T", Use::Drawn, texGenSwitch<1>},
    {0x0C62, "TEXTURE_GEN_R", Use::Drawn, texGenSwitch<2>},
    {0x0C63, "TEXTURE_GEN_Q", Use::Drawn, texGenSwitch<3>},
    // NoEffect: it acts on evaluators only (GL 2.1 section 5.1), whose calls are refused (xscreensaver bubble3d turns
    // it on and draws with glBegin alone).
    {0x0D80, "AUTO_NORMAL", Use::NoEffect, [](GlGroups& g) -> bool& { return g.eval.autoNormal; }},
    // They act on polygons drawn as points or lines (glPolygonMode).
    {0x2A01, "POLYGON_OFFSET_POINT", Use::Drawn, [](GlGroups& g) -> bool& { return g.polygon.offset.point; }},
    {0x2A02, "POLYGON_OFFSET_LINE", Use::Drawn, [](GlGroups& g) -> bool& { return g.polygon.offset.line; }},
    {0x3000, "CLIP_PLANE0", Use::Drawn, clipPlaneSwitch<0>},
    {0x3001, "CLIP_PLANE1", Use::Drawn, clipPlaneSwitch<1>},
    {0x3002, "CLIP_PLANE2", Use::Drawn, clipPlaneSwitch<2>},
    {0x3003, "CLIP_PLANE3", Use::Drawn, clipPlaneSwitch<3>},
    {0x3004, "CLIP_PLANE4", Use::Drawn, clipPlaneSwitch<4>},
    {0x3005, "CLIP_PLANE5", Use::Drawn, clipPlaneSwitch<5>},
    {0x4000, "LIGHT0", Use::Drawn, lightSwitch<0>},
    {0x4001, "LIGHT1", Use::Drawn, lightSwitch<1>},
    {0x4002, "LIGHT2", Use::Drawn, lightSwitch<2>},
    {0x4003, "LIGHT3", Use::Drawn, lightSwitch<3>},
    {0x4004, "LIGHT4", Use::Drawn, lightSwitch<4>},
    {0x4005, "LIGHT5", Use::Drawn, lightSwitch<5>},
    {0x4006, "LIGHT6", Use::Drawn, lightSwitch<6>},
    {0x4007, "LIGHT7", Use::Drawn, lightSwitch<7>},
    {0x8037, "POLYGON_OFFSET_FILL", Use::Drawn, [](GlGroups& g) -> bool& { return g.polygon.offset.fill; }},
    {0x803A, "RESCALE_NORMAL", Use::Drawn, [](GlGroups& g) -> bool& { return g.transform.rescaleNormal; }},
    {0x809D, "MULTISAMPLE", Use::NoEffect, [](GlGroups& g) -> bool& { return g.multisample.enabled; }},
};

}  // namespace

std::span<const Capability> capabilities() { return kCapabilities; }

const Capability* findCapability(uint64_t cap) {
    for (const Capability& c : kCapabilities)
        if (c.gl == cap) return &c;
    return nullptr;
}

}  // namespace lampa
