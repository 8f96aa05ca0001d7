#include "peers/report.h"

#include <cstdio>

namespace tide::bench {
namespace {
const PeerRow* tide_row(const SceneRun& s) {
    for (const PeerRow& r : s.rows)
        if (r.renderer == "tide" && r.ok) return &r;
    return nullptr;
}

nlohmann::ordered_json to_json(const HighSpp& h) {
    return {{"renderer", h.renderer},
            {"spp", h.spp},
            {"seconds", h.seconds},
            {"var_of_mean", h.var_of_mean},
            {"mean", h.mean},
            {"cached", h.cached},
            {"key", h.key}};
}

nlohmann::ordered_json to_json(const PeerRow& r) {
    nlohmann::ordered_json j = {{"renderer", r.renderer}, {"ok", r.ok}};
    if (!r.ok) {
        j["error"] = r.error;
        return j;
    }
    j.update({{"load_seconds", r.load_seconds},
              {"first_render_seconds", r.first_seconds},
              {"seconds", r.seconds},
              {"median_seconds", r.median_seconds},
              {"samples_per_s", r.samples_per_s},
              {"mse", r.mse},
              {"mean_mse", r.mean_mse},
              {"mean_rel_mse", r.mean_rel_mse},
              {"efficiency", r.efficiency},
              {"image_mean", r.image_mean}});
    if (r.renderer == "tide") {
        j["setup_seconds"] = r.setup_seconds;
        j["mse_against_own_high_spp"] = r.mse_own;
    }
    return j;
}
}  // namespace

nlohmann::ordered_json ratios(const SceneRun& s) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    const PeerRow* t = tide_row(s);
    if (!t) return j;
    for (const PeerRow& r : s.rows)
        if (r.ok && r.renderer != "tide")
            j["tide/" + r.renderer] = {{"samples_per_s", t->samples_per_s / r.samples_per_s},
                                       {"efficiency", t->efficiency / r.efficiency},
                                       {"mse", t->mean_mse / r.mean_mse}};
    return j;
}

void print_scene(const SceneRun& s) {
    if (!s.skipped.empty()) {
        std::printf("%-12s skipped: %s\n", s.name.c_str(), s.skipped.c_str());
        return;
    }
    for (const PeerRow& r : s.rows) {
        if (!r.ok) {
            std::printf("%-12s %-12s failed: %s\n", s.name.c_str(), r.renderer.c_str(),
                        r.error.c_str());
            continue;
        }
        std::printf("%-12s %-12s %7.2f %8.2f %9.3f %11.4g %11.4g %11.4g %11.4g\n", s.name.c_str(),
                    r.renderer.c_str(), r.load_seconds, r.first_seconds, r.median_seconds,
                    r.samples_per_s, r.mean_mse, r.mean_rel_mse, r.efficiency);
    }
    const nlohmann::ordered_json rs = ratios(s);
    for (const auto& [name, v] : rs.items())
        std::printf("%-12s ratio %-24s samples/s %.3g, efficiency %.3g, MSE %.3g\n", s.name.c_str(),
                    name.c_str(), v["samples_per_s"].get<double>(), v["efficiency"].get<double>(),
                    v["mse"].get<double>());
    std::printf(
        "%-12s reference %s %u spp (%s, %.1f s), noise %.3g; tide %u spp (%s, %.1f s), noise "
        "%.3g\n",
        s.name.c_str(), s.reference.renderer.c_str(), s.reference.spp,
        s.reference.cached ? "cached" : "rendered", s.reference.seconds, s.reference.var_of_mean,
        s.tide_high.spp, s.tide_high.cached ? "cached" : "rendered", s.tide_high.seconds,
        s.tide_high.var_of_mean);
    std::printf(
        "%-12s bias tide-reference: MSE %.3g = noise %.3g + bias^2 %.3g; mean %.5g against "
        "%.5g (%+.2f%%)\n",
        s.name.c_str(), s.bias.mse, s.reference.var_of_mean + s.tide_high.var_of_mean, s.bias.bias2,
        s.tide_high.mean, s.reference.mean, 100.0 * s.bias.rel_mean_diff);
    if (const PeerRow* t = tide_row(s))
        std::printf("%-12s tide MSE against its own %u spp image: %.4g (of %.4g)\n", s.name.c_str(),
                    s.tide_high.spp, t->mse_own, t->mean_mse);
}

nlohmann::ordered_json to_json(const PeersRun& run) {
    nlohmann::ordered_json scenes = nlohmann::ordered_json::array();
    for (const SceneRun& s : run.scenes) {
        nlohmann::ordered_json j = {{"scene", s.name}, {"path", s.path}};
        if (!s.skipped.empty()) {
            j["skipped"] = s.skipped;
            scenes.push_back(j);
            continue;
        }
        nlohmann::ordered_json rows = nlohmann::ordered_json::array();
        for (const PeerRow& r : s.rows) rows.push_back(to_json(r));
        j.update({{"width", s.width},
                  {"height", s.height},
                  {"reference", to_json(s.reference)},
                  {"tide_high_spp", to_json(s.tide_high)},
                  {"bias",
                   {{"mse", s.bias.mse},
                    {"rel_mse", s.bias.rel_mse},
                    {"noise", s.reference.var_of_mean + s.tide_high.var_of_mean},
                    {"bias2", s.bias.bias2},
                    {"rel_mean_diff", s.bias.rel_mean_diff}}},
                  {"renderers", rows},
                  {"ratios", ratios(s)}});
        scenes.push_back(j);
    }
    return {{"bench", "peers"}, {"settings", run.settings}, {"scenes", scenes}};
}
}  // namespace tide::bench
