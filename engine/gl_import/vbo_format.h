// Which current attributes Mesa 22.3 stores with each vertex of a primitive (its vbo "vertex format"), and so
// whether a draw's colour varies per vertex or is the current colour. It matters for the pixels: a colour no
// vertex varies is read by Mesa's fixed-function fragment program as the current value itself
// (ff_fragment_shader.cpp: an input outside ctx->varying_vp_inputs is the current attribute), where a colour
// stored per vertex is interpolated, and interpolating equal colours still rounds (0.1 x 255 = 25.5 lands on 25
// in some pixels and on 26 in others). Measured with small OSMesa programs (docs/trace-import.md, "One
// colour"), Mesa 22.3 llvmpipe:
//  - immediate mode: an attribute given between glBegin and glEnd joins the format and stays in it, set again
//    outside glBegin/glEnd too, for the following primitives, until Mesa flushes its buffered vertices: a call
//    that changes GL state (a setter given the value it holds already returns before flushing), a matrix
//    operation other than glPushMatrix (glPopMatrix only when the matrix it restores differs), glClear,
//    glFlush, glFinish, glCallList, an array draw. An attribute given outside glBegin/glEnd that is not in the
//    format only sets the current value, and ends the format when more than 8 vertices are buffered
//    (vbo_exec_wrap_upgrade_vertex's heuristic);
//  - a display list: its primitives hold the attributes given between their glBegin and glEnd, and those of the
//    primitives compiled right before them with nothing but glBegin/glEnd pairs between (vbo_save merges them);
//    any other call in the list, an attribute outside glBegin/glEnd included, starts a new run;
//  - an array draw varies the attributes whose arrays are enabled.
#pragma once

#include <cstdint>

namespace lampa::gl_import {

enum VertexAttribute : uint8_t { kAttribColor = 1, kAttribNormal = 2, kAttribTexCoord = 4, kAttribMaterial = 8, kAttribFogCoord = 16 };

class VboFormat {
public:
    // A current-attribute call (glColor, glNormal, glTexCoord, glMaterial, glArrayElement's arrays). True when it
    // flushed the immediate vertices (the heuristic above).
    bool attribute(uint8_t attributes, bool insideBegin, bool inList) {
        uint8_t& format = inList ? list_ : exec_;
        if (insideBegin) {
            format |= attributes;
        } else if (inList) {
            list_ = 0;  // an attribute outside glBegin/glEnd is a list entry of its own
        } else if ((exec_ & attributes) != attributes && exec_ != 0 && buffered_ > 8) {
            exec_ = 0;
            buffered_ = 0;
            return true;
        }
        return false;
    }
    void vertex(bool inList) {
        if (!inList) ++buffered_;
    }
    // Mesa flushes its buffered immediate vertices and resets their format (or, in a list, a new run starts).
    void flush(bool inList) {
        if (inList) {
            list_ = 0;
        } else {
            exec_ = 0;
            buffered_ = 0;
        }
    }
    // The attributes the primitive being ended stores per vertex.
    uint8_t perVertex(bool inList) const { return inList ? list_ : exec_; }
    // A list starts or ends running: its primitives make a run of their own.
    void listBoundary() { list_ = 0; }
    // Nothing buffered in immediate mode stores an attribute per vertex: a flush would change nothing.
    bool execIdle() const { return exec_ == 0; }

private:
    uint8_t exec_ = 0;      // immediate mode's format
    uint32_t buffered_ = 0;  // immediate vertices since the format was last reset
    uint8_t list_ = 0;      // the running display list's format
};

}  // namespace lampa::gl_import
