// GlMachine's client vertex arrays and attribute stacks (client_arrays.cpp, attrib_stack.cpp): the state
// types, kept apart from gl_machine.h so that they can grow without touching the machine's other state.
//
// How apitrace records client arrays (measured, apitrace 11.1; docs/trace-import.md "Client arrays"): a
// gl*Pointer call that points at user memory is not recorded when the program makes it. Before each draw
// that reads user memory (glDrawArrays, glDrawElements, glDrawRangeElements) the tracer writes one *fake*
// gl*Pointer call per enabled array, whose pointer is a blob holding that array's bytes from the pointer up
// to the last element the draw reads; glretrace keeps each blob alive, so a later glArrayElement reads the
// last blob given. glInterleavedArrays with user memory is recorded as the fake glEnableClientState /
// glDisableClientState calls it implies (and the fake pointer calls at the next draw).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_groups.h"
#include "gl_import/textures.h"

namespace lampa::gl_import {

// One array (GL 2.1 section 2.8, table 6.7-6.9): its switch, its format, and the bytes the trace holds.
struct ClientArray {
    bool enabled = false;
    int size = 4;              // components (normals: 3)
    uint64_t type = 0x1406;    // GL_FLOAT
    int64_t stride = 0;        // as given; 0: tightly packed
    std::shared_ptr<const std::vector<uint8_t>> bytes;  // the last pointer call's blob; null: none given
    uint64_t pointerCall = 0;  // that call's number (for messages)
    // GL 1.5: the array buffer bound at the pointer call (0: client memory) and the pointer as an offset into it;
    // a draw reads that buffer's bytes as they are then (GlMachine::bindArrayBuffers).
    uint64_t buffer = 0, offset = 0;
};

struct ClientArrays {
    ClientArray vertex, normal, color, texCoord;  // texCoord: unit 0's
    // GL 1.3: the texture coordinate arrays of units 1 .. 7, and glClientActiveTexture's unit, which
    // glTexCoordPointer and GL_TEXTURE_COORD_ARRAY name (GL_CLIENT_VERTEX_ARRAY_BIT).
    std::array<ClientArray, kMaxTextureUnits - 1> unitTexCoord;
    size_t clientActive = 0;
    ClientArray& activeTexCoord() { return clientActive == 0 ? texCoord : unitTexCoord[clientActive - 1]; }
    ClientArray fogCoord{.size = 1};  // GL 1.4 GL_FOG_COORD_ARRAY (glFogCoordPointer)
    // Arrays lampa does not draw (secondary colour, edge flag, colour index): their switch.
    bool otherEnabled[3] = {false, false, false};
    uint64_t arrayBuffer = 0, elementArrayBuffer = 0;  // glBindBuffer bindings (only 0 is drawn)
};

// What one glPushAttrib saved: every group (gl/gl_groups.h) and the texture state; glPopAttrib puts back
// the groups of `mask` (attrib_stack.cpp).
struct ServerAttribs {
    uint64_t mask = 0;
    GlGroups groups;
    GlTextures::Saved textures;  // GL_ENABLE_BIT / GL_TEXTURE_BIT (textures.h)
};

struct ClientAttribs {
    uint64_t mask = 0;
    ClientArrays arrays;
    GlTextures::Saved textures;  // GL_CLIENT_PIXEL_STORE_BIT: the unpack state
};

}  // namespace lampa::gl_import
