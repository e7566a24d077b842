#include "explain/explain_report.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace lampa::explain {
namespace {

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* format, ...) {
    char buf[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    return buf;
}

int byte(float c) { return int(std::floor(double(c) * 255.0 + 0.5)); }
std::string bytes3(glm::vec3 c) { return fmt("(%d,%d,%d)", byte(c.r), byte(c.g), byte(c.b)); }
std::string bytes4(glm::u8vec4 c) { return fmt("(%d,%d,%d,%d)", c.r, c.g, c.b, c.a); }
std::string f3(glm::vec3 v) { return fmt("(%.6f, %.6f, %.6f)", v.x, v.y, v.z); }
std::string f4(glm::vec4 v) { return fmt("(%.6f, %.6f, %.6f, %.6f)", v.x, v.y, v.z, v.w); }

// GL 1.3 multitexture: one line per unit past 0 that samples a texture, its environment on the colour before it.
std::string unitLines(const PixelExplanation& e, const Scene& scene) {
    std::string out;
    for (const PixelExplanation::UnitTerm& u : e.units) {
        const std::string name = size_t(u.texture) < scene.textures.size() ? scene.textures[size_t(u.texture)].name : "";
        out += fmt("texture unit %d: texture %d \"%s\", GL_%s: texel ", u.unit, u.texture, name.c_str(), toString(u.env)) +
               (u.texel ? f4(*u.texel) : std::string("(not captured)")) + " -> " + f4(u.result) + "\n";
    }
    return out;
}
// A term: its float value and, for reading against the lecture, x 255 rounded.
std::string term(glm::vec3 v) { return f3(v) + "  = " + bytes3(v) + "/255"; }

nlohmann::json j3(glm::vec3 v) { return {v.x, v.y, v.z}; }
nlohmann::json j4(glm::vec4 v) { return {v.x, v.y, v.z, v.w}; }
nlohmann::json jb(glm::u8vec4 v) { return {v.r, v.g, v.b, v.a}; }

const char* cullName(CullMode c) {
    switch (c) {
        case CullMode::None: return "none";
        case CullMode::Back: return "GL_BACK";
        case CullMode::Front: return "GL_FRONT";
        case CullMode::FrontAndBack: return "GL_FRONT_AND_BACK";
    }
    return "?";
}

std::string cmNames(int mask) {
    std::string s;
    const char* names[4] = {"emission", "ambient", "diffuse", "specular"};
    for (int b = 0; b < 4; ++b)
        if (mask & (1 << b)) s += std::string(s.empty() ? "" : "+") + names[b];
    return s.empty() ? "off" : s;
}

bool inexactPow(const VertexLighting& v) {
    for (const LightTerm& t : v.lights)
        if (t.inexactPow) return true;
    return false;
}

void vertexText(std::string& out, const CornerExplanation& c, int k) {
    const VertexLighting& v = c.lighting;
    out += fmt("\nvertex %d (index %u): position %s, normal %s, glColor %s\n", k, c.index, f3(c.vertex.position).c_str(),
               f3(c.vertex.normal).c_str(), f4(c.vertex.color).c_str());
    if (!v.lighting) {
        out += "  lighting off (GL 2.1 2.14.6): the vertex colour, clamped: " + f4(v.primary) + "\n";
    } else {
        out += fmt("  lit for the %s face; N = %s (%s space); glColorMaterial tracks: %s\n",
                   v.face == 0 ? "front" : "back (two-sided: -N, back material)", f3(v.normal).c_str(),
                   v.eyeSpace ? "eye" : "object", cmNames(v.colorMaterialMask).c_str());
        out += "  material: ambient " + f3(v.ambientMaterial) + " diffuse " + f4(v.diffuseMaterial) + "\n";
        out += "            specular " + f3(v.specularMaterial) + " emission " + f3(v.emissionMaterial) + "\n";
        out += "  emission          e_m            " + term(v.emission) + "\n";
        out += "  scene ambient     a_s x a_m      " + term(v.sceneAmbient) + "\n";
        for (const LightTerm& t : v.lights) {
            out += fmt("  GL_LIGHT%d %s: N.L %.6f, N.H %.6f, shininess %g\n", t.light,
                       t.positional ? "positional" : "directional", t.nDotL, t.nDotH, t.shininess);
            std::string att = t.positional ? (t.distanceAttenuated ? fmt("distance %.6f, 1/(k0+k1 d+k2 d^2) = %.6f",
                                                                         t.distance, t.distanceFactor)
                                                                   : fmt("distance %.6f, not attenuated", t.distance))
                                           : std::string("directional: not attenuated");
            std::string spot = t.spot ? fmt("spot: -VP.dir %.6f vs cos(cutoff) %.6f -> factor %.6f", t.spotCos,
                                            t.spotCosCutoff, t.spotFactor)
                                      : std::string("no spot (cutoff 180)");
            out += "    " + att + "; " + spot + fmt("; attenuation x spot = %.6f\n", t.attenuation);
            out += "    ambient         a_l x a_m      " + term(t.ambient) + "\n";
            out += fmt("    diffuse   max(N.L,0)=%.6f x d_l x d_m  ", t.diffuseFactor) + term(t.diffuse) + "\n";
            out += fmt("    specular  %s=%.6f x s_l x s_m  ", t.nDotL > 0 ? "(N.H)^s" : "N.L<=0", t.specularFactor) +
                   term(t.specular) + (t.specularSeparate ? "  (secondary colour)" : "") + "\n";
        }
        out += "  primary before clamp " + f4(v.primarySum) + ", after " + f4(v.primary) + "\n";
        if (v.lights.size() && v.lights.front().specularSeparate)
            out += "  secondary before clamp " + f3(v.secondarySum) + ", after " + f3(v.secondary) + "\n";
        out += "  as the lecture adds it (x255, rounded, zero terms left out): " + lectureSum(v) + "\n";
    }
    if (c.gpuColour && !c.agrees())  // the last bits: 9 significant digits tell two floats apart
        out += fmt("  the GPU's colour for this vertex: (%.9g, %.9g, %.9g, %.9g)  (CPU: (%.9g, %.9g, %.9g, %.9g), not "
                   "bit-identical%s)\n",
                   c.gpuColour->x, c.gpuColour->y, c.gpuColour->z, c.gpuColour->w, c.cpuColour.x, c.cpuColour.y,
                   c.cpuColour.z, c.cpuColour.w,
                   inexactPow(v) ? ": a pow was taken, and llvmpipe's pow is its own approximation" : "");
    else if (c.gpuColour)
        out += "  the GPU's colour for this vertex: " + f4(*c.gpuColour) +
               (c.agrees() ? " (equal to the CPU's)\n"
                           : "  (CPU: " + f4(c.cpuColour) + ", not bit-identical" +
                                 (inexactPow(v) ? ": a pow was taken, and llvmpipe's pow is its own approximation" : "") +
                                 ")\n");
    else
        out += "  the GPU's colour for this vertex: not captured (the capture missed the pixel)\n";
}

}  // namespace

std::string lectureSum(const VertexLighting& v) {
    std::vector<glm::vec3> terms;
    for (const LightTerm& t : v.lights) {
        terms.push_back(t.diffuse);
        terms.push_back(t.specular);
        terms.push_back(t.ambient);
    }
    terms.push_back(v.emission);
    terms.push_back(v.sceneAmbient);
    std::string s;
    for (const glm::vec3& t : terms) {
        if (bytes3(t) == "(0,0,0)") continue;
        s += (s.empty() ? "" : " + ") + bytes3(t);
    }
    if (s.empty()) s = "(0,0,0)";
    glm::vec3 total = glm::vec3(v.primary);
    if (!v.lights.empty() && v.lights.front().specularSeparate) total = glm::clamp(total + glm::vec3(v.secondary), 0.0f, 1.0f);
    return s + " = " + bytes3(total);
}

namespace {

// The per-fragment operations a draw's fragment goes through, in GL's order (GL 2.1 section 4.1: alpha test,
// stencil test, depth test, blending or logic op, then the colour mask), where they are not GL's pass-through.
std::string fragmentOps(const FragmentStep& f) {
    std::string s;
    const auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
    if (f.alphaTest.enabled) add(fmt("alpha test %s %.4f", toString(f.alphaTest.func), f.alphaTest.ref));
    if (f.stencil.test)
        add(fmt("stencil %s ref %d mask 0x%02x, ops %s/%s/%s", toString(f.stencil.func), f.stencil.ref,
                f.stencil.valueMask & 0xFFu, toString(f.stencil.fail), toString(f.stencil.depthFail),
                toString(f.stencil.depthPass)));
    add(f.depth.test ? fmt("depth %s%s", toString(f.depth.func), f.depth.mask ? "" : " (no depth writes)")
                     : std::string("depth test off"));
    if (f.logicOp.enabled) {
        add(fmt("logic op %s", toString(f.logicOp.op)));
    } else if (f.blend.enabled) {
        const BlendState& b = f.blend;
        std::string bl = fmt("blend %s, %s", toString(b.srcRGB), toString(b.dstRGB));
        if (b.srcAlpha != b.srcRGB || b.dstAlpha != b.dstRGB) bl += fmt(" (alpha %s, %s)", toString(b.srcAlpha), toString(b.dstAlpha));
        if (b.equationRGB != BlendEquation::Add || b.equationAlpha != BlendEquation::Add)
            bl += fmt(" %s/%s", toString(b.equationRGB), toString(b.equationAlpha));
        add(bl);
    } else {
        add("replaces the pixel");
    }
    const ColorMask& m = f.colorMask;
    if (m != kAllChannels) add(fmt("colour mask %c%c%c%c", m[0] ? 'R' : '-', m[1] ? 'G' : '-', m[2] ? 'B' : '-', m[3] ? 'A' : '-'));
    return s;
}

void fragmentsText(std::string& out, const PixelExplanation& e) {
    if (e.fragments.empty() && e.fragmentsLeftOut == 0) return;
    out += "fragments at the pixel, in draw order (each draw's own colour there; the pixel before -> after it):\n";
    for (const FragmentStep& f : e.fragments) {
        out += fmt("  draw %d \"%s\" [%s]: colour %s; %s: ", f.draw, f.nodeName.c_str(), f.materialName.c_str(),
                   f4(f.source).c_str(), fragmentOps(f).c_str());
        if (f.clearBefore) out += "cleared first, ";
        out += bytes4(f.before) + " -> " + bytes4(f.after) +
               (f.changed() ? "\n" : " (unchanged: a test rejected it, its mask kept the pixel, or it wrote the same value)\n");
    }
    if (e.fragmentsLeftOut) out += fmt("  ... and %zu more draws over it (not listed)\n", e.fragmentsLeftOut);
}

}  // namespace

std::string explainText(const PixelExplanation& e, const Scene& scene) {
    std::string out = fmt("pixel (%d,%d) of %dx%d (x right, y down from the top-left, as in the PNG)\n", e.x, e.y,
                          e.width, e.height);
    out += "written (RGBA8, the render's pixel): " + bytes4(e.written) + "  float render: " + f4(e.writtenFloat) + "\n";
    fragmentsText(out, e);
    if (!e.covered()) {
        out += "no triangle covers it: the background (glClearColor " + f4(e.background) + ")";
        return out;
    }
    out += fmt("covered by draw %d (node \"%s\", primitive %d, material %d \"%s\"), triangle %d: the nearest fragment "
               "that passed GL_LESS\n",
               e.triangle.draw, e.nodeName.c_str(), e.primitive, e.material, e.materialName.c_str(), e.triangle.triangle);
    out += fmt("  %s-facing (glFrontFace %s, glCullFace %s), %s, %s, %s%s\n", e.frontFacing ? "front" : "back",
               e.frontFace == FrontFace::CCW ? "GL_CCW" : "GL_CW", cullName(e.cull), e.flat ? "GL_FLAT" : "GL_SMOOTH",
               e.lighting ? "lighting on" : "lighting off", e.twoSide ? "two-sided lighting" : "one-sided lighting",
               e.separateSpecular ? ", GL_SEPARATE_SPECULAR_COLOR" : "");
    if (!e.alphaNote.empty()) out += "  note: " + e.alphaNote + "\n";
    for (int k = 0; k < 3; ++k) vertexText(out, e.corners[size_t(k)], k);
    out += "\n";
    if (e.pointCorner >= 0)
        out += fmt("glPolygonMode GL_POINT: the triangle's vertices drawn as points; the pixel is vertex %d's, its "
                   "colour (weights one-hot)\n", e.pointCorner);
    else if (e.flat)
        out += "GL_FLAT: the provoking (last) vertex's colour, weights (0, 0, 1)\n";
    else
        out += fmt("barycentric weights at the pixel centre: window space (%.6f, %.6f, %.6f), perspective-correct "
                   "(%.6f, %.6f, %.6f)\n",
                   e.screenWeights.x, e.screenWeights.y, e.screenWeights.z, e.weights.x, e.weights.y, e.weights.z);
    out += "interpolated primary colour " + f4(e.primary) + "\n";
    if (e.separateSpecular) out += "interpolated secondary colour " + f4(e.secondary) + "\n";
    if (e.texture >= 0) {
        const std::string name = size_t(e.texture) < scene.textures.size() ? scene.textures[size_t(e.texture)].name : "";
        out += (e.texGen ? fmt("texture %d \"%s\" at (s,t) generated by glTexGen, GL_%s: texel ", e.texture, name.c_str(), toString(e.texEnv))
                         : fmt("texture %d \"%s\" at (s,t) = (%.6f, %.6f), GL_%s: texel ", e.texture, name.c_str(),
                               e.uv.x, e.uv.y, toString(e.texEnv))) +
               (e.texel ? f4(*e.texel) : std::string("(not captured)")) + " -> " + f4(e.firstUnit) + "\n";
    } else {
        out += "untextured (no GL_MODULATE)\n";
    }
    out += unitLines(e, scene);
    if (e.separateSpecular) out += "colour sum (GL 2.1 3.9): primary x texel + secondary = " + f4(e.sum) + "\n";
    if (e.fog) {
        const FogState& f = *e.fog;
        const std::string how = f.mode == FogMode::Linear ? fmt("(end - z) / (end - start), start %g, end %g", f.start, f.end)
                                : f.mode == FogMode::Exp  ? fmt("e^(-density z), density %g", f.density)
                                                          : fmt("e^(-(density z)^2), density %g", f.density);
        out += fmt("fog GL_%s (GL 2.1 3.10): distance z = %s = %.6f, f = %s = %.6f; fog colour x (1 - f) + colour x f = ",
                   toString(f.mode), f.fromCoord ? "|glFogCoord| (GL_FOG_COORD_SRC GL_FOG_COORD)" : "|z_eye|", e.fogDistance,
                   how.c_str(), e.fogFactor) +
               f4(e.fogged) + " (alpha kept)\n";
    }
    out += "clamped to [0,1] " + f4(e.clamped) + " -> 8-bit " + bytes4(e.cpuWritten) + " (CPU)\n";
    out += "written " + bytes4(e.written) + " (GPU)" +
           (e.cpuAgrees() ? ": the CPU's value equals it"
                          : ": the CPU's recomputation differs (lavapipe's interpolation and pow are not the CPU's; "
                            "the written value is the GPU's)");
    return out;
}

namespace {

// "name (GL_LIGHTi)", or "GL_LIGHTi" for a light the scene does not name.
std::string lightLabel(const Scene& scene, int light) {
    const std::string name = size_t(light) < scene.lightNames.size() ? scene.lightNames[size_t(light)] : std::string();
    return name.empty() ? fmt("GL_LIGHT%d", light) : "\"" + name + "\" (GL_LIGHT" + std::to_string(light) + ")";
}

// One vertex's colour as the lecture adds it, each non-zero term named: "(23,5,3) = scene ambient (17,3,3) +
// "ceiling_light" (GL_LIGHT0) ambient (6,1,1)"; a light that adds nothing is said so, with why.
std::string vertexShort(const CornerExplanation& c, const Scene& scene) {
    const VertexLighting& v = c.lighting;
    if (!v.lighting) return "lighting off: the vertex colour " + bytes3(glm::vec3(v.primary));
    std::string s;
    const auto add = [&](const std::string& label, glm::vec3 t) {
        if (bytes3(t) != "(0,0,0)") s += (s.empty() ? "" : " + ") + label + " " + bytes3(t);
    };
    add("emission", v.emission);
    add("scene ambient", v.sceneAmbient);
    std::string dark;
    for (const LightTerm& t : v.lights) {
        const std::string label = lightLabel(scene, t.light);
        std::string terms;  // this light's non-zero terms
        for (const auto& [name, value] : {std::pair<const char*, glm::vec3>{"ambient", t.ambient}, {"diffuse", t.diffuse},
                                          {t.specularSeparate ? "specular (secondary)" : "specular", t.specular}})
            if (bytes3(value) != "(0,0,0)") terms += (terms.empty() ? "" : " + ") + std::string(name) + " " + bytes3(value);
        if (!terms.empty()) s += (s.empty() ? "" : " + ") + label + " [" + terms + "]";
        else
            dark += (dark.empty() ? "" : ", ") + label + (t.spot && t.spotFactor == 0 ? " (outside its spot cone)"
                                                          : t.nDotL <= 0                 ? " (faces away: N.L <= 0)"
                                                                                         : " (attenuated to 0)");
    }
    glm::vec3 total = glm::vec3(v.primary);
    if (!v.lights.empty() && v.lights.front().specularSeparate) total = glm::clamp(total + glm::vec3(v.secondary), 0.0f, 1.0f);
    std::string out = bytes3(total) + " = " + (s.empty() ? std::string("(0,0,0)") : s);
    if (bytes3(glm::vec3(v.primarySum)) != bytes3(glm::vec3(v.primary))) out += ", clamped";
    if (!dark.empty()) out += "; nothing from " + dark;
    return out + (v.face == 0 ? "" : " [back face: -N, back material]");
}

}  // namespace

std::string explainShortText(const PixelExplanation& e, const Scene& scene) {
    std::string out = fmt("pixel (%d,%d) of %dx%d: written %s\n", e.x, e.y, e.width, e.height, bytes4(e.written).c_str());
    fragmentsText(out, e);
    if (!e.covered()) {
        out += "no triangle covers it: the background (glClearColor " + f4(e.background) + ")";
        return out;
    }
    out += fmt("draw %d \"%s\" [%s], triangle %d: %s-facing, %s, %s\n", e.triangle.draw, e.nodeName.c_str(),
               e.materialName.c_str(), e.triangle.triangle, e.frontFacing ? "front" : "back",
               e.flat ? "GL_FLAT" : "GL_SMOOTH", e.lighting ? "lighting on" : "lighting off");
    out += "vertex colours, each term in 8-bit units (rounded each, so the sum may be 1 off the total):\n";
    std::string previous;
    for (int k = 0; k < 3; ++k) {
        const std::string v = vertexShort(e.corners[size_t(k)], scene);
        out += fmt("vertex %d: ", k) + (v == previous ? std::string("the same") : v) + "\n";
        previous = v;
    }
    if (e.pointCorner >= 0)
        out += fmt("drawn as points (glPolygonMode GL_POINT): vertex %d's colour", e.pointCorner);
    else if (e.flat)
        out += "GL_FLAT: vertex 2's colour (the provoking vertex)";
    else
        out += fmt("interpolated with weights (%.3f, %.3f, %.3f)", e.weights.x, e.weights.y, e.weights.z);
    out += " -> " + f4(e.primary) + "\n";
    if (e.texture >= 0)
        out += fmt("texture %d, GL_%s: texel ", e.texture, toString(e.texEnv)) +
               (e.texel ? f4(*e.texel) : std::string("(not captured)")) + " -> " + f4(e.firstUnit) + "\n";
    out += unitLines(e, scene);
    if (e.fog) out += fmt("fog GL_%s, f = %.6f -> ", toString(e.fog->mode), e.fogFactor) + f4(e.fogged) + "\n";
    out += "clamped and rounded to 8 bits: " + bytes4(e.cpuWritten) + (e.cpuAgrees() ? " = the written value" :
           " (the written value is the GPU's: " + bytes4(e.written) + ")") + "\n";
    out += "(--verbose: every vertex's sum term by term, N.L, N.H, attenuation and spot factors)";
    return out;
}

nlohmann::json explainJson(const PixelExplanation& e, const Scene& scene) {
    nlohmann::json j;
    j["pixel"] = {e.x, e.y};
    j["size"] = {e.width, e.height};
    j["written"] = jb(e.written);
    j["written_float"] = j4(e.writtenFloat);
    j["covered"] = e.covered();
    j["alpha_note"] = e.alphaNote.empty() ? nlohmann::json() : nlohmann::json(e.alphaNote);
    nlohmann::json fragments = nlohmann::json::array();
    for (const FragmentStep& f : e.fragments) {
        const ColorMask& m = f.colorMask;
        fragments.push_back({{"draw", f.draw},
                             {"node", f.nodeName},
                             {"material_name", f.materialName},
                             {"source", j4(f.source)},
                             {"before", jb(f.before)},
                             {"after", jb(f.after)},
                             {"clear_before", f.clearBefore},
                             {"operations", fragmentOps(f)},
                             {"blend", f.blend.enabled && !f.logicOp.enabled},
                             {"color_mask", {m[0], m[1], m[2], m[3]}}});
    }
    j["fragments"] = fragments;
    j["fragments_left_out"] = e.fragmentsLeftOut;
    if (!e.covered()) {
        j["background"] = j4(e.background);
        return j;
    }
    j["draw"] = e.triangle.draw;
    j["triangle"] = e.triangle.triangle;
    j["node"] = e.nodeName;
    j["primitive"] = e.primitive;
    j["material"] = e.material;
    j["material_name"] = e.materialName;
    j["front_facing"] = e.frontFacing;
    j["front_face"] = e.frontFace == FrontFace::CCW ? "GL_CCW" : "GL_CW";
    j["cull_face"] = cullName(e.cull);
    j["shade_model"] = e.flat ? "GL_FLAT" : "GL_SMOOTH";
    if (e.pointCorner >= 0) j["point_vertex"] = e.pointCorner;  // glPolygonMode GL_POINT: the vertex whose point it is
    j["lighting"] = e.lighting;
    j["two_side"] = e.twoSide;
    j["separate_specular"] = e.separateSpecular;
    nlohmann::json corners = nlohmann::json::array();
    for (const CornerExplanation& c : e.corners) {
        const VertexLighting& v = c.lighting;
        nlohmann::json cj{{"index", c.index},      {"position", j3(c.vertex.position)}, {"normal", j3(c.vertex.normal)},
                          {"color", j4(c.vertex.color)}, {"clip", j4(c.clip)}, {"window", {c.window.x, c.window.y}},
                          {"lighting", v.lighting}, {"cpu_colour", j4(c.cpuColour)}};
        cj["gpu_colour"] = c.gpuColour ? j4(*c.gpuColour) : nlohmann::json(nullptr);
        cj["gpu_equals_cpu"] = c.agrees();
        if (v.lighting) {
            cj["face"] = v.face == 0 ? "front" : "back";
            cj["lit_normal"] = j3(v.normal);
            cj["eye_space"] = v.eyeSpace;
            cj["color_material"] = cmNames(v.colorMaterialMask);
            cj["material"] = {{"ambient", j4(v.ambientMaterial)}, {"diffuse", j4(v.diffuseMaterial)},
                              {"specular", j4(v.specularMaterial)}, {"emission", j4(v.emissionMaterial)}};
            cj["emission"] = j3(v.emission);
            cj["scene_ambient"] = j3(v.sceneAmbient);
            nlohmann::json lights = nlohmann::json::array();
            for (const LightTerm& t : v.lights)
                lights.push_back({{"light", t.light},
                                  {"positional", t.positional},
                                  {"spot", t.spot},
                                  {"to_light", j3(t.toLight)},
                                  {"distance", t.distance},
                                  {"distance_attenuated", t.distanceAttenuated},
                                  {"distance_factor", t.distanceFactor},
                                  {"spot_cos", t.spotCos},
                                  {"spot_cos_cutoff", t.spotCosCutoff},
                                  {"spot_factor", t.spotFactor},
                                  {"attenuation", t.attenuation},
                                  {"n_dot_l", t.nDotL},
                                  {"n_dot_h", t.nDotH},
                                  {"shininess", t.shininess},
                                  {"diffuse_factor", t.diffuseFactor},
                                  {"specular_factor", t.specularFactor},
                                  {"ambient", j3(t.ambient)},
                                  {"diffuse", j3(t.diffuse)},
                                  {"specular", j3(t.specular)},
                                  {"specular_in_secondary", t.specularSeparate},
                                  {"inexact_pow", t.inexactPow}});
            cj["lights"] = lights;
            cj["lecture_sum"] = lectureSum(v);
        }
        cj["primary_before_clamp"] = j4(v.primarySum);
        cj["primary"] = j4(v.primary);
        cj["secondary_before_clamp"] = j4(v.secondarySum);
        cj["secondary"] = j4(v.secondary);
        corners.push_back(cj);
    }
    j["vertices"] = corners;
    j["screen_weights"] = {e.screenWeights.x, e.screenWeights.y, e.screenWeights.z};
    j["weights"] = j3(e.weights);
    j["interpolated_primary"] = j4(e.primary);
    j["interpolated_secondary"] = j4(e.secondary);
    j["texture"] = e.texture;
    if (e.texture >= 0) {
        j["uv"] = {e.uv.x, e.uv.y};
        j["texel"] = e.texel ? j4(*e.texel) : nlohmann::json(nullptr);
        if (size_t(e.texture) < scene.textures.size()) j["texture_name"] = scene.textures[size_t(e.texture)].name;
    }
    if (!e.units.empty()) {  // GL 1.3 multitexture: the units past 0, in order
        nlohmann::json units = nlohmann::json::array();
        for (const PixelExplanation::UnitTerm& u : e.units)
            units.push_back({{"unit", u.unit}, {"texture", u.texture}, {"texEnv", toString(u.env)},
                             {"texel", u.texel ? j4(*u.texel) : nlohmann::json(nullptr)}, {"result", j4(u.result)}});
        j["textureUnits"] = units;
    }
    j["modulated"] = j4(e.modulated);
    j["sum"] = j4(e.sum);
    if (e.fog)
        j["fog"] = {{"mode", toString(e.fog->mode)}, {"coordSource", e.fog->fromCoord ? "FOG_COORD" : "FRAGMENT_DEPTH"},
                    {"distance", e.fogDistance}, {"factor", e.fogFactor},
                    {"color", j4(e.fog->color)}, {"fogged", j4(e.fogged)}};
    j["clamped"] = j4(e.clamped);
    j["cpu_written"] = jb(e.cpuWritten);
    j["cpu_equals_written"] = e.cpuAgrees();
    return j;
}

}  // namespace lampa::explain
