// glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib (GL 2.1 section 6.1.14, the
// "attribute" column of tables 6.5-6.43) over the state GlMachine models. The one home of which group holds
// which of the machine's fields: new state joins its groups here.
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

bool GlMachine::attribCall(const trace::Call& call, const std::string& n) {
    if (n == "glPushAttrib") {
        if (attribStack_.size() >= kMaxAttribDepth)
            fail(call, "attribute stack overflow (depth 16, GL_STACK_OVERFLOW)");
        // Everything is saved; glPopAttrib restores the groups of the mask (bits lampa does not model hold
        // state whose use lampa refuses, so restoring them changes nothing it draws).
        ServerAttribs a;
        a.mask = call.args.at(0).toUInt();
        a.gl = gl_;
        a.material = material_;
        a.colorMaterialOn = colorMaterialOn_;
        a.colorMaterialFace = colorMaterialFace_;
        a.colorMaterialMode = colorMaterialMode_;
        a.depthTest = depthTest_;
        a.depthFunc = depthFunc_;
        a.depthMask = depthMask_;
        a.cullEnabled = cullEnabled_;
        a.cullMode = cullMode_;
        a.scissorTest = scissorTest_;
        a.viewport = viewport_;
        a.clearColor = clearColor_;
        a.currentNormal = current_.normal;
        a.currentColor = current_.color;
        a.currentTexCoord = current_.texCoord;
        a.polygonMode[0] = polygonMode_[0];
        a.polygonMode[1] = polygonMode_[1];
        a.matrixMode = matrixMode_;
        a.textures = textures_.save();
        attribStack_.push_back(a);
        return true;
    }
    if (n == "glPopAttrib") {
        if (attribStack_.empty()) fail(call, "attribute stack underflow (GL_STACK_UNDERFLOW)");
        const ServerAttribs a = attribStack_.back();
        attribStack_.pop_back();
        const uint64_t m = a.mask;
        // Mesa 22.3 quirk (measured, docs/trace-import.md "Attribute stacks"): a colour or normal set since
        // glPushAttrib(GL_CURRENT_BIT) survives the pop when the last draw before it was an array draw, and with
        // GL_COLOR_MATERIAL on in some orders of calls (the current colour, or only the tracked material, keeps
        // the value). Not characterised further: a pop that changes the current colour or normal is refused,
        // after the pop (so --skip-unsupported goes on with GL's restored state).
        const bool mesaKeepsCurrent =
            (m & GL_CURRENT_BIT) && (current_.color != a.currentColor || current_.normal != a.currentNormal);
        if (m & GL_CURRENT_BIT) {  // current colour, normal, texture coordinates
            current_.normal = a.currentNormal;
            current_.color = a.currentColor;
            current_.texCoord = a.currentTexCoord;
        }
        if (m & GL_POLYGON_BIT) {  // cull face switch and mode, front face, polygon modes
            polygonMode_[0] = a.polygonMode[0];
            polygonMode_[1] = a.polygonMode[1];
            cullEnabled_ = a.cullEnabled;
            cullMode_ = a.cullMode;
            gl_.frontFace = a.gl.frontFace;
        }
        if (m & GL_LIGHTING_BIT) {
            // Every light (its switch included), the light model, the lighting switch, glShadeModel, the
            // materials, colour material's switch, face and mode. Light positions and spot directions come back
            // as stored (eye space), not transformed again (Mesa's _mesa_PopAttrib copies them).
            gl_.lights = a.gl.lights;
            gl_.lightModel = a.gl.lightModel;
            gl_.lighting = a.gl.lighting;
            gl_.shadeModel = a.gl.shadeModel;
            material_ = a.material;
            colorMaterialOn_ = a.colorMaterialOn;
            colorMaterialFace_ = a.colorMaterialFace;
            colorMaterialMode_ = a.colorMaterialMode;
        }
        if (m & GL_DEPTH_BUFFER_BIT) {  // depth test switch, function, write mask (clear depth: always 1 here)
            depthTest_ = a.depthTest;
            depthFunc_ = a.depthFunc;
            depthMask_ = a.depthMask;
        }
        if (m & GL_VIEWPORT_BIT) viewport_ = a.viewport;
        if (m & GL_TRANSFORM_BIT) {  // matrix mode, GL_NORMALIZE, GL_RESCALE_NORMAL (clip planes: refused)
            matrixMode_ = a.matrixMode;
            gl_.normalize = a.gl.normalize;
            gl_.rescaleNormal = a.gl.rescaleNormal;
        }
        if (m & GL_ENABLE_BIT) {  // every glEnable switch the machine models
            gl_.lighting = a.gl.lighting;
            for (size_t i = 0; i < gl_.lights.size(); ++i) gl_.lights[i].enabled = a.gl.lights[i].enabled;
            gl_.normalize = a.gl.normalize;
            gl_.rescaleNormal = a.gl.rescaleNormal;
            cullEnabled_ = a.cullEnabled;
            depthTest_ = a.depthTest;
            scissorTest_ = a.scissorTest;
            colorMaterialOn_ = a.colorMaterialOn;
            textures_.restoreEnable(a.textures);  // GL_TEXTURE_2D
        }
        if (m & GL_TEXTURE_BIT) textures_.restoreTextureBit(a.textures);
        if (m & GL_COLOR_BUFFER_BIT) clearColor_ = a.clearColor;  // clear colour (blend, logic op: refused)
        if (m & GL_SCISSOR_BIT) scissorTest_ = a.scissorTest;
        if (mesaKeepsCurrent)
            fail(call, "GL_CURRENT_BIT with the current colour or normal changed since glPushAttrib (Mesa 22.3 "
                       "does not always restore them): not supported");
        return true;
    }
    if (n == "glPushClientAttrib") {
        if (clientAttribStack_.size() >= kMaxAttribDepth)
            fail(call, "client attribute stack overflow (depth 16, GL_STACK_OVERFLOW)");
        clientAttribStack_.push_back({call.args.at(0).toUInt(), arrays_, textures_.save()});
        return true;
    }
    if (n == "glPopClientAttrib") {
        if (clientAttribStack_.empty()) fail(call, "client attribute stack underflow (GL_STACK_UNDERFLOW)");
        const ClientAttribs a = clientAttribStack_.back();
        clientAttribStack_.pop_back();
        // GL_CLIENT_VERTEX_ARRAY_BIT: the arrays' switches, formats and pointers (here: the bytes the trace gave
        // them) and the buffer bindings. GL_CLIENT_PIXEL_STORE_BIT: the unpack state glTexImage2D reads.
        if (a.mask & GL_CLIENT_VERTEX_ARRAY_BIT) arrays_ = a.arrays;
        if (a.mask & GL_CLIENT_PIXEL_STORE_BIT) textures_.restoreUnpack(a.textures);
        return true;
    }
    return false;
}

}  // namespace lampa::gl_import
