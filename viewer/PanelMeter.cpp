#include "viewer/PanelMeter.h"

#include <algorithm>
#include <imgui.h>

namespace ppfx::viewer {

namespace {

// The part of a label ImGui shows: up to "##" (the rest only makes the id unique).
std::string visible(const std::string& label) {
    return label.substr(0, label.find("##"));
}

float textWidth(const std::string& s) {
    return ImGui::CalcTextSize(s.c_str()).x;
}

float contentRight() {
    return ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
}

} // namespace

void PanelMeter::begin(const std::string& name) {
    r_ = PanelRecord{};
    r_.name = name;
}

void PanelMeter::fit(const std::string& label, float natural, float right, float limit) {
    r_.wantWidth = std::max(r_.wantWidth, natural);
    if (right > limit + 0.5f) {
        r_.clipped.push_back(visible(label));
    }
}

void PanelMeter::text(const std::string& text) {
    fit(text, textWidth(text), ImGui::GetItemRectMax().x, contentRight());
}

void PanelMeter::labelled(const std::string& label, float minWidget) {
    const ImGuiStyle& s = ImGui::GetStyle();
    const float widget = std::max(minWidget, ImGui::GetFrameHeight());
    fit(label, widget + s.ItemInnerSpacing.x + textWidth(visible(label)), ImGui::GetItemRectMax().x,
        contentRight());
}

void PanelMeter::button(const std::string& label) {
    fit(label, ImGui::GetItemRectSize().x, ImGui::GetItemRectMax().x, contentRight());
}

void PanelMeter::header(const std::string& label) {
    const float inset = ImGui::GetTreeNodeToLabelSpacing();
    const float need = inset + textWidth(visible(label)) + ImGui::GetStyle().FramePadding.x;
    fit(label, need, ImGui::GetItemRectMin().x + need, ImGui::GetItemRectMax().x);
}

PanelRecord PanelMeter::end() {
    const ImGuiStyle& s = ImGui::GetStyle();
    r_.x = ImGui::GetWindowPos().x;
    r_.y = ImGui::GetWindowPos().y;
    r_.w = ImGui::GetWindowSize().x;
    r_.h = ImGui::GetWindowSize().y;
    r_.wantWidth += 2.0f * s.WindowPadding.x + s.ScrollbarSize; // room for a scrollbar when it comes
    // The cursor stands below the last item (plus one item spacing), counted from the window's top as if it
    // were not scrolled: the contents' height with the title bar and the top padding.
    r_.wantHeight = ImGui::GetCursorPosY() - s.ItemSpacing.y + s.WindowPadding.y;
    return r_;
}

float PanelMeter::labelRoom(const std::vector<std::string>& labels) {
    float widest = 0.0f;
    for (const std::string& l : labels) {
        widest = std::max(widest, textWidth(visible(l)));
    }
    return widest + ImGui::GetStyle().ItemInnerSpacing.x;
}

} // namespace ppfx::viewer
