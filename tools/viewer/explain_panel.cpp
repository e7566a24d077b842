#include "viewer/explain_panel.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "io/error.h"
#include "explain/explain_report.h"

namespace lampa::viewer {

void ExplainPanel::pick(int x, int y) {
    pixel_ = glm::ivec2(x, y);
    fingerprint_.clear();  // explain at the next update
    open_ = true;
    place_ = true;
}

bool ExplainPanel::update(vk::Renderer& sceneRenderer, const ViewSetup& view, const FrameSettings& frame,
                          const std::string& fingerprint) {
    if (!pixel_ || !open_ || fingerprint == fingerprint_) return false;
    fingerprint_ = fingerprint;
    if (pixel_->x >= frame.width || pixel_->y >= frame.height) {
        error_ = "the picked pixel is outside the window now";
        last_.reset();
        return false;
    }
    if (!explainer_) explainer_ = std::make_unique<explain::PixelExplainer>(ctx_, scene_);
    last_ = explainer_->explain(sceneRenderer, view, frame, pixel_->x, pixel_->y);
    text_ = explain::explainShortText(*last_, scene_);  // the short form; lampa explain --verbose has the rest
    error_.clear();
    ++updates_;
    // One line per explanation on stderr: what tests/test_viewer.cpp checks against `lampa render`.
    const explain::PixelExplanation& e = *last_;
    std::fprintf(stderr, "lampa: view: explain %d,%d (%dx%d): written %d,%d,%d,%d cpu %d,%d,%d,%d draw %d triangle %d\n",
                 e.x, e.y, e.width, e.height, e.written.r, e.written.g, e.written.b, e.written.a, e.cpuWritten.r,
                 e.cpuWritten.g, e.cpuWritten.b, e.cpuWritten.a, e.triangle.draw, e.triangle.triangle);
    return true;
}

void ExplainPanel::draw(float sx, float sy) {
    if (!pixel_ || !open_) return;
    // The marker: a ring around the pixel (window coordinates = framebuffer / scale).
    const ImVec2 c((float(pixel_->x) + 0.5f) / sx, (float(pixel_->y) + 0.5f) / sy);
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    dl->AddCircle(c, 7.0f, IM_COL32(0, 0, 0, 255), 16, 3.0f);
    dl->AddCircle(c, 7.0f, IM_COL32(255, 255, 0, 255), 16, 1.5f);
    // Between the two side panels (340 wide each, panels.cpp), at the bottom, or at the top when the pixel is
    // in the bottom part: beside the other panels and never over the pixel.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float side = 350.0f, width = std::max(360.0f, display.x - 2 * side - 10.0f), height = 230.0f;
    if (place_) {
        const float x = std::min(side, std::max(0.0f, display.x - width));
        const float y = c.y > display.y - height - 20.0f ? 10.0f : display.y - height - 10.0f;
        ImGui::SetNextWindowPos(ImVec2(x, y));
        ImGui::SetNextWindowSize(ImVec2(width, height));
        place_ = false;
    }
    if (foldChanged_) ImGui::SetNextWindowCollapsed(folded_, ImGuiCond_Always);
    foldChanged_ = false;
    if (ImGui::Begin("Explain pixel (X / Ctrl+click)", &open_)) {
        if (!error_.empty()) {
            ImGui::TextUnformatted(error_.c_str());
        } else if (last_) {
            const explain::PixelExplanation& e = *last_;
            ImGui::ColorButton("##written", ImVec4(e.written.r / 255.0f, e.written.g / 255.0f, e.written.b / 255.0f, 1.0f),
                               ImGuiColorEditFlags_NoTooltip, ImVec2(40, 20));
            ImGui::SameLine();
            ImGui::Text("pixel %d,%d written (%d,%d,%d,%d) %s", e.x, e.y, e.written.r, e.written.g, e.written.b,
                        e.written.a, e.cpuAgrees() ? "= the CPU's sum" : "(CPU differs, see below)");
            ImGui::Separator();
            ImGui::BeginChild("##breakdown", ImVec2(0, 0), false);
            ImGui::PushTextWrapPos(0.0f);  // wrapped at the panel's edge: no line is cut off
            ImGui::TextUnformatted(text_.c_str());
            ImGui::PopTextWrapPos();
            ImGui::EndChild();
        } else {
            ImGui::TextUnformatted("explaining at the next frame...");
        }
    }
    ImGui::End();
}

}  // namespace lampa::viewer
