// Where the viewer's panels go, computed every frame from the window's size and what the panels' contents ask
// for (measured in the frame before, PanelMeter.h), so that no two overlap and all stay inside the window at
// any size: Chain and below it Probe in a column on the left, Scene in a column on the right, the keys help
// and the messages (reload, drop and save problems) between them, at the top and at the bottom. No ImGui
// here.
#pragma once

namespace ppfx::viewer {

struct PanelRect {
    float x = 0.0f;
    float y = 0.0f;
    float w = 0.0f;
    float h = 0.0f;
};

// What the contents ask for; a 0 height hides the panel.
struct PanelNeeds {
    float leftWidth = 0.0f; // the widest line of Chain and Probe
    float probeHeight = 0.0f;
    float sceneWidth = 0.0f;
    float sceneHeight = 0.0f;
    float messagesHeight = 0.0f;
    float helpWidth = 0.0f;
    float helpHeight = 0.0f;
};

struct PanelLayout {
    PanelRect chain;
    PanelRect probe;
    PanelRect scene;
    PanelRect messages;
    PanelRect help;

    static constexpr float kMargin = 8.0f;
    static constexpr float kMaxColumn = 0.4f; // of the window's width, each side column at most

    static PanelLayout compute(float width, float height, const PanelNeeds& needs);
};

} // namespace ppfx::viewer
