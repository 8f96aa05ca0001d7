// tide_bench: throughput of the wavefront pipeline on the Cornell box, with the error each
// render reaches beside its speed. Two runs of the same render in one process:
//  1. without profiling: samples/s of the whole pipeline (waves only, after a warm-up);
//  2. with OpenCL profiling events (which serialize launches): per-stage milliseconds per
//     bounce, and extend / connect Mrays/s from kernel time alone.
// Usage: tide_bench [--width W] [--height H] [--spp N] [--device SPEC] [--scene NAME]
#include <CLI/CLI.hpp>
#include <cstdio>

#include "cl/device.h"
#include "error.h"
#include "render/render.h"
#include "scene/scene.h"

using namespace tide;

int main(int argc, char** argv) {
    CLI::App app{"tide_bench: wavefront throughput per stage"};
    int width = 512, height = 512;
    uint32_t spp = 8;
    std::string device_spec, scene_name = "cornell";
    app.add_option("--width", width)->capture_default_str();
    app.add_option("--height", height)->capture_default_str();
    app.add_option("--spp", spp)->capture_default_str();
    app.add_option("--device", device_spec);
    app.add_option("--scene", scene_name)->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    try {
        Scene scene = load_scene(scene_name);
        DeviceInfo dev = select_device(device_spec);
        RenderOptions o;
        o.width = width;
        o.height = height;
        o.spp = 1;
        render(scene, dev, o);  // warm-up: program build and first launches compile
        o.spp = spp;
        RenderResult plain = render(scene, dev, o);
        o.profile = true;
        RenderResult prof = render(scene, dev, o);

        Film::Summary e = plain.film.summary();
        std::printf("scene %s %dx%d, %u spp, %zu paths in flight, device %s\n", scene_name.c_str(),
                    width, height, spp, plain.paths, dev.name.c_str());
        std::printf("samples/s: %.3g (%.3f s for %llu samples; profiled run %.3f s)\n",
                    plain.samples / plain.seconds, plain.seconds,
                    static_cast<unsigned long long>(plain.samples), prof.seconds);
        std::printf("error: mean radiance %.5g +- %.2g, rms per-pixel std. error %.4g (%.2f%%)\n",
                    e.mean, e.mean_std_error, e.rms_std_error, 100.0 * e.rms_std_error / e.mean);
        StageStats::Row t = prof.stats.total();
        auto rate = [&](Stage s) {
            int i = static_cast<int>(s);
            return t.seconds[i] > 0.0 ? t.items[i] / t.seconds[i] * 1e-6 : 0.0;
        };
        std::printf("extend: %.2f Mrays/s, connect: %.2f Mrays/s (kernel time only)\n",
                    rate(Stage::Extend), rate(Stage::Connect));
        std::printf("\nms per bounce (profiling events), rays in the extension queue:\n");
        std::vector<int> used;  // stages launched in this scene (one shade kernel per BRDF type)
        for (int i = 0; i < kStageCount; ++i)
            if (t.launches[i] > 0) used.push_back(i);
        std::printf("%6s %10s", "bounce", "paths");
        for (int i : used) std::printf(" %13s", stage_name(stage_at(i)));
        std::printf("\n");
        for (size_t b = 0; b < prof.stats.bounce.size(); ++b) {
            const StageStats::Row& r = prof.stats.bounce[b];
            std::printf("%6zu %10llu", b,
                        static_cast<unsigned long long>(r.items[static_cast<int>(Stage::Extend)]));
            for (int i : used) std::printf(" %13.2f", r.seconds[i] * 1e3);
            std::printf("\n");
        }
        std::printf("%6s %10llu", "total",
                    static_cast<unsigned long long>(t.items[static_cast<int>(Stage::Extend)]));
        for (int i : used) std::printf(" %13.2f", t.seconds[i] * 1e3);
        std::printf("\n");
    } catch (const Error& e) {
        std::fprintf(stderr, "tide_bench: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
