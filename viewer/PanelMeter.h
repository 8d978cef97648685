// Measures one ImGui panel while it is drawn: the width and height its contents ask for (the next frame's
// PanelLayout uses them) and the labels that do not fit the width the panel got, with the panel's rectangle
// (the script's `layout` reports both). Call begin() right after ImGui::Begin and end() right before
// ImGui::End, and one of the item calls after each item with text.
#pragma once

#include <string>
#include <vector>

namespace ppfx::viewer {

struct PanelRecord {
    std::string name;
    float x = 0.0f;
    float y = 0.0f;
    float w = 0.0f;
    float h = 0.0f;
    float wantWidth = 0.0f;           // the widest item's natural width, with the panel's padding
    float wantHeight = 0.0f;          // the contents' height, with the title bar and padding
    std::vector<std::string> clipped; // labels cut off by the panel's right edge
};

class PanelMeter {
public:
    void begin(const std::string& name);
    // A text line (natural width: the text's).
    void text(const std::string& text);
    // A widget with its label on the right (checkbox, slider, drag, combo): minWidget is the least width the
    // widget itself needs (0 for a checkbox: its box is the frame height).
    void labelled(const std::string& label, float minWidget);
    // A button (its natural width is its own).
    void button(const std::string& label);
    // A collapsing header: its label sits inside its frame, which spans the panel.
    void header(const std::string& label);
    PanelRecord end();

    // The room a panel keeps right of its widgets for the widest of these labels (PushItemWidth(-room)).
    static float labelRoom(const std::vector<std::string>& labels);

private:
    void fit(const std::string& label, float natural, float right, float limit);
    PanelRecord r_;
};

} // namespace ppfx::viewer
