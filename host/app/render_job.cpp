#include "app/render_job.h"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <unistd.h>

#include "app/commands.h"
#include "app/partial.h"
#include "error.h"
#include "render/image_io.h"
#include "render/memory_budget.h"
#include "render/render.h"
#include "scene/preview.h"
#include "scene/scene.h"

namespace tide::app {
namespace {
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler stores g_stop");
struct sigaction g_old_int {
}, g_old_term{};

extern "C" void on_stop_signal(int sig) {
    g_signal = sig;
    g_stop.store(true);
}
}  // namespace

StopOnSignals::StopOnSignals() {
    g_stop = false;
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &g_old_int);
    sigaction(SIGTERM, &sa, &g_old_term);
}
StopOnSignals::~StopOnSignals() {
    sigaction(SIGINT, &g_old_int, nullptr);
    sigaction(SIGTERM, &g_old_term, nullptr);
}
const std::atomic<bool>* StopOnSignals::flag() const {
    return &g_stop;
}
int StopOnSignals::signal() const {
    return static_cast<int>(g_signal);
}

namespace {
// --resume FILE: its film, checked against this render; sets o.skip.
Film resume_from(const std::string& file, const Metadata& identity, RenderOptions& o,
                 uint64_t npix) {
    FilmFile f = read_film_file(file);
    Metadata want = identity;
    check_same_render(f.metadata, file, want, "this render's options");
    Ranges r = parse_ranges(metadata_value(f.metadata, "tide:sample_ranges"), file);
    uint64_t begin = npix * o.first_sample, end = begin + npix * o.spp;
    if (r.size() != 1 || r[0].first != begin || r[0].second > end)
        throw Error(file + " holds linear samples " + format_ranges(r) + ", not a start of [" +
                    std::to_string(begin) + ", " + std::to_string(end) +
                    ") that this render asks for (give the same --spp or --samples)");
    o.skip = r[0].second - begin;
    return f.film;
}

void print_summary(const RenderOptions& o, const RenderResult& r, const DeviceInfo& device,
                   const Film& film) {
    Film::Summary e = film.summary();
    uint64_t npix = film.size();
    const uint64_t pool = static_cast<uint64_t>(r.paths) * r.bytes_per_path;
    std::printf(
        "paths in flight: %zu (%zu bytes per path: %s; scene %s, film %s; total %s of %s "
        "device memory), sort %s\n",
        r.paths, r.bytes_per_path, format_bytes(pool).c_str(), format_bytes(r.scene_bytes).c_str(),
        format_bytes(r.film_bytes).c_str(),
        format_bytes(pool + r.scene_bytes + r.film_bytes).c_str(),
        format_bytes(device.global_mem).c_str(), enum_name(r.sort));
    std::printf("kernels: %s, %s pipeline, %s precision, built in %.2f s (%s)\n",
                enum_name(o.pipeline.kernels), enum_name(o.pipeline.pipeline),
                enum_name(o.integrator.precision), r.build.seconds, cache_state(r.build));
    std::printf("rendered %dx%d, %.2f spp in %.2f s (setup %.2f s): %s samples/s\n", film.width,
                film.height, static_cast<double>(film.samples()) / npix, r.seconds, r.setup_seconds,
                format_count(r.samples / r.seconds).c_str());
    std::printf(
        "estimated error: mean radiance %.7g +- %.2g (1 s.e.), rms per-pixel "
        "standard error %.3g (%.2f%% of the mean)\n",
        e.mean, e.mean_std_error, e.rms_std_error,
        e.mean > 0.0 ? 100.0 * e.rms_std_error / e.mean : 0.0);
    Film::ClampReport cr = film.clamp_report();
    if (std::isfinite(o.integrator.clamp))
        std::printf("firefly clamp %g removed %.4g (%.3g%% of the energy)\n", o.integrator.clamp,
                    cr.removed, 100.0 * cr.fraction());
    std::printf("dropped for NaN/Inf: shade %u, connect %u, accumulate %u; clamped %u samples\n",
                r.drops.nan_shade, r.drops.nan_connect, r.drops.nan_accumulate, r.drops.clamped);
    if (r.nan_dropped)
        std::printf("warning: %llu samples met a NaN or Inf; their bad part counts as black\n",
                    static_cast<unsigned long long>(r.nan_dropped));
}
}  // namespace

JobResult render_to_files(const RenderArgs& a, const DeviceInfo& device,
                          const std::atomic<bool>* stop) {
    Scene scene = load_scene(a.scene, parse_defines(a.defines));
    apply_scene_options(a, scene);
    const bool preview_light = !a.no_preview_light && add_preview_light(scene);
    RenderOptions o = make_render_options(a, scene);
    Camera cam = make_camera(scene.camera, o.width > 0 ? o.width : scene.width,
                             o.height > 0 ? o.height : scene.height);
    const uint64_t npix = static_cast<uint64_t>(cam.width) * cam.height;
    // --no-preview-light is in it (tide:preview_light): lit and unlit parts never merge.
    const Metadata identity = render_identity(a, o, cam.width, cam.height);
    bool has_exr = false;
    for (const std::string& p : a.outputs)
        has_exr |= p.size() > 4 && p.substr(p.size() - 4) == ".exr";
    if (o.checkpoint_seconds > 0.0 && !has_exr)
        throw Error("--checkpoint needs an .exr --out (the file a later --resume reads)");
    Film base;  // --resume: the samples already done
    if (!a.resume.empty()) base = resume_from(a.resume, identity, o, npix);

    auto metadata = [&](const Film& film, uint64_t done, double seconds, const DropCounts& drops) {
        Metadata md = identity;
        if (preview_light)
            md.emplace_back("tide:preview_radiance", std::to_string(kPreviewRadiance));
        if (!scene.moment.empty()) md.emplace_back("tide:moment", scene.moment);
        if (scene.aov.present()) {  // Mitsuba's aov integrator (render/image_io.cpp)
            md.emplace_back("tide:aov", scene.aov.spec());
            if (scene.aov.nested) {
                md.emplace_back("tide:aov_image", scene.aov.nested_name);
                md.emplace_back("tide:aov_alpha", scene.aov.alpha_one ? "one" : "hits");
            }
        }
        md.insert(md.end(),
                  {{"tide:scene", a.scene},
                   {"tide:samples",
                    std::to_string(o.first_sample) + ":" + std::to_string(o.first_sample + o.spp)},
                   {"tide:sample_ranges",
                    format_ranges({{npix * o.first_sample, npix * o.first_sample + done}})},
                   {"tide:partial", done < npix * o.spp ? "1" : "0"},
                   {"tide:spp", std::to_string(static_cast<double>(film.samples()) / npix)},
                   {"tide:render_time", std::to_string(seconds)},
                   {"tide:device", device.name + " (" + device.platform_name + ")"},
                   {"tide:version", TIDE_VERSION},
                   {"tide:nan_dropped", std::to_string(drops.nan_total())},
                   {"tide:nan_shade", std::to_string(drops.nan_shade)},
                   {"tide:nan_connect", std::to_string(drops.nan_connect)},
                   {"tide:nan_accumulate", std::to_string(drops.nan_accumulate)},
                   {"tide:clamped_samples", std::to_string(drops.clamped)},
                   {"tide:clamp_removed_fraction", std::to_string(film.clamp_report().fraction())},
                   {"Software", std::string("tide ") + TIDE_VERSION}});
        return md;
    };
    auto with_base = [&](Film film) {
        if (!a.resume.empty()) film.merge(base);
        return film;
    };
    if (o.checkpoint_seconds > 0.0)
        o.checkpoint = [&](const Film& film, uint64_t done) {
            Film f = with_base(film);
            Metadata md = metadata(f, done, 0.0, DropCounts{});
            for (const std::string& path : a.outputs) write_image(path, f, md);
            if (!a.quiet)
                std::printf("checkpoint: %llu of %llu samples\n",
                            static_cast<unsigned long long>(done),
                            static_cast<unsigned long long>(npix * o.spp));
            std::fflush(stdout);
        };

    bool tty = !a.quiet && isatty(fileno(stderr));
    if (!a.quiet)
        std::printf("tide %s: %s on %s (%s)\n", TIDE_VERSION, a.scene.c_str(), device.name.c_str(),
                    device.platform_name.c_str());
    if (!a.quiet && scene.bare_mesh)
        std::printf("mesh %s: %s\n", scene.name.c_str(), describe_mesh_framing(scene).c_str());
    if (!a.quiet && preview_light)
        std::printf(
            "preview light: a uniform white environment (constant, radiance %g), as the mesh "
            "has no emitter; --no-preview-light turns it off\n",
            kPreviewRadiance);
    // On stderr even when quiet, as the loaders' warnings.
    if (count_emitters(scene) == 0)
        std::fprintf(stderr, "tide: warning: %s has no emitter%s: the image will be black\n",
                     a.scene.c_str(), scene.bare_mesh ? " (--no-preview-light)" : "");
    if (!a.quiet && o.skip)
        std::printf("resuming %s: %llu of %llu samples done\n", a.resume.c_str(),
                    static_cast<unsigned long long>(o.skip),
                    static_cast<unsigned long long>(npix * o.spp));
    std::fflush(stdout);
    ProgressFn progress;
    if (tty)
        progress = [&](uint64_t done, uint64_t total, double s) {
            double rate = s > 0.0 ? (done - o.skip) / s : 0.0;
            double eta = rate > 0.0 ? (total - done) / rate : 0.0;
            std::fprintf(stderr, "\r  %s / %s samples, %s samples/s, ETA %.0f s   ",
                         format_count(done).c_str(), format_count(total).c_str(),
                         format_count(rate).c_str(), eta);
            std::fflush(stderr);
        };
    o.stop = stop;
    RenderResult r = render(scene, device, o, progress);
    if (tty) std::fprintf(stderr, "\n");
    Film film = with_base(r.film);
    if (!a.quiet) print_summary(o, r, device, film);
    Metadata md = metadata(film, r.linear_done, r.seconds, r.drops);
    JobResult j;
    for (const std::string& path : a.outputs) {
        write_image(path, film, md);
        j.outputs.push_back(path);
        if (!a.quiet) std::printf("wrote %s%s\n", path.c_str(), r.complete ? "" : " (partial)");
    }
    j.complete = r.complete;
    j.spp = static_cast<double>(film.samples()) / npix;
    j.seconds = r.seconds;
    j.setup_seconds = r.setup_seconds;
    j.samples_per_second = r.seconds > 0.0 ? r.samples / r.seconds : 0.0;
    j.error = film.summary();
    j.paths = r.paths;
    j.bytes_per_path = r.bytes_per_path;
    return j;
}
}  // namespace tide::app
