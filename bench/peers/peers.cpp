#include "peers/peers.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <csignal>
#include <fstream>
#include <memory>

#include "cl/device.h"
#include "error.h"
#include "peers/image_cache.h"
#include "peers/image_error.h"
#include "peers/mitsuba.h"
#include "peers/report.h"
#include "render/render.h"

namespace tide::bench {
namespace fs = std::filesystem;
namespace {
constexpr uint32_t kReferenceSeed = 1000000;  // far from the timed renders' seeds 0, 1, ...
constexpr uint32_t kWarmupSeed = 2000003;
constexpr uint32_t kSppPerPass = 64;  // the reference's passes (their spread: its variance)

// What every renderer is given for one scene.
struct Settings {
    int width = 0, height = 0;
    uint32_t spp = 0;
    uint32_t max_depth = 0;   // > 0: forced (Tide's UINT32_MAX: unlimited); 0: the file's
    uint32_t tide_depth = 0;  // what Tide renders with: the forced depth, else the scene's
    bool box_filter = false;  // forced on both renderers
    uint32_t rr_depth = 5;
    int threads = 2, repeats = 1;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return in ? a + " " + b + " " + c : "unknown";
}

std::vector<std::string> default_scenes() {
    std::vector<std::string> out;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(TIDE_SCENES_DIR, ec))
        if (e.path().extension() == ".xml") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    if (out.empty())
        throw Error(std::string("no scenes/*.xml in ") + TIDE_SCENES_DIR + " (give --scenes)");
    return out;
}

RenderOptions tide_options(const Settings& s, uint32_t spp, uint32_t seed) {
    RenderOptions o;
    o.width = s.width;
    o.height = s.height;
    o.spp = spp;
    o.integrator.max_depth = s.tide_depth;
    o.integrator.rr_depth = s.rr_depth;
    o.integrator.seed = seed;
    return o;
}

// Fills the row's figures from its per-render seconds and errors.
void finish_row(PeerRow& r, const Settings& s, const std::vector<ImageError>& errors) {
    r.median_seconds = median(r.seconds);
    r.samples_per_s = static_cast<double>(s.width) * s.height * s.spp / r.median_seconds;
    for (const ImageError& e : errors) {
        r.mse.push_back(e.mse);
        r.mean_mse += e.mse / errors.size();
        r.mean_rel_mse += e.rel_mse / errors.size();
    }
    r.efficiency = 1.0 / (r.mean_mse * r.median_seconds);
    r.ok = true;
}

// The first render in the process: program build (or kernel cache read) and PoCL's compile
// on first launch; its seconds, setup included.
double tide_warmup(const Scene& scene, const DeviceInfo& dev, const Settings& s) {
    RenderResult w = render(scene, dev, tide_options(s, 1, kWarmupSeed));
    return w.setup_seconds + w.seconds;
}

// Tide's high-spp image of the scene (cached).
RgbImage tide_high(const Scene& scene, const std::string& path, const DeviceInfo& dev,
                   const Settings& s, uint32_t spp, const ImageCache& cache, HighSpp& h) {
    KeyHash key;
    add_scene_files(key, path)
        .add("tide-high-v1")
        .add(std::to_string(s.width) + "x" + std::to_string(s.height))
        .add(std::to_string(spp) + " " + std::to_string(s.tide_depth) + " " +
             std::to_string(s.rr_depth) + (s.box_filter ? " box" : ""))
        .add(tide_build_id())
        .add(dev.name + dev.driver);
    h = {"tide", spp, 0.0, 0.0, 0.0, false, key.hex()};
    RgbImage img;
    nlohmann::json meta;
    if (cache.load(h.key, img, meta)) {
        h.cached = true;
        h.seconds = meta.value("seconds", 0.0);
        h.var_of_mean = meta.value("var_of_mean", 0.0);
    } else {
        RenderResult r = render(scene, dev, tide_options(s, spp, kReferenceSeed));
        img = film_rgb(r.film);
        const double se = r.film.summary().rms_std_error;
        h.seconds = r.seconds;
        h.var_of_mean = se * se;
        cache.store(h.key, {{"seconds", h.seconds}, {"var_of_mean", h.var_of_mean}, {"spp", spp}},
                    &img);
    }
    h.mean = image_mean(img);
    return img;
}

// The common reference: Mitsuba's llvm_ad_rgb at spp (cached). False with `why` on failure.
bool mitsuba_reference(const MitsubaDriver& drv, const MitsubaProbe& probe, const std::string& path,
                       const Settings& s, uint32_t spp, const ImageCache& cache,
                       const std::string& work, RgbImage& img, HighSpp& h, std::string& why) {
    MitsubaSettings m{"llvm_ad_rgb",  s.width,      s.height,  0, s.max_depth,
                      kReferenceSeed, s.box_filter, s.threads, 1, 0};
    m.passes = static_cast<int>(std::max<uint32_t>(2, spp / kSppPerPass));
    m.spp = spp / static_cast<uint32_t>(m.passes);
    KeyHash key;
    add_scene_files(key, path)
        .add("mitsuba-reference-v1")
        .add(std::to_string(s.width) + "x" + std::to_string(s.height))
        .add(std::to_string(m.passes) + "x" + std::to_string(m.spp) + " " +
             std::to_string(s.max_depth) + (s.box_filter ? " box" : ""))
        .add(probe.mitsuba + " " + probe.drjit + " " + probe.libllvm)
        .add(MitsubaDriver::text());
    h = {"llvm_ad_rgb", m.spp * static_cast<uint32_t>(m.passes), 0.0, 0.0, 0.0, false, key.hex()};
    nlohmann::json meta;
    if (cache.load(h.key, img, meta)) {
        h.cached = true;
    } else {
        const std::string out =
            cache.enabled() ? cache.image_path(h.key) : work + "/reference-" + h.key + ".exr";
        MitsubaRun run = drv.render(path, m, out);
        if (!run.ok) {
            why = run.error;
            return false;
        }
        meta = {{"seconds", run.info.value("seconds", 0.0)},
                {"var_of_mean", run.info.value("var_of_mean", 0.0)},
                {"passes", m.passes},
                {"spp", h.spp}};
        img = read_rgb(out);
        cache.store(h.key, meta);
    }
    h.seconds = meta.value("seconds", 0.0);
    h.var_of_mean = meta.value("var_of_mean", 0.0);
    h.mean = image_mean(img);
    return true;
}

// The timed renders of one scene, renderer after renderer for each seed in turn, so that
// load on the machine hits them alike: Tide in process, each Mitsuba variant in its driver
// (scene loaded and warmed up once). Fills the rows, Tide's first.
void timed_renders(SceneRun& sr, const Scene& scene, double load_seconds, double first_seconds,
                   const DeviceInfo& dev, const Settings& s, const MitsubaDriver& drv,
                   const std::vector<std::string>& variants, const std::string& work,
                   const RgbImage& reference, const RgbImage& own) {
    PeerRow tide;
    tide.renderer = "tide";
    tide.load_seconds = load_seconds;
    tide.first_seconds = first_seconds;
    tide.mse_own = 0.0;
    std::vector<PeerRow> rows(variants.size());
    std::vector<std::unique_ptr<MitsubaSession>> sessions;
    for (size_t v = 0; v < variants.size(); ++v) {
        MitsubaSettings m{variants[v], s.width,      s.height,  s.spp, s.max_depth,
                          0,           s.box_filter, s.threads, 1,     0};
        sessions.push_back(std::make_unique<MitsubaSession>(drv, sr.path, m));
        rows[v].renderer = variants[v];
        rows[v].load_seconds = sessions[v]->info().value("load_seconds", 0.0);
        rows[v].first_seconds = sessions[v]->info().value("first_render_seconds", 0.0);
    }
    std::vector<std::vector<ImageError>> errors(variants.size() + 1);
    bool tide_ok = true;
    for (int k = 0; k < s.repeats; ++k) {
        try {
            if (tide_ok) {
                RenderResult t =
                    render(scene, dev, tide_options(s, s.spp, static_cast<uint32_t>(k)));
                RgbImage img = film_rgb(t.film);
                tide.seconds.push_back(t.seconds);
                tide.setup_seconds += t.setup_seconds / s.repeats;
                errors[0].push_back(image_error(img, reference));
                tide.mse_own += image_error(img, own).mse / s.repeats;
                if (k == 0) tide.image_mean = image_mean(img);
            }
        } catch (const Error& e) {
            tide_ok = false;
            tide.error = e.what();
        }
        for (size_t v = 0; v < variants.size(); ++v) {
            MitsubaSession& m = *sessions[v];
            if (!m.ok()) continue;
            const std::string out =
                work + "/" + sr.name + "-" + variants[v] + "-" + std::to_string(k) + ".exr";
            const double seconds = m.render(static_cast<uint32_t>(k), out);
            if (seconds < 0.0) continue;
            try {
                RgbImage img = read_rgb(out);
                rows[v].seconds.push_back(seconds);
                errors[v + 1].push_back(image_error(img, reference));
                if (k == 0) rows[v].image_mean = image_mean(img);
            } catch (const Error& e) {
                rows[v].error = e.what();
            }
        }
    }
    if (tide_ok) finish_row(tide, s, errors[0]);
    sr.rows.push_back(tide);
    for (size_t v = 0; v < variants.size(); ++v) {
        if (!sessions[v]->ok()) rows[v].error = sessions[v]->error();
        if (rows[v].error.empty()) finish_row(rows[v], s, errors[v + 1]);
        sr.rows.push_back(rows[v]);
    }
}

// The numbers' ranges are checked by the command line (host/app/cmd_bench.cpp).
void check_options(const PeersOptions& o) {
    for (const std::string& v : o.variants)
        if (v != "llvm_ad_rgb" && v != "scalar_rgb")
            throw Error("unknown variant '" + v + "' (llvm_ad_rgb, scalar_rgb)");
    for (const std::string& s : o.scenes)
        if (!fs::is_regular_file(s)) throw Error("no scene file " + s);
}

// Removes the temporary work directory on the way out.
struct WorkDir {
    std::string path;
    bool temporary = false;
    ~WorkDir() {
        std::error_code ec;
        if (temporary) fs::remove_all(path, ec);
    }
};
}  // namespace

int run_peers(const PeersOptions& o) {
    check_options(o);
    std::string python = o.python;
    if (python.empty())
        python = std::getenv("TIDE_PEERS_PYTHON") ? std::getenv("TIDE_PEERS_PYTHON") : "";
    if (python.empty()) python = "python3";
    std::vector<std::string> paths = o.scenes.empty() ? default_scenes() : o.scenes;

    WorkDir work;
    if (!o.keep.empty()) {
        fs::create_directories(o.keep);
        work.path = o.keep;
    } else {
        std::string tmpl = (fs::temp_directory_path() / "tide-peers-XXXXXX").string();
        if (!::mkdtemp(tmpl.data())) throw Error("cannot make a temporary directory " + tmpl);
        work.path = tmpl;
        work.temporary = true;
    }
    // A Mitsuba driver that dies must read as that renderer's error, not end the bench.
    struct IgnoreSigpipe {
        void (*old)(int) = std::signal(SIGPIPE, SIG_IGN);
        ~IgnoreSigpipe() { std::signal(SIGPIPE, old == SIG_ERR ? SIG_DFL : old); }
    } ignore_sigpipe;
    MitsubaDriver drv(python, work.path);
    MitsubaProbe probe = drv.probe();
    if (!probe.ok) {
        std::printf(
            "tide bench peers: skipped: Mitsuba 3 not importable by %s (pip install "
            "mitsuba): %s\n",
            python.c_str(), probe.reason.c_str());
        return 0;
    }
    // PoCL's CPU device runs this many threads (read when OpenCL starts; a value already in
    // the environment wins).
    ::setenv("POCL_CPU_MAX_CU_NUM", std::to_string(o.threads).c_str(), 0);
    DeviceInfo dev = select_device(o.device);
    ImageCache cache;

    PeersRun run;
    run.settings = {{"width", o.width},
                    {"spp", o.spp},
                    {"max_depth", o.max_depth ? std::to_string(o.max_depth) : "the file's"},
                    {"box_filter", o.box_filter},
                    {"rr_depth", 5},
                    {"repeats", o.repeats},
                    {"threads", o.threads},
                    {"ref_spp", o.ref_spp},
                    {"tide_ref_spp", o.tide_ref_spp},
                    {"tide_version", TIDE_VERSION},
                    {"device", dev.name + " (" + dev.platform_name + ", " + dev.driver + ")"},
                    {"compute_units", dev.compute_units},
                    {"python", python},
                    {"mitsuba", probe.mitsuba},
                    {"drjit", probe.drjit},
                    {"libllvm", probe.libllvm},
                    {"cache", cache.enabled() ? cache.image_path("*") : "none"},
                    {"load_average_before", load_average()}};
    std::printf(
        "tide bench peers: Tide %s on %s (%u compute units) against Mitsuba %s (Dr.Jit %s, %s; "
        "%d threads), by %s; width %d, spp %u, max_depth %s, %d repeats; load average %s\n",
        TIDE_VERSION, dev.name.c_str(), dev.compute_units, probe.mitsuba.c_str(),
        probe.drjit.c_str(), probe.libllvm.empty() ? "no libLLVM" : probe.libllvm.c_str(),
        o.threads, python.c_str(), o.width, o.spp,
        o.max_depth ? (std::to_string(o.max_depth) + " (forced)").c_str() : "each file's",
        o.repeats, load_average().c_str());
    std::printf("the files as they are%s\n",
                o.box_filter ? ", except the pixel filter: a box forced on both (--box-filter)"
                             : " (pixel filter, depth and integrator as each file says)");
    std::printf("%-12s %-12s %7s %8s %9s %11s %11s %11s %11s\n", "scene", "renderer", "load s",
                "first s", "render s", "samples/s", "MSE", "relMSE", "1/(MSE s)");
    std::fflush(stdout);

    for (const std::string& path : paths) {
        SceneRun sr;
        sr.path = path;
        sr.name = fs::path(path).stem().string();
        run.scenes.push_back(sr);
        SceneRun& s = run.scenes.back();
        Scene scene;
        auto t0 = std::chrono::steady_clock::now();
        try {
            scene = load_scene(path);
        } catch (const Error& e) {
            s.skipped = std::string("Tide refuses it: ") + e.what();
        }
        const double load_seconds = seconds_since(t0);
        if (s.skipped.empty() && scene.camera.crop_width > 0) s.skipped = "a crop window";
        Settings set;
        set.width = o.width;
        set.height = std::max(1, static_cast<int>(std::lround(static_cast<double>(o.width) *
                                                              scene.height / scene.width)));
        set.spp = o.spp;
        set.max_depth = o.max_depth;
        set.tide_depth = o.max_depth ? o.max_depth : scene.max_depth ? scene.max_depth : 16;
        set.box_filter = o.box_filter;
        if (o.box_filter) scene.camera.filter_stddev = 0.0f;
        set.rr_depth = scene.rr_depth ? scene.rr_depth : 5;
        set.threads = o.threads;
        set.repeats = o.repeats;
        if (s.skipped.empty() && (static_cast<int64_t>(o.width) * scene.height) % scene.width)
            std::printf(
                "%-12s warning: %dx%d does not keep the film's aspect ratio exactly; "
                "Tide keeps the vertical field of view, Mitsuba the fov_axis one\n",
                s.name.c_str(), set.width, set.height);
        s.width = set.width;
        s.height = set.height;
        RgbImage ref, own;
        std::string why;
        if (s.skipped.empty() && !mitsuba_reference(drv, probe, path, set, o.ref_spp, cache,
                                                    work.path, ref, s.reference, why))
            s.skipped = why;
        if (!s.skipped.empty()) {
            print_scene(s);
            std::fflush(stdout);
            continue;
        }
        double first_seconds = 0.0;
        try {
            first_seconds = tide_warmup(scene, dev, set);
            own = tide_high(scene, path, dev, set, o.tide_ref_spp, cache, s.tide_high);
        } catch (const Error& e) {
            s.skipped = std::string("Tide cannot render it: ") + e.what();
            print_scene(s);
            continue;
        }
        ImageError b = image_error(own, ref);
        s.bias.mse = b.mse;
        s.bias.rel_mse = b.rel_mse;
        s.bias.bias2 = b.mse - s.reference.var_of_mean - s.tide_high.var_of_mean;
        s.bias.rel_mean_diff = s.reference.mean != 0.0
                                   ? (s.tide_high.mean - s.reference.mean) / s.reference.mean
                                   : 0.0;
        timed_renders(s, scene, load_seconds, first_seconds, dev, set, drv, o.variants, work.path,
                      ref, own);
        print_scene(s);
        std::fflush(stdout);
    }
    run.settings["load_average_after"] = load_average();
    std::printf("load average after: %s\n", load_average().c_str());
    if (!o.json.empty()) {
        std::ofstream f(o.json);
        f << to_json(run).dump(2) << "\n";
        if (!f) throw Error("cannot write " + o.json);
        std::printf("wrote %s\n", o.json.c_str());
    }
    return 0;
}
}  // namespace tide::bench
