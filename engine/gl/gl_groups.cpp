// The glEnable capabilities (gl_groups.h): GL values from GL 2.1's gl.h.
#include "gl/gl_groups.h"

namespace lampa {
namespace {

using Use = Capability::Use;

// In GL value order; no two entries share a value (test GlGroups.CapabilitiesAreDistinctAndNamed).
constexpr Capability kCapabilities[] = {
    {0x0B10, 1, "POINT_SMOOTH", Use::NoEffect, [](GlGroups& g, size_t) -> bool& { return g.point.smooth; }},
    {0x0B20, 1, "LINE_SMOOTH", Use::NoEffect, [](GlGroups& g, size_t) -> bool& { return g.line.smooth; }},
    {0x0B24, 1, "LINE_STIPPLE", Use::NoEffect, [](GlGroups& g, size_t) -> bool& { return g.line.stipple; }},
    {0x0B41, 1, "POLYGON_SMOOTH", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.polygon.smooth; }},
    {0x0B42, 1, "POLYGON_STIPPLE", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.polygon.stipple; }},
    {0x0B44, 1, "CULL_FACE", Use::Drawn, [](GlGroups& g, size_t) -> bool& { return g.polygon.cullEnabled; }},
    {0x0B50, 1, "LIGHTING", Use::Drawn, [](GlGroups& g, size_t) -> bool& { return g.lighting.enabled; }},
    {0x0B57, 1, "COLOR_MATERIAL", Use::Drawn,
     [](GlGroups& g, size_t) -> bool& { return g.lighting.colorMaterial.enabled; }},
    {0x0B60, 1, "FOG", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.fog.enabled; }},
    {0x0B71, 1, "DEPTH_TEST", Use::Drawn, [](GlGroups& g, size_t) -> bool& { return g.depth.test; }},
    {0x0B90, 1, "STENCIL_TEST", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.stencil.test; }},
    {0x0BA1, 1, "NORMALIZE", Use::Drawn, [](GlGroups& g, size_t) -> bool& { return g.transform.normalize; }},
    {0x0BC0, 1, "ALPHA_TEST", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.color.alphaTest; }},
    {0x0BD0, 1, "DITHER", Use::NoEffect, [](GlGroups& g, size_t) -> bool& { return g.color.dither; }},
    {0x0BE2, 1, "BLEND", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.color.blend; }},
    {0x0BF2, 1, "COLOR_LOGIC_OP", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.color.logicOpEnabled; }},
    // Drawn: lampa draws with it on (a draw with the scissor test on is refused at the draw, gl_machine_state.cpp).
    {0x0C11, 1, "SCISSOR_TEST", Use::Drawn, [](GlGroups& g, size_t) -> bool& { return g.scissor.test; }},
    {0x2A01, 1, "POLYGON_OFFSET_POINT", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.polygon.offsetPoint; }},
    {0x2A02, 1, "POLYGON_OFFSET_LINE", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.polygon.offsetLine; }},
    {0x3000, kMaxClipPlanes, "CLIP_PLANE0", Use::Refused,
     [](GlGroups& g, size_t i) -> bool& { return g.transform.clipPlaneEnabled[i]; }},
    {0x4000, kMaxLights, "LIGHT0", Use::Drawn, [](GlGroups& g, size_t i) -> bool& { return g.lighting.lights[i].enabled; }},
    {0x8037, 1, "POLYGON_OFFSET_FILL", Use::Refused, [](GlGroups& g, size_t) -> bool& { return g.polygon.offsetFill; }},
    {0x803A, 1, "RESCALE_NORMAL", Use::Drawn, [](GlGroups& g, size_t) -> bool& { return g.transform.rescaleNormal; }},
    {0x809D, 1, "MULTISAMPLE", Use::NoEffect, [](GlGroups& g, size_t) -> bool& { return g.multisample.enabled; }},
};

}  // namespace

std::span<const Capability> capabilities() { return kCapabilities; }

const Capability* findCapability(uint64_t cap, size_t* index) {
    for (const Capability& c : kCapabilities) {
        if (cap >= c.gl && cap - c.gl < c.count) {
            if (index) *index = size_t(cap - c.gl);
            return &c;
        }
    }
    return nullptr;
}

}  // namespace lampa
