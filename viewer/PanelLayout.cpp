#include "viewer/PanelLayout.h"

#include <algorithm>

namespace ppfx::viewer {

PanelLayout PanelLayout::compute(float width, float height, const PanelNeeds& needs) {
    const float m = kMargin;
    const float column = std::max(0.0f, kMaxColumn * width - m);
    PanelLayout l;
    const float left = std::min(needs.leftWidth, column);
    const float probe = std::min(needs.probeHeight, std::max(0.0f, height - 3.0f * m) / 2.0f);
    l.probe = {m, height - m - probe, left, probe};
    l.chain = {m, m, left, std::max(0.0f, height - 3.0f * m - probe)};
    const bool scene = needs.sceneHeight > 0.0f;
    const float right = scene ? std::min(needs.sceneWidth, column) : 0.0f;
    if (scene) {
        l.scene = {width - m - right, m, right,
                   std::min(needs.sceneHeight, std::max(0.0f, height - 2.0f * m))};
    }
    // The middle keeps the picture; the help and the messages take only what they need of it.
    const float x0 = 2.0f * m + left;
    const float x1 = scene ? width - 2.0f * m - right : width - m;
    const float middle = std::max(0.0f, x1 - x0);
    const float messages = std::min(needs.messagesHeight, std::max(0.0f, height - 3.0f * m) / 2.0f);
    if (messages > 0.0f) {
        l.messages = {x0, height - m - messages, middle, messages};
    }
    if (needs.helpHeight > 0.0f) {
        const float room = std::max(0.0f, height - 2.0f * m - (messages > 0.0f ? messages + m : 0.0f));
        l.help = {x0, m, std::min(needs.helpWidth, middle), std::min(needs.helpHeight, room)};
    }
    return l;
}

} // namespace ppfx::viewer
