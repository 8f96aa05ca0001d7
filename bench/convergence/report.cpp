#include "convergence/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "error.h"

namespace tide::convergence {
namespace {
std::ofstream open_out(const std::string& path) {
    std::ofstream out(path);
    if (!out) throw Error(path + ": cannot write");
    return out;
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

const ConfigResult* baseline_of(const SceneResult& s) {
    for (const ConfigResult& c : s.configs)
        if (c.name == "baseline") return &c;
    return nullptr;
}
}  // namespace

ConvergencePoint at_time(const ConfigResult& c, double t) {
    ConvergencePoint out;
    out.seconds = t;
    const std::vector<ConvergencePoint>& p = c.points;
    if (p.empty() || !(t > 0.0)) return out;
    auto scaled = [&](const ConvergencePoint& q) {  // slope -1 from q
        out.mse = q.mse * q.seconds / t;
        out.rel_mse = q.rel_mse * q.seconds / t;
        out.spp = q.spp;
        return out;
    };
    if (t <= p.front().seconds) return scaled(p.front());
    if (t >= p.back().seconds) return scaled(p.back());
    for (size_t i = 1; i < p.size(); ++i) {
        const ConvergencePoint &a = p[i - 1], &b = p[i];
        if (t > b.seconds || !(b.seconds > a.seconds)) continue;
        double w = std::log(t / a.seconds) / std::log(b.seconds / a.seconds);
        auto lerp = [&](double x, double y) {
            return x > 0.0 && y > 0.0 ? std::exp((1 - w) * std::log(x) + w * std::log(y))
                                      : (1 - w) * x + w * y;
        };
        out.mse = lerp(a.mse, b.mse);
        out.rel_mse = lerp(a.rel_mse, b.rel_mse);
        out.spp = w < 0.5 ? a.spp : b.spp;
        return out;
    }
    return scaled(p.back());
}

double equal_time(const SceneResult& s) {
    double t = INFINITY;
    for (const ConfigResult& c : s.configs)
        if (!c.points.empty()) t = std::min(t, c.points.back().seconds);
    return std::isfinite(t) ? t : 0.0;
}

void write_csv(const std::string& path, const std::vector<SceneResult>& results) {
    std::ofstream out = open_out(path);
    out << "scene,config,axis,spp,seconds,mse,rel_mse,efficiency\n";
    for (const SceneResult& s : results)
        for (const ConfigResult& c : s.configs)
            for (const ConvergencePoint& p : c.points)
                out << s.scene << ',' << c.name << ',' << c.axis << ',' << p.spp << ','
                    << fmt("%.6g", p.seconds) << ',' << fmt("%.6g", p.mse) << ','
                    << fmt("%.6g", p.rel_mse) << ',' << fmt("%.6g", p.efficiency()) << '\n';
    if (!out) throw Error(path + ": write failed");
}

void write_json(const std::string& path, const std::vector<SceneResult>& results,
                const std::string& command) {
    nlohmann::json j;
    j["command"] = command;
    j["metrics"] = {{"mse", "mean over pixels and channels of (v - r)^2"},
                    {"rel_mse", "mean of (v - r)^2 / (r^2 + 0.01)"},
                    {"efficiency", "1 / (mse * seconds)"},
                    {"seconds", "render time of samples [0, spp): waves, no compile or upload"}};
    for (const SceneResult& s : results) {
        nlohmann::json js;
        js["scene"] = s.scene;
        js["width"] = s.width;
        js["height"] = s.height;
        js["max_depth"] = s.max_depth;
        const Reference& r = s.reference;
        js["reference"] = {{"spp", r.spp},
                           {"key", r.key},
                           {"path", r.path},
                           {"cached", r.cached},
                           {"seconds", r.seconds},
                           {"own_mse", r.own.mse},
                           {"own_rel_mse", r.own.rel_mse}};
        const double t = equal_time(s);
        js["equal_time_seconds"] = t;
        for (const ConfigResult& c : s.configs) {
            nlohmann::json jc = {{"name", c.name}, {"axis", c.axis}};
            for (const ConvergencePoint& p : c.points)
                jc["points"].push_back({{"spp", p.spp},
                                        {"seconds", p.seconds},
                                        {"mse", p.mse},
                                        {"rel_mse", p.rel_mse},
                                        {"efficiency", p.efficiency()}});
            ConvergencePoint e = at_time(c, t);
            jc["at_equal_time"] = {
                {"mse", e.mse}, {"rel_mse", e.rel_mse}, {"efficiency", e.efficiency()}};
            js["configs"].push_back(jc);
        }
        j["scenes"].push_back(js);
    }
    std::ofstream out = open_out(path);
    out << j.dump(2) << '\n';
    if (!out) throw Error(path + ": write failed");
}

void write_summary(const std::string& path, const std::vector<SceneResult>& results,
                   const std::string& command, const std::string& device) {
    std::ofstream out = open_out(path);
    out << "# tide bench convergence\n\n`" << command << "`\n\nDevice: " << device
        << ". Error against a reference of the baseline configuration (at least 16x the largest "
           "spp; its own expected MSE is given, which every MSE below includes). Time: render "
           "time of the samples (no compile, no upload). Configurations ranked by MSE at equal "
           "time (interpolated on log-log to the shortest of the configurations' longest "
           "times); efficiency = 1 / (MSE x time).\n";
    for (const SceneResult& s : results) {
        const double t = equal_time(s);
        const Reference& r = s.reference;
        out << "\n## " << s.scene << " (" << s.width << "x" << s.height << ", max depth "
            << (s.max_depth == UINT32_MAX ? std::string("unlimited") : std::to_string(s.max_depth))
            << ")\n\nReference: " << r.spp << " spp" << (r.cached ? " (cached)" : "")
            << ", its own MSE " << fmt("%.3g", r.own.mse) << ", relMSE "
            << fmt("%.3g", r.own.rel_mse) << ". Equal time: " << fmt("%.3g", t) << " s.\n\n";
        std::vector<std::pair<ConvergencePoint, const ConfigResult*>> rows;
        for (const ConfigResult& c : s.configs) rows.push_back({at_time(c, t), &c});
        std::stable_sort(rows.begin(), rows.end(),
                         [](const auto& a, const auto& b) { return a.first.mse < b.first.mse; });
        const ConfigResult* base = baseline_of(s);
        const double base_mse = base ? at_time(*base, t).mse : 0.0;
        out << "| rank | configuration | MSE | relMSE | MSE / baseline | efficiency | spp in "
               "time |\n|---:|---|---:|---:|---:|---:|---:|\n";
        int rank = 0;
        for (const auto& [p, c] : rows)
            out << "| " << ++rank << " | " << c->name << " | " << fmt("%.3g", p.mse) << " | "
                << fmt("%.3g", p.rel_mse) << " | "
                << (base_mse > 0.0 ? fmt("%.2f", p.mse / base_mse) : std::string("-")) << " | "
                << fmt("%.3g", p.efficiency()) << " | " << p.spp << " |\n";
    }
    if (!out) throw Error(path + ": write failed");
}
}  // namespace tide::convergence
