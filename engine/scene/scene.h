// A loaded scene as plain values: what both renderers (Vulkan and the GL reference) draw.
// Geometry is already triangle lists (strips and fans converted with GL's vertex order, so the provoking
// vertex -- GL's last -- is the last index of every triangle), line lists, single line strips or point lists,
// in the primitive's own space.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/file_access.h"

#include <glm/glm.hpp>

#include "gl/gl_state.h"
#include "gl/mesa_matrix_ops.h"
#include "gl/texture.h"

namespace lampa {

// One vertex as the GPU reads it (tightly packed, 48 bytes).
struct Vertex {
    glm::vec3 position{0};
    glm::vec3 normal{0, 0, 1};
    glm::vec4 color{1, 1, 1, 1};  // COLOR_0 (glColor), else (1,1,1,1)
    glm::vec2 uv{0};  // the TEXCOORD_n set the material's base colour texture reads (TEXCOORD_0 by default)
    float fogCoord = 0;  // _LAMPA_FOG_COORD (glFogCoord), read by fog under GL_FOG_COORD_SRC GL_FOG_COORD; else 0
};
static_assert(sizeof(Vertex) == 52);

// What a primitive's indices list (GL 2.1 section 2.6.1, as both renderers draw it). A glTF LINE_LOOP is a
// LineStrip whose last index is its first (GL's closing segment, with GL's provoking vertex and the stipple
// counter carried on); GL_LINES and GL_LINE_STRIP reset the stipple counter where GL does (each segment, each
// strip), so a strip is never split into a list.
enum class Topology : uint8_t { Triangles, Lines, LineStrip, Points };

struct Primitive {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  // always indexed (non-indexed glTF gets 0..n-1), in `topology`'s order
    Topology topology = Topology::Triangles;
    int material = -1;              // index into Scene::materials; -1: the default material
    bool hasColors = false;         // COLOR_0 present
    bool hasFogCoords = false;      // _LAMPA_FOG_COORD present
    // The TEXCOORD_n sets texture units past unit 0 read (GlState::textureUnits), by n, one per vertex; empty
    // where the primitive has no such set or no unit reads it (the unit then reads (0, 0), GL's initial current
    // coordinate).
    std::vector<std::vector<glm::vec2>> texCoordSets;
};

struct Mesh {
    std::string name;
    std::vector<int> primitives;  // indices into Scene::primitives
};

// glTF's alphaMode (docs/LAMPA_fixed_function.md, rules A1-A3): OPAQUE ignores alpha for coverage; MASK is
// GL's alpha test glAlphaFunc(GL_GEQUAL, alphaCutoff); BLEND is glBlendFunc(GL_SRC_ALPHA,
// GL_ONE_MINUS_SRC_ALPHA) with glDepthMask(GL_FALSE), drawn after the other draws, back to front.
enum class AlphaMode { Opaque, Mask, Blend };

// A material as GL sees it, plus the glTF facts that decide culling / two-sidedness when the scene
// extension does not say (docs/LAMPA_fixed_function.md).
struct Material {
    std::string name;
    GlMaterial gl;
    bool doubleSided = false;
    int texture = -1;  // index into Scene::textures (baseColorTexture, GL_MODULATE); -1: none
    // KHR_texture_transform on the base colour texture: the GL_TEXTURE matrix (column-major 4x4, glTF's
    // T * R * S in its upper-left 2x2 and column 3; rule T2). Absent: identity (no texture matrix).
    std::optional<glm::mat4> textureMatrix;
    // KHR_materials_unlit: GL_LIGHTING off for this material's draws (rule U1; scene/draw_rules.cpp).
    bool unlit = false;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;  // glTF's default; used by MASK only
    // LAMPA_fixed_function 1.1: glShadeModel for the primitives using this material; absent: the scene's.
    std::optional<ShadeModel> shadeModel;
};

// One thing to draw: a primitive under a world matrix.
struct DrawItem {
    int primitive = 0;
    glm::mat4 world{1.0f};
    bool mirrored = false;  // det(world) < 0: glTF flips the winding, so the front face is reversed
    std::string nodeName;
    int state = -1;  // Scene::nodeStates index: the node's LAMPA_fixed_function 1.1 state block; -1: none
    // LAMPA_fixed_function 1.2 node "clear": a glClear right before this draw (the node's first draw only).
    std::optional<ClearState> clear;
    // LAMPA_fixed_function 1.2 node "copies": framebuffer pixels copied into textures right before this draw,
    // before its clear (the node's first draw only), in order.
    std::vector<TextureCopy> copies;
    // LAMPA_fixed_function 1.2 node "primitiveMode": the GL primitive the node's triangles are Mesa's split of
    // (QUADS: pairs (a, b, d), (b, c, d) of quads (a, b, c, d); POLYGON: (v[i+1], v[i+2], v0) of one polygon),
    // whose inner edges glPolygonMode GL_LINE / GL_POINT does not draw; TRIANGLES: every edge is the polygon's.
    PrimitiveMode primitiveMode = PrimitiveMode::Triangles;
    // Under QUADS or POLYGON: the GL primitive's vertex order (scene/polygon_split.h unsplitIndices), which
    // the reference renderer draws with that mode.
    std::vector<uint32_t> glIndices;
};

// LAMPA_fixed_function 1.1 node state block (nodes[i].extensions.LAMPA_fixed_function): GL state for the
// node's own mesh draws that replaces the scene's. Absent fields: the scene's value (Scene::gl, as the
// state file and the viewer leave it). Applied by drawGlState (scene/draw_rules.h), the only place.
struct NodeState {
    std::optional<std::vector<int>> lights;  // Scene::lightPool indices, in GL light order (GL_LIGHT0 first)
    std::optional<bool> lighting;
    std::optional<glm::vec4> lightModelAmbient;
    std::optional<bool> localViewer;
    std::optional<bool> twoSide;
    std::optional<ColorControl> colorControl;
    std::optional<bool> normalize;
    std::optional<bool> rescaleNormal;
    std::optional<FrontFace> frontFace;
    std::optional<CullMode> cullFace;
    std::optional<glm::mat4> projection;  // replaces the camera's (column-major, GL clip convention)
    std::optional<DepthState> depth;      // LAMPA_fixed_function 1.2
    std::optional<BlendState> blend;
    std::optional<ColorMask> colorMask;
    std::optional<AlphaTestState> alphaTest;
    std::optional<LineState> line;    // glLineWidth, glLineStipple (line primitives only)
    std::optional<PointState> point;  // glPointSize (point primitives only)
    std::optional<ScissorState> scissor;  // GL_SCISSOR_TEST, glScissor
    std::optional<glm::ivec4> viewport;   // glViewport(x, y, width, height)
    std::optional<PolygonOffsetState> polygonOffset;  // GL_POLYGON_OFFSET_FILL, glPolygonOffset
    std::optional<StencilState> stencil;  // GL_STENCIL_TEST, glStencilFunc, glStencilOp, glStencilMask
    std::optional<DepthRange> depthRange;  // glDepthRange
    std::optional<LogicOpState> logicOp;   // GL_COLOR_LOGIC_OP, glLogicOp
    std::optional<PolygonMode> polygonMode;      // glPolygonMode(GL_FRONT, mode): FILL, LINE or POINT
    std::optional<PolygonMode> backPolygonMode;  // glPolygonMode(GL_BACK, mode)
    std::optional<FogState> fog;             // GL_FOG, glFog
    std::optional<TexGenState> texGen;       // GL_TEXTURE_GEN_S .. _Q, glTexGen (unit 0)
    std::optional<TexEnvState> texEnv;       // glTexEnv (unit 0)
    std::optional<ClipPlanes> clipPlanes;    // GL_CLIP_PLANEi, glClipPlane
    std::optional<glm::mat4> textureMatrix;  // the GL_TEXTURE matrix (unit 0, columns)
    std::optional<std::vector<TextureUnit>> textureUnits;  // units 1.. (replaces the scene's whole list)
    std::optional<ClearState> clear;  // a glClear before the node's first draw (the loader moves it to that DrawItem)
    std::vector<TextureCopy> copies;  // glCopyTexSubImage2D calls before it (the loader moves them likewise)
    std::optional<PrimitiveMode> primitiveMode;  // 1.2: QUADS or POLYGON (the loader copies it to the node's draws)
    // 1.2 "modelview": the calls that built the draws' modelview from glLoadIdentity; replaces view x world.
    std::optional<mesa::ModelviewCalls> modelview;
};

struct Camera {
    enum class Type { Perspective, Orthographic };
    std::string name;
    Type type = Type::Perspective;
    float yfov = 0.8f;               // radians
    std::optional<float> aspect;     // absent: the target's aspect
    float znear = 0.1f;
    std::optional<float> zfar;       // absent: infinite projection
    float xmag = 1, ymag = 1;        // orthographic half extents
    glm::mat4 world{1.0f};           // camera-to-world (the node's world matrix, no scale expected)
    // LAMPA_fixed_function 1.1: the exact GL projection matrix (column-major, GL clip convention); when
    // present it replaces the glTF projection (an imported program's glFrustum/glOrtho/glLoadMatrix).
    std::optional<glm::mat4> projection;
};

struct Scene {
    std::string name;
    std::string sourcePath;
    int sceneIndex = -1;       // index of the drawn scene in the file's "scenes"; -1: the file has none
    size_t fileSceneCount = 0; // how many scenes the file has (compare --scene all draws each)
    std::vector<Primitive> primitives;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;  // RGBA8, every mip level already built (gl/texture.h)
    bool texturing = true;          // GL_TEXTURE_2D for textured materials (off: every draw untextured)
    std::vector<DrawItem> draws;
    std::vector<Camera> cameras;
    std::vector<std::string> lightNames;  // node/light name of each GL light in use (for messages and UIs)
    // GL state of the scene. Light positions and spot directions are in world space. gl.cullFace and
    // gl.lightModel.twoSide unset: glTF decides per material (doubleSided).
    GlState gl;
    // Every light the drawn scene instantiates, in node order, world space, enabled (LAMPA_fixed_function
    // 1.1: node blocks pick from these; gl.lights holds the scene's own set).
    std::vector<GlLight> lightPool;
    std::vector<NodeState> nodeStates;  // DrawItem::state indexes this
    // LAMPA_fixed_function 1.1 scene fields: the program's framebuffer size (glViewport at (0,0)) and its
    // glClearColor. Commands use them when --size / --background are not given.
    std::optional<glm::ivec2> viewport;
    std::optional<glm::vec4> clearColor;
    glm::vec3 boundsMin{0}, boundsMax{0};  // world-space bounds of all draws (auto-fit camera)
    std::vector<std::string> warnings;
    // Set when the file says it is approximate (asset.extras.lampa.approximate: lampa import-trace
    // --skip-unsupported skipped calls): what the PNG provenance of its renders says ("Approximate" chunk).
    std::string approximate;
    // Every file the loader read (the scene file, its buffers and images): no output may replace one of
    // them (io/output_files.h).
    std::vector<FileId> inputFiles;

    // Why the scene is approximate, without the provenance's "yes: " ("lampa import-trace --skip-unsupported
    // skipped 8 calls"); "" for a whole scene. What compare's results and the commands' notes say.
    std::string approximateReason() const {
        return approximate.rfind("yes: ", 0) == 0 ? approximate.substr(5) : approximate;
    }
};

// The default material (glTF's default material, mapped: docs/LAMPA_fixed_function.md).
Material defaultMaterial();

}  // namespace lampa
