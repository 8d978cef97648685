#include "renderer/PlanReport.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace ppfx::deferred {

namespace {

std::string mebibytes(std::size_t bytes) {
    char s[32];
    std::snprintf(s, sizeof s, "%.2f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return s;
}

const PassTiming* timingOf(const SceneRenderer* r, const std::string& type) {
    if (r == nullptr) {
        return nullptr;
    }
    for (const PassTiming& t : r->timings()) {
        if (t.type == type) {
            return &t;
        }
    }
    return nullptr;
}

std::string summaryOf(const SceneRenderer* r, const std::string& type) {
    if (r == nullptr) {
        return {};
    }
    for (const auto& [t, s] : r->summaries()) {
        if (t == type) {
            return s;
        }
    }
    return {};
}

} // namespace

std::string planReportText(const RenderPlan& plan, const SceneRenderer* renderer) {
    std::ostringstream o;
    const SceneFeatures& f = plan.features;
    o << "scene: " << f.drawnInstances << " mesh instances, " << f.lights() << " lights (" << f.pointLights
      << " point, " << f.spotLights << " spot, " << f.directionalLights << " directional";
    if (f.skippedLights > 0) {
        o << "; " << f.skippedLights << " black or zero-intensity left out";
    }
    o << "), self-illumination " << (f.selfIllumination ? "yes" : "no") << ", glow "
      << (f.glow ? "yes" : "no") << ", environment " << (f.environment ? "yes" : "no") << "\n";
    o << "image: " << plan.width << "x" << plan.height << ", GBuffer " << gbufferPrecisionName(plan.precision)
      << "\n";
    o << "passes:\n";
    for (const PassPlan& p : plan.passes) {
        if (p.runs) {
            o << "  run   " << p.type;
            if (const PassTiming* t = timingOf(renderer, p.type)) {
                char ms[64];
                std::snprintf(ms, sizeof ms, "  %.3f ms", t->milliseconds);
                if (t->wallMilliseconds > 0.0) {
                    std::snprintf(ms, sizeof ms, "  %.3f ms (wall %.3f ms)", t->milliseconds, t->wallMilliseconds);
                }
                o << ms;
            }
            o << "\n";
            for (const std::string& v : p.variants) {
                o << "          variant " << v << "\n";
            }
            for (const TargetSpec& t : p.targets) {
                o << "          target  " << t.name << " " << t.width << "x" << t.height << " " << t.format
                  << " " << mebibytes(t.bytes) << "\n";
            }
            if (std::string s = summaryOf(renderer, p.type); !s.empty()) {
                o << "          " << s << "\n";
            }
        } else {
            o << "  skip  " << p.type << ": " << p.reason << "\n";
        }
    }
    o << "shared targets:\n";
    for (const TargetSpec& t : plan.shared) {
        o << "  " << t.name << " " << t.width << "x" << t.height << " " << t.format << " "
          << mebibytes(t.bytes) << "\n";
    }
    o << "target memory: " << mebibytes(plan.totalBytes()) << "\n";
    if (renderer != nullptr) {
        o << "programs compiled: " << renderer->shaders().compiled().size() << "\n";
        for (const ShaderCache::Compiled& c : renderer->shaders().compiled()) {
            o << "  " << c.fragment << ": " << definesText(c.defines) << "\n";
        }
    }
    return o.str();
}

std::string planReportJson(const RenderPlan& plan, const SceneRenderer* renderer) {
    using nlohmann::json;
    json j;
    j["width"] = plan.width;
    j["height"] = plan.height;
    j["gbuffer"] = gbufferPrecisionName(plan.precision);
    const SceneFeatures& f = plan.features;
    j["scene"] = {{"instances", f.drawnInstances},
                  {"pointLights", f.pointLights},
                  {"spotLights", f.spotLights},
                  {"directionalLights", f.directionalLights},
                  {"skippedLights", f.skippedLights},
                  {"selfIllumination", f.selfIllumination},
                  {"glow", f.glow},
                  {"environment", f.environment}};
    auto targetJson = [](const TargetSpec& t) {
        return json{{"name", t.name},
                    {"width", t.width},
                    {"height", t.height},
                    {"format", t.format},
                    {"bytes", t.bytes}};
    };
    json passes = json::array();
    for (const PassPlan& p : plan.passes) {
        json e{{"type", p.type}, {"enabled", p.enabled}, {"runs", p.runs}};
        if (!p.runs) {
            e["reason"] = p.reason;
        }
        e["variants"] = p.variants;
        json targets = json::array();
        for (const TargetSpec& t : p.targets) {
            targets.push_back(targetJson(t));
        }
        e["targets"] = targets;
        if (const PassTiming* t = timingOf(renderer, p.type)) {
            e["gpuMilliseconds"] = t->milliseconds;
            if (t->wallMilliseconds > 0.0) {
                e["wallMilliseconds"] = t->wallMilliseconds;
            }
        }
        if (std::string s = summaryOf(renderer, p.type); !s.empty()) {
            e["summary"] = s;
        }
        passes.push_back(e);
    }
    j["passes"] = passes;
    json shared = json::array();
    for (const TargetSpec& t : plan.shared) {
        shared.push_back(targetJson(t));
    }
    j["sharedTargets"] = shared;
    j["targetBytes"] = plan.totalBytes();
    if (renderer != nullptr) {
        json compiled = json::array();
        for (const ShaderCache::Compiled& c : renderer->shaders().compiled()) {
            compiled.push_back(
                {{"vertex", c.vertex}, {"fragment", c.fragment}, {"defines", definesText(c.defines)}});
        }
        j["compiled"] = compiled;
    }
    return j.dump(2) + "\n";
}

} // namespace ppfx::deferred
