#include "vk/pipeline.h"

#include <algorithm>
#include <exception>
#include <initializer_list>
#include <iterator>
#include <thread>
#include <vector>

#include "io/idle_cores.h"
#include "scene/scene.h"
#include "shader_variants.h"
#include "vk/buffer.h"
#include "vk/check.h"

namespace lampa::vk {
namespace {

// GL_COMBINE's state as fixed_function.frag's specialisation constants 23 and 24 (read back there, combine()):
// 23: bits 0-2 the RGB function, 3-5 the alpha function (CombineFunc's order), 6-7 and 8-9 log2 of GL_RGB_SCALE and
// GL_ALPHA_SCALE; 24: two bits each, from bit 0: the three RGB sources, the three RGB operands, the three alpha
// sources, the three alpha operands (CombineSource's and CombineOperand's order).
uint32_t scaleShift(float scale) { return scale == 4 ? 2u : scale == 2 ? 1u : 0u; }
uint32_t combineFunctions(const CombineState& c) {
    return uint32_t(c.rgb) | uint32_t(c.alpha) << 3 | scaleShift(c.rgbScale) << 6 | scaleShift(c.alphaScale) << 8;
}
uint32_t combineArguments(const CombineState& c) {
    uint32_t v = 0;
    for (size_t i = 0; i < 3; ++i) {
        v |= uint32_t(c.rgbSource[i]) << (2 * i) | uint32_t(c.rgbOperand[i]) << (6 + 2 * i);
        v |= uint32_t(c.alphaSource[i]) << (12 + 2 * i) | uint32_t(c.alphaOperand[i]) << (18 + 2 * i);
    }
    return v;
}

// A texture unit past 0 as fixed_function.frag's specialisation constants 30 + 3 (u - 1) .. 32 + 3 (u - 1) (read
// back there, applyUnit): the first bit 0 on, bits 1-3 glTexEnv's mode (TexEnvMode's order), 4-5 the texture's
// components, 6-7 its GL_CLAMP axes, 8-17 GL_COMBINE's functions and scales (combineFunctions); the second and third
// the RGB and the alpha arguments, 4 bits each from bit 0: the three sources (CombineSource's order), then the three
// operands.
std::array<uint32_t, 3> unitConstants(const UnitFunction& u) {
    if (!u.on) return {0u, 0u, 0u};
    uint32_t rgb = 0, alpha = 0;
    for (size_t i = 0; i < 3; ++i) {
        rgb |= uint32_t(u.combine.rgbSource[i]) << (4 * i) | uint32_t(u.combine.rgbOperand[i]) << (12 + 4 * i);
        alpha |= uint32_t(u.combine.alphaSource[i]) << (4 * i) | uint32_t(u.combine.alphaOperand[i]) << (12 + 4 * i);
    }
    return {1u | uint32_t(u.env) << 1 | uint32_t(u.format) << 4 | uint32_t(u.clamp) << 6 | combineFunctions(u.combine) << 8,
            rgb, alpha};
}

// GL's per-fragment enums as Vulkan's (the Vulkan spec's tables match GL 2.1 tables 4.1-4.2 one for one).
VkCompareOp toVk(CompareFunc f) {
    switch (f) {
        case CompareFunc::Never: return VK_COMPARE_OP_NEVER;
        case CompareFunc::Less: return VK_COMPARE_OP_LESS;
        case CompareFunc::Equal: return VK_COMPARE_OP_EQUAL;
        case CompareFunc::LessEqual: return VK_COMPARE_OP_LESS_OR_EQUAL;
        case CompareFunc::Greater: return VK_COMPARE_OP_GREATER;
        case CompareFunc::NotEqual: return VK_COMPARE_OP_NOT_EQUAL;
        case CompareFunc::GreaterEqual: return VK_COMPARE_OP_GREATER_OR_EQUAL;
        default: return VK_COMPARE_OP_ALWAYS;
    }
}

VkStencilOp toVk(StencilOp o) {
    switch (o) {
        case StencilOp::Keep: return VK_STENCIL_OP_KEEP;
        case StencilOp::Zero: return VK_STENCIL_OP_ZERO;
        case StencilOp::Replace: return VK_STENCIL_OP_REPLACE;
        case StencilOp::Incr: return VK_STENCIL_OP_INCREMENT_AND_CLAMP;
        case StencilOp::Decr: return VK_STENCIL_OP_DECREMENT_AND_CLAMP;
        case StencilOp::Invert: return VK_STENCIL_OP_INVERT;
        case StencilOp::IncrWrap: return VK_STENCIL_OP_INCREMENT_AND_WRAP;
        case StencilOp::DecrWrap: return VK_STENCIL_OP_DECREMENT_AND_WRAP;
    }
    return VK_STENCIL_OP_KEEP;
}

VkLogicOp toVk(LogicOp o) {
    switch (o) {
        case LogicOp::Clear: return VK_LOGIC_OP_CLEAR;
        case LogicOp::And: return VK_LOGIC_OP_AND;
        case LogicOp::AndReverse: return VK_LOGIC_OP_AND_REVERSE;
        case LogicOp::Copy: return VK_LOGIC_OP_COPY;
        case LogicOp::AndInverted: return VK_LOGIC_OP_AND_INVERTED;
        case LogicOp::Noop: return VK_LOGIC_OP_NO_OP;
        case LogicOp::Xor: return VK_LOGIC_OP_XOR;
        case LogicOp::Or: return VK_LOGIC_OP_OR;
        case LogicOp::Nor: return VK_LOGIC_OP_NOR;
        case LogicOp::Equiv: return VK_LOGIC_OP_EQUIVALENT;
        case LogicOp::Invert: return VK_LOGIC_OP_INVERT;
        case LogicOp::OrReverse: return VK_LOGIC_OP_OR_REVERSE;
        case LogicOp::CopyInverted: return VK_LOGIC_OP_COPY_INVERTED;
        case LogicOp::OrInverted: return VK_LOGIC_OP_OR_INVERTED;
        case LogicOp::Nand: return VK_LOGIC_OP_NAND;
        case LogicOp::Set: return VK_LOGIC_OP_SET;
    }
    return VK_LOGIC_OP_COPY;
}

VkBlendFactor toVk(BlendFactor f) {
    switch (f) {
        case BlendFactor::Zero: return VK_BLEND_FACTOR_ZERO;
        case BlendFactor::One: return VK_BLEND_FACTOR_ONE;
        case BlendFactor::SrcColor: return VK_BLEND_FACTOR_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor: return VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
        case BlendFactor::DstColor: return VK_BLEND_FACTOR_DST_COLOR;
        case BlendFactor::OneMinusDstColor: return VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR;
        case BlendFactor::SrcAlpha: return VK_BLEND_FACTOR_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha: return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        case BlendFactor::DstAlpha: return VK_BLEND_FACTOR_DST_ALPHA;
        case BlendFactor::OneMinusDstAlpha: return VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA;
        case BlendFactor::ConstantColor: return VK_BLEND_FACTOR_CONSTANT_COLOR;
        case BlendFactor::OneMinusConstantColor: return VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR;
        case BlendFactor::ConstantAlpha: return VK_BLEND_FACTOR_CONSTANT_ALPHA;
        case BlendFactor::OneMinusConstantAlpha: return VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_ALPHA;
        default: return VK_BLEND_FACTOR_SRC_ALPHA_SATURATE;
    }
}

VkBlendOp toVk(BlendEquation e) {
    switch (e) {
        case BlendEquation::Add: return VK_BLEND_OP_ADD;
        case BlendEquation::Subtract: return VK_BLEND_OP_SUBTRACT;
        case BlendEquation::ReverseSubtract: return VK_BLEND_OP_REVERSE_SUBTRACT;
        case BlendEquation::Min: return VK_BLEND_OP_MIN;
        default: return VK_BLEND_OP_MAX;
    }
}

VkPrimitiveTopology toVk(Topology t) {
    switch (t) {
        case Topology::Lines: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
        case Topology::LineStrip: return VK_PRIMITIVE_TOPOLOGY_LINE_STRIP;
        case Topology::Points: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
        default: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    }
}

// A set layout with one descriptor per type, at bindings 0, 1, ...
UniqueDescriptorSetLayout layoutOf(VkDevice dev, std::initializer_list<VkDescriptorType> types, VkShaderStageFlags stages,
                                   const char* what) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (const VkDescriptorType t : types)
        bindings.push_back({.binding = uint32_t(bindings.size()), .descriptorType = t, .descriptorCount = 1, .stageFlags = stages});
    const VkDescriptorSetLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                               .bindingCount = uint32_t(bindings.size()),
                                               .pBindings = bindings.data()};
    return createUnique<UniqueDescriptorSetLayout>(dev, vkCreateDescriptorSetLayout, info, what);
}

}  // namespace

UniqueShaderModule makeModule(VkDevice dev, const uint32_t* code, size_t bytes) {
    VkShaderModuleCreateInfo ci{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO, .codeSize = bytes, .pCode = code};
    return createUnique<UniqueShaderModule>(dev, vkCreateShaderModule, ci, "vkCreateShaderModule");
}

VkPipeline createPipeline(VkDevice dev, VkGraphicsPipelineCreateInfo gci, const std::vector<VkDynamicState>& dynamic,
                          VkFormat colorFormat, VkFormat depthFormat, const char* what) {
    const VkPipelineDynamicStateCreateInfo dy{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                              .dynamicStateCount = uint32_t(dynamic.size()),
                                              .pDynamicStates = dynamic.data()};
    const VkPipelineRenderingCreateInfo rendering{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
        .colorAttachmentCount = 1,
        .pColorAttachmentFormats = &colorFormat,
        .depthAttachmentFormat = depthFormat,
        .stencilAttachmentFormat = hasStencil(depthFormat) ? depthFormat : VK_FORMAT_UNDEFINED};
    gci.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
    gci.pNext = &rendering;
    gci.pDynamicState = &dy;
    VkPipeline p = VK_NULL_HANDLE;
    check(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &gci, nullptr, &p), what);
    return p;
}

// glColorMask (GL 2.1 section 4.2.2).
VkColorComponentFlags colorWriteMask(const ColorMask& m) {
    return (m[0] ? VK_COLOR_COMPONENT_R_BIT : 0u) | (m[1] ? VK_COLOR_COMPONENT_G_BIT : 0u) |
           (m[2] ? VK_COLOR_COMPONENT_B_BIT : 0u) | (m[3] ? VK_COLOR_COMPONENT_A_BIT : 0u);
}

FixedFunctionPipeline::FixedFunctionPipeline(const Context& ctx) : ctx_(ctx) {
    VkDevice dev = ctx.device();
    dynamic_.assign(kDynamicStates.begin(), kDynamicStates.end());
    dynamic_.insert(dynamic_.end(), kDepthStencilDynamicStates.begin(), kDepthStencilDynamicStates.end());
    if (ctx.dynamicOutput()) dynamic_.insert(dynamic_.end(), kOutputDynamicStates.begin(), kOutputDynamicStates.end());
    // Set 0: the per-draw constants, binding 0 a uniform block read only for values, never for branches (the
    // fragment stage reads the fog's from it); binding 1 the same memory as a storage buffer, for the generic
    // pipeline's key (shaders/fixed_function.vert).
    setLayout_ = layoutOf(dev, {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC},
                           VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, "vkCreateDescriptorSetLayout");
    // Set 1: the texture.
    textureSetLayout_ = layoutOf(dev, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, VK_SHADER_STAGE_FRAGMENT_BIT,
                                  "vkCreateDescriptorSetLayout (texture)");
    // Set 2: the textures of units 1 .. 7 (GL 1.3 multitexture; bound by multitextured frames only).
    const VkDescriptorSetLayoutBinding units{.binding = 0,
                                             .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                             .descriptorCount = kMaxTextureUnits - 1,
                                             .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT};
    const VkDescriptorSetLayoutCreateInfo uci{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                              .bindingCount = 1,
                                              .pBindings = &units};
    unitsSetLayout_ = createUnique<UniqueDescriptorSetLayout>(dev, vkCreateDescriptorSetLayout, uci,
                                                             "vkCreateDescriptorSetLayout (texture units)");
    const VkDescriptorSetLayout sets[3] = {setLayout_, textureSetLayout_, unitsSetLayout_};
    // Push constants, one range for both stages (pipeline.h kPushStages): the draw's viewport transform and
    // back-colour vertices (fixed_function.vert Raster) and the masked clear's colour (clear.frag).
    const VkPushConstantRange range{.stageFlags = kPushStages, .offset = 0, .size = kPushSize};
    VkPipelineLayoutCreateInfo lci{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                   .setLayoutCount = 3,
                                   .pSetLayouts = sets,
                                   .pushConstantRangeCount = 1,
                                   .pPushConstantRanges = &range};
    layout_ = createUnique<UniquePipelineLayout>(dev, vkCreatePipelineLayout, lci, "vkCreatePipelineLayout");
}

VertexKey FixedFunctionPipeline::vertexKeyFor(const VertexKey& planned) {
    for (const VertexKey& k : specialised_)
        if (k == planned) return planned;
    if (specialised_.size() >= kMaxVertexKeys) return VertexKey{.generic = true};
    specialised_.push_back(planned);
    return planned;
}

PipelineKey FixedFunctionPipeline::pipelinePart(PipelineKey key) const {
    const PipelineKey defaults;
    key.depth = defaults.depth;
    key.stencil = defaults.stencil;
    key.blend.color = defaults.blend.color;
    if (ctx_.dynamicOutput()) {
        key.blend = defaults.blend;
        key.colorMask = defaults.colorMask;
        key.logicOp = defaults.logicOp;
    }
    return key;
}

void FixedFunctionPipeline::setDrawState(VkCommandBuffer cmd, const PipelineKey& key) const {
    // GL 2.1 section 4.1.6: glEnable(GL_DEPTH_TEST), glDepthFunc, glDepthMask (with the test off GL writes no
    // depth either, as Vulkan).
    vkCmdSetDepthTestEnable(cmd, key.depth.test ? VK_TRUE : VK_FALSE);
    vkCmdSetDepthWriteEnable(cmd, key.depth.mask ? VK_TRUE : VK_FALSE);
    vkCmdSetDepthCompareOp(cmd, toVk(key.depth.func));
    // GL 2.1 section 4.1.5: the stencil test, one set of state for both faces (GL 1.x); lavapipe tests and
    // updates with llvmpipe's depth-stencil code, the one GL's stencil test reaches.
    const StencilState& st = key.stencil;
    vkCmdSetStencilTestEnable(cmd, st.test && hasStencil(key.depthFormat) ? VK_TRUE : VK_FALSE);
    vkCmdSetStencilOp(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, toVk(st.fail), toVk(st.depthPass), toVk(st.depthFail),
                      toVk(st.func));
    vkCmdSetStencilCompareMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, st.valueMask);
    vkCmdSetStencilWriteMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, st.writeMask);
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, uint32_t(st.ref));
    // GL 2.1 section 4.1.8: glBlendColor.
    const BlendState& b = key.blend;
    const float constants[4] = {b.color.r, b.color.g, b.color.b, b.color.a};
    vkCmdSetBlendConstants(cmd, constants);
    const Context::DynamicOutput* out = ctx_.dynamicOutput();
    if (!out) return;  // the pipeline holds blending, the write mask and the logic op (get)
    // GL 2.1 section 4.1.8: glBlendFuncSeparate, glBlendEquationSeparate; section 4.2.2 glColorMask; section
    // 4.1.10 GL_COLOR_LOGIC_OP in place of blending (Vulkan too ignores blending under a logic op).
    const VkBool32 enable = b.enabled ? VK_TRUE : VK_FALSE;
    out->setBlendEnable(cmd, 0, 1, &enable);
    const VkColorBlendEquationEXT equation{.srcColorBlendFactor = toVk(b.srcRGB),
                                           .dstColorBlendFactor = toVk(b.dstRGB),
                                           .colorBlendOp = toVk(b.equationRGB),
                                           .srcAlphaBlendFactor = toVk(b.srcAlpha),
                                           .dstAlphaBlendFactor = toVk(b.dstAlpha),
                                           .alphaBlendOp = toVk(b.equationAlpha)};
    out->setBlendEquation(cmd, 0, 1, &equation);
    const VkColorComponentFlags mask = colorWriteMask(key.colorMask);
    out->setWriteMask(cmd, 0, 1, &mask);
    out->setLogicOpEnable(cmd, key.logicOp.enabled ? VK_TRUE : VK_FALSE);
    out->setLogicOp(cmd, toVk(key.logicOp.op));
}

VkPipeline FixedFunctionPipeline::find(const PipelineKey& key) const {
    for (const Entry& e : pipelines_)
        if (e.key == key) return e.pipeline;
    return VK_NULL_HANDLE;
}

VkPipeline FixedFunctionPipeline::get(const PipelineKey& drawKey) {
    const PipelineKey key = pipelinePart(drawKey);
    if (const VkPipeline p = find(key)) return p;
    pipelines_.push_back({key, build(key)});
    ++madeByGet_;
    return pipelines_.back().pipeline;
}

void FixedFunctionPipeline::prepare(const std::vector<PipelineKey>& drawKeys) {
    std::vector<PipelineKey> missing;
    for (const PipelineKey& k : drawKeys) {
        const PipelineKey key = pipelinePart(k);
        if (!find(key) && std::find(missing.begin(), missing.end(), key) == missing.end()) missing.push_back(key);
    }
    if (missing.size() < 2) return;  // one is made by get where the draw needs it
    // lavapipe compiles each pipeline's shaders within vkCreateGraphicsPipelines, and two calls on two threads
    // run side by side (Vulkan's pipeline creation is free-threaded): one thread per idle core, at most 4,
    // each taking every n-th key. On a machine already busy (ctest -j2 on 2 cores) the keys are made here one
    // after another: threads beyond the idle cores could only take time from the processes running there.
    const size_t threads = std::min<size_t>(missing.size(), std::min(4u, idleCores()));
    std::vector<UniquePipeline> made(missing.size());
    std::vector<std::exception_ptr> failed(threads);
    auto work = [&](size_t first) {
        try {
            for (size_t i = first; i < missing.size(); i += threads) made[i] = build(missing[i]);
        } catch (...) {
            failed[first] = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (size_t t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : failed)
        if (e) std::rethrow_exception(e);
    for (size_t i = 0; i < missing.size(); ++i) pipelines_.push_back({missing[i], std::move(made[i])});
}

UniquePipeline FixedFunctionPipeline::build(const PipelineKey& key) const {
    VkDevice dev = ctx_.device();
    // The modules of the frame's variant, both stages compiled per variant (shaders/CMakeLists.txt), so that
    // they pass on and declare only the varyings the variant reads (shaders/fixed_function.frag).
    const unsigned bits = (key.shader.twoSided ? 1u : 0u) | (key.shader.textured ? 2u : 0u) |
                          (key.shader.separateSpecular ? 4u : 0u) | (key.shader.alphaTest ? 8u : 0u) |
                          (key.shader.fog ? 16u : 0u) | (key.shader.clip ? 32u : 0u);
    // The units' variant exists textured only (shaders/CMakeLists.txt: kUnitVariants, by the other bits).
    const ShaderModules& sm = key.shader.units ? kUnitVariants[key.shader.flat ? 1 : 0][bits >> 2 << 1 | (bits & 1u)]
                                               : kShaderVariants[key.shader.flat ? 1 : 0][bits];
    UniqueShaderModule vert = makeModule(dev, sm.vertex.code, sm.vertex.bytes);
    UniqueShaderModule frag = makeModule(dev, sm.fragment.code, sm.fragment.bytes);
    // Specialisation constants, 4 bytes each, ids 4..17: id 4 (VkBool32), fragment stage: the alpha test
    // compares in 8 bits, as llvmpipe does for an RGBA8 colour buffer (fixed_function.frag); ids 5..15 (int),
    // vertex stage: the draw's vertex key; id 16 (VkBool32): the generic pipeline (VertexKey::generic); id 17
    // (uint), fragment stage: glAlphaFunc's function, GL's value minus GL_NEVER; id 18 (VkBool32), vertex
    // stage: a point draw (GL's aliased point rules, fixed_function.vert glPoint); id 19 (uint), fragment stage:
    // GL_FOG's function, 0 none, 1 LINEAR, 2 EXP, 3 EXP2 (fixed_function.frag); id 20 (uint), fragment stage:
    // glTexEnv's mode, TexEnvMode's order (0 MODULATE, 1 DECAL, 2 BLEND, 3 REPLACE, 4 ADD); id 21 (uint): the
    // texture's components, bit 0 colour, bit 1 alpha; id 22 (VkBool32), both stages: GL_POINT_SMOOTH's points
    // (fixed_function.vert glSmoothPoint, fixed_function.frag smoothPoint); ids 23, 24 (uint), fragment stage:
    // GL_COMBINE's functions and arguments (combineFunctions, combineArguments above); id 25 (uint): the texture's
    // GL_CLAMP axes (fixed_function.frag TEX_CLAMP); ids 26 .. 29 unused; ids 30 .. 50 (uint), fragment stage: three
    // per texture unit 1 .. 7 (unitConstants above); ids 51 .. 57 (int), vertex stage: the vertex key's units.
    const VkBool32 unorm8 = key.colorFormat == VK_FORMAT_R8G8B8A8_UNORM || key.colorFormat == VK_FORMAT_B8G8R8A8_UNORM;
    constexpr uint32_t kFirstId = 4, kSpecCount = 54;
    uint32_t spec[kSpecCount] = {unorm8, uint32_t(key.vertex.flags), uint32_t(key.vertex.colorMaterial),
                                 uint32_t(key.vertex.lightCount)};
    for (int i = 0; i < kMaxLights; ++i) spec[4 + i] = uint32_t(key.vertex.light[size_t(i)]);
    spec[4 + kMaxLights] = key.vertex.generic ? VK_TRUE : VK_FALSE;
    spec[5 + kMaxLights] = uint32_t(key.alphaFunc);  // CompareFunc is in GL's order, Never .. Always
    const bool polygonPoints = key.polygonMode == PolygonMode::Point && ctx_.fillModeNonSolid();
    spec[6 + kMaxLights] = key.topology == Topology::Points || polygonPoints ? VK_TRUE : VK_FALSE;
    spec[7 + kMaxLights] = key.fog ? 1u + uint32_t(*key.fog) : 0u;  // FogMode: Linear, Exp, Exp2
    spec[8 + kMaxLights] = uint32_t(key.texEnv);
    spec[9 + kMaxLights] = key.texFormat;
    spec[10 + kMaxLights] = key.smoothPoints && key.topology == Topology::Points ? VK_TRUE : VK_FALSE;
    spec[11 + kMaxLights] = combineFunctions(key.combine);
    spec[12 + kMaxLights] = combineArguments(key.combine);
    spec[13 + kMaxLights] = key.texClamp;
    for (size_t u = 0; u < key.units.size(); ++u) {
        const std::array<uint32_t, 3> c = unitConstants(key.units[u]);
        for (size_t j = 0; j < 3; ++j) spec[26 + 3 * u + j] = c[j];
        spec[47 + u] = uint32_t(key.vertex.units[u]);
    }
    static_assert(47 + kMaxTextureUnits - 1 == kSpecCount);
    VkSpecializationMapEntry entries[kSpecCount];
    for (uint32_t i = 0; i < kSpecCount; ++i) entries[i] = {kFirstId + i, i * uint32_t(sizeof(uint32_t)), sizeof(uint32_t)};
    const VkSpecializationInfo si{.mapEntryCount = kSpecCount, .pMapEntries = entries, .dataSize = sizeof spec, .pData = spec};
    VkPipelineShaderStageCreateInfo stages[2] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = vert, .pName = "main", .pSpecializationInfo = &si},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
         .module = frag, .pName = "main", .pSpecializationInfo = &si}};
    VkVertexInputBindingDescription vb{.binding = 0, .stride = sizeof(Vertex), .inputRate = VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attrs[5] = {
        {.location = 0, .binding = 0, .format = VK_FORMAT_R32G32B32_SFLOAT, .offset = offsetof(Vertex, position)},
        {.location = 1, .binding = 0, .format = VK_FORMAT_R32G32B32_SFLOAT, .offset = offsetof(Vertex, normal)},
        {.location = 2, .binding = 0, .format = VK_FORMAT_R32G32B32A32_SFLOAT, .offset = offsetof(Vertex, color)},
        {.location = 3, .binding = 0, .format = VK_FORMAT_R32G32_SFLOAT, .offset = offsetof(Vertex, uv)},
        {.location = 4, .binding = 0, .format = VK_FORMAT_R32_SFLOAT, .offset = offsetof(Vertex, fogCoord)}};
    // The units' variant: binding 1, the TEXCOORD_0 .. 7 sets of each vertex (renderer.cpp unitCoords_), at 5 .. 12.
    VkVertexInputBindingDescription bindings[2] = {
        vb, {.binding = 1, .stride = sizeof(glm::vec2) * kMaxTextureUnits, .inputRate = VK_VERTEX_INPUT_RATE_VERTEX}};
    VkVertexInputAttributeDescription allAttrs[5 + kMaxTextureUnits];
    std::copy(std::begin(attrs), std::end(attrs), allAttrs);
    for (uint32_t n = 0; n < uint32_t(kMaxTextureUnits); ++n)
        allAttrs[5 + n] = {.location = 5 + n, .binding = 1, .format = VK_FORMAT_R32G32_SFLOAT, .offset = uint32_t(sizeof(glm::vec2)) * n};
    VkPipelineVertexInputStateCreateInfo vi{.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
                                            .vertexBindingDescriptionCount = key.shader.units ? 2u : 1u,
                                            .pVertexBindingDescriptions = bindings,
                                            .vertexAttributeDescriptionCount = key.shader.units ? 5u + kMaxTextureUnits : 5u,
                                            .pVertexAttributeDescriptions = allAttrs};
    VkPipelineInputAssemblyStateCreateInfo ia{.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
                                              .topology = toVk(key.topology)};
    // GL clip z in [-1,1]: the viewport maps it as glDepthRange(0,1) does.
    VkPipelineViewportDepthClipControlCreateInfoEXT clip{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_DEPTH_CLIP_CONTROL_CREATE_INFO_EXT, .negativeOneToOne = VK_TRUE};
    VkPipelineViewportStateCreateInfo vp{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                         .pNext = ctx_.depthClipNegativeOneToOne() ? &clip : nullptr,
                                         .viewportCount = 1,
                                         .scissorCount = 1};
    // GL's provoking vertex: the last one.
    VkPipelineRasterizationProvokingVertexStateCreateInfoEXT provoking{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_PROVOKING_VERTEX_STATE_CREATE_INFO_EXT,
        .provokingVertexMode = VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT};
    // GL 2.1 section 3.4: aliased lines, each segment's pixels chosen by the diamond-exit rule, with
    // glLineStipple's pattern. Bresenham mode is the one lavapipe hands llvmpipe as GL's aliased lines
    // (line_rectangular off), so both rasterise with the same code; GL_LINE_SMOOTH (section 3.4.2) is the
    // smooth mode, which lavapipe hands llvmpipe as GL's antialiased lines (line_smooth) (measured:
    // docs/trace-import.md "Lines and points").
    // A triangle draw in glPolygonMode GL_LINE is lines too (lavapipe hands llvmpipe the polygon mode, and its
    // draw module makes each triangle's edges lines, as for GL); in GL_POINT, its vertices points (the vertex
    // stage places each vertex as GL's point: fixed_function.vert glPoint).
    const bool polygonLines = key.polygonMode == PolygonMode::Line && ctx_.fillModeNonSolid();
    const bool lines = key.topology == Topology::Lines || key.topology == Topology::LineStrip || polygonLines;
    VkPipelineRasterizationLineStateCreateInfoEXT lineState{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_LINE_STATE_CREATE_INFO_EXT,
        .pNext = ctx_.provokingVertexLast() ? &provoking : nullptr,
        .lineRasterizationMode = key.line.smooth && ctx_.smoothLines() ? VK_LINE_RASTERIZATION_MODE_RECTANGULAR_SMOOTH_EXT
                                                 : VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT,
        .stippledLineEnable = key.line.stipple ? VK_TRUE : VK_FALSE,
        .lineStippleFactor = uint32_t(key.line.stippleFactor),
        .lineStipplePattern = key.line.stipplePattern};
    const void* rsNext = ctx_.provokingVertexLast() ? &provoking : nullptr;
    if (lines && ctx_.bresenhamLines()) rsNext = &lineState;
    VkPipelineRasterizationStateCreateInfo rs{.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
                                              .pNext = rsNext,
                                              .polygonMode = polygonLines    ? VK_POLYGON_MODE_LINE
                                                             : polygonPoints ? VK_POLYGON_MODE_POINT
                                                                             : VK_POLYGON_MODE_FILL,
                                              .cullMode = VK_CULL_MODE_NONE,
                                              .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
                                              .lineWidth = 1.0f};
    VkPipelineMultisampleStateCreateInfo ms{.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
                                            .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    // The depth and stencil tests are dynamic state on every device (Vulkan 1.3; setDrawState holds their GL
    // rules): nothing of them is the pipeline's.
    const VkPipelineDepthStencilStateCreateInfo ds{.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    // Blending and the logic op: held here only where the device cannot make them dynamic (setDrawState holds
    // their GL rules). lavapipe blends with llvmpipe's blend code, the one OSMesa's blending reaches (same
    // formats, same factors), and combines with its logic-op code.
    const BlendState& b = key.blend;
    VkPipelineColorBlendAttachmentState blend{.blendEnable = b.enabled ? VK_TRUE : VK_FALSE,
                                              .srcColorBlendFactor = toVk(b.srcRGB),
                                              .dstColorBlendFactor = toVk(b.dstRGB),
                                              .colorBlendOp = toVk(b.equationRGB),
                                              .srcAlphaBlendFactor = toVk(b.srcAlpha),
                                              .dstAlphaBlendFactor = toVk(b.dstAlpha),
                                              .alphaBlendOp = toVk(b.equationAlpha),
                                              .colorWriteMask = colorWriteMask(key.colorMask)};
    const bool logic = key.logicOp.enabled && ctx_.logicOp();
    VkPipelineColorBlendStateCreateInfo cb{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                           .logicOpEnable = logic ? VK_TRUE : VK_FALSE,
                                           .logicOp = toVk(key.logicOp.op),
                                           .attachmentCount = 1,
                                           .pAttachments = &blend,
                                           .blendConstants = {b.color.r, b.color.g, b.color.b, b.color.a}};
    // Dynamic state (dynamic_), the depth bias among it: GL_POLYGON_OFFSET_FILL and glPolygonOffset per
    // draw (renderer.cpp; Vulkan 1.3 core); the depth and stencil state and, where the device has it, the blend
    // state are set by setDrawState (pipelinePart leaves them out of the key).
    const VkPipeline p = createPipeline(dev,
                                        {.stageCount = 2,
                                         .pStages = stages,
                                         .pVertexInputState = &vi,
                                         .pInputAssemblyState = &ia,
                                         .pViewportState = &vp,
                                         .pRasterizationState = &rs,
                                         .pMultisampleState = &ms,
                                         .pDepthStencilState = &ds,
                                         .pColorBlendState = &cb,
                                         .layout = layout_},
                                        dynamic_, key.colorFormat, key.depthFormat, "vkCreateGraphicsPipelines");
    return UniquePipeline(dev, p);
}

}  // namespace lampa::vk
