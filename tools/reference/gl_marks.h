// Marks in the reference's sequence of GL calls (gl_draw_sequence.h): where a frame, a lighting state, a
// light, a material, a texture or a draw begins and ends. They call no GL. Drawing through GlApi they are
// no-ops; export_gl's CProgramWriter turns each block into one function of the exported C program, named and
// commented after the scene object it sets (docs/export-gl.md).
#pragma once

#include <string>

#include "reference/gl_api.h"

namespace lampa::reference {

enum class Block {
    Frame,          // viewport, clear, the frame's fixed state
    LightingState,  // projection, lights, light model, switches (index: -1 scene, else a node state block)
    Light,          // one GL light (index: 0..7 as GL_LIGHTi)
    Textures,       // every texture object (index -1)
    Texture,        // one texture (index: Scene::textures)
    Draw,           // one draw (index: Scene::draws)
    Material,       // a draw's material (index: Scene::materials, -1 the default material)
    Finish,         // after the last draw
};

// `label`: the object's name in the scene (node, material, texture), possibly empty.
inline void beginBlock(const GlApi&, Block, int /*index*/, const std::string& /*label*/) {}
inline void endBlock(const GlApi&) {}

}  // namespace lampa::reference
