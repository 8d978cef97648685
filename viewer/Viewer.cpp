#include "viewer/Viewer.h"

#include "base/LeakCheck.h"
#include "classes/Builtins.h"
#include "effects/DeferredClasses.h"
#include "format/ParameterParser.h"
#include "gpu/GlObject.h"
#include "gpu/ImageTransfer.h"
#include "gpu/Program.h"
#include "gpu/TextureReadback.h"
#include "image/ImageFile.h"
#include "shader/ShaderSource.h"
#include "viewer/ChainSession.h"
#include "viewer/ControllerSaver.h"
#include "viewer/PanelLayout.h"
#include "viewer/PanelMeter.h"
#include "viewer/ParameterSaver.h"
#include "viewer/SceneSource.h"
#include "viewer/Script.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <array>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <imgui.h>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>
#include <tuple>

namespace ppfx::viewer {

namespace {

namespace fs = std::filesystem;

constexpr int kExitErrors = 1;
constexpr int kExitNoGpu = 3;

runtime::FrameTime frameTime(long long frame, double fps, std::uint64_t seed) {
    runtime::FrameTime t;
    t.frame = frame;
    t.dt = 1.0 / fps;
    t.time = static_cast<double>(frame) / fps; // as `ppfx apply --frame N`
    t.seed = seed;
    return t;
}

// The pixel values at one point of a texture, read back (one texel: cheap enough every frame).
std::array<float, 4> texel(GLuint tex, int x, int y) {
    std::array<float, 4> v{0, 0, 0, 0};
    glGetTextureSubImage(tex, 0, x, y, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof(v), v.data());
    return v;
}

bool finiteAll(const std::array<float, 4>& v) {
    return std::all_of(v.begin(), v.end(), [](float f) { return std::isfinite(f); });
}

class Viewer {
public:
    explicit Viewer(const ViewerOptions& o) : o_(o), inputPath_(o.input), chains_(o.chains) {}
    int run();

private:
    bool init();
    void renderChain();
    void drawView();
    void drawUi();
    // Panels: placed by PanelLayout, measured by meter_ (their records of this frame are in panels_).
    bool beginPanel(const char* name, const PanelRect& r, bool* open = nullptr, ImGuiWindowFlags flags = 0);
    void endPanel();
    void text(const std::string& line); // a measured line of text
    [[nodiscard]] PanelLayout layoutPanels() const;
    void measureNeeds();
    void drawChainPanel(const PanelRect& r);
    void drawPass(runtime::ChainInstance& inst, const plan::Step& st);
    void drawProbePanel(const PanelRect& r);
    [[nodiscard]] std::string messages() const; // the overlay's text: reload, drop and save problems
    bool writeLayout(const std::string& path, Diagnostics& diags);
    bool resize(int width, int height, const SourceLocation& where, Diagnostics& diags);
    bool screenshot(const std::string& path, Diagnostics& diags);
    bool runScript(Diagnostics& diags);
    void frame(); // one window frame: chain, view, UI, swap
    void handleKeys();

    const ViewerOptions& o_;
    std::string inputPath_;           // what is shown (changed by a drop)
    std::vector<std::string> chains_; // the chains, in order (a dropped .pp is appended)
    std::string dropErrors_;          // the last drop that could not be opened
    double lastWaitMs_ = 0.0;         // the last wait-reload: edit to reloaded frame
    void onDrop(const std::vector<std::string>& paths);
    bool openInput(const std::string& path, Diagnostics& diags);
    void rebuildSession();
    GLFWwindow* window_ = nullptr;
    format::SearchPaths paths_;
    runtime::Registries registries_;
    std::vector<runtime::ParamOverride> overrides_;
    std::unique_ptr<ChainSession> session_;
    image::Image input_;
    gpu::TextureHandle inputTex_;
    std::unique_ptr<SceneSource> scene_; // a glTF input; its render is the chains' input
    GLuint sceneTex_ = 0;
    [[nodiscard]] GLuint inputTexture() const { return scene_ ? sceneTex_ : inputTex_.get(); }
    [[nodiscard]] bool isScene() const;
    void drawSceneUi(const PanelRect& r);
    void orbitInput();
    GLuint output_ = 0;
    std::optional<gpu::Program> view_;
    gpu::VertexArrayHandle vao_;
    long long frame_ = 0;
    bool playing_ = false;
    bool showHelp_ = false;
    float zoom_ = 0.0f; // 0: fit
    glm::vec2 pan_{0.0f};
    float split_ = 0.0f; // fraction of the window; 0 = no split (output only)
    double lastPoll_ = 0.0;
    double renderMs_ = 0.0;
    std::array<float, 4> probeIn_{}, probeOut_{};
    int probeX_ = -1, probeY_ = -1;
    std::map<int, bool> keys_;
    bool dragging_ = false;
    std::set<int> bypassed_; // passes switched off in the panel
    std::string saveErrors_; // why the last Save could not save some values (PPR012)
    bool saveEdits();
    PanelMeter meter_;
    std::vector<PanelRecord> panels_;
    // Estimates for the first frame; then what the panels asked for in the frame before.
    PanelNeeds needs_{360.0f, 110.0f, 300.0f, 300.0f, 120.0f, 320.0f, 220.0f};
    std::array<float, 2> leftWants_{360.0f, 0.0f}; // Chain's and Probe's widths: one column holds both
    bool orbiting_ = false;
    glm::dvec2 lastCursor_{0.0};
};

bool Viewer::init() {
    Diagnostics diags;
    format::checkDataDirs(o_.dataDirs, diags); // a typo in a folder name is a warning (PPR015)
    for (const std::string& d : o_.dataDirs) {
        paths_.append(format::SearchPaths::forDataDir(d));
    }
    paths_.append(format::SearchPaths::defaults());
    effects::registerBuiltins(registries_);
    deferred::registerDeferredClasses(registries_);
    for (const std::string& s : o_.sets) {
        runtime::ParamOverride po;
        std::string problem;
        if (!runtime::parseOverride(s, po, problem)) {
            diags.error("PPR007", SourceLocation{"--set", 0, 0}, problem);
        }
        overrides_.push_back(po);
    }
    if (isScene()) {
        // Stands for the rendered image (size, type, encoding): F16 as `ppfx render` writes its output from.
        input_ = image::Image::allocate(o_.sceneWidth, o_.sceneHeight, 4, image::PixelType::F16,
                                        image::Encoding::Srgb);
        std::cerr << formatDiagnostics(diags);
        return !diags.hasErrors();
    }
    std::optional<image::Image> img = image::readImage(inputPath_, diags);
    if (!img || diags.hasErrors()) {
        std::cerr << formatDiagnostics(diags);
        return false;
    }
    input_ = std::move(*img);
    std::cerr << formatDiagnostics(diags); // the warnings
    return true;
}

bool Viewer::isScene() const {
    const std::string ext = fs::path(inputPath_).extension().string();
    return ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB";
}

void Viewer::renderChain() {
    runtime::ChainInstance* inst = session_->instance();
    if (inst == nullptr) {
        output_ = inputTexture();
        return;
    }
    Diagnostics diags;
    inst->setProfiling(true); // per-pass times for the panel
    for (std::size_t i = 0; i < inst->chain().passes.size(); ++i) {
        inst->setBypassed(i, bypassed_.count(static_cast<int>(i)) != 0); // survives reloads
    }
    const auto t0 = std::chrono::steady_clock::now();
    output_ = inst->render(inputTexture(), frameTime(frame_, o_.fps, o_.seed), diags);
    glFinish();
    renderMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (output_ == 0) {
        output_ = inputTexture();
    }
}

void Viewer::drawView() {
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
    glDisable(GL_BLEND);
    const float fit = std::min(static_cast<float>(w) / input_.width, static_cast<float>(h) / input_.height);
    const float zoom = zoom_ > 0.0f ? zoom_ : fit;
    // The divider follows the mouse while the left button holds it (grabbed within 6 pixels).
    double mx = 0.0;
    double my = 0.0;
    glfwGetCursorPos(window_, &mx, &my);
    const bool button = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool overUi = ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse;
    if (button && !overUi && split_ > 0.0f && (dragging_ || std::abs(mx - split_ * w) < 6.0)) {
        dragging_ = true;
        split_ = std::clamp(static_cast<float>(mx) / static_cast<float>(w), 0.001f, 1.0f);
    } else if (!button) {
        dragging_ = false;
    }
    const glm::vec2 offset = glm::vec2(w - input_.width * zoom, h - input_.height * zoom) * 0.5f + pan_;
    const gpu::Program& p = *view_;
    glUseProgram(p.get());
    auto uniform = [&](const char* n) { return glGetUniformLocation(p.get(), n); };
    glBindTextureUnit(0, inputTexture());
    glBindTextureUnit(1, output_);
    glProgramUniform1i(p.get(), uniform("uBefore"), 0);
    glProgramUniform1i(p.get(), uniform("uAfter"), 1);
    const bool inLinear = input_.encoding == image::Encoding::Linear;
    bool outLinear = inLinear;
    if (runtime::ChainInstance* inst = session_->instance();
        inst != nullptr && inst->plan().outputStep >= 0) {
        const auto& st = inst->plan().steps[static_cast<std::size_t>(inst->plan().outputStep)];
        outLinear = st.space == plan::Space::Linear;
    }
    glProgramUniform1i(p.get(), uniform("uBeforeLinear"), inLinear ? 1 : 0);
    glProgramUniform1i(p.get(), uniform("uAfterLinear"), outLinear ? 1 : 0);
    glProgramUniform1f(p.get(), uniform("uSplit"), split_ * static_cast<float>(w));
    glProgramUniform1f(p.get(), uniform("uZoom"), zoom);
    glProgramUniform2f(p.get(), uniform("uOffset"), offset.x, offset.y);
    glProgramUniform2f(p.get(), uniform("uWindow"), static_cast<float>(w), static_cast<float>(h));
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    // The probe: the image pixel under the cursor, top-left origin as in files.
    double cx = 0.0;
    double cy = 0.0;
    glfwGetCursorPos(window_, &cx, &cy);
    const float px = (static_cast<float>(cx) - offset.x) / zoom;
    const float py = (static_cast<float>(h - cy) - offset.y) / zoom;
    if (px >= 0.0f && py >= 0.0f && px < input_.width && py < input_.height) {
        probeX_ = static_cast<int>(px);
        probeY_ = input_.height - 1 - static_cast<int>(py);
        probeIn_ = texel(inputTexture(), static_cast<int>(px), static_cast<int>(py));
        probeOut_ = texel(output_, static_cast<int>(px), static_cast<int>(py));
    } else {
        probeX_ = probeY_ = -1;
    }
}

bool Viewer::beginPanel(const char* name, const PanelRect& r, bool* open, ImGuiWindowFlags flags) {
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
    const bool shown = ImGui::Begin(name, open,
                                    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                        ImGuiWindowFlags_NoSavedSettings | flags);
    meter_.begin(name);
    return shown;
}

void Viewer::endPanel() {
    panels_.push_back(meter_.end());
    ImGui::End();
}

void Viewer::text(const std::string& line) {
    ImGui::TextUnformatted(line.c_str());
    meter_.text(line);
}

std::string Viewer::messages() const {
    std::string m;
    if (!session_->errors().empty()) {
        m += "Reload failed, showing the last good chain:\n" + session_->errors();
    }
    if (!dropErrors_.empty()) {
        m += "Could not open the dropped file:\n" + dropErrors_;
    }
    if (!saveErrors_.empty()) {
        m += "Not saved:\n" + saveErrors_;
    }
    return m;
}

// The panels' places follow from the window's size and from what their contents asked for in the frame
// before (PanelLayout.h); the first frame uses estimates.
PanelLayout Viewer::layoutPanels() const {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    PanelNeeds needs = needs_;
    needs.sceneHeight = scene_ ? needs_.sceneHeight : 0.0f;
    needs.messagesHeight = messages().empty() ? 0.0f : needs_.messagesHeight;
    needs.helpHeight = showHelp_ ? needs_.helpHeight : 0.0f;
    return PanelLayout::compute(display.x, display.y, needs);
}

void Viewer::measureNeeds() {
    for (const PanelRecord& r : panels_) {
        if (r.name == "Chain" || r.name == "Probe") {
            leftWants_[r.name == "Chain" ? 0 : 1] = r.wantWidth;
            if (r.name == "Probe") {
                needs_.probeHeight = r.wantHeight;
            }
        } else if (r.name == "Scene") {
            needs_.sceneWidth = r.wantWidth;
            needs_.sceneHeight = r.wantHeight;
        } else if (r.name == "Messages") {
            needs_.messagesHeight = r.wantHeight;
        } else if (r.name == "Keys") {
            needs_.helpWidth = r.wantWidth;
            needs_.helpHeight = r.wantHeight;
        }
    }
    needs_.leftWidth = std::max(leftWants_[0], leftWants_[1]);
}

void Viewer::drawUi() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const PanelLayout layout = layoutPanels();
    panels_.clear();
    drawChainPanel(layout.chain);
    drawProbePanel(layout.probe);
    if (scene_) {
        drawSceneUi(layout.scene);
    }
    if (const std::string m = messages(); !m.empty()) {
        ImGui::SetNextWindowBgAlpha(0.85f);
        beginPanel("Messages", layout.messages);
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", m.c_str()); // wrapped: never cut off
        ImGui::PopStyleColor();
        endPanel();
    }
    if (showHelp_) {
        beginPanel("Keys", layout.help, &showHelp_);
        for (const char* line : {"F1 this help", "Space play/pause", "Right step one frame",
                                 "Left back one frame", "+/- zoom (nearest texels when magnified)", "0 fit",
                                 "arrows with Shift: pan", "S toggle the before/after split", "Esc quit"}) {
            text(line);
        }
        endPanel();
    }
    measureNeeds();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Viewer::drawChainPanel(const PanelRect& r) {
    runtime::ChainInstance* inst = session_->instance();
    beginPanel("Chain", r);
    // Widgets end where the widest label begins, so every label fits whatever width the panel gets.
    std::vector<std::string> labels = {"frame", "split", "enabled"};
    if (inst != nullptr) {
        for (const runtime::LoadedPass& lp : inst->chain().passes) {
            for (const auto& [name, value] : lp.params.all()) {
                labels.push_back(name);
            }
        }
    }
    ImGui::PushItemWidth(-PanelMeter::labelRoom(labels));
    text(fs::path(inputPath_).filename().string());
    char line[96];
    std::snprintf(line, sizeof line, "frame %lld, t = %.3f s", frame_, static_cast<double>(frame_) / o_.fps);
    text(line);
    std::snprintf(line, sizeof line, "render %.2f ms", renderMs_);
    text(line);
    if (ImGui::Button(playing_ ? "Pause" : "Play")) {
        playing_ = !playing_;
    }
    meter_.button("Pause");
    ImGui::SameLine();
    if (ImGui::Button("Step")) {
        ++frame_;
    }
    meter_.button("Step");
    int f = static_cast<int>(frame_);
    if (ImGui::SliderInt("frame", &f, 0, 1000)) {
        frame_ = f;
    }
    meter_.labelled("frame", 120.0f);
    ImGui::SliderFloat("split", &split_, 0.0f, 1.0f);
    meter_.labelled("split", 120.0f);
    if (inst != nullptr) {
        for (const plan::Step& st : inst->plan().steps) {
            if (st.kind == plan::StepKind::Pass) {
                drawPass(*inst, st);
            }
        }
    }
    ImGui::PopItemWidth();
    endPanel();
}

void Viewer::drawPass(runtime::ChainInstance& inst, const plan::Step& st) {
    runtime::LoadedPass& lp = inst.chain().passes[static_cast<std::size_t>(st.pass)];
    const std::size_t si = static_cast<std::size_t>(&st - inst.plan().steps.data());
    const double ms = si < inst.stepMilliseconds().size() ? inst.stepMilliseconds()[si] : 0.0;
    char timing[32];
    std::snprintf(timing, sizeof timing, "  %.2f ms", ms);
    const std::string header =
        std::to_string(st.pass) + " " + lp.name() + timing + "###pass" + std::to_string(st.pass);
    const bool open = ImGui::CollapsingHeader(header.c_str());
    meter_.header(header);
    if (!open) {
        return;
    }
    ImGui::PushID(st.pass);
    text(std::to_string(st.width) + "x" + std::to_string(st.height) + " " +
         format::textureFormatName(st.format));
    bool on = bypassed_.count(st.pass) == 0;
    if (ImGui::Checkbox("enabled", &on)) {
        if (on) {
            bypassed_.erase(st.pass);
        } else {
            bypassed_.insert(st.pass);
        }
    }
    meter_.labelled("enabled", 0.0f);
    for (const auto& [name, value] : lp.params.all()) {
        const int n = format::componentCount(value.type);
        if (value.type == format::ParamType::Texture || n > 4 || format::isIntegerType(value.type)) {
            continue;
        }
        float v[4] = {0, 0, 0, 0};
        for (int k = 0; k < n; ++k) {
            v[k] = static_cast<float>(value.values[static_cast<std::size_t>(k)]);
        }
        // The material's Min/Max/Step annotations, when it has them, shape the widget.
        const format::ParameterDef* def = lp.material->find(name);
        float lo = 0.0f;
        float hi = 0.0f;
        float speed = 0.01f;
        if (def != nullptr && def->minValue && def->maxValue) {
            lo = static_cast<float>(*def->minValue);
            hi = static_cast<float>(*def->maxValue);
            speed = (hi - lo) / 200.0f;
        }
        if (def != nullptr && def->step) {
            speed = static_cast<float>(*def->step);
        }
        const bool changed = ImGui::DragScalarN(name.c_str(), ImGuiDataType_Float, v, n, speed,
                                                lo < hi ? &lo : nullptr, lo < hi ? &hi : nullptr);
        meter_.labelled(name, 48.0f * static_cast<float>(n));
        if (changed) {
            session_->edit(st.pass, name, std::vector<double>(v, v + n));
        }
    }
    const bool passEdited = std::any_of(session_->tuning().edits.begin(), session_->tuning().edits.end(),
                                        [&](const auto& e) { return e.first.first == st.pass; });
    if (passEdited) {
        if (ImGui::Button("Save to file")) {
            saveEdits();
        }
        meter_.button("Save to file");
    }
    ImGui::PopID();
}

void Viewer::drawProbePanel(const PanelRect& r) {
    beginPanel("Probe", r);
    if (probeX_ < 0) {
        text("move the cursor over the image");
    } else {
        char line[128];
        std::snprintf(line, sizeof line, "pixel %d, %d", probeX_, probeY_);
        text(line);
        std::snprintf(line, sizeof line, "in  %.6g %.6g %.6g %.6g", probeIn_[0], probeIn_[1], probeIn_[2],
                      probeIn_[3]);
        text(line);
        std::snprintf(line, sizeof line, "out %.6g %.6g %.6g %.6g", probeOut_[0], probeOut_[1], probeOut_[2],
                      probeOut_[3]);
        text(line);
        if (!finiteAll(probeIn_) || !finiteAll(probeOut_)) {
            text(std::string("NaN/Inf in the ") + (finiteAll(probeIn_) ? "output" : "input") + "!");
        }
    }
    endPanel();
}

// Files dropped onto the window: chains are appended, an image or a scene replaces the input. What cannot be
// opened is reported in the overlay and changes nothing.
void Viewer::onDrop(const std::vector<std::string>& paths) {
    Diagnostics diags;
    dropErrors_.clear();
    for (const std::string& p : paths) {
        const std::string ext = fs::path(p).extension().string();
        if (ext == ".pp" || ext == ".PP") {
            chains_.push_back(p);
            rebuildSession();
        } else if (!openInput(p, diags)) {
            dropErrors_ += formatDiagnostics(diags);
            diags = Diagnostics();
        }
    }
}

bool Viewer::openInput(const std::string& path, Diagnostics& diags) {
    const std::string previous = inputPath_;
    inputPath_ = path;
    if (isScene()) {
        std::unique_ptr<SceneSource> s =
            SceneSource::load(path, o_.sr, o_.sceneWidth, o_.sceneHeight, paths_, diags);
        if (!s) {
            inputPath_ = previous;
            return false;
        }
        scene_ = std::move(s);
        input_ = image::Image::allocate(o_.sceneWidth, o_.sceneHeight, 4, image::PixelType::F16,
                                        scene_->displayEncoded() ? image::Encoding::Srgb
                                                                 : image::Encoding::Linear);
        sceneTex_ = scene_->render(frameTime(frame_, o_.fps, o_.seed));
    } else {
        std::optional<image::Image> img = image::readImage(path, diags);
        if (!img) {
            inputPath_ = previous;
            return false;
        }
        scene_.reset();
        input_ = std::move(*img);
        inputTex_ = gpu::uploadImage(input_);
    }
    rebuildSession();
    return true;
}

void Viewer::rebuildSession() {
    // What was tuned (the script's `set`, unsaved edits) stays; passes keep their indices when a chain is
    // appended.
    Tuning tuning = session_ ? session_->tuning() : Tuning{overrides_, {}};
    session_ = std::make_unique<ChainSession>(chains_, std::move(tuning), paths_, registries_, o_.seed);
    session_->build(input_.width, input_.height, input_.encoding); // a failure shows in the overlay
}

// Writes every edited value where it comes from: the element that set it (ParameterSaver.h) or, for a value a
// class pushes, the class's attribute in the .pp (ControllerSaver.h). What cannot be saved is reported in the
// overlay and stays tuned. The watcher then reloads the changed files, which now hold the tuned values.
bool Viewer::saveEdits() {
    saveErrors_.clear();
    runtime::ChainInstance* inst = session_->instance();
    if (inst == nullptr) {
        return true;
    }
    const runtime::LoadedChain& chain = inst->chain();
    Diagnostics diags;
    std::vector<EditKey> held;
    std::map<int, std::vector<EditKey>> pushed; // by controller
    for (const auto& [key, values] : session_->tuning().edits) {
        const auto pass = static_cast<std::size_t>(key.first);
        const runtime::ParamValue* v =
            pass < chain.passes.size() ? chain.passes[pass].params.find(key.second) : nullptr;
        if (v != nullptr && v->pushedBy >= 0) {
            pushed[v->pushedBy].push_back(key);
        } else if (v != nullptr && saveParameter(key.second, *v, diags)) {
            held.push_back(key);
        }
    }
    // Classes lower in a file first: an element added to one moves the lines below it, not those above.
    std::vector<int> order;
    for (const auto& [k, edits] : pushed) {
        order.push_back(k);
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const SourceLocation& x = chain.controllers[static_cast<std::size_t>(a)].location;
        const SourceLocation& y = chain.controllers[static_cast<std::size_t>(b)].location;
        return std::tie(x.file, y.line) < std::tie(y.file, x.line);
    });
    const ControllerSaver saver(chain);
    for (int k : order) {
        const std::vector<EditKey> saved = saver.save(k, pushed[k], diags);
        held.insert(held.end(), saved.begin(), saved.end());
    }
    for (const EditKey& key : held) {
        session_->forgetEdit(key);
    }
    saveErrors_ = formatDiagnostics(diags);
    if (!saveErrors_.empty()) {
        std::cerr << saveErrors_;
    }
    return !diags.hasErrors();
}

void Viewer::drawSceneUi(const PanelRect& r) {
    beginPanel("Scene", r);
    std::vector<std::string> labels = {"GBuffer view"};
    for (const deferred::RendererPassDef& p : scene_->definition().passes) {
        labels.push_back(p.type->name);
    }
    ImGui::PushItemWidth(-PanelMeter::labelRoom(labels));
    text("right drag: orbit, wheel: distance");
    bool changed = false;
    for (deferred::RendererPassDef& p : scene_->definition().passes) {
        if (p.type->name == "GBufferDebug") {
            continue; // the view combo below drives it
        }
        bool on = p.enabled;
        if (ImGui::Checkbox(p.type->name.c_str(), &on)) {
            p.enabled = on;
            changed = true;
        }
        meter_.labelled(p.type->name, 0.0f);
    }
    const std::string current = scene_->debugView().empty() ? "image" : scene_->debugView();
    const bool open = ImGui::BeginCombo("GBuffer view", current.c_str());
    meter_.labelled("GBuffer view", 120.0f);
    if (open) {
        if (ImGui::Selectable("image", scene_->debugView().empty())) {
            scene_->setDebugView("");
            changed = true;
        }
        for (const deferred::GBufferView& v : deferred::gbufferViews()) {
            if (ImGui::Selectable(v.name.c_str(), scene_->debugView() == v.name)) {
                scene_->setDebugView(v.name);
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    for (const deferred::PassTiming& t : scene_->renderer().timings()) {
        char line[64];
        std::snprintf(line, sizeof line, "%-12s %.2f ms", t.type.c_str(), t.milliseconds);
        text(line);
    }
    ImGui::PopItemWidth();
    endPanel();
    if (changed) {
        Diagnostics diags;
        if (!scene_->apply(diags)) {
            std::cerr << formatDiagnostics(diags); // the previous renderer stays
        }
    }
}

void Viewer::orbitInput() {
    double x = 0.0;
    double y = 0.0;
    glfwGetCursorPos(window_, &x, &y);
    const bool overUi = ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse;
    OrbitCamera& o = scene_->orbit();
    if (glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS && !overUi) {
        if (orbiting_) {
            o.yaw -= static_cast<float>(x - lastCursor_.x) * 0.01f;
            o.pitch = std::clamp(o.pitch + static_cast<float>(y - lastCursor_.y) * 0.01f, -1.5f, 1.5f);
            o.moved = true;
        }
        orbiting_ = true;
    } else {
        orbiting_ = false;
    }
    if (!overUi && ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().MouseWheel != 0.0f) {
        o.distance *= std::pow(0.9f, ImGui::GetIO().MouseWheel);
        o.moved = true;
    }
    lastCursor_ = glm::dvec2(x, y);
}

void Viewer::handleKeys() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard) {
        return;
    }
    // Edges of GLFW key states (ImGui 1.86 names only its navigation keys).
    auto pressed = [&](int key) {
        const bool down = glfwGetKey(window_, key) == GLFW_PRESS;
        bool& was = keys_[key];
        const bool edge = down && !was;
        was = down;
        return edge;
    };
    const bool shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    if (pressed(GLFW_KEY_F1)) {
        showHelp_ = !showHelp_;
    }
    if (pressed(GLFW_KEY_SPACE)) {
        playing_ = !playing_;
    }
    if (pressed(GLFW_KEY_RIGHT)) {
        if (shift) {
            pan_.x -= 32.0f;
        } else {
            ++frame_;
        }
    }
    if (pressed(GLFW_KEY_LEFT)) {
        if (shift) {
            pan_.x += 32.0f;
        } else {
            frame_ = std::max(0LL, frame_ - 1);
        }
    }
    if (pressed(GLFW_KEY_UP) && shift) {
        pan_.y -= 32.0f;
    }
    if (pressed(GLFW_KEY_DOWN) && shift) {
        pan_.y += 32.0f;
    }
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    const float fit = std::min(static_cast<float>(w) / input_.width, static_cast<float>(h) / input_.height);
    if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) {
        zoom_ = (zoom_ > 0.0f ? zoom_ : fit) * 2.0f;
    }
    if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) {
        zoom_ = (zoom_ > 0.0f ? zoom_ : fit) * 0.5f;
    }
    if (pressed(GLFW_KEY_0)) {
        zoom_ = 0.0f;
        pan_ = glm::vec2(0.0f);
    }
    if (pressed(GLFW_KEY_S)) {
        split_ = split_ > 0.0f ? 0.0f : 0.5f;
    }
    if (pressed(GLFW_KEY_ESCAPE)) {
        glfwSetWindowShouldClose(window_, 1);
    }
}

void Viewer::frame() {
    glfwPollEvents();
    const double now = glfwGetTime();
    if (now - lastPoll_ > 0.2) { // five polls a second: an edit shows within a quarter second
        lastPoll_ = now;
        session_->reloadIfChanged();
    }
    if (scene_) {
        orbitInput();
        sceneTex_ = scene_->render(frameTime(frame_, o_.fps, o_.seed));
    }
    renderChain();
    drawView();
    drawUi();
    handleKeys();
    glfwSwapBuffers(window_);
}

// The chain's output as `ppfx apply --frame N` writes it: a separate instance planned for the file's type and
// encoding, so the screenshot is the same computation as the command line's, not a capture of the window.
bool Viewer::screenshot(const std::string& path, Diagnostics& diags) {
    if (!image::isSupportedExtension(path)) {
        diags.error("PPI005", SourceLocation{path, 0, 0},
                    "unsupported screenshot file type (use .png, .jpg, .exr, .hdr, .tif)");
        return false;
    }
    const image::PixelType sceneType = image::defaultOutputType(path, input_.type);
    if (scene_ && session_->chainFiles().empty()) {
        // The rendered image as `ppfx render -o` writes it: RGB, encoded for the file's convention.
        const image::Image out = deferred::readRgbForFile(sceneTex_, input_.width, input_.height,
                                                          input_.encoding, sceneType, plan::kDitherAmplitude);
        image::WriteOptions wo;
        wo.type = sceneType;
        return image::writeImageAtomic(out, path, diags, wo);
    }
    // The chain as tuned (the script's `set` and the edits), planned for the file as `ppfx apply` plans it.
    std::optional<runtime::LoadedChain> chain = session_->loadTuned(diags);
    if (!chain) {
        return false;
    }
    const image::PixelType outType = image::defaultOutputType(path, input_.type);
    plan::PlanOptions po;
    po.outputType = outType;
    const image::Encoding fileEnc = image::fileEncoding(outType);
    po.outputSpace = fileEnc == image::Encoding::Srgb ? plan::Space::Srgb : plan::Space::Linear;
    // Scenes as `ppfx render` (RGB); images as `ppfx apply`.
    const int channels = scene_ ? 3 : runtime::outputChannels(*chain, input_.channels, path);
    std::unique_ptr<runtime::ChainInstance> inst =
        runtime::ChainInstance::create(std::move(*chain), registries_, paths_, o_.seed, diags);
    if (!inst || !inst->prepare(input_.width, input_.height, input_.encoding, po, diags)) {
        return false;
    }
    std::optional<image::Image> out =
        inst->run(inputTexture(), frameTime(frame_, o_.fps, o_.seed), channels, outType, fileEnc, diags);
    if (!out) {
        return false;
    }
    image::WriteOptions wo;
    wo.type = outType;
    return image::writeImageAtomic(*out, path, diags, wo);
}

// The panels' rectangles and the labels cut off, as JSON. Two frames first: the layout follows what the
// contents asked for in the frame before.
bool Viewer::writeLayout(const std::string& path, Diagnostics& diags) {
    frame();
    frame();
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    nlohmann::json panels = nlohmann::json::array();
    bool clipped = false;
    for (const PanelRecord& r : panels_) {
        panels.push_back({{"name", r.name},
                          {"x", r.x},
                          {"y", r.y},
                          {"width", r.w},
                          {"height", r.h},
                          {"clippedLabels", r.clipped}});
        clipped = clipped || !r.clipped.empty();
    }
    const nlohmann::json j{
        {"window", {display.x, display.y}}, {"panels", panels}, {"anyLabelClipped", clipped}};
    std::ofstream out(path);
    out << j.dump(2) << "\n";
    if (!out) {
        diags.error("PPR011", SourceLocation{path, 0, 0}, "cannot write the layout");
        return false;
    }
    return true;
}

// Resizes the window as a user would, and renders until the window system has done it.
bool Viewer::resize(int width, int height, const SourceLocation& where, Diagnostics& diags) {
    if (width <= 0 || height <= 0) {
        diags.error("PPR011", where, "resize takes a positive width and height");
        return false;
    }
    glfwSetWindowSize(window_, width, height);
    const double start = glfwGetTime();
    int w = 0;
    int h = 0;
    do {
        frame();
        glfwGetWindowSize(window_, &w, &h);
    } while ((w != width || h != height) && glfwGetTime() - start < 2.0);
    if (w != width || h != height) {
        diags.error("PPR011", where,
                    "the window system kept the window at " + std::to_string(w) + "x" + std::to_string(h));
        return false;
    }
    frame();
    return true;
}

bool Viewer::runScript(Diagnostics& diags) {
    std::optional<std::vector<ScriptCommand>> script = readScript(o_.script, diags);
    if (!script) {
        return false;
    }
    for (const ScriptCommand& c : *script) {
        const SourceLocation where{o_.script, c.line, 1};
        if (c.verb == "frames") {
            const int n = std::max(0, std::atoi(c.args[0].c_str()));
            for (int i = 0; i < n; ++i) {
                ++frame_;
                frame();
            }
        } else if (c.verb == "screenshot") {
            if (!screenshot(c.args[0], diags)) {
                return false;
            }
        } else if (c.verb == "copy") {
            std::error_code ec;
            fs::copy_file(c.args[0], c.args[1], fs::copy_options::overwrite_existing, ec);
            if (ec) {
                diags.error("PPR011", where, "copy failed: " + ec.message());
                return false;
            }
        } else if (c.verb == "wait-reload") {
            const double limit = c.args.empty() ? 2.0 : std::atof(c.args[0].c_str());
            const int before = session_->reloads();
            const double start = glfwGetTime();
            while (session_->reloads() == before && glfwGetTime() - start < limit) {
                frame();
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
            frame();
            lastWaitMs_ = (glfwGetTime() - start) * 1000.0; // from the edit to a frame of the reloaded chain
        } else if (c.verb == "status") {
            nlohmann::json j{{"frame", frame_},
                             {"input", inputPath_},
                             {"chains", chains_},
                             {"dropErrors", dropErrors_},
                             {"lastReloadMs", lastWaitMs_},
                             {"size", {input_.width, input_.height}},
                             {"reloads", session_->reloads()},
                             {"failedReloads", session_->failedReloads()},
                             {"overlay", session_->errors()},
                             {"saveErrors", saveErrors_},
                             {"unsavedEdits", session_->tuning().edits.size()},
                             {"watched", session_->watchedFiles()}};
            std::ofstream(c.args[0]) << j.dump(2) << "\n";
        } else if (c.verb == "probe") {
            const int x = std::atoi(c.args[0].c_str());
            const int y = std::atoi(c.args[1].c_str());
            if (x < 0 || y < 0 || x >= input_.width || y >= input_.height) {
                diags.error("PPR011", where, "probe position outside the image");
                return false;
            }
            const int gy = input_.height - 1 - y; // textures are bottom-up
            const auto in = texel(inputTexture(), x, gy);
            const auto out = texel(output_, x, gy);
            auto values = [](const std::array<float, 4>& v) {
                nlohmann::json a = nlohmann::json::array();
                for (float f : v) {
                    a.push_back(std::isfinite(f)
                                    ? nlohmann::json(f)
                                    : nlohmann::json(std::isnan(f) ? "NaN" : (f > 0 ? "Inf" : "-Inf")));
                }
                return a;
            };
            nlohmann::json j{{"x", x},
                             {"y", y},
                             {"input", values(in)},
                             {"output", values(out)},
                             {"inputFinite", finiteAll(in)},
                             {"outputFinite", finiteAll(out)}};
            std::ofstream(c.args[2]) << j.dump(2) << "\n";
        } else if (c.verb == "set") {
            runtime::ParamOverride po;
            std::string problem;
            // As one more --set: the chain reloads with it, so a class attribute reaches the passes too.
            if (!runtime::parseOverride(c.args[0], po, problem) || !session_->addOverride(po, diags)) {
                diags.error("PPR011", where, problem.empty() ? "the override did not apply" : problem);
                return false;
            }
            frame();
        } else if (c.verb == "gbuffer-view" || c.verb == "pass") {
            if (!scene_) {
                diags.error("PPR011", where, "'" + c.verb + "' needs a glTF scene as the input");
                return false;
            }
            if (c.verb == "gbuffer-view") {
                const bool image = c.args[0] == "image";
                if (!image && deferred::findGBufferView(c.args[0]) == nullptr) {
                    diags.error("PPR011", where, "no GBuffer view '" + c.args[0] + "'");
                    return false;
                }
                scene_->setDebugView(image ? "" : c.args[0]);
            } else {
                bool found = false;
                for (deferred::RendererPassDef& p : scene_->definition().passes) {
                    if (p.type->name == c.args[0]) {
                        p.enabled = c.args[1] == "on";
                        found = true;
                    }
                }
                if (!found || (c.args[1] != "on" && c.args[1] != "off")) {
                    diags.error("PPR011", where,
                                "the scene-renderer file has no pass '" + c.args[0] +
                                    "', or the state is not on/off");
                    return false;
                }
            }
            if (!scene_->apply(diags)) {
                return false;
            }
            frame();
        } else if (c.verb == "edit") {
            // As a widget edit: PASS.PARAM=VALUES, the value keeps its origin so `save` can write it back.
            const std::string& a = c.args[0];
            const auto dot = a.find('.');
            const auto eq = a.find('=');
            runtime::ChainInstance* inst = session_->instance();
            if (dot == std::string::npos || eq == std::string::npos || eq < dot || inst == nullptr) {
                diags.error("PPR011", where, "edit takes PASS.PARAM=VALUES with a pass number");
                return false;
            }
            const std::size_t pass = static_cast<std::size_t>(std::atoi(a.substr(0, dot).c_str()));
            const std::string name = a.substr(dot + 1, eq - dot - 1);
            const runtime::ParamValue* v =
                pass < inst->chain().passes.size() ? inst->chain().passes[pass].params.find(name) : nullptr;
            std::vector<double> values;
            std::string problem;
            if (v == nullptr || !format::parseValues(a.substr(eq + 1), v->type, values, problem)) {
                diags.error("PPR011", where, "no such parameter, or a bad value: " + problem);
                return false;
            }
            session_->edit(static_cast<int>(pass), name, values); // keeps the value's origin and pushedBy
            frame();
        } else if (c.verb == "drop") {
            onDrop({c.args[0]});
            frame();
        } else if (c.verb == "bypass") {
            const int pass = std::atoi(c.args[0].c_str());
            if (c.args[1] == "on") {
                bypassed_.insert(pass);
            } else if (c.args[1] == "off") {
                bypassed_.erase(pass);
            } else {
                diags.error("PPR011", where, "bypass takes a pass number and on or off");
                return false;
            }
            frame();
        } else if (c.verb == "save") {
            saveEdits(); // what cannot be saved is in the overlay (status: saveErrors), as in the window
        } else if (c.verb == "layout") {
            if (!writeLayout(c.args[0], diags)) {
                return false;
            }
        } else if (c.verb == "resize") {
            if (!resize(std::atoi(c.args[0].c_str()), std::atoi(c.args[1].c_str()), where, diags)) {
                return false;
            }
        } else if (c.verb == "quit") {
            break;
        }
    }
    return true;
}

int Viewer::run() {
    if (!init()) {
        return kExitErrors;
    }
    if (glfwInit() == 0) {
        std::cerr << "ppfx-view: error[PPG001]: cannot open a window (no display? run under xvfb-run)\n";
        return kExitNoGpu;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    const bool scripted = !o_.script.empty() || !o_.screenshot.empty();
    window_ = glfwCreateWindow(o_.windowWidth, o_.windowHeight, ("ppfx-view " + o_.input).c_str(), nullptr,
                               nullptr);
    if (window_ == nullptr) {
        std::cerr << "ppfx-view: error[PPG002]: no OpenGL 4.5 core window\n";
        glfwTerminate();
        return kExitNoGpu;
    }
    glfwMakeContextCurrent(window_);
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        static_cast<Viewer*>(glfwGetWindowUserPointer(w))
            ->onDrop(std::vector<std::string>(paths, paths + count));
    });
    glfwSwapInterval(scripted ? 0 : 1);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini files left in the user's folder
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 450");
    int rc = 0;
    {
        Diagnostics diags;
        auto vs =
            shader::preprocessShader(*format::resolveFile("common/fullscreen.vert", "", paths_.shaderRoots),
                                     shader::Stage::Vertex, {}, paths_, diags);
        auto fsrc = shader::preprocessShader(*format::resolveFile("viewer/view.frag", "", paths_.shaderRoots),
                                             shader::Stage::Fragment, {}, paths_, diags);
        if (vs && fsrc) {
            view_ = gpu::Program::build(*vs, *fsrc, diags);
        }
        vao_ = gpu::createVertexArray();
        if (isScene()) {
            scene_ = SceneSource::load(inputPath_, o_.sr, o_.sceneWidth, o_.sceneHeight, paths_, diags);
            if (!scene_) {
                std::cerr << formatDiagnostics(diags);
                rc = kExitErrors;
            } else {
                input_.encoding = scene_->displayEncoded() ? image::Encoding::Srgb : image::Encoding::Linear;
                sceneTex_ = scene_->render(frameTime(0, o_.fps, o_.seed));
            }
        } else {
            inputTex_ = gpu::uploadImage(input_);
        }
        session_ =
            std::make_unique<ChainSession>(chains_, Tuning{overrides_, {}}, paths_, registries_, o_.seed);
        const bool built = rc == 0 && session_->build(input_.width, input_.height, input_.encoding);
        if (rc != 0) {
            // the scene did not load: reported above
        } else if (!view_ || (scripted && !built)) {
            std::cerr << formatDiagnostics(diags) << session_->errors();
            rc = kExitErrors;
        } else if (!o_.script.empty()) {
            frame();
            if (!runScript(diags)) {
                rc = kExitErrors;
            }
            std::cerr << formatDiagnostics(diags);
        } else if (!o_.screenshot.empty()) {
            frame(); // frame 0
            for (int i = 1; i < o_.frames; ++i) {
                ++frame_;
                frame();
            }
            if (!screenshot(o_.screenshot, diags)) {
                rc = kExitErrors;
            }
            std::cerr << formatDiagnostics(diags);
        } else {
            while (glfwWindowShouldClose(window_) == 0) {
                frame();
                if (playing_) {
                    ++frame_;
                }
            }
        }
        session_.reset();
        scene_.reset();
        inputTex_.reset();
        view_.reset();
        vao_.reset();
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    // Everything of ours is gone now: the leak check runs here, before the window system's teardown. Mesa's
    // GLX driver leaks 112 bytes in glfwTerminate and unloads itself, which leaves nothing to name in a
    // report or in a suppression (docs/robustness.md, "Sanitizers").
    ppfx::checkLeaksBeforeExit();
    glfwDestroyWindow(window_);
    glfwTerminate();
    return rc;
}

} // namespace

int runViewer(const ViewerOptions& options) {
    Viewer v(options);
    return v.run();
}

} // namespace ppfx::viewer
