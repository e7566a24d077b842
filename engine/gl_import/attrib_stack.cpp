// glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib (GL 2.1 section 6.1.14, the
// "attribute" column of tables 6.5-6.43) over GlMachine's state, which is kept in those groups
// (gl/gl_groups.h): push copies every group, pop copies back the groups its mask names.
//
// Stack depth 16 each (Mesa MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH). Mesa answers an overflow
// or underflow with GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW and changes nothing; lampa refuses the trace
// naming the call instead (malformed input, never skipped), as it does for the matrix stacks: a program that
// overflows a stack is not one whose frame can be trusted.
#include <GL/gl.h>

#include "gl_import/gl_machine.h"

namespace lampa::gl_import {
namespace {

constexpr size_t kMaxAttribDepth = 16;  // Mesa MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH

}  // namespace

void GlMachine::onPushAttrib(const Context& c) {
    if (attribStack_.size() >= kMaxAttribDepth) fail(c.call, "attribute stack overflow (depth 16, GL_STACK_OVERFLOW)");
    // Every group is saved; glPopAttrib puts back the groups of the mask.
    attribStack_.push_back({c.call.args.at(0).toUInt(), state_, textures_.save()});
}

void GlMachine::onPopAttrib(const Context& c) {
    if (attribStack_.empty()) fail(c.call, "attribute stack underflow (GL_STACK_UNDERFLOW)");
    ServerAttribs a = std::move(attribStack_.back());
    attribStack_.pop_back();
    const uint64_t m = a.mask;
    GlGroups& saved = a.groups;
    // Mesa 22.3 quirk (measured, docs/trace-import.md "Attribute stacks"): a colour or normal set since
    // glPushAttrib(GL_CURRENT_BIT) survives the pop when the last draw before it was an array draw, and with
    // GL_COLOR_MATERIAL on in some orders of calls (the current colour, or only the tracked material, keeps
    // the value). Not characterised further: a pop that changes the current colour or normal is refused,
    // after the pop (so --skip-unsupported goes on with GL's restored state).
    const bool mesaKeepsCurrent = (m & GL_CURRENT_BIT) && (state_.current.color != saved.current.color ||
                                                           state_.current.normal != saved.current.normal);
    // One line per group (GL 2.1 table 6.*, "attribute" column); all come from the one saved copy, so their
    // order does not matter. Light positions and spot directions come back
    // as stored (eye space), not transformed again (Mesa's _mesa_PopAttrib copies them).
    if (m & GL_CURRENT_BIT) state_.current = saved.current;
    if (m & GL_LIGHTING_BIT) state_.lighting = saved.lighting;
    if (m & GL_POLYGON_BIT) state_.polygon = saved.polygon;
    if (m & GL_TRANSFORM_BIT) state_.transform = saved.transform;
    if (m & GL_VIEWPORT_BIT) state_.viewport = saved.viewport;
    if (m & GL_DEPTH_BUFFER_BIT) state_.depth = saved.depth;
    if (m & GL_STENCIL_BUFFER_BIT) state_.stencil = saved.stencil;
    if (m & GL_COLOR_BUFFER_BIT) state_.color = saved.color;
    if (m & GL_SCISSOR_BIT) state_.scissor = saved.scissor;
    if (m & GL_FOG_BIT) {
        // Mesa 22.3's _mesa_PopAttrib restores every glFog value but GL_FOG_COORD_SRC (attrib.c calls glFog for
        // the colour, density, start, end, index and mode only): the source set since the push stays, as
        // measured (trace_fog coord: 1,865 pixels off the program with GL's restored source).
        const bool fromCoord = state_.fog.fromCoord;
        state_.fog = saved.fog;
        state_.fog.fromCoord = fromCoord;
    }
    if (m & GL_LINE_BIT) state_.line = saved.line;
    if (m & GL_POINT_BIT) state_.point = saved.point;
    if (m & GL_MULTISAMPLE_BIT) state_.multisample = saved.multisample;
    if (m & GL_EVAL_BIT) state_.eval = saved.eval;
    if (m & GL_LIST_BIT) state_.list = saved.list;
    if (m & GL_ENABLE_BIT) {
        // Every glEnable switch, from gl/gl_groups.cpp's one list of them.
        for (const Capability& cap : capabilities()) cap.field(state_) = cap.field(saved);
        // Units 1 .. 7's GL_TEXTURE_GEN_S .. _Q (unit 0's are in the list above) and every unit's GL_TEXTURE_2D.
        for (size_t u = 0; u < state_.unitTexGen.size(); ++u)
            for (size_t k = 0; k < 4; ++k) state_.unitTexGen[u].coord[k].enabled = saved.unitTexGen[u].coord[k].enabled;
        textures_.restoreEnable(a.textures);
    }
    if (m & GL_TEXTURE_BIT) {
        textures_.restoreTextureBit(a.textures);
        state_.texGen = saved.texGen;  // the switches, modes and planes, of every unit
        state_.unitTexGen = saved.unitTexGen;
    }
    if (mesaKeepsCurrent)
        fail(c.call, "GL_CURRENT_BIT with the current colour or normal changed since glPushAttrib (Mesa 22.3 "
                     "does not always restore them): not supported");
}

void GlMachine::onPushClientAttrib(const Context& c) {
    if (clientAttribStack_.size() >= kMaxAttribDepth)
        fail(c.call, "client attribute stack overflow (depth 16, GL_STACK_OVERFLOW)");
    clientAttribStack_.push_back({c.call.args.at(0).toUInt(), arrays_, textures_.save()});
}

void GlMachine::onPopClientAttrib(const Context& c) {
    if (clientAttribStack_.empty()) fail(c.call, "client attribute stack underflow (GL_STACK_UNDERFLOW)");
    const ClientAttribs a = clientAttribStack_.back();
    clientAttribStack_.pop_back();
    // GL_CLIENT_VERTEX_ARRAY_BIT: the arrays' switches, formats and pointers (here: the bytes the trace gave
    // them) and the buffer bindings. GL_CLIENT_PIXEL_STORE_BIT: the unpack state glTexImage2D reads.
    if (a.mask & GL_CLIENT_VERTEX_ARRAY_BIT) arrays_ = a.arrays;
    if (a.mask & GL_CLIENT_PIXEL_STORE_BIT) textures_.restoreUnpack(a.textures);
}

}  // namespace lampa::gl_import
