// gl_enums' tables against <GL/gl.h>: every name is the header's (without "GL_") and every value the
// header's value of that name; glName spells the values export-gl writes as the header does.
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <GL/glext.h>

#include <map>
#include <string>

#include "gl/gl_enums.h"

namespace {

using namespace lampa;

#define LAMPA_GL(e) {#e, e}
// The header's names of every value the tables hold, and of the values export-gl writes.
const std::map<std::string, uint32_t> kHeader = {
    LAMPA_GL(GL_FRONT), LAMPA_GL(GL_BACK), LAMPA_GL(GL_FRONT_AND_BACK), LAMPA_GL(GL_CCW), LAMPA_GL(GL_CW),
    LAMPA_GL(GL_SMOOTH), LAMPA_GL(GL_FLAT), LAMPA_GL(GL_SINGLE_COLOR), LAMPA_GL(GL_SEPARATE_SPECULAR_COLOR),
    LAMPA_GL(GL_EMISSION), LAMPA_GL(GL_AMBIENT), LAMPA_GL(GL_DIFFUSE), LAMPA_GL(GL_SPECULAR),
    LAMPA_GL(GL_AMBIENT_AND_DIFFUSE), LAMPA_GL(GL_MODELVIEW), LAMPA_GL(GL_PROJECTION), LAMPA_GL(GL_TEXTURE),
    LAMPA_GL(GL_POINT), LAMPA_GL(GL_LINE), LAMPA_GL(GL_FILL), LAMPA_GL(GL_NEVER), LAMPA_GL(GL_LESS),
    LAMPA_GL(GL_EQUAL), LAMPA_GL(GL_LEQUAL), LAMPA_GL(GL_GREATER), LAMPA_GL(GL_NOTEQUAL), LAMPA_GL(GL_GEQUAL),
    LAMPA_GL(GL_ALWAYS), LAMPA_GL(GL_KEEP), LAMPA_GL(GL_ZERO), LAMPA_GL(GL_REPLACE), LAMPA_GL(GL_INCR),
    LAMPA_GL(GL_DECR), LAMPA_GL(GL_INVERT), LAMPA_GL(GL_INCR_WRAP), LAMPA_GL(GL_DECR_WRAP), LAMPA_GL(GL_ONE),
    LAMPA_GL(GL_SRC_COLOR), LAMPA_GL(GL_ONE_MINUS_SRC_COLOR), LAMPA_GL(GL_DST_COLOR),
    LAMPA_GL(GL_ONE_MINUS_DST_COLOR), LAMPA_GL(GL_SRC_ALPHA), LAMPA_GL(GL_ONE_MINUS_SRC_ALPHA),
    LAMPA_GL(GL_DST_ALPHA), LAMPA_GL(GL_ONE_MINUS_DST_ALPHA), LAMPA_GL(GL_CONSTANT_COLOR),
    LAMPA_GL(GL_ONE_MINUS_CONSTANT_COLOR), LAMPA_GL(GL_CONSTANT_ALPHA), LAMPA_GL(GL_ONE_MINUS_CONSTANT_ALPHA),
    LAMPA_GL(GL_SRC_ALPHA_SATURATE), LAMPA_GL(GL_FUNC_ADD), LAMPA_GL(GL_FUNC_SUBTRACT),
    LAMPA_GL(GL_FUNC_REVERSE_SUBTRACT), LAMPA_GL(GL_MIN), LAMPA_GL(GL_MAX), LAMPA_GL(GL_CLEAR), LAMPA_GL(GL_AND),
    LAMPA_GL(GL_AND_REVERSE), LAMPA_GL(GL_COPY), LAMPA_GL(GL_AND_INVERTED), LAMPA_GL(GL_NOOP), LAMPA_GL(GL_XOR),
    LAMPA_GL(GL_OR), LAMPA_GL(GL_NOR), LAMPA_GL(GL_EQUIV), LAMPA_GL(GL_OR_REVERSE), LAMPA_GL(GL_COPY_INVERTED),
    LAMPA_GL(GL_OR_INVERTED), LAMPA_GL(GL_NAND), LAMPA_GL(GL_SET), LAMPA_GL(GL_LINEAR), LAMPA_GL(GL_EXP),
    LAMPA_GL(GL_EXP2),
    // texturing
    LAMPA_GL(GL_REPEAT), LAMPA_GL(GL_CLAMP_TO_EDGE), LAMPA_GL(GL_MIRRORED_REPEAT), LAMPA_GL(GL_CLAMP),
    LAMPA_GL(GL_CLAMP_TO_BORDER), LAMPA_GL(GL_NEAREST), LAMPA_GL(GL_NEAREST_MIPMAP_NEAREST),
    LAMPA_GL(GL_LINEAR_MIPMAP_NEAREST), LAMPA_GL(GL_NEAREST_MIPMAP_LINEAR), LAMPA_GL(GL_LINEAR_MIPMAP_LINEAR),
    LAMPA_GL(GL_TEXTURE_1D), LAMPA_GL(GL_TEXTURE_2D), LAMPA_GL(GL_TEXTURE_3D), LAMPA_GL(GL_TEXTURE_CUBE_MAP),
    LAMPA_GL(GL_PROXY_TEXTURE_2D), LAMPA_GL(GL_MODULATE), LAMPA_GL(GL_DECAL), LAMPA_GL(GL_BLEND), LAMPA_GL(GL_ADD),
    LAMPA_GL(GL_COMBINE), LAMPA_GL(GL_RED), LAMPA_GL(GL_GREEN), LAMPA_GL(GL_BLUE), LAMPA_GL(GL_ALPHA),
    LAMPA_GL(GL_RGB), LAMPA_GL(GL_RGBA), LAMPA_GL(GL_BGR), LAMPA_GL(GL_BGRA), LAMPA_GL(GL_LUMINANCE),
    LAMPA_GL(GL_LUMINANCE_ALPHA), LAMPA_GL(GL_INTENSITY), LAMPA_GL(GL_ALPHA8), LAMPA_GL(GL_LUMINANCE8),
    LAMPA_GL(GL_LUMINANCE8_ALPHA8), LAMPA_GL(GL_INTENSITY8), LAMPA_GL(GL_RGB8), LAMPA_GL(GL_RGBA8),
    LAMPA_GL(GL_R3_G3_B2), LAMPA_GL(GL_RGB5), LAMPA_GL(GL_RGBA4), LAMPA_GL(GL_RGB5_A1), LAMPA_GL(GL_ALPHA4),
    LAMPA_GL(GL_LUMINANCE4), LAMPA_GL(GL_LUMINANCE4_ALPHA4), LAMPA_GL(GL_LUMINANCE6_ALPHA2), LAMPA_GL(GL_INTENSITY4),
    LAMPA_GL(GL_RGB4), LAMPA_GL(GL_RGBA2), LAMPA_GL(GL_BYTE),
    LAMPA_GL(GL_UNSIGNED_BYTE), LAMPA_GL(GL_SHORT), LAMPA_GL(GL_UNSIGNED_SHORT), LAMPA_GL(GL_INT),
    LAMPA_GL(GL_UNSIGNED_INT), LAMPA_GL(GL_FLOAT), LAMPA_GL(GL_POINTS), LAMPA_GL(GL_LINES), LAMPA_GL(GL_LINE_LOOP),
    LAMPA_GL(GL_LINE_STRIP), LAMPA_GL(GL_TRIANGLES), LAMPA_GL(GL_TRIANGLE_STRIP), LAMPA_GL(GL_TRIANGLE_FAN),
    LAMPA_GL(GL_QUADS), LAMPA_GL(GL_QUAD_STRIP), LAMPA_GL(GL_POLYGON),
    // names no lampa enum holds (capabilities, arrays, pnames)
    LAMPA_GL(GL_DITHER), LAMPA_GL(GL_MULTISAMPLE), LAMPA_GL(GL_DEPTH_TEST), LAMPA_GL(GL_LIGHTING),
    LAMPA_GL(GL_NORMALIZE), LAMPA_GL(GL_RESCALE_NORMAL), LAMPA_GL(GL_CULL_FACE), LAMPA_GL(GL_COLOR_MATERIAL),
    LAMPA_GL(GL_ALPHA_TEST), LAMPA_GL(GL_LIGHT0), LAMPA_GL(GL_LIGHT1), LAMPA_GL(GL_LIGHT2), LAMPA_GL(GL_LIGHT3),
    LAMPA_GL(GL_LIGHT4), LAMPA_GL(GL_LIGHT5), LAMPA_GL(GL_LIGHT6), LAMPA_GL(GL_LIGHT7), LAMPA_GL(GL_VERTEX_ARRAY),
    LAMPA_GL(GL_NORMAL_ARRAY), LAMPA_GL(GL_COLOR_ARRAY), LAMPA_GL(GL_TEXTURE_COORD_ARRAY), LAMPA_GL(GL_POSITION),
    LAMPA_GL(GL_SPOT_DIRECTION), LAMPA_GL(GL_SPOT_EXPONENT), LAMPA_GL(GL_SPOT_CUTOFF),
    LAMPA_GL(GL_CONSTANT_ATTENUATION), LAMPA_GL(GL_LINEAR_ATTENUATION), LAMPA_GL(GL_QUADRATIC_ATTENUATION),
    LAMPA_GL(GL_LIGHT_MODEL_AMBIENT), LAMPA_GL(GL_LIGHT_MODEL_LOCAL_VIEWER), LAMPA_GL(GL_LIGHT_MODEL_TWO_SIDE),
    LAMPA_GL(GL_LIGHT_MODEL_COLOR_CONTROL), LAMPA_GL(GL_SHININESS), LAMPA_GL(GL_UNPACK_ALIGNMENT),
    LAMPA_GL(GL_PACK_ALIGNMENT), LAMPA_GL(GL_TEXTURE_BASE_LEVEL), LAMPA_GL(GL_TEXTURE_MAX_LEVEL),
    LAMPA_GL(GL_TEXTURE_MAG_FILTER), LAMPA_GL(GL_TEXTURE_MIN_FILTER), LAMPA_GL(GL_TEXTURE_WRAP_S),
    LAMPA_GL(GL_TEXTURE_WRAP_T), LAMPA_GL(GL_TEXTURE_ENV), LAMPA_GL(GL_TEXTURE_ENV_MODE), LAMPA_GL(GL_TEXTURE_LOD_BIAS),
};
#undef LAMPA_GL

template <typename E>
void expectHeaderNames() {
    for (const GlEnumEntry<E>& e : glEnumTable<E>()) {
        if (e.gl == kGlOff) continue;
        const auto it = kHeader.find(std::string("GL_") + e.name);
        ASSERT_NE(it, kHeader.end()) << e.name;
        EXPECT_EQ(it->second, e.gl) << e.name;
        EXPECT_EQ(enumFromGl<E>(e.gl), e.value) << e.name;  // one entry per GL value within a table
        EXPECT_EQ(toGl(e.value), e.gl) << e.name;
    }
}

TEST(GlEnums, EveryNameAndValueIsTheGlHeaders) {
    expectHeaderNames<Face>();
    expectHeaderNames<CullMode>();
    expectHeaderNames<FrontFace>();
    expectHeaderNames<ShadeModel>();
    expectHeaderNames<ColorControl>();
    expectHeaderNames<ColorMaterialMode>();
    expectHeaderNames<MatrixMode>();
    expectHeaderNames<PolygonMode>();
    expectHeaderNames<CompareFunc>();
    expectHeaderNames<StencilOp>();
    expectHeaderNames<BlendFactor>();
    expectHeaderNames<BlendEquation>();
    expectHeaderNames<LogicOp>();
    expectHeaderNames<FogMode>();
    expectHeaderNames<TexWrap>();
    expectHeaderNames<TexFilter>();
    expectHeaderNames<TexMinFilter>();
    expectHeaderNames<TexTarget>();
    expectHeaderNames<TexEnvMode>();
    expectHeaderNames<PixelFormat>();
    expectHeaderNames<InternalFormat>();
    expectHeaderNames<DataType>();
    expectHeaderNames<PrimitiveMode>();
}

TEST(GlEnums, GlNameSpellsEveryValueAsTheHeader) {
    // Values GL gives several names (0, 1) are not checked here; glName's order settles them.
    for (const auto& [name, value] : kHeader) {
        if (value <= 1) continue;
        const char* n = glName(value);
        ASSERT_NE(n, nullptr) << name;
        EXPECT_EQ(std::string("GL_") + n, name);
    }
    EXPECT_STREQ(glName(0), "ZERO");
    EXPECT_STREQ(glName(1), "ONE");
    EXPECT_EQ(glName(0x1900), nullptr);  // GL_COLOR_INDEX: no lampa table names it
    EXPECT_EQ(glName(kGlOff), nullptr);
}

}  // namespace
