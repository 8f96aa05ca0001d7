#include "render/render.h"

#include <algorithm>
#include <chrono>

#include "error.h"
#include "render/megakernel.h"
#include "render/memory_budget.h"
#include "scene/device_scene.h"

namespace tide {
namespace {
using clock = std::chrono::steady_clock;

// The waves of a render on either pipeline (Wavefront or Megakernel: the same interface).
template <typename Pipe>
RenderResult run_waves(Pipe& pipe, const DeviceScene& ds, const Camera& cam,
                       const DeviceInfo& device, const RenderOptions& o, const ProgressFn& progress,
                       clock::time_point t0) {
    uint64_t npix = static_cast<uint64_t>(cam.width) * cam.height;  // the crop window
    uint64_t total = npix * o.spp;
    size_t pool = std::min<uint64_t>(pipe.paths(), total);
    RenderResult r;
    r.paths = pool;
    r.sort = pipe.sort_mode();
    r.bytes_per_path = pipe.bytes_per_path();
    r.scene_bytes = scene_bytes(ds);
    r.film_bytes = npix * film_pixel_bytes(ds);
    r.build = pipe.build_report();
    r.device = device.name;
    auto t1 = clock::now();
    r.setup_seconds = std::chrono::duration<double>(t1 - t0).count();

    uint64_t begin = npix * o.first_sample, done = std::min(o.skip, total);
    double last_checkpoint = 0.0;
    while (done < total && !(o.stop && o.stop->load())) {
        const uint64_t end = pipe.wave_end(begin + done, begin + total);
        pipe.run_wave(begin + done, end - (begin + done));
        done = end - begin;
        double elapsed = std::chrono::duration<double>(clock::now() - t1).count();
        if (progress) progress(done, total, elapsed);
        if (o.checkpoint && done < total && elapsed - last_checkpoint >= o.checkpoint_seconds) {
            o.checkpoint(pipe.read_film(), done);
            last_checkpoint = elapsed;
        }
        if (o.time_limit > 0.0 && elapsed >= o.time_limit) break;
    }
    r.film = pipe.read_film();
    r.seconds = std::chrono::duration<double>(clock::now() - t1).count();
    r.samples = done - std::min(o.skip, total);
    r.first_linear = begin;
    r.linear_done = done;
    r.complete = done == total;
    r.drops = pipe.drop_counts();
    r.nan_dropped = r.drops.nan_total();
    r.stats = pipe.stats();
    return r;
}
}  // namespace

RenderResult render(const Scene& scene, const DeviceInfo& device, const RenderOptions& o,
                    const ProgressFn& progress) {
    int width = o.width > 0 ? o.width : scene.width;
    int height = o.height > 0 ? o.height : scene.height;
    if (width <= 0 || height <= 0 || static_cast<uint64_t>(width) * height > (1u << 28))
        throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                    " out of range (1 to 2^28 pixels)");
    if (o.spp == 0) throw Error("--spp must be at least 1");
    auto t0 = clock::now();
    const Scene* sc = &scene;
    Scene uniform;  // --hemisphere uniform: every Lambert material samples uniformly
    if (o.integrator.uniform_hemisphere) {
        uniform = scene;
        for (SceneMaterial& m : uniform.materials)
            if (m.type == TIDE_BRDF_LAMBERT) m.flags |= TIDE_BRDF_F_UNIFORM;
        sc = &uniform;
    }
    DeviceScene ds = prepare_scene(*sc, o.integrator.light_pick == LightPick::Uniform);
    Camera cam = make_camera(scene.camera, width, height);
    // Mitsuba's duv_dx and duv_dy: the camera's ray differentials, scaled for these samples.
    if (ds.features.aov_uv_partials) ds.features.aov_packed += aov_differential_options(cam, o.spp);
    size_t paths = o.memory_budget ? paths_for_budget(ds, cam, o, device) : o.paths;
    const uint64_t total = static_cast<uint64_t>(cam.width) * cam.height * o.spp;
    if (o.pipeline.pipeline == Pipeline::Megakernel) {
        Megakernel mk(device, ds, cam, o.integrator, o.pipeline, paths, o.profile, total);
        return run_waves(mk, ds, cam, device, o, progress, t0);
    }
    Wavefront wf(device, ds, cam, o.integrator, o.pipeline, paths, o.profile, total);
    return run_waves(wf, ds, cam, device, o, progress, t0);
}
}  // namespace tide
