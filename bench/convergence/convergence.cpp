#include "convergence/convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "cl/kernel_cache.h"
#include "convergence/configs.h"
#include "convergence/reference.h"
#include "convergence/report.h"
#include "error.h"
#include "render/image_error.h"
#include "scene/builtin.h"

namespace tide::bench {
extern const char* const kConvergencePlotPy;  // bench/convergence/plot.py (embed_text.cmake)
}

namespace tide::convergence {
using bench::kConvergencePlotPy;

namespace {
namespace fs = std::filesystem;

// A --scenes entry: a built-in name, a file, or the name of a scene in the scene directory
// (TIDE_SCENE_DIR, else this source tree's scenes/), with or without .xml.
std::string resolve_scene(const std::string& name) {
    const std::vector<std::string> builtin = builtin_scene_names();
    if (std::find(builtin.begin(), builtin.end(), name) != builtin.end()) return name;
    if (fs::is_regular_file(name)) return name;
    const char* env = std::getenv("TIDE_SCENE_DIR");
    const fs::path dir = env && *env ? fs::path(env) : fs::path(TIDE_SOURCE_SCENE_DIR);
    for (const fs::path& p : {dir / name, dir / (name + ".xml")})
        if (fs::is_regular_file(p)) return p.string();
    std::string known;
    for (const std::string& b : builtin) known += (known.empty() ? "" : ", ") + b;
    throw Error("--scenes " + name + ": neither a built-in scene (" + known + ") nor a file (" +
                "nor " + (dir / (name + ".xml")).string() + ")");
}

// The options of every render of a scene: its size and its file's depths.
RenderOptions scene_options(const Scene& scene, const ConvergenceOptions& o) {
    RenderOptions r;
    r.width = o.width;
    r.height = o.height > 0 ? o.height
                            : std::max(1, static_cast<int>(std::lround(
                                              double(o.width) * scene.height / scene.width)));
    if (scene.max_depth) r.integrator.max_depth = scene.max_depth;
    if (scene.rr_depth) r.integrator.rr_depth = scene.rr_depth;
    return r;
}

// One round of one configuration on one scene: a short warm-up render (PoCL compiles each
// kernel on its first launch), then samples [0, spp) at doubling spp, each step adding its
// samples to the film of the last. Points hold each step's own seconds (not cumulative).
std::vector<ConvergencePoint> run_round(const Scene& scene, const DeviceInfo& dev,
                                        const RenderOptions& base, const Config& c,
                                        const ConvergenceOptions& o, const Film& reference) {
    RenderOptions r = base;
    const uint32_t max_depth = r.integrator.max_depth, rr_depth = r.integrator.rr_depth;
    r.integrator = c.integrator;
    r.integrator.max_depth = max_depth;
    r.integrator.rr_depth = rr_depth;
    r.pipeline = c.pipeline;
    r.integrator.seed = o.seed + 7;  // warm-up
    r.spp = 1;
    render(scene, dev, r);
    r.integrator.seed = o.seed;
    std::vector<ConvergencePoint> points;
    Film film;
    uint32_t done = 0;
    for (uint32_t spp = o.min_spp; spp <= o.max_spp; spp *= 2) {
        r.first_sample = done;
        r.spp = spp - done;
        RenderResult step = render(scene, dev, r);
        if (done == 0)
            film = std::move(step.film);
        else
            film.merge(step.film);
        done = spp;
        ImageError e = image_error(film, reference);
        points.push_back({spp, step.seconds, e.mse, e.rel_mse});
        if (spp > o.max_spp / 2) break;  // no overflow of spp *= 2
    }
    return points;
}

// Every configuration on one scene, in `rounds` interleaved rounds (round 1 runs each
// configuration once, then round 2...): the images are the same bits every round, and each
// step keeps its shortest time, which a load spike on a shared machine then leaves out.
std::vector<ConfigResult> run_configs(const Scene& scene, const DeviceInfo& dev,
                                      const RenderOptions& base, const std::vector<Config>& configs,
                                      const ConvergenceOptions& o, const Film& reference) {
    std::vector<ConfigResult> out;
    for (const Config& c : configs) out.push_back({c.name, c.axis, {}});
    for (uint32_t round = 0; round < o.rounds; ++round)
        for (size_t i = 0; i < configs.size(); ++i) {
            std::vector<ConvergencePoint> p = run_round(scene, dev, base, configs[i], o, reference);
            std::vector<ConvergencePoint>& best = out[i].points;
            if (round == 0) best = p;
            for (size_t k = 0; k < p.size(); ++k)
                best[k].seconds = std::min(best[k].seconds, p[k].seconds);
        }
    for (ConfigResult& c : out) {
        double seconds = 0.0;
        for (ConvergencePoint& p : c.points) {
            seconds += p.seconds;
            p.seconds = seconds;  // samples [0, spp): all steps so far
            std::printf("  %-24s %5u spp %8.3f s  MSE %.4g  relMSE %.4g\n", c.name.c_str(), p.spp,
                        p.seconds, p.mse, p.rel_mse);
        }
    }
    std::fflush(stdout);
    return out;
}

std::string cache_dir(const ConvergenceOptions& o) {
    if (!o.cache.empty()) return o.cache;
    std::string k = kernel_cache_dir();
    if (k.empty())
        throw Error(
            "--cache: no default cache directory (set TIDE_CACHE_DIR or HOME, or give "
            "--cache DIR)");
    return (fs::path(k) / "convergence").string();
}

// The command that reproduces this run, for the outputs.
std::string command_line(const ConvergenceOptions& o, const std::vector<std::string>& scenes,
                         const std::vector<Config>& configs) {
    auto join = [](const std::vector<std::string>& v) {
        std::string s;
        for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
        return s;
    };
    std::vector<std::string> names;
    for (const Config& c : configs) names.push_back(c.name);
    std::string cmd = "tide bench convergence --scenes " + join(scenes);
    if (!o.configs.empty()) cmd += " --configs " + join(names);
    cmd += " --min-spp " + std::to_string(o.min_spp) + " --max-spp " + std::to_string(o.max_spp);
    if (o.reference_factor != 16)
        cmd += " --reference-factor " + std::to_string(o.reference_factor);
    cmd += " --width " + std::to_string(o.width);
    if (o.height) cmd += " --height " + std::to_string(o.height);
    if (o.seed != 1) cmd += " --seed " + std::to_string(o.seed);
    if (o.rounds != 1) cmd += " --rounds " + std::to_string(o.rounds);
    return cmd;
}

// The first Python with matplotlib of: $TIDE_PYTHON, python3 on the PATH, /usr/bin/python3
// (Debian's python3-matplotlib is for the latter; a PATH may put another python3 first).
std::string python_with_matplotlib() {
    std::vector<std::string> candidates = {"python3", "/usr/bin/python3"};
    if (const char* p = std::getenv("TIDE_PYTHON"); p && *p)
        candidates.insert(candidates.begin(), p);
    for (const std::string& py : candidates)
        if (std::system(("'" + py + "' -c 'import matplotlib' >/dev/null 2>&1").c_str()) == 0)
            return py;
    return "";
}

void make_plots(const ConvergenceOptions& o) {
    if (!o.plots) return;
    const std::string py = python_with_matplotlib();
    if (py.empty()) {
        std::printf(
            "plots skipped: no python3 with matplotlib found ($TIDE_PYTHON, python3, "
            "/usr/bin/python3; Debian: python3-matplotlib, in scripts/install-deps.sh); "
            "CSV, JSON and summary.md are written\n");
        return;
    }
    const fs::path script = fs::path(o.out) / "plot.py";
    {
        std::ofstream f(script);
        f << kConvergencePlotPy;
        if (!f) throw Error(script.string() + ": cannot write");
    }
    const std::string cmd = "'" + py + "' '" + script.string() + "' '" +
                            (fs::path(o.out) / "convergence.csv").string() + "' '" + o.out + "'";
    std::fflush(stdout);
    if (std::system(cmd.c_str()) != 0) throw Error("plotting failed: " + cmd);
}
}  // namespace

int run_convergence(const ConvergenceOptions& o) {
    // Each number's range is checked by the command line (host/app/cmd_bench.cpp).
    if (o.max_spp < o.min_spp)
        throw Error("--max-spp must be at least --min-spp (" + std::to_string(o.min_spp) +
                    "), got " + std::to_string(o.max_spp));
    const std::vector<std::string> names =
        o.scenes.empty() ? std::vector<std::string>{"cornell", "veach-mis", "gallery", "env-lit"}
                         : o.scenes;
    std::vector<std::string> specs;
    for (const std::string& n : names) specs.push_back(resolve_scene(n));
    const std::vector<Config> configs = select_configs(o.configs);
    const std::string cache = cache_dir(o);
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw Error("--out " + o.out + ": cannot create it: " + ec.message());
    const DeviceInfo dev = select_device(o.device);
    std::printf("device: %s\n", dev.name.c_str());

    std::vector<SceneResult> results;
    for (size_t i = 0; i < specs.size(); ++i) {
        Scene scene = load_scene(specs[i]);
        RenderOptions base = scene_options(scene, o);
        SceneResult s;
        s.scene = names[i];
        s.width = base.width;
        s.height = base.height;
        s.max_depth = base.integrator.max_depth;
        // The reference: the baseline's settings (unbiased: no clamp), another seed.
        RenderOptions ro = base;
        const Config baseline = all_configs().front();
        ro.integrator = baseline.integrator;
        ro.integrator.max_depth = base.integrator.max_depth;
        ro.integrator.rr_depth = base.integrator.rr_depth;
        ro.integrator.seed = o.seed + 1000;
        ro.spp = o.max_spp * o.reference_factor;
        std::printf("%s: %dx%d, reference %u spp\n", names[i].c_str(), base.width, base.height,
                    ro.spp);
        std::fflush(stdout);
        s.reference = get_reference(specs[i], scene, dev, ro, cache);
        std::printf("  reference %s: %s (own MSE %.3g, relMSE %.3g)\n",
                    s.reference.cached ? "cache hit" : "rendered and stored",
                    s.reference.path.c_str(), s.reference.own.mse, s.reference.own.rel_mse);
        s.configs = run_configs(scene, dev, base, configs, o, s.reference.film);
        results.push_back(std::move(s));
    }
    const fs::path out(o.out);
    write_csv((out / "convergence.csv").string(), results);
    const std::string command = command_line(o, names, configs);
    write_json((out / "convergence.json").string(), results, command);
    write_summary((out / "summary.md").string(), results, command, dev.name);
    std::printf("wrote %s, %s, %s\n", (out / "convergence.csv").c_str(),
                (out / "convergence.json").c_str(), (out / "summary.md").c_str());
    make_plots(o);
    return 0;
}
}  // namespace tide::convergence
