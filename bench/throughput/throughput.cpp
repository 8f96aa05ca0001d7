#include "throughput/throughput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "error.h"
#include "throughput/embree.h"
#include "throughput/report.h"
#include "throughput/scenes.h"

namespace tide::bench {
namespace {
std::string load_average() {
    std::ifstream f("/proc/loadavg");
    std::string a, b, c;
    f >> a >> b >> c;
    return a + " " + b + " " + c;
}

// A result disagrees with Embree's: a hit against a miss, or another primitive at a distance
// more than 1e-4 (relative) away. Any-hit results differ only in hit against miss.
bool mismatch(bool any_hit, float ta, uint32_t pa, float tb, uint32_t pb) {
    bool ha = pa != TIDE_NO_HIT, hb = pb != TIDE_NO_HIT;
    if (ha != hb) return true;
    if (!ha || any_hit || pa == pb) return false;
    return std::fabs(ta - tb) > 1e-4f * std::fmax(std::fabs(ta), std::fabs(tb));
}

size_t count_mismatches(const RayBatch& b, const std::vector<size_t>& sample, const Hits& h,
                        const Hits& ref) {
    size_t n = 0;
    for (size_t i : sample) n += mismatch(b.any_hit, h.t[i], h.prim[i], ref.t[i], ref.prim[i]);
    return n;
}

// Every `stride`-th ray, at most `count` of them.
std::vector<size_t> sample_of(size_t n, size_t count) {
    std::vector<size_t> s;
    size_t stride = std::max<size_t>(1, n / std::max<size_t>(1, count));
    for (size_t i = 0; i < n && s.size() < count; i += stride) s.push_back(i);
    return s;
}

BatchResult run_batch(const RayBatch& b, ClTracer& cl, const NativeTracer& native,
                      const EmbreeTracer& embree, const ThroughputOptions& o) {
    BatchResult r;
    r.name = b.name;
    r.kernel = b.any_hit ? "connect" : "extend";
    r.rays = b.size();
    Hits h_cl, h_native, h_e1, h_e1m, ref;
    cl.load(b);
    r.tracers = {{"opencl", [&] { cl.run(); }, {}},
                 {"native", [&] { native.trace(b, h_native); }, {}},
                 {"embree1", [&] { embree.trace(b, EmbreeCall::One, h_e1); }, {}},
                 {"embree1M", [&] { embree.trace(b, EmbreeCall::Stream, h_e1m); }, {}}};
    time_in_turns(r.tracers, b.size(), o.repeats, o.min_seconds);
    for (Timed& t : r.tracers) t.pass = nullptr;  // they refer to this frame
    cl.read(h_cl);
    r.counts = cl.counts();
    std::vector<size_t> sample = sample_of(b.size(), o.check_rays);
    embree.trace_sample(b, sample, ref);
    r.checked = sample.size();
    r.mismatch_opencl = count_mismatches(b, sample, h_cl, ref);
    r.mismatch_native = count_mismatches(b, sample, h_native, ref);
    return r;
}

SceneResult run_scene(const std::string& name, const DeviceInfo& dev, const ThroughputOptions& o,
                      std::string* embree_version) {
    Scene scene = make_throughput_scene(name);
    DeviceScene ds = prepare_scene(scene);
    SceneResult s;
    s.name = name;
    s.triangles = ds.bvh.tris.size();
    s.bvh_nodes = ds.bvh.nodes.size();
    s.bvh_depth = ds.bvh.depth;
    s.bvh_seconds = ds.build_seconds;
    {
        std::vector<RayBatch> batches = make_ray_batches(scene, ds.bvh, o.rays, o.threads);
        EmbreeTracer embree(ds.bvh.tris, o.threads);
        *embree_version = embree.version();
        s.embree_seconds = embree.build_seconds();
        NativeTracer native(ds.bvh, ds.prim_info, o.threads);
        ClTracer cl(dev, ds, o.rays);
        s.opencl_build = cl.build_report();
        s.counters_build_seconds = cl.counters_build_seconds();
        for (const RayBatch& b : batches) s.batches.push_back(run_batch(b, cl, native, embree, o));
    }  // their memory freed before the render
    if (o.render_spp > 0) {
        s.profile = profile_render(scene, dev, o.render_size, o.render_spp);
        s.has_profile = true;
    }
    if (o.pipeline_spp > 0) {
        s.pipelines =
            compare_pipelines(scene, dev, o.render_size, o.pipeline_spp, o.repeats, o.min_seconds);
        s.has_pipelines = true;
    }
    return s;
}
}  // namespace

int run_throughput(const ThroughputOptions& o) {
    // The numbers' ranges are checked by the command line (host/app/cmd_bench.cpp).
    std::vector<std::string> names = o.scenes.empty() ? throughput_scene_names() : o.scenes;
    const std::vector<std::string> known = throughput_scene_names();
    for (const std::string& n : names)
        if (std::find(known.begin(), known.end(), n) == known.end())
            throw Error("unknown bench scene '" + n + "' (" + scene_list() + ")");
    DeviceInfo dev = select_device(o.device);
    RunInfo run;
    run.device = dev.name + " (" + dev.platform_name + ", " + dev.driver + ")";
    run.rays = o.rays;
    run.threads = o.threads;
    run.repeats = o.repeats;
    run.min_seconds = o.min_seconds;
    run.check_rays = o.check_rays;
    run.load_before = load_average();
    std::printf(
        "tide bench throughput: %zu rays per batch; OpenCL on %s; native and Embree on "
        "%d threads; %d repeats of >= %.0f ms (Mrays/s as median/best); load average "
        "%s\n",
        o.rays, run.device.c_str(), o.threads, o.repeats, 1e3 * o.min_seconds,
        run.load_before.c_str());
    std::vector<SceneResult> scenes;
    for (const std::string& n : names) {
        scenes.push_back(run_scene(n, dev, o, &run.embree_version));
        print_scene(scenes.back());
        if (scenes.back().has_profile) print_render_profile(n, scenes.back().profile);
        if (scenes.back().has_pipelines) print_pipelines(n, scenes.back().pipelines);
        std::fflush(stdout);
    }
    print_pipeline_summary(scenes);
    run.load_after = load_average();
    std::printf("\nEmbree %s; load average after: %s\n", run.embree_version.c_str(),
                run.load_after.c_str());
    if (!o.json.empty()) {
        std::ofstream f(o.json);
        f << to_json(run, scenes).dump(2) << "\n";
        if (!f) throw Error("cannot write " + o.json);
        std::printf("wrote %s\n", o.json.c_str());
    }
    return 0;
}
}  // namespace tide::bench
