// The fixed-function graphics pipeline: one layout, one pipeline per (shader variant, target formats).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "scene/state_key.h"
#include "vk/context.h"
#include "vk/unique.h"

namespace lampa::vk {

// The frame plan's shader variant (scene/state_key.h: one of the 2 x 32 compiled module pairs; specialisation
// constant 4 follows the colour format), the draw's vertex key (5..15) and the formats of the target it draws into.
struct PipelineKey {
    ShaderVariant shader;
    VertexKey vertex;  // the draw's vertex-stage specialisation (constant ids 5..15)
    // The draw's per-fragment state (scene/frame_plan.h PlannedDraw): glTF BLEND's rule A3 or the draw's
    // LAMPA_fixed_function 1.2 state; the renderer binds another pipeline where it changes.
    DepthState depth = sceneDepth(false);
    BlendState blend = sceneBlend(false);
    ColorMask colorMask = kAllChannels;
    CompareFunc alphaFunc = CompareFunc::GreaterEqual;  // glAlphaFunc (specialisation constant 17)
    // The input assembly, and for lines the stipple (GL_LINE_STIPPLE, glLineStipple); the width is dynamic
    // state, so the key's is always 1.
    Topology topology = Topology::Triangles;
    LineState line;
    StencilState stencil;  // GL_STENCIL_TEST and its functions (scene/draw_rules.h: 8-bit ref and masks)
    LogicOpState logicOp;  // GL_COLOR_LOGIC_OP, glLogicOp
    PolygonMode polygonMode = PolygonMode::Fill;  // glPolygonMode
    std::optional<FogMode> fog;  // GL_FOG's mode (specialisation constant 19); unset: no fog
    TexEnvMode texEnv = TexEnvMode::Modulate;  // glTexEnv (constant 20) of a texture with these components (21)
    uint8_t texFormat = 3;
    CombineState combine;  // GL_COMBINE (constants 23, 24; texEnv Combine only)
    uint8_t texClamp = 0;  // GL_CLAMP axes of the texture (constant 25)
    std::array<UnitFunction, kMaxTextureUnits - 1> units{};  // texture units 1.. (constants 30 .. 50)
    bool smoothPoints = false;  // GL_POINT_SMOOTH of a point draw (specialisation constant 22)
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    bool operator==(const PipelineKey&) const = default;
};

// The state every pipeline of the renderer leaves dynamic (set per draw by renderer.cpp).
inline constexpr std::array<VkDynamicState, 7> kDynamicStates = {
    VK_DYNAMIC_STATE_VIEWPORT,   VK_DYNAMIC_STATE_SCISSOR,    VK_DYNAMIC_STATE_CULL_MODE,        VK_DYNAMIC_STATE_FRONT_FACE,
    VK_DYNAMIC_STATE_LINE_WIDTH, VK_DYNAMIC_STATE_DEPTH_BIAS, VK_DYNAMIC_STATE_DEPTH_BIAS_ENABLE};
// The draws' pipelines also leave the depth and stencil tests and the blend colour dynamic (Vulkan 1.3 core),
// and where the device has them (Context::dynamicOutput) blending, the colour write mask and the logic op:
// FixedFunctionPipeline::setDrawState sets them.
inline constexpr std::array<VkDynamicState, 9> kDepthStencilDynamicStates = {
    VK_DYNAMIC_STATE_DEPTH_TEST_ENABLE,    VK_DYNAMIC_STATE_DEPTH_WRITE_ENABLE, VK_DYNAMIC_STATE_DEPTH_COMPARE_OP,
    VK_DYNAMIC_STATE_STENCIL_TEST_ENABLE,  VK_DYNAMIC_STATE_STENCIL_OP,         VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK,
    VK_DYNAMIC_STATE_STENCIL_WRITE_MASK,   VK_DYNAMIC_STATE_STENCIL_REFERENCE,  VK_DYNAMIC_STATE_BLEND_CONSTANTS};
inline constexpr std::array<VkDynamicState, 5> kOutputDynamicStates = {
    VK_DYNAMIC_STATE_COLOR_BLEND_ENABLE_EXT, VK_DYNAMIC_STATE_COLOR_BLEND_EQUATION_EXT,
    VK_DYNAMIC_STATE_COLOR_WRITE_MASK_EXT,   VK_DYNAMIC_STATE_LOGIC_OP_ENABLE_EXT, VK_DYNAMIC_STATE_LOGIC_OP_EXT};

// glColorMask (GL 2.1 section 4.2.2) as a colour write mask.
VkColorComponentFlags colorWriteMask(const ColorMask& m);
// A shader module of embedded SPIR-V.
UniqueShaderModule makeModule(VkDevice dev, const uint32_t* code, size_t bytes);
// One of the renderer's pipelines: `gci`'s stages and fixed state, with `dynamic` (kDynamicStates and more) and
// dynamic rendering into a colour attachment of colorFormat and a depth (and, where it has one, stencil)
// attachment of depthFormat.
VkPipeline createPipeline(VkDevice dev, VkGraphicsPipelineCreateInfo gci, const std::vector<VkDynamicState>& dynamic,
                          VkFormat colorFormat, VkFormat depthFormat, const char* what);

// A glClear under glColorMask or a partial glStencilMask (engine/vk/clear_pipeline.cpp): a quad of the clear
// colour writing the channels `colorMask` (none: the colour buffer untouched) and, where `stencilMask` is not
// 0, those bits of the stencil buffer set to `stencil`.
struct ClearKey {
    ColorMask colorMask{};
    uint32_t stencilMask = 0;
    uint32_t stencil = 0;
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    bool operator==(const ClearKey&) const = default;
};
// The push constants, one range for both stages: the draw's viewport transform at 0 (fixed_function.vert
// Raster), the clear pipeline's colour at kClearColorOffset (shaders/clear.frag), and at kBackFromOffset the
// first vertex the vertex stage gives the back colours (fixed_function.vert backFrom: the copies of a quads or
// polygon draw in GL_LINE / GL_POINT mode; kNoBackFrom otherwise).
inline constexpr uint32_t kClearColorOffset = 16;
inline constexpr uint32_t kBackFromOffset = 32;
inline constexpr uint32_t kPushSize = 36;
inline constexpr int32_t kNoBackFrom = 0x7FFFFFFF;
inline constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// Distinct specialised vertex keys one FixedFunctionPipeline compiles at most; draws with further keys use
// the generic pipeline (VertexKey::generic). Each key is a pipeline (~2 MiB of lavapipe's and LLVM's memory,
// ~10-15 ms to create, measured), and a file's node blocks and materials can name a key per draw.
inline constexpr size_t kMaxVertexKeys = 64;

class FixedFunctionPipeline {
public:
    explicit FixedFunctionPipeline(const Context& ctx);
    VkPipelineLayout layout() const { return layout_; }
    VkDescriptorSetLayout setLayout() const { return setLayout_; }
    VkDescriptorSetLayout textureSetLayout() const { return textureSetLayout_; }  // set 1: the texture
    VkDescriptorSetLayout unitsSetLayout() const { return unitsSetLayout_; }  // set 2: texture units 1 .. 7
    // Created on first use; cull mode, front face, line width, viewport and scissor are dynamic state, and so
    // are the depth and stencil tests, the blend colour and (Context::dynamicOutput) blending, the write mask
    // and the logic op: keys that differ only in those get one pipeline. After binding it, setDrawState.
    VkPipeline get(const PipelineKey& key);
    // Makes the pipelines of `keys` that do not exist yet, side by side on one thread per idle core, so that
    // a frame's first draws find them (Renderer::record asks before its first frame). Only a speed-up: get
    // makes any key it finds missing.
    void prepare(const std::vector<PipelineKey>& keys);
    size_t size() const { return pipelines_.size(); }  // the draws' pipelines made so far
    // Of those, the ones get made because no prepare had (tests: a frame's first record leaves none to get but
    // a two-mode draw's other mode, so Renderer::drawKeys forms the keys its loop binds).
    size_t madeByGet() const { return madeByGet_; }
    // The key's dynamic per-fragment state (above) into `cmd`: after binding get(key)'s pipeline, whenever the
    // key changed, and again after a pipeline that holds that state itself (the masked clear's).
    void setDrawState(VkCommandBuffer cmd, const PipelineKey& key) const;
    // The vertex key a draw's pipeline uses: its own while fewer than kMaxVertexKeys distinct keys have been
    // asked for (first come, first kept), else the generic one.
    VertexKey vertexKeyFor(const VertexKey& planned);
    // The masked clear's pipeline (clear_pipeline.cpp), created on first use. It shares layout() and
    // kDynamicStates with the draws' pipelines and holds its own depth, stencil and blend state: after it, the
    // draw's pipeline is bound again and setDrawState.
    VkPipeline clear(const ClearKey& key);

private:
    // The key a pipeline is made and found by: the dynamic state left at its defaults.
    PipelineKey pipelinePart(PipelineKey key) const;
    // The pipeline made for a key (pipelinePart's), or VK_NULL_HANDLE.
    VkPipeline find(const PipelineKey& key) const;
    // A new pipeline for a key (pipelinePart's); reads only the context and the layouts (prepare calls it on
    // several threads at once).
    UniquePipeline build(const PipelineKey& key) const;

    const Context& ctx_;
    std::vector<VkDynamicState> dynamic_;  // the draws' pipelines' dynamic state
    UniqueDescriptorSetLayout setLayout_;
    UniqueDescriptorSetLayout textureSetLayout_;
    UniqueDescriptorSetLayout unitsSetLayout_;
    UniquePipelineLayout layout_;
    struct Entry {
        PipelineKey key;
        UniquePipeline pipeline;
    };
    std::vector<Entry> pipelines_;
    size_t madeByGet_ = 0;
    struct ClearEntry {
        ClearKey key;
        UniquePipeline pipeline;
    };
    std::vector<ClearEntry> clears_;
    std::vector<VertexKey> specialised_;  // the keys given their own pipelines, at most kMaxVertexKeys
};

}  // namespace lampa::vk
