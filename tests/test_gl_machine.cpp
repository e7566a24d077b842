// The importer's GL machine from the inside: its call table (every entry point it knows, listed), its state
// in glPushAttrib's groups (gl/gl_groups.h) and what push/pop copy. Calls are built in memory, as the trace
// reader would give them.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "test_paths.h"
#include "gl/gl_groups.h"
#include "gl/mesa_matrix_ops.h"
#include "gl_import/gl_machine.h"

namespace lampa::test {
namespace {

using gl_import::CallEntry;
using gl_import::GlMachine;

trace::Value u(uint64_t v) { return trace::Value{v}; }
trace::Value f(double v) { return trace::Value{v}; }
trace::Value s(int64_t v) { return trace::Value{v}; }

struct Machine {
    GlMachine m{"t.trace"};
    uint64_t no = 0;
    std::map<std::string, std::shared_ptr<trace::FunctionSig>> sigs;

    Machine() { call("glXCreateContext", {}); }
    void call(const std::string& name, std::vector<trace::Value> args, std::optional<trace::Value> ret = std::nullopt) {
        auto& sig = sigs[name];
        if (!sig) sig = std::make_shared<trace::FunctionSig>(trace::FunctionSig{sigs.size(), name, {}});
        trace::Call c;
        c.no = no++;
        c.sig = sig;
        c.args = std::move(args);
        if (ret) c.ret = *ret, c.hasRet = true;
        m.execute(c);
    }
    std::string refusal(const std::string& name, std::vector<trace::Value> args, std::optional<trace::Value> ret = std::nullopt) {
        try {
            call(name, std::move(args), std::move(ret));
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }
};

std::string flagsText(uint8_t flags) {
    std::string s;
    if (flags & CallEntry::kImmediate) s += " immediate";
    if (flags & CallEntry::kInsideBegin) s += " inside-begin";
    if (flags & CallEntry::kIgnoredInsideBegin) s += " ignored-inside-begin";
    if (flags & CallEntry::kArrayDraw) s += " array-draw";
    return s;
}

const char* typeText(gl_import::ArgType t) {
    static const char* const kNames[] = {"-", "byte", "ubyte", "short", "ushort", "int", "uint", "float", "double"};
    return kNames[size_t(t)];
}

// The table as text, one line per entry point: "name count type [v] flags".
std::string tableText() {
    std::ostringstream out;
    for (const CallEntry* e : GlMachine::callTable()) {
        out << e->name;
        if (e->form.type != gl_import::ArgType::None)
            out << " " << int(e->form.count) << " " << typeText(e->form.type) << (e->form.vector ? " v" : "");
        out << flagsText(e->flags) << "\n";
    }
    return out.str();
}

// The checked-in list (tests/gl_call_table.txt): an entry point joins or leaves the importer on purpose.
// LAMPA_UPDATE_CALL_TABLE=1 rewrites it after such a change.
TEST(CallTable, ListsEveryEntry) {
    const std::string path = std::string(LAMPA_SOURCE_DIR) + "/tests/gl_call_table.txt";
    const std::string now = tableText();
    if (std::getenv("LAMPA_UPDATE_CALL_TABLE")) std::ofstream(path, std::ios::binary) << now;
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path;
    const std::string listed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(now, listed) << "the call table changed; if on purpose: LAMPA_UPDATE_CALL_TABLE=1 lampa_tests "
                              "--gtest_filter=CallTable.ListsEveryEntry";
    EXPECT_GT(GlMachine::callTable().size(), 200u);
}

TEST(CallTable, EveryEntryIsUniqueHandledAndTypedByItsName) {
    std::set<std::string> names;
    for (const CallEntry* e : GlMachine::callTable()) {
        EXPECT_TRUE(names.insert(e->name).second) << e->name << " twice";
        EXPECT_NE(e->handler, nullptr) << e->name;
        EXPECT_EQ(GlMachine::findCall(e->name), e) << e->name;
        // A typed family member carries its count in its name (glColor4ub: 4), when the name has one.
        const size_t digit = e->name.find_first_of("1234");
        if (e->form.count > 0 && e->form.count <= 4 && digit != std::string::npos && e->name != "glCallLists")
            EXPECT_EQ(e->name[digit] - '0', e->form.count) << e->name;
        // A vector form's name ends in v, before an extension suffix (glFogCoordfvEXT, glMultiTexCoord2fvARB,
        // glWindowPos2ivMESA).
        std::string core = e->name;
        for (const std::string ext : {"EXT", "ARB", "MESA"})
            if (core.size() > ext.size() && core.compare(core.size() - ext.size(), ext.size(), ext) == 0)
                core.resize(core.size() - ext.size());
        if (e->form.vector && e->form.count <= 4) EXPECT_EQ(core.back(), 'v') << e->name;
    }
    EXPECT_EQ(GlMachine::findCall("glColor4ub")->form.type, gl_import::ArgType::UByte);
    EXPECT_TRUE(GlMachine::findCall("glNormal3sv")->form.vector);
    EXPECT_EQ(GlMachine::findCall("glSecondaryColor3f"), nullptr);  // not known: refused in one place
}

TEST(CallTable, UnknownCallsAreRefusedInOnePlace) {
    Machine t;
    EXPECT_EQ(t.refusal("glSecondaryColor3f", {f(0.5), f(0.5), f(0.5)}), "t.trace: call 1 glSecondaryColor3f: not supported");
    // GL 2.0 shaders and GL 3.0 vertex array objects name the feature (and are never skipped).
    EXPECT_EQ(t.refusal("glBindVertexArray", {u(1)}), "t.trace: call 2 glBindVertexArray: vertex array objects (GL 3.0): not supported");
    // Queries change nothing, inside glBegin/glEnd too.
    EXPECT_EQ(t.refusal("glGetFloatv", {u(GL_MODELVIEW_MATRIX)}), "");
}

TEST(GlGroups, CapabilitiesAreDistinctAndNamed) {
    std::set<uint64_t> values;
    GlGroups defaults;
    for (const Capability& c : capabilities()) {
        EXPECT_NE(std::string(c.name), "") << c.gl;
        EXPECT_TRUE(values.insert(c.gl).second) << c.name << " twice";
        EXPECT_EQ(findCapability(c.gl), &c);
        EXPECT_EQ(glName(c.gl), std::string(c.name));  // the one name table of capabilities
        // GL 2.1 table 6.*: every switch is off at start except GL_DITHER and GL_MULTISAMPLE.
        const bool on = c.field(defaults);
        EXPECT_EQ(on, c.gl == GL_DITHER || c.gl == GL_MULTISAMPLE) << c.name;
        // Each switch is its own field: setting it changes that one switch only.
        GlGroups g;
        c.field(g) = !on;
        for (const Capability& other : capabilities())
            if (&other != &c) EXPECT_EQ(other.field(g), other.field(defaults)) << c.name << " moves " << other.name;
    }
    EXPECT_EQ(findCapability(GL_LIGHT0 + 7)->name, std::string("LIGHT7"));
    EXPECT_EQ(findCapability(GL_TEXTURE_2D), nullptr);  // lives with the texture objects
}

TEST(GlGroups, EnableRefusalsNameTheCapability) {
    Machine t;
    EXPECT_EQ(t.refusal("glEnable", {u(GL_POLYGON_STIPPLE)}), "t.trace: call 1 glEnable: GL_POLYGON_STIPPLE: not supported");
    EXPECT_EQ(t.refusal("glEnable", {u(GL_LINE_SMOOTH)}), "");  // drawn
    EXPECT_EQ(t.refusal("glEnable", {u(0x1234)}), "t.trace: call 3 glEnable: 0x1234: not supported");
    EXPECT_EQ(t.refusal("glDisable", {u(GL_POLYGON_STIPPLE)}), "");  // off already: nothing changes
    EXPECT_EQ(t.refusal("glEnable", {u(GL_POINT_SMOOTH)}), "");  // drawn (refused only for polygons drawn as points)
    EXPECT_TRUE(t.m.state().point.smooth);
    EXPECT_EQ(t.refusal("glEnable", {u(GL_AUTO_NORMAL)}), "");  // evaluators only, which are refused themselves
    EXPECT_TRUE(t.m.state().eval.autoNormal);
    EXPECT_EQ(t.refusal("glEnable", {u(GL_TEXTURE_GEN_Q)}), "");  // drawn (1.2 texGen q)
    EXPECT_TRUE(t.m.state().texGen.coord[3].enabled);
}

// glTexGen's modes per coordinate as Mesa's texgen.c takes them (GL 2.1 section 2.12.4): SPHERE_MAP for s and t,
// REFLECTION_MAP and NORMAL_MAP for s, t and r; the others are GL_INVALID_ENUM, the mode kept.
TEST(GlGroups, TexGenModesPerCoordinate) {
    Machine t;
    t.call("glTexGeni", {u(GL_R), u(GL_TEXTURE_GEN_MODE), s(GL_REFLECTION_MAP)});
    t.call("glTexGeni", {u(GL_T), u(GL_TEXTURE_GEN_MODE), s(GL_NORMAL_MAP)});
    t.call("glTexGeni", {u(GL_R), u(GL_TEXTURE_GEN_MODE), s(GL_SPHERE_MAP)});
    t.call("glTexGeni", {u(GL_Q), u(GL_TEXTURE_GEN_MODE), s(GL_NORMAL_MAP)});
    t.call("glTexGeni", {u(GL_Q), u(GL_TEXTURE_GEN_MODE), s(GL_OBJECT_LINEAR)});
    const auto& c = t.m.state().texGen.coord;
    EXPECT_EQ(c[1].mode, TexGenMode::NormalMap);
    EXPECT_EQ(c[2].mode, TexGenMode::ReflectionMap);
    EXPECT_EQ(c[3].mode, TexGenMode::ObjectLinear);
    ASSERT_EQ(t.m.warnings().size(), 1u);
    EXPECT_EQ(t.m.warnings()[0].what, "glTexGeni: GL_INVALID_ENUM: the call has no effect, as in GL");
    EXPECT_EQ(t.m.warnings()[0].count, 2);
}

// GL 1.3 multitexture: glActiveTexture picks the unit glTexGen, GL_TEXTURE_GEN_* and the texture matrix stack act on;
// a unit past llvmpipe's 8 is GL_INVALID_ENUM (no effect, one warning); glPushAttrib(GL_TEXTURE_BIT) restores every
// unit's texgen and the active unit, GL_ENABLE_BIT every unit's switches.
TEST(GlGroups, TextureUnitsHaveTheirOwnTexgenAndTheActiveOneIsRestored) {
    Machine t;
    t.call("glActiveTexture", {u(GL_TEXTURE2)});
    t.call("glTexGeni", {u(GL_S), u(GL_TEXTURE_GEN_MODE), s(GL_SPHERE_MAP)});
    t.call("glEnable", {u(GL_TEXTURE_GEN_S)});
    t.call("glActiveTexture", {u(GL_TEXTURE0 + 8)});  // no effect
    EXPECT_EQ(t.m.state().unitTexGen[1].coord[0].mode, TexGenMode::SphereMap);
    EXPECT_TRUE(t.m.state().unitTexGen[1].coord[0].enabled);
    EXPECT_FALSE(t.m.state().texGen.coord[0].enabled);  // unit 0's untouched
    EXPECT_EQ(t.m.state().texGen.coord[0].mode, TexGenMode::EyeLinear);
    EXPECT_EQ(t.m.textureState().active, 2u);
    ASSERT_EQ(t.m.warnings().size(), 1u);
    EXPECT_EQ(t.m.warnings()[0].what, "glActiveTexture: GL_INVALID_ENUM: the call has no effect, as in GL");
    t.call("glPushAttrib", {u(GL_TEXTURE_BIT | GL_ENABLE_BIT)});
    t.call("glDisable", {u(GL_TEXTURE_GEN_S)});
    t.call("glTexGeni", {u(GL_S), u(GL_TEXTURE_GEN_MODE), s(GL_OBJECT_LINEAR)});
    t.call("glActiveTexture", {u(GL_TEXTURE1)});
    t.call("glEnable", {u(GL_TEXTURE_2D)});
    EXPECT_TRUE(t.m.textureState().units[1].enabled);
    t.call("glPopAttrib", {});
    EXPECT_EQ(t.m.textureState().active, 2u);
    EXPECT_FALSE(t.m.textureState().units[1].enabled);
    EXPECT_TRUE(t.m.state().unitTexGen[1].coord[0].enabled);
    EXPECT_EQ(t.m.state().unitTexGen[1].coord[0].mode, TexGenMode::SphereMap);
    // The texture matrix stacks are per unit: unit 2's is the one glMatrixMode(GL_TEXTURE) names now.
    t.call("glMatrixMode", {u(GL_TEXTURE)});
    t.call("glScalef", {f(2), f(2), f(2)});
    EXPECT_EQ(t.m.matrices().texture.m[0], 2.0f);
    t.call("glActiveTexture", {u(GL_TEXTURE0)});
    EXPECT_EQ(t.m.matrices().texture.m[0], 1.0f);
}

// glBitmap (pixel_rectangles.cpp): what its quad cannot carry is refused by name, before anything is drawn; the raster
// position moves by xmove / ymove, also where it is invalid (outside the view volume: nothing drawn).
TEST(GlGroups, BitmapsAndDrawPixelsRefuseWhatTheirQuadCannotCarry) {
    Machine t;
    t.call("glViewport", {s(0), s(0), s(64), s(64)});
    t.call("glClear", {u(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)});
    t.call("glPixelStorei", {u(GL_UNPACK_ALIGNMENT), s(1)});  // rows of 1 byte (8 bits)
    const trace::Value bits{trace::BlobValue{std::vector<uint8_t>(8, 0xFF)}};
    auto bitmap = [&](int64_t w, int64_t h) {
        return t.refusal("glBitmap", {s(w), s(h), f(0), f(0), f(3), f(1), bits});
    };
    t.call("glEnable", {u(GL_DEPTH_TEST)});
    EXPECT_NE(bitmap(8, 8).find("glBitmap: a bitmap with the depth test on: not supported"), std::string::npos);
    t.call("glDisable", {u(GL_DEPTH_TEST)});
    EXPECT_NE(bitmap(8, 9).find("a bitmap of 8x9 needs 9 bytes; the trace holds 8"), std::string::npos);
    t.call("glEnable", {u(GL_LIGHTING)});
    t.call("glRasterPos2i", {s(0), s(0)});
    t.call("glDisable", {u(GL_LIGHTING)});
    EXPECT_NE(bitmap(8, 8).find("a raster position set with lighting on"), std::string::npos);
    t.call("glRasterPos3f", {f(5), f(0), f(0)});  // outside: invalid
    EXPECT_FALSE(t.m.state().current.rasterValid);
    EXPECT_EQ(bitmap(8, 8), "");  // draws nothing, moves the position
    EXPECT_EQ(t.m.frame().draws.size(), 0u);
    t.call("glRasterPos2f", {f(0.25), f(-0.5)});  // the identity projection: the viewport's centre
    EXPECT_TRUE(t.m.state().current.rasterValid);
    EXPECT_EQ(t.m.state().current.rasterPos, glm::vec4(40, 16, 0.5f, 1));
    EXPECT_EQ(bitmap(8, 8), "");
    EXPECT_EQ(t.m.frame().draws.size(), 1u);
    EXPECT_EQ(t.m.state().current.rasterPos, glm::vec4(43, 17, 0.5f, 1));
    // Values the quad cannot stand on (found by reading the code for the fuzzer's cases): refused by name.
    EXPECT_NE(t.refusal("glBitmap", {s(8), s(8), f(std::nan("")), f(0), f(0), f(0), bits}).find("an xorig or yorig"),
              std::string::npos);
    t.call("glWindowPos2f", {f(1e30), f(0)});
    EXPECT_NE(bitmap(8, 8).find("a raster position that is not a finite number within 2^24 pixels"), std::string::npos);
    t.call("glWindowPos2i", {s(40), s(16)});
    // glDrawPixels: colour pixels only, no flipped zoom; an image drawn as one quad.
    const std::string depth = t.refusal("glDrawPixels", {s(2), s(2), u(GL_DEPTH_COMPONENT), u(GL_FLOAT), bits});
    EXPECT_NE(depth.find("glDrawPixels: glDrawPixels of "), std::string::npos) << depth;
    EXPECT_NE(depth.find(" pixels: not supported"), std::string::npos) << depth;
    t.call("glPixelZoom", {f(-1), f(1)});
    EXPECT_NE(t.refusal("glDrawPixels", {s(2), s(2), u(GL_RGBA), u(GL_UNSIGNED_BYTE), bits}).find("a negative glPixelZoom"),
              std::string::npos);
    t.call("glPixelZoom", {f(1), f(1)});
    EXPECT_NE(t.refusal("glDrawPixels", {s(2), s(2), u(GL_RGBA), u(GL_UNSIGNED_BYTE), bits}).find("the unpack state reads 16"),
              std::string::npos);
    EXPECT_EQ(t.refusal("glDrawPixels", {s(2), s(1), u(GL_RGBA), u(GL_UNSIGNED_BYTE), bits}), "");
    EXPECT_EQ(t.m.frame().draws.size(), 2u);
}

TEST(GlGroups, PopAttribRestoresTheGroupsOfItsMaskOnly) {
    Machine t;
    t.call("glPushAttrib", {u(GL_LINE_BIT | GL_COLOR_BUFFER_BIT)});
    t.call("glLineWidth", {f(3)});
    t.call("glBlendFunc", {u(GL_SRC_ALPHA), u(GL_ONE_MINUS_SRC_ALPHA)});
    t.call("glPointSize", {f(5)});
    t.call("glDepthFunc", {u(GL_LEQUAL)});
    EXPECT_EQ(t.m.state().line.width, 3.0f);
    EXPECT_EQ(t.m.state().color.blend.dstRGB, BlendFactor::OneMinusSrcAlpha);
    t.call("glPopAttrib", {});
    EXPECT_EQ(t.m.state().line.width, 1.0f);                         // GL_LINE_BIT
    EXPECT_EQ(t.m.state().color.blend.srcRGB, BlendFactor::One);     // GL_COLOR_BUFFER_BIT
    EXPECT_EQ(t.m.state().point.size, 5.0f);                         // GL_POINT_BIT: not in the mask
    EXPECT_EQ(t.m.state().depth.func, CompareFunc::LessEqual);       // GL_DEPTH_BUFFER_BIT: not in the mask
}

TEST(GlGroups, EnableBitRestoresTheSwitchesAndNotTheirGroups) {
    Machine t;
    t.call("glPushAttrib", {u(GL_ENABLE_BIT)});
    t.call("glEnable", {u(GL_LIGHTING)});
    t.call("glEnable", {u(GL_LIGHT0 + 5)});
    t.call("glEnable", {u(GL_CULL_FACE)});
    t.call("glCullFace", {u(GL_FRONT)});
    t.call("glShadeModel", {u(GL_FLAT)});
    t.call("glPopAttrib", {});
    const GlGroups& s = t.m.state();
    EXPECT_FALSE(s.lighting.enabled);
    EXPECT_FALSE(s.lighting.lights[5].enabled);
    EXPECT_FALSE(s.polygon.cullEnabled);
    EXPECT_EQ(s.polygon.cullFace, Face::Front);            // glCullFace is GL_POLYGON_BIT's
    EXPECT_EQ(s.lighting.shadeModel, ShadeModel::Flat);    // glShadeModel is GL_LIGHTING_BIT's
}

TEST(GlGroups, LightingBitRestoresLightsMaterialAndColorMaterial) {
    Machine t;
    t.call("glPushAttrib", {u(GL_LIGHTING_BIT)});
    t.call("glEnable", {u(GL_COLOR_MATERIAL)});
    t.call("glColorMaterial", {u(GL_FRONT), u(GL_EMISSION)});
    t.call("glMaterialf", {u(GL_BACK), u(GL_SHININESS), f(40)});
    t.call("glLightf", {u(GL_LIGHT2), u(GL_SPOT_CUTOFF), f(30)});
    t.call("glPopAttrib", {});
    const GlGroups& s = t.m.state();
    EXPECT_EQ(s.lighting, LightingGroup{});
}

TEST(GlGroups, InvalidEnumsGoThroughTheTable) {
    Machine t;
    // GL 2.1 section 2.14.3: glColorMaterial's face is FRONT, BACK or FRONT_AND_BACK (lampa used to take any
    // other value as FRONT_AND_BACK); refused as its mode is.
    EXPECT_EQ(t.refusal("glColorMaterial", {u(GL_LEFT), u(GL_DIFFUSE)}),
              "t.trace: call 1 glColorMaterial: not a face (GL_INVALID_ENUM)");
    // The per-fragment and line state: a value GL rejects has no effect, as in GL.
    t.call("glDepthFunc", {u(GL_ONE)});
    t.call("glBlendFunc", {u(GL_ONE), u(GL_SRC_ALPHA_SATURATE)});
    t.call("glLineWidth", {f(-2)});
    EXPECT_EQ(t.m.state().depth.func, CompareFunc::Less);
    EXPECT_EQ(t.m.state().color.blend.dstRGB, BlendFactor::Zero);
    EXPECT_EQ(t.m.state().line.width, 1.0f);
    t.call("glDepthFunc", {u(GL_GEQUAL)});
    EXPECT_EQ(t.m.state().depth.func, CompareFunc::GreaterEqual);
    t.call("glDepthFunc", {u(0)});
    t.call("glStencilOp", {u(GL_KEEP), u(GL_ONE), u(GL_KEEP)});
    t.call("glScissor", {s(0), s(0), s(-1), s(4)});
    EXPECT_EQ(t.m.state().depth.func, CompareFunc::GreaterEqual);
    EXPECT_EQ(t.m.state().stencil.depthFail, StencilOp::Keep);
    // Light and material values out of GL's ranges: GL_INVALID_VALUE, the value kept (measured on Mesa 22.3).
    t.call("glMaterialf", {u(GL_FRONT_AND_BACK), u(GL_SHININESS), f(10)});
    t.call("glMaterialf", {u(GL_FRONT_AND_BACK), u(GL_SHININESS), f(182)});
    t.call("glLightf", {u(GL_LIGHT0), u(GL_SPOT_EXPONENT), f(200)});
    t.call("glLightf", {u(GL_LIGHT0), u(GL_SPOT_CUTOFF), f(100)});
    t.call("glLightf", {u(GL_LIGHT0), u(GL_LINEAR_ATTENUATION), f(-1)});
    EXPECT_EQ(t.m.state().lighting.material[0].shininess, 10.0f);
    EXPECT_EQ(t.m.state().lighting.material[1].shininess, 10.0f);
    EXPECT_EQ(t.m.state().lighting.lights[0].spotExponent, 0.0f);
    EXPECT_EQ(t.m.state().lighting.lights[0].spotCutoff, 180.0f);
    EXPECT_EQ(t.m.state().lighting.lights[0].linearAttenuation, 0.0f);
    // Each said once per message, counted (two glDepthFunc calls).
    std::vector<std::string> said;
    for (const auto& w : t.m.warnings()) said.push_back(w.what + " x" + std::to_string(w.count));
    const std::string tail = ": the call has no effect, as in GL x";
    EXPECT_EQ(said, (std::vector<std::string>{"glDepthFunc: GL_INVALID_ENUM" + tail + "2",
                                              "glBlendFunc: GL_INVALID_ENUM" + tail + "1",
                                              "glLineWidth: GL_INVALID_VALUE" + tail + "1",
                                              "glStencilOp: GL_INVALID_ENUM" + tail + "1",
                                              "glScissor: GL_INVALID_VALUE" + tail + "1",
                                              "glMaterialf: shininess 182 is outside [0, 128]: GL_INVALID_VALUE" + tail + "1",
                                              "glLightf: spot exponent 200 is outside [0, 128]: GL_INVALID_VALUE" + tail + "1",
                                              "glLightf: spot cutoff 100 is outside [0, 90] and not 180: GL_INVALID_VALUE" + tail + "1",
                                              "glLightf: attenuation -1 is negative (attenuation factors must be >= 0): GL_INVALID_VALUE" +
                                                  tail + "1"}));
}

// Values no scene can hold are refused by name: a NaN depth range or clear depth, an infinite polygon offset.
TEST(GlGroups, NonFiniteDepthValuesAreRefused) {
    Machine t;
    const double nan = std::nan(""), inf = HUGE_VAL;
    EXPECT_EQ(t.refusal("glDepthRange", {f(nan), f(1)}), "t.trace: call 1 glDepthRange: a depth range that is not a number: not supported");
    EXPECT_EQ(t.refusal("glClearDepth", {f(nan)}), "t.trace: call 2 glClearDepth: a clear depth that is not a number: not supported");
    EXPECT_EQ(t.refusal("glPolygonOffset", {f(1), f(inf)}),
              "t.trace: call 3 glPolygonOffset: a factor or units not a finite number: not supported");
    t.call("glDepthRange", {f(-2), f(3)});  // clamped, as GL does
    EXPECT_EQ(t.m.state().viewport.depthRange, (DepthRange{0.0f, 1.0f}));
}

TEST(GlGroups, CallsMesaIgnoresInsideBeginChangeNothing) {
    Machine t;
    t.call("glBegin", {u(GL_TRIANGLES)});
    t.call("glLineWidth", {f(4)});  // GL_INVALID_OPERATION: Mesa ignores it
    EXPECT_NE(t.refusal("glShadeModel", {u(GL_FLAT)}), "");  // refused, naming the glBegin
    t.call("glEnd", {});
    EXPECT_EQ(t.m.state().line.width, 1.0f);
}

// The calls a draw's modelview was built by (ImportedDraw::modelviewCalls, written as the node's "modelview"):
// from glLoadIdentity, with the flags it kept; glMultMatrix of an identity (gluLookAt's, with -0 entries) is
// skipped as Mesa skips it; glLoadMatrix ends the chain; push and pop keep one per stack entry.
TEST(GlMachineModelview, CallsSinceLoadIdentityWithTheFlagsItKept) {
    Machine t;
    t.call("glViewport", {s(0), s(0), s(64), s(48)});
    t.call("glClear", {u(GL_COLOR_BUFFER_BIT)});
    const auto tri = [&] {
        t.call("glBegin", {u(GL_TRIANGLES)});
        t.call("glVertex3f", {f(0), f(0), f(0)});
        t.call("glVertex3f", {f(1), f(0), f(0)});
        t.call("glVertex3f", {f(0), f(1), f(0)});
        t.call("glEnd", {});
        return t.m.frame().draws.back().modelviewCalls;
    };
    using Kind = mesa::MatrixCall::Kind;
    t.call("glScalef", {f(1), f(1.3), f(0.9)});  // a general scale before the glLoadIdentity: its flag stays
    t.call("glLoadIdentity", {});
    t.call("glMultMatrixf", {trace::Value{trace::ArrayValue{{f(1), f(0), f(-0.0), f(0), f(-0.0), f(1), f(-0.0), f(0),
                                                              f(0), f(0), f(1), f(0), f(0), f(0), f(0), f(1)}}}});
    t.call("glTranslated", {f(-0.0), f(-0.0), f(-30)});
    t.call("glPushMatrix", {});
    t.call("glScalef", {f(1.1), f(1.1), f(1.1)});
    t.call("glRotatef", {f(-3578.628), f(0), f(0), f(1)});
    std::optional<mesa::ModelviewCalls> c = tri();
    ASSERT_TRUE(c);
    EXPECT_EQ(c->flags, mesa::MAT_FLAG_GENERAL_SCALE);
    ASSERT_EQ(c->calls.size(), 3u);
    EXPECT_EQ(c->calls[0].kind, Kind::Translate);
    EXPECT_EQ(c->calls[2], (mesa::MatrixCall{Kind::Rotate, {-3578.628f, 0, 0, 1}}));
    const mesa::Matrix replayed = mesa::replay(*c);
    const mesa::Matrix& drawn = t.m.frame().draws.back().modelview;
    EXPECT_EQ(std::memcmp(replayed.m, drawn.m, sizeof drawn.m), 0);
    t.call("glPopMatrix", {});
    c = tri();
    ASSERT_TRUE(c);
    EXPECT_EQ(c->calls.size(), 1u);  // the translate only: the pushed entry's calls are gone with it
    t.call("glLoadMatrixf", {trace::Value{trace::ArrayValue{{f(2), f(0), f(0), f(0), f(0), f(2), f(0), f(0), f(0), f(0),
                                                              f(2), f(0), f(0), f(0), f(0), f(1)}}}});
    EXPECT_FALSE(tri());
    t.call("glMatrixMode", {u(GL_PROJECTION)});
    t.call("glLoadIdentity", {});  // the projection's: the modelview's chain stays ended
    t.call("glMatrixMode", {u(GL_MODELVIEW)});
    EXPECT_FALSE(tri());
}

// The framebuffer of the program's context from its chooser call (framebuffer_config.h): a depth or stencil
// size of 0 or absent is no buffer (GLX_RGBA and GLX_DOUBLEBUFFER take no value in glXChooseVisual's list);
// a NULL list is every default; a list of another kind keeps both; the configuration counts at context
// creation; without a chooser both buffers are there.
TEST(GlMachineFramebuffer, ChooserListsDecideDepthAndStencil) {
    const auto list = [](std::vector<int64_t> v) {
        trace::ArrayValue a;
        for (int64_t x : v) a.elements.push_back(s(x));
        return trace::Value{a};
    };
    const auto chosen = [](const std::string& name, std::vector<trace::Value> args) {
        trace::Call c;
        c.no = 7;
        c.sig = std::make_shared<trace::FunctionSig>(trace::FunctionSig{1, name, {}});
        c.args = std::move(args);
        return gl_import::chosenConfig(c);
    };
    constexpr int64_t kRgba = 4, kDouble = 5, kDepth = 12, kStencil = 13, kEglDepth = 0x3025, kEglNone = 0x3038;
    auto v = chosen("glXChooseVisual", {u(0), u(0), list({kRgba, kDouble, kDepth, 16, 0})});
    ASSERT_TRUE(v);
    EXPECT_TRUE(v->depth);
    EXPECT_FALSE(v->stencil);
    EXPECT_EQ(v->chosenBy, "call 7 glXChooseVisual");
    // GLX_DOUBLEBUFFER followed by the depth size: read as a boolean, not as the value of the next name.
    v = chosen("glXChooseVisual", {u(0), u(0), list({kDouble, kDepth, 0, kStencil, 8, 0})});
    EXPECT_FALSE(v->depth);
    EXPECT_TRUE(v->stencil);
    v = chosen("glXChooseFBConfig", {u(0), u(0), list({kDouble, 1, kDepth, 24, kStencil, 8, 0}), u(0)});
    EXPECT_TRUE(v->depth && v->stencil);
    v = chosen("glXChooseFBConfig", {u(0), u(0), trace::Value{}, u(0)});
    EXPECT_FALSE(v->depth || v->stencil);
    v = chosen("eglChooseConfig", {u(0), list({kEglDepth, 8, kEglNone}), u(0), u(1), u(0)});
    EXPECT_TRUE(v->depth);
    EXPECT_FALSE(v->stencil);
    v = chosen("glXChooseVisual", {u(0), u(0), f(1.0)});  // not a list: both kept
    EXPECT_TRUE(v->depth && v->stencil);
    // Alpha bits: glXChooseVisual's GLX_ALPHA_SIZE 0 or absent is none (measured there); the other choosers
    // take a size as a minimum, so a positive one has alpha bits and 0 or absent leaves it unknown.
    constexpr int64_t kAlpha = 11, kEglAlpha = 0x3021;
    EXPECT_EQ(chosen("glXChooseVisual", {u(0), u(0), list({kRgba, kDepth, 16, 0})})->alpha, false);
    EXPECT_EQ(chosen("glXChooseVisual", {u(0), u(0), list({kRgba, kAlpha, 8, 0})})->alpha, true);
    EXPECT_EQ(chosen("glXChooseVisual", {u(0), u(0), trace::Value{}})->alpha, false);
    EXPECT_EQ(chosen("glXChooseFBConfig", {u(0), u(0), list({kAlpha, 8, 0}), u(0)})->alpha, true);
    EXPECT_FALSE(chosen("glXChooseFBConfig", {u(0), u(0), list({kAlpha, 0, 0}), u(0)})->alpha.has_value());
    EXPECT_EQ(chosen("eglChooseConfig", {u(0), list({kEglAlpha, 8, kEglDepth, 8, kEglNone}), u(0), u(1), u(0)})->alpha, true);
    EXPECT_FALSE(chosen("eglChooseConfig", {u(0), list({kEglDepth, 8, kEglNone}), u(0), u(1), u(0)})->alpha.has_value());
    EXPECT_FALSE(chosen("glXCreateContext", {}));

    Machine m;  // no chooser: both buffers
    EXPECT_TRUE(m.m.framebuffer().depth && m.m.framebuffer().stencil);
    EXPECT_EQ(m.m.framebuffer().chosenBy, "");
    m.call("glXChooseVisual", {u(0), u(0), list({kRgba, 0})});
    EXPECT_TRUE(m.m.framebuffer().depth) << "counts only at context creation";
    m.call("glXCreateContext", {});
    EXPECT_FALSE(m.m.framebuffer().depth || m.m.framebuffer().stencil);
}

// glCopyTexImage2D / glCopyTexSubImage2D (gl_machine.cpp onCopyTexImage, textures.cpp copyTexImage): what the
// scene cannot carry is refused by name, and a frame's copies reach the draw after them.
TEST(GlMachineCopies, RefusalsNameWhatTheSceneCannotCarry) {
    const auto copy = [](uint64_t format, int64_t size) {
        return std::vector<trace::Value>{u(GL_TEXTURE_2D), s(0), u(format), s(0), s(0), s(size), s(size), s(0)};
    };
    const auto quad = [](Machine& m) {
        m.call("glBegin", {u(GL_QUADS)});
        m.call("glVertex2f", {f(0), f(0)});
        m.call("glVertex2f", {f(1), f(0)});
        m.call("glVertex2f", {f(1), f(1)});
        m.call("glVertex2f", {f(0), f(1)});
        m.call("glEnd", {});
    };
    constexpr size_t npos = std::string::npos;
    Machine m;  // no chooser: the colour buffer's alpha bits are not known
    m.m.collect(true);
    m.call("glViewport", {s(0), s(0), s(320), s(240)});
    m.call("glBindTexture", {u(GL_TEXTURE_2D), u(1)});
    EXPECT_NE(m.refusal("glCopyTexImage2D", copy(GL_LUMINANCE, 8)).find("a copy of pixels this frame has not drawn"), npos);
    m.call("glClear", {u(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)});
    EXPECT_NE(m.refusal("glCopyTexImage2D", copy(GL_RGBA, 8)).find("alpha bits the trace does not give"), npos);
    EXPECT_NE(m.refusal("glCopyTexImage2D", copy(3, 8)).find("internal format 0x0003: not supported"), npos);
    EXPECT_NE(m.refusal("glCopyTexImage2D", copy(GL_RGBA4, 8)).find("kept in fewer bits"), npos);
    EXPECT_NE(m.refusal("glCopyTexImage2D", {u(GL_TEXTURE_2D), s(1), u(GL_RGB), s(0), s(0), s(8), s(8), s(0)}).find("level 1"), npos);
    m.call("glCopyTexImage2D", copy(GL_LUMINANCE, 8));
    EXPECT_NE(m.refusal("glCopyTexSubImage2D", {u(GL_TEXTURE_2D), s(0), s(4), s(4), s(0), s(0), s(8), s(8)}).find("GL_INVALID_VALUE"), npos);
    m.call("glTexParameteri", {u(GL_TEXTURE_2D), u(GL_TEXTURE_MIN_FILTER), s(GL_NEAREST)});
    m.call("glEnable", {u(GL_TEXTURE_2D)});
    quad(m);  // samples the copy of this frame
    ASSERT_EQ(m.m.frame().draws.size(), 1u);
    ASSERT_EQ(m.m.frame().draws[0].copies.size(), 1u);
    ASSERT_EQ(m.m.frame().draws[0].copies[0]->targets.size(), 1u);
    EXPECT_EQ(m.m.frame().draws[0].copies[0]->targets[0], m.m.frame().draws[0].texture);
    EXPECT_TRUE(m.m.frame().draws[0].texture->copyTarget);
    // A clear of both buffers after a copy keeps the draws that made its pixels: it is a clear between draws.
    m.call("glClear", {u(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)});
    quad(m);
    ASSERT_EQ(m.m.frame().draws.size(), 2u);
    EXPECT_TRUE(m.m.frame().draws[1].clear && m.m.frame().draws[1].clear->color);
    m.call("glXSwapBuffers", {});
    // The next frame: the texels are an earlier frame's pixels, which no scene holds.
    m.m.endFrame();
    m.call("glClear", {u(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)});
    m.call("glBegin", {u(GL_QUADS)});
    m.call("glVertex2f", {f(0), f(0)});
    m.call("glVertex2f", {f(1), f(0)});
    m.call("glVertex2f", {f(1), f(1)});
    m.call("glVertex2f", {f(0), f(1)});
    EXPECT_NE(m.refusal("glEnd", {}).find("texture 1: texels copied from the framebuffer in an earlier frame"), npos);
}

// GL 1.5 buffer objects (client_arrays.cpp): bounded, checked against the trace's bytes.
TEST(GlMachineBuffers, SizesAndRangesAreCheckedBeforeAnythingIsHeld) {
    constexpr size_t npos = std::string::npos;
    Machine m;
    EXPECT_NE(m.refusal("glBufferData", {u(GL_ARRAY_BUFFER), s(16), trace::Value{}, u(GL_STATIC_DRAW)}).find("no buffer bound"), npos);
    m.call("glBindBuffer", {u(GL_ARRAY_BUFFER), u(3)});
    EXPECT_NE(m.refusal("glBufferData", {u(GL_ARRAY_BUFFER), s(int64_t(1) << 40), trace::Value{}, u(GL_STATIC_DRAW)}).find("MiB in all"), npos);
    EXPECT_NE(m.refusal("glBufferData", {u(GL_ARRAY_BUFFER), s(-1), trace::Value{}, u(GL_STATIC_DRAW)}).find("GL_INVALID_VALUE"), npos);
    m.call("glBufferData", {u(GL_ARRAY_BUFFER), s(16), trace::Value{}, u(GL_STATIC_DRAW)});
    EXPECT_NE(m.refusal("glBufferSubData", {u(GL_ARRAY_BUFFER), s(12), s(8), trace::Value{trace::BlobValue{std::vector<uint8_t>(8)}}}).find("outside the buffer"), npos);
    EXPECT_NE(m.refusal("glBindBuffer", {u(GL_PIXEL_UNPACK_BUFFER), u(4)}).find("buffer target"), npos);
    // An array draw from a buffer compiled into a list (GL copies the contents at compile time): refused there.
    m.call("glEnableClientState", {u(GL_VERTEX_ARRAY)});
    m.call("glVertexPointer", {s(2), u(GL_FLOAT), s(0), trace::Value{}});
    m.call("glNewList", {u(1), u(GL_COMPILE)});
    EXPECT_NE(m.refusal("glDrawArrays", {u(GL_TRIANGLES), s(0), s(3)}).find("from buffer objects compiled into a display list"), npos);
}

// glMapBuffer / glMapBufferRange as apitrace records them (the returned pointer, then fake memcpy calls of what the
// program wrote): each write lands in the mapped range; GL's errors and writes lampa cannot place are refused.
TEST(GlMachineBuffers, MappedBuffersTakeApitracesCopies) {
    constexpr size_t npos = std::string::npos;
    const auto blob = [](size_t n) { return trace::Value{trace::BlobValue{std::vector<uint8_t>(n, 7)}}; };
    Machine m;
    m.call("glBindBuffer", {u(GL_ARRAY_BUFFER), u(3)});
    EXPECT_NE(m.refusal("glMapBuffer", {u(GL_ARRAY_BUFFER), u(GL_WRITE_ONLY)}, u(0x1000)).find("a buffer without data (GL_INVALID_OPERATION)"), npos);
    m.call("glBufferData", {u(GL_ARRAY_BUFFER), s(16), trace::Value{}, u(GL_STATIC_DRAW)});
    m.call("glMapBuffer", {u(GL_ARRAY_BUFFER), u(GL_WRITE_ONLY)});  // no pointer returned (a failed map): nothing mapped
    EXPECT_NE(m.refusal("memcpy", {u(0x1000), blob(4), u(4)}).find("a copy into memory that no mapped buffer holds: not supported"), npos);
    EXPECT_NE(m.refusal("glUnmapBuffer", {u(GL_ARRAY_BUFFER)}).find("not mapped (GL_INVALID_OPERATION)"), npos);
    EXPECT_NE(m.refusal("glMapBufferRange", {u(GL_ARRAY_BUFFER), s(8), s(16), u(GL_MAP_WRITE_BIT)}, u(0x1008)).find("outside the buffer's data"), npos);
    // Mapped at 0x1000: copies inside the 16 bytes land; one past the end, or a second map, is refused.
    m.call("glMapBuffer", {u(GL_ARRAY_BUFFER), u(GL_WRITE_ONLY)}, u(0x1000));
    EXPECT_EQ(m.refusal("memcpy", {u(0x1004), blob(12), u(12)}), "");
    EXPECT_NE(m.refusal("memcpy", {u(0x1008), blob(12), u(12)}).find("no mapped buffer holds"), npos);
    EXPECT_NE(m.refusal("memcpy", {u(0x1000), blob(2), u(4)}).find("the bytes are not in the trace"), npos);
    EXPECT_NE(m.refusal("glMapBuffer", {u(GL_ARRAY_BUFFER), u(GL_WRITE_ONLY)}, u(0x2000)).find("mapped already"), npos);
    // Drawing from it while mapped is GL_INVALID_OPERATION.
    m.call("glEnableClientState", {u(GL_VERTEX_ARRAY)});
    m.call("glVertexPointer", {s(2), u(GL_FLOAT), s(0), trace::Value{}});
    EXPECT_NE(m.refusal("glDrawArrays", {u(GL_TRIANGLES), s(0), s(2)}).find("an array in a mapped buffer (GL_INVALID_OPERATION)"), npos);
    m.call("glUnmapBuffer", {u(GL_ARRAY_BUFFER)});
    // A read-only mapping takes no write; glBufferData's new store unmaps.
    m.call("glMapBufferRange", {u(GL_ARRAY_BUFFER), s(8), s(8), u(GL_MAP_READ_BIT)}, u(0x3008));
    EXPECT_NE(m.refusal("memcpy", {u(0x3008), blob(4), u(4)}).find("mapped GL_READ_ONLY: not supported"), npos);
    m.call("glBufferData", {u(GL_ARRAY_BUFFER), s(16), trace::Value{}, u(GL_STATIC_DRAW)});
    EXPECT_NE(m.refusal("glUnmapBuffer", {u(GL_ARRAY_BUFFER)}).find("not mapped"), npos);
}

// Which draws hold their colour per vertex (gl_import/vbo_format.h), case by case as Mesa 22.3 was measured to
// store it (trace_vertex_forms colours shows the pixels): unlit, a colour kept out of the vertices is drawn as the
// current colour, uninterpolated.
TEST(GlMachineVertexFormat, ColourPerVertexWhereMesaStoresIt) {
    Machine m;
    m.call("glViewport", {s(0), s(0), s(64), s(64)});
    m.call("glClear", {u(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)});
    const auto colour = [&] { m.call("glColor3f", {f(0.1), f(0.5), f(0.3)}); };
    const auto strip = [&](bool perVertex) {
        m.call("glBegin", {u(GL_LINE_STRIP)});
        for (int i = 0; i < 12; ++i) {
            if (perVertex) colour();
            m.call("glVertex2f", {f(i), f(i % 2)});
        }
        m.call("glEnd", {});
    };
    strip(true);
    colour();
    strip(false);  // colour still in the format: per vertex
    m.call("glTranslatef", {f(0), f(0), f(0)});
    colour();
    strip(false);  // flushed: the current colour
    strip(true);
    m.call("glShadeModel", {u(GL_SMOOTH)});  // unchanged: no flush
    m.call("glPushMatrix", {});
    m.call("glPopMatrix", {});  // the same matrix: no flush
    m.call("glEnable", {u(GL_CULL_FACE)});
    m.call("glEnable", {u(GL_CULL_FACE)});
    strip(false);  // glEnable changed the state: flushed
    strip(true);
    m.call("glEnable", {u(GL_CULL_FACE)});  // already on: no flush
    strip(false);
    m.call("glNormal3f", {f(0), f(1), f(0)});  // not in the format, more than 8 vertices buffered: a new format
    strip(false);
    strip(true);
    m.call("glBindTexture", {u(GL_TEXTURE_2D), u(0)});  // bound already: no flush (bind_texture_object returns)
    strip(false);
    m.call("glBindTexture", {u(GL_TEXTURE_2D), u(3)});  // another: flushed
    strip(false);
    strip(true);
    m.call("glFlush", {});
    strip(false);
    strip(true);
    m.call("glColorMask", {u(1), u(1), u(1), u(0)});  // a state change, not a colour: flushed
    strip(false);
    m.call("glNewList", {u(1), u(GL_COMPILE)});
    strip(true);
    strip(false);  // merged with the strip before: per vertex
    colour();      // a list entry of its own
    strip(false);
    m.call("glEndList", {});
    m.call("glCallList", {u(1)});
    strip(false);  // glCallList flushed the immediate vertices
    m.call("glXSwapBuffers", {u(0), u(0)});
    trace::Call at;
    const gl_import::ImportedFrame frame = m.m.takeFrame(at);
    std::vector<bool> varies;
    for (const auto& d : frame.draws) varies.push_back(d.colorVaries);
    EXPECT_EQ(varies, (std::vector<bool>{true, true, false, true, false, true, true, false, true, true, false,  // immediate
                                         true, false, true, false, true, true, false, false}));
}

}  // namespace
}  // namespace lampa::test
