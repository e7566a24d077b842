#version 450
// A glClear under glColorMask or a partial glStencilMask, drawn as Mesa's state tracker draws one (st_cb_clear.c
// clear_with_quad: a quad of the clear colour, the masks as the draw's write masks): one triangle over the
// whole viewport, limited by the scissor (the clear's box or the framebuffer). No vertex input.
void main() {
    const vec2 p = vec2(float((gl_VertexIndex & 1) * 4 - 1), float((gl_VertexIndex & 2) * 2 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
