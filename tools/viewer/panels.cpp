#include "viewer/panels.h"

#include <cstdio>
#include <initializer_list>

#include <imgui.h>

#include "scene/draw_rules.h"
#include "gl/gl_limits.h"
#include "viewer/toggles.h"

namespace lampa::viewer {
namespace {

constexpr ImGuiColorEditFlags kColorFlags = ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR;
constexpr float kPanelWidth = 340.0f;  // two panels leave about half of a 1280-wide window to the scene

template <typename E>
bool enumCombo(const char* label, E& value, std::initializer_list<E> values) {
    bool changed = false;
    if (ImGui::BeginCombo(label, toString(value))) {
        for (E e : values) {
            if (ImGui::Selectable(toString(e), e == value)) {
                value = e;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

// A switch that may be unset: "glTF (per material)" (absent) or one value.
template <typename T>
void overrideCombo(const char* label, std::optional<T>& value, std::initializer_list<T> values, const char* (*name)(T)) {
    const char* kGltf = "glTF (per material)";
    if (ImGui::BeginCombo(label, value ? name(*value) : kGltf)) {
        if (ImGui::Selectable(kGltf, !value)) value.reset();
        for (T v : values)
            if (ImGui::Selectable(name(v), value && *value == v)) value = v;
        ImGui::EndCombo();
    }
}

const char* boolName(bool b) { return b ? "on" : "off"; }
const char* cullName(CullMode m) { return toString(m); }

// A drag or slider over one GL parameter: an edit gl/gl_limits.h refuses (the attenuation (0, 0, 0),
// a zero spot direction) is undone, so the viewer never holds a state the state file would refuse.
template <typename Widget>
void guardedLightEdit(GlLight& l, Widget widget) {
    const GlLight before = l;
    if (widget() && firstProblem(l)) l = before;
}

void switchesSection(Scene& s) {
    GlState& gl = s.gl;
    ImGui::Checkbox("lighting (L)", &gl.lighting);
    ImGui::SameLine(190);
    ImGui::Checkbox("normalize (N)", &gl.normalize);
    ImGui::Checkbox("rescale normal (R)", &gl.rescaleNormal);
    enumCombo("shade model (F)", gl.shadeModel, {ShadeModel::Smooth, ShadeModel::Flat});
    enumCombo("front face (O)", gl.frontFace, {FrontFace::CCW, FrontFace::CW});
    overrideCombo("cull face (C)", gl.cullFace, {CullMode::None, CullMode::Front, CullMode::Back, CullMode::FrontAndBack},
                  &cullName);
    overrideCombo("two-side (T)", gl.lightModel.twoSide, {true, false}, &boolName);
}

// GL_FOG and glFog (GL 2.1 section 3.10; the scene's 1.2 fog: node blocks with their own fog keep theirs).
// Ranges as glFog takes them: a density >= 0, start and end any, the colour in [0, 1].
void fogSection(FogState& f) {
    ImGui::Checkbox("fog (GL_FOG)", &f.enabled);
    if (!f.enabled) return;
    enumCombo("mode##fog", f.mode, {FogMode::Linear, FogMode::Exp, FogMode::Exp2});
    if (f.mode == FogMode::Linear) {
        ImGui::DragFloat("start##fog", &f.start, 0.05f, -1e4f, 1e4f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
        ImGui::DragFloat("end##fog", &f.end, 0.05f, -1e4f, 1e4f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    } else {
        ImGui::DragFloat("density##fog", &f.density, 0.002f, 0.0f, 100.0f, "%.4f", ImGuiSliderFlags_AlwaysClamp);
    }
    if (ImGui::ColorEdit4("colour##fog", &f.color[0], ImGuiColorEditFlags_Float)) f.color = glm::clamp(f.color, 0.0f, 1.0f);
}

// glTexEnv of texture unit 0 (GL 2.1 section 3.8.13, tables 3.22 / 3.23; the scene's 1.2 texEnv: node blocks with
// their own keep theirs): the environment mode and GL_TEXTURE_ENV_COLOR, which GL_BLEND and GL_COMBINE's CONSTANT
// use. GL_COMBINE draws the scene's combiner state (GL's initial one, MODULATE, where the scene has none); the panel
// does not edit the combiner itself.
void texEnvSection(TexEnvState& t, const char* note = "textured draws of unit 0; a node's own texEnv block keeps its own") {
    enumCombo("mode##texenv", t.mode, {TexEnvMode::Modulate, TexEnvMode::Decal, TexEnvMode::Blend, TexEnvMode::Replace,
                                       TexEnvMode::Add, TexEnvMode::Combine});
    if (ImGui::ColorEdit4("colour##texenv", &t.color[0], ImGuiColorEditFlags_Float)) t.color = glm::clamp(t.color, 0.0f, 1.0f);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", note);
    ImGui::PopTextWrapPos();
}

// GL 1.3 multitexture: the environment of each texture unit past 0 that the scene or a node block has (1.2
// textureUnits), edited in every block that has the unit (a node's units replace the scene's, so each holds its
// own): the mode and GL_TEXTURE_ENV_COLOR; the shown values are the first block's.
void textureUnitsSection(Scene& s) {
    std::vector<std::vector<TextureUnit>*> lists;
    if (!s.gl.textureUnits.empty()) lists.push_back(&s.gl.textureUnits);
    for (NodeState& b : s.nodeStates)
        if (b.textureUnits && !b.textureUnits->empty()) lists.push_back(&*b.textureUnits);
    size_t units = 0;
    for (const auto* l : lists) units = std::max(units, l->size());
    for (size_t u = 0; u < units; ++u) {
        TexEnvState* shown = nullptr;
        for (auto* l : lists)
            if (u < l->size() && (*l)[u].texture >= 0) shown = &(*l)[u].env;
        if (!shown) continue;
        ImGui::PushID(int(u));
        ImGui::Text("unit %d", int(u + 1));
        TexEnvState edited = *shown;
        texEnvSection(edited, "every block with this unit");
        if (!(edited == *shown))
            for (auto* l : lists)
                if (u < l->size() && (*l)[u].texture >= 0) {
                    (*l)[u].env.mode = edited.mode;
                    (*l)[u].env.color = edited.color;
                }
        ImGui::PopID();
    }
}

void lightModelSection(GlLightModel& lm) {
    ImGui::ColorEdit4("ambient##lm", &lm.ambient[0], kColorFlags);
    ImGui::Checkbox("local viewer (V)", &lm.localViewer);
    enumCombo("color control (K)", lm.colorControl, {ColorControl::SingleColor, ColorControl::SeparateSpecular});
    ImGui::TextDisabled("two-side: see the override above (T)");
}

void lightSection(GlLight& l) {
    ImGui::Checkbox("enabled", &l.enabled);
    ImGui::ColorEdit4("ambient", &l.ambient[0], kColorFlags);
    ImGui::ColorEdit4("diffuse", &l.diffuse[0], kColorFlags);
    ImGui::ColorEdit4("specular", &l.specular[0], kColorFlags);
    ImGui::DragFloat4("position (w)", &l.position[0], 0.02f);
    ImGui::TextDisabled("world space; w = 0: directional");
    guardedLightEdit(l, [&] { return ImGui::DragFloat3("spot direction", &l.spotDirection[0], 0.01f); });
    bool spot = isSpotlight(l.spotCutoff);
    if (ImGui::Checkbox("spot light", &spot)) l.spotCutoff = spot ? 45.0f : kSpotCutoffOff;
    // Ranges: gl/gl_limits.h (GL 2.1 2.14.1).
    if (spot)
        ImGui::SliderFloat("spot cutoff", &l.spotCutoff, 0.0f, gl_limits::kMaxSpotCutoff, "%.2f deg", ImGuiSliderFlags_AlwaysClamp);
    ImGui::SliderFloat("spot exponent", &l.spotExponent, 0.0f, gl_limits::kMaxSpotExponent, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;
    guardedLightEdit(l, [&] { return ImGui::DragFloat("constant att.", &l.constantAttenuation, 0.01f, 0.0f, 1e6f, "%.4f", kClamp); });
    guardedLightEdit(l, [&] { return ImGui::DragFloat("linear att.", &l.linearAttenuation, 0.005f, 0.0f, 1e6f, "%.4f", kClamp); });
    guardedLightEdit(l, [&] { return ImGui::DragFloat("quadratic att.", &l.quadraticAttenuation, 0.002f, 0.0f, 1e6f, "%.4f", kClamp); });
    ImGui::TextDisabled("attenuation (0, 0, 0) is refused (1/0)");
}

void faceSection(GlMaterialFace& f) {
    ImGui::ColorEdit4("ambient", &f.ambient[0], kColorFlags);
    ImGui::ColorEdit4("diffuse", &f.diffuse[0], kColorFlags);
    ImGui::ColorEdit4("specular", &f.specular[0], kColorFlags);
    ImGui::ColorEdit4("emission", &f.emission[0], kColorFlags);
    ImGui::SliderFloat("shininess", &f.shininess, 0.0f, gl_limits::kMaxShininess, "%.2f", ImGuiSliderFlags_AlwaysClamp);
}

constexpr std::initializer_list<CompareFunc> kFuncs = {CompareFunc::Never,   CompareFunc::Less,     CompareFunc::Equal,
                                                       CompareFunc::LessEqual, CompareFunc::Greater, CompareFunc::NotEqual,
                                                       CompareFunc::GreaterEqual, CompareFunc::Always};
constexpr std::initializer_list<BlendFactor> kDstFactors = {
    BlendFactor::Zero,          BlendFactor::One,           BlendFactor::SrcColor,         BlendFactor::OneMinusSrcColor,
    BlendFactor::DstColor,      BlendFactor::OneMinusDstColor, BlendFactor::SrcAlpha,      BlendFactor::OneMinusSrcAlpha,
    BlendFactor::DstAlpha,      BlendFactor::OneMinusDstAlpha, BlendFactor::ConstantColor, BlendFactor::OneMinusConstantColor,
    BlendFactor::ConstantAlpha, BlendFactor::OneMinusConstantAlpha};
constexpr std::initializer_list<BlendFactor> kSrcFactors = {
    BlendFactor::Zero,          BlendFactor::One,           BlendFactor::SrcColor,         BlendFactor::OneMinusSrcColor,
    BlendFactor::DstColor,      BlendFactor::OneMinusDstColor, BlendFactor::SrcAlpha,      BlendFactor::OneMinusSrcAlpha,
    BlendFactor::DstAlpha,      BlendFactor::OneMinusDstAlpha, BlendFactor::ConstantColor, BlendFactor::OneMinusConstantColor,
    BlendFactor::ConstantAlpha, BlendFactor::OneMinusConstantAlpha, BlendFactor::SrcAlphaSaturate};
constexpr std::initializer_list<BlendEquation> kEquations = {BlendEquation::Add, BlendEquation::Subtract,
                                                             BlendEquation::ReverseSubtract, BlendEquation::Min,
                                                             BlendEquation::Max};

// The node block the selected draw's edits go to (LAMPA_fixed_function 1.1/1.2): its own (shared by the node's
// draws), or a new empty one for this draw alone (an empty block changes nothing: every field is the scene's).
NodeState& nodeBlock(Scene& s, DrawItem& d) {
    if (d.state < 0) {
        s.nodeStates.emplace_back();
        d.state = int(s.nodeStates.size()) - 1;
    }
    return s.nodeStates[size_t(d.state)];
}

// The selected draw's per-fragment state (LAMPA_fixed_function 1.2) as both renderers resolve it (its node
// block, else the scene's, else glTF's rules A1-A3). Depth, blending and the alpha test are edited into the
// draw's node block, so they act on that node's draws; the rest is shown (the window has a stencil buffer
// only when the scene uses one, so the stencil test is not offered where it would have none).
void fragmentSection(Scene& s, DrawItem& d, const ResolvedDraw& rd) {
    DepthState depth = rd.depth;
    bool edited = ImGui::Checkbox("depth test", &depth.test);
    ImGui::SameLine(190);
    edited |= ImGui::Checkbox("depth writes", &depth.mask);
    edited |= enumCombo("depth func", depth.func, kFuncs);
    if (edited) nodeBlock(s, d).depth = depth;

    BlendState blend = rd.blend;
    edited = ImGui::Checkbox("blend", &blend.enabled);
    if (blend.enabled) {
        const bool separate = blend.srcAlpha != blend.srcRGB || blend.dstAlpha != blend.dstRGB;
        const BlendState before = blend;
        edited |= enumCombo("src factor", blend.srcRGB, kSrcFactors);
        edited |= enumCombo("dst factor", blend.dstRGB, kDstFactors);
        if (!separate) {  // glBlendFunc sets both pairs
            blend.srcAlpha = blend.srcRGB;
            blend.dstAlpha = blend.dstRGB;
        } else {
            edited |= enumCombo("src alpha factor", blend.srcAlpha, kSrcFactors);
            edited |= enumCombo("dst alpha factor", blend.dstAlpha, kDstFactors);
        }
        edited |= enumCombo("equation", blend.equationRGB, kEquations);
        if (before.equationAlpha == before.equationRGB) blend.equationAlpha = blend.equationRGB;
        edited |= ImGui::ColorEdit4("blend color", &blend.color[0], ImGuiColorEditFlags_Float);
        blend.color = glm::clamp(blend.color, 0.0f, 1.0f);  // glBlendColor clamps
    }
    if (edited) nodeBlock(s, d).blend = blend;

    AlphaTestState alpha = rd.alphaTest;
    edited = ImGui::Checkbox("alpha test", &alpha.enabled);
    if (alpha.enabled) {
        edited |= enumCombo("alpha func", alpha.func, kFuncs);
        edited |= ImGui::SliderFloat("alpha ref", &alpha.ref, 0.0f, 1.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    }
    if (edited) nodeBlock(s, d).alphaTest = alpha;

    const ColorMask& m = rd.colorMask;
    ImGui::Text("colour mask %c%c%c%c", m[0] ? 'R' : '-', m[1] ? 'G' : '-', m[2] ? 'B' : '-', m[3] ? 'A' : '-');
    const StencilState& st = rd.stencil;
    if (st.test)
        ImGui::Text("stencil %s ref %d mask 0x%02x, ops %s / %s / %s, writes 0x%02x", toString(st.func), st.ref,
                    st.valueMask & 0xFFu, toString(st.fail), toString(st.depthFail), toString(st.depthPass),
                    st.writeMask & 0xFFu);
    else
        ImGui::TextDisabled("stencil off");
    if (rd.scissor.enabled)
        ImGui::Text("scissor box %d %d %d %d", rd.scissor.box.x, rd.scissor.box.y, rd.scissor.box.z, rd.scissor.box.w);
    if (rd.polygonOffset.any()) ImGui::Text("polygon offset %g, %g", rd.polygonOffset.factor, rd.polygonOffset.units);
    if (rd.depthRange.near != 0 || rd.depthRange.far != 1)
        ImGui::Text("depth range [%g, %g]", rd.depthRange.near, rd.depthRange.far);
    if (rd.logicOp.enabled) ImGui::Text("logic op %s (blending off)", toString(rd.logicOp.op));
    if (rd.drawsLines())
        ImGui::Text("line width %g%s%s", rd.line.width, rd.line.stipple ? ", stippled" : "", rd.line.smooth ? ", smooth" : "");
    if (rd.drawsPoints()) ImGui::Text("point size %g%s", rd.point.size, rd.point.smooth && rd.topology == Topology::Points ? ", smooth" : "");
    if (rd.mixedPolygonModes()) ImGui::Text("polygon mode %s front, %s back", toString(rd.polygonMode), toString(rd.backPolygonMode));
    else if (rd.polygonMode != PolygonMode::Fill) ImGui::Text("polygon mode %s", toString(rd.polygonMode));
    if (rd.fog.enabled)
        ImGui::Text("fog %s%s", toString(rd.fog.mode),
                    rd.fog.mode == FogMode::Linear ? "" : (" density " + std::to_string(rd.fog.density)).c_str());
    ImGui::TextDisabled("edits go to the node's block (not saved in the state file)");
}

// The side panels are docked against the window's left and right edges, full height, and placed again whenever
// the window's size changes: the scene is drawn only between them (viewer/scene_area.h). They can be moved.
ImGuiCond placement(const UiState& ui, const FrameInfo& info) {
    return ui.placedForWidth == info.width && ui.placedForHeight == info.height ? ImGuiCond_FirstUseEver : ImGuiCond_Always;
}

// The current window, when it is shown whole (not folded to its title bar): opaque (imgui_layer.cpp's style).
void reportOpaque(PanelRequests& req) {
    if (ImGui::IsWindowCollapsed()) return;
    const ImVec2 p = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    req.opaque.emplace_back(p.x, p.y, p.x + size.x, p.y + size.y);
}

void statePanel(Scene& s, UiState& ui, const FrameInfo& info, PanelRequests& req) {
    const ImGuiCond place = placement(ui, info);
    ImGui::SetNextWindowPos(ImVec2(0, 0), place);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(info.height)), place);
    if (ui.collapseChanged) ImGui::SetNextWindowCollapsed(ui.collapsed, ImGuiCond_Always);
    ImGui::Begin("GL state (M: fold all)");
    reportOpaque(req);
    ImGui::PushItemWidth(ImGui::GetFontSize() * -10.0f);  // leave room for the labels
    ImGui::Text("%.2f ms/frame (%.0f fps)  %dx%d", ui.frameMs, ui.frameMs > 0 ? 1000.0f / ui.frameMs : 0.0f,
                info.width, info.height);
    ImGui::TextDisabled("%s", info.deviceName.c_str());
    // ui.camera is kAutoCamera, a scene camera, or (any other value, e.g. the camera of a --state file)
    // a camera that is not in the scene's list: never index the list with it.
    const bool listed = ui.camera >= 0 && size_t(ui.camera) < s.cameras.size();
    const char* camName = ui.camera == kAutoCamera ? "auto" : listed ? s.cameras[size_t(ui.camera)].name.c_str() : "state file";
    if (ImGui::BeginCombo("camera", camName)) {
        if (ImGui::Selectable("auto (0)", ui.camera == kAutoCamera)) req.selectCamera = true, req.camera = kAutoCamera;
        for (size_t i = 0; i < s.cameras.size(); ++i) {
            char label[160];
            std::snprintf(label, sizeof label, "%s (%zu)##cam%zu", s.cameras[i].name.c_str(), i + 1, i);
            if (ImGui::Selectable(label, ui.camera == int(i))) req.selectCamera = true, req.camera = int(i);
        }
        ImGui::EndCombo();
    }
    if (ImGui::Button("screenshot + state (F12)")) req.screenshot = true;
    ImGui::SameLine();
    if (ImGui::Button("help (H)")) ui.showHelp = !ui.showHelp;
    if (!info.lastScreenshot.empty()) ImGui::TextWrapped("saved %s", info.lastScreenshot.c_str());

    if (ImGui::CollapsingHeader("Switches", ImGuiTreeNodeFlags_DefaultOpen)) switchesSection(s);
    if (ImGui::CollapsingHeader("Light model", ImGuiTreeNodeFlags_DefaultOpen)) lightModelSection(s.gl.lightModel);
    if (ImGui::CollapsingHeader("Fog", s.gl.fog.enabled ? ImGuiTreeNodeFlags_DefaultOpen : 0)) fogSection(s.gl.fog);
    if (!s.textures.empty() && ImGui::CollapsingHeader("Texture environment (unit 0)")) texEnvSection(s.gl.texEnv);
    if (!s.textures.empty() && ImGui::CollapsingHeader("Texture units 1..")) textureUnitsSection(s);
    if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (int i = 0; i < kMaxLights; ++i) {
            GlLight& l = s.gl.lights[size_t(i)];
            const char* name = size_t(i) < s.lightNames.size() ? s.lightNames[size_t(i)].c_str() : "";
            char label[160];
            std::snprintf(label, sizeof label, "GL_LIGHT%d %s%s###light%d", i, name, l.enabled ? "" : " (off)", i);
            ImGui::PushID(i);
            if (ImGui::TreeNodeEx(label, i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
                lightSection(l);
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

void materialPanel(Scene& s, UiState& ui, const FrameInfo& info, PanelRequests& req) {
    const ImGuiCond place = placement(ui, info);
    ImGui::SetNextWindowPos(ImVec2(float(info.width) - kPanelWidth, 0), place);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(info.height)), place);
    if (ui.collapseChanged) ImGui::SetNextWindowCollapsed(ui.collapsed, ImGuiCond_Always);
    ImGui::Begin("Object / material");
    reportOpaque(req);
    ImGui::PushItemWidth(ImGui::GetFontSize() * -10.0f);
    if (s.draws.empty()) {
        ImGui::TextDisabled("the scene has no draws");
        ImGui::PopItemWidth();
        ImGui::End();
        return;
    }
    if (ui.selectedDraw < 0 || size_t(ui.selectedDraw) >= s.draws.size()) ui.selectedDraw = 0;
    ImGui::BeginChild("draws", ImVec2(0, 160), true);
    for (size_t i = 0; i < s.draws.size(); ++i) {
        const DrawItem& d = s.draws[i];
        const Primitive& p = s.primitives[size_t(d.primitive)];
        char label[200];
        std::snprintf(label, sizeof label, "%zu %s  [%s]##draw%zu", i, d.nodeName.empty() ? "(unnamed)" : d.nodeName.c_str(),
                      materialOf(s, p).name.c_str(), i);
        if (ImGui::Selectable(label, ui.selectedDraw == int(i))) ui.selectedDraw = int(i);
    }
    ImGui::EndChild();

    DrawItem& d = s.draws[size_t(ui.selectedDraw)];
    const Primitive& prim = s.primitives[size_t(d.primitive)];
    const ResolvedDraw rd = resolveDraw(s, d);
    ImGui::Text("node \"%s\", %zu triangles%s", d.nodeName.c_str(), prim.indices.size() / 3, d.mirrored ? ", mirrored" : "");
    ImGui::Text("resolved: cull %s, front %s, two-side %s", toString(rd.cull), toString(rd.frontFace),
                rd.twoSide ? "on" : "off");
    if (ImGui::CollapsingHeader("Per-fragment (depth, blend, alpha test)")) {
        ImGui::PushID("fragment");
        fragmentSection(s, d, rd);
        ImGui::PopID();
    }
    if (prim.material < 0 || size_t(prim.material) >= s.materials.size()) {
        ImGui::TextWrapped("glTF default material (no material in the file): read-only");
        ImGui::PopItemWidth();
        ImGui::End();
        return;
    }
    Material& m = s.materials[size_t(prim.material)];
    ImGui::Text("material %d \"%s\"", prim.material, m.name.c_str());
    ImGui::Checkbox("doubleSided (glTF)", &m.doubleSided);
    enumCombo("color material face", m.gl.colorMaterialFace, {Face::Front, Face::Back, Face::FrontAndBack});
    enumCombo("color material mode", m.gl.colorMaterialMode,
              {ColorMaterialMode::None, ColorMaterialMode::Emission, ColorMaterialMode::Ambient, ColorMaterialMode::Diffuse,
               ColorMaterialMode::Specular, ColorMaterialMode::AmbientAndDiffuse});
    if (!prim.hasColors && m.gl.colorMaterialMode != ColorMaterialMode::None)
        ImGui::TextDisabled("(no COLOR_0: tracks the default colour 1,1,1,1)");
    ImGui::PushID("front");
    if (ImGui::CollapsingHeader("Front", ImGuiTreeNodeFlags_DefaultOpen)) faceSection(m.gl.front);
    ImGui::PopID();
    ImGui::PushID("back");
    if (ImGui::CollapsingHeader("Back", ImGuiTreeNodeFlags_DefaultOpen)) faceSection(m.gl.back);
    ImGui::PopID();
    if (ImGui::Button("back = front")) m.gl.back = m.gl.front;
    ImGui::PopItemWidth();
    ImGui::End();
}

void helpOverlay(const Scene& s, UiState& ui, const FrameInfo& info) {
    ImGui::SetNextWindowPos(ImVec2(float(info.width) * 0.5f, float(info.height) * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::Begin("Help (H / F1)", &ui.showHelp, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextUnformatted("left drag: orbit   right / middle drag: pan   wheel: zoom");
    ImGui::TextUnformatted("W A S D: fly   Q / E: down / up   Home: back to the selected camera");
    ImGui::TextUnformatted("1..9: file cameras   0: auto camera   F12 or P: screenshot + state");
    ImGui::TextUnformatted("Tab: hide panels   M: fold / unfold every panel   H / F1: this help   Esc: quit");
    ImGui::TextUnformatted("X or Ctrl+click: explain the pixel under the cursor (docs/explain.md)");
    ImGui::Separator();
    if (ImGui::BeginTable("keys", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        for (const ToggleKey& t : toggleKeys()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(t.keyName);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(t.label);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(toggleValue(s, t).c_str());
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace

PanelRequests drawPanels(Scene& scene, UiState& ui, const FrameInfo& info) {
    PanelRequests req;
    if (ui.showPanels) {
        statePanel(scene, ui, info, req);
        materialPanel(scene, ui, info, req);
        ui.placedForWidth = info.width;
        ui.placedForHeight = info.height;
    } else {
        ImGui::SetNextWindowPos(ImVec2(10, 10));
        ImGui::SetNextWindowBgAlpha(0.5f);
        ImGui::Begin("##fps", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs);
        ImGui::Text("%.2f ms  %s  (Tab: panels, H: help)", ui.frameMs, info.cameraName.c_str());
        ImGui::End();
    }
    if (ui.showHelp) helpOverlay(scene, ui, info);
    ui.collapseChanged = false;
    return req;
}

}  // namespace lampa::viewer
