#include "throughput/render_profile.h"

#include <cstdio>

#include "render/render.h"

namespace tide::bench {
namespace {
constexpr int kExtend = static_cast<int>(Stage::Extend);
constexpr int kConnect = static_cast<int>(Stage::Connect);

double ratio(uint64_t a, uint64_t b) {
    return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
}
}  // namespace

RenderProfile profile_render(const Scene& scene, const DeviceInfo& device, int size, uint32_t spp) {
    RenderOptions o;
    o.width = size;
    o.height = size;
    o.spp = 1;
    render(scene, device, o);  // warm-up
    o.spp = spp;
    o.profile = true;
    RenderResult r = render(scene, device, o);
    RenderProfile p;
    p.size = size;
    p.spp = spp;
    p.paths = r.paths;
    p.seconds = r.seconds;
    p.samples_per_s = static_cast<double>(r.samples) / r.seconds;
    p.stats = r.stats;
    StageStats::Row t = r.stats.total();
    for (int i = 0; i < kStageCount; ++i)
        if (t.launches[i] > 0) p.stages.push_back(i);
    return p;
}

void print_render_profile(const std::string& scene, const RenderProfile& p) {
    std::printf(
        "render profile: %s %dx%d, %u spp, %zu paths in flight, %.2f s with profiling "
        "events (%.3g samples/s)\n",
        scene.c_str(), p.size, p.size, p.spp, p.paths, p.seconds, p.samples_per_s);
    std::printf("%6s %9s %9s %9s | ms:", "bounce", "extended", "occupancy", "shadow");
    for (int i : p.stages) std::printf(" %13s", stage_name(stage_at(i)));
    std::printf("\n");
    const uint64_t camera = p.stats.bounce.empty() ? 0 : p.stats.bounce[0].items[kExtend];
    for (size_t b = 0; b < p.stats.bounce.size(); ++b) {
        const StageStats::Row& r = p.stats.bounce[b];
        std::printf("%6zu %9llu %9.3f %9.3f |    ", b,
                    static_cast<unsigned long long>(r.items[kExtend]),
                    ratio(r.items[kExtend], camera), ratio(r.items[kConnect], r.items[kExtend]));
        for (int i : p.stages) std::printf(" %13.2f", 1e3 * r.seconds[i]);
        std::printf("\n");
    }
    StageStats::Row t = p.stats.total();
    std::printf("%6s %9llu %9s %9s |    ", "total",
                static_cast<unsigned long long>(t.items[kExtend]), "", "");
    for (int i : p.stages) std::printf(" %13.2f", 1e3 * t.seconds[i]);
    std::printf("\n%38s M items/s:", "");
    for (int i : p.stages) std::printf(" %13.1f", t.items[i] / t.seconds[i] * 1e-6);
    std::printf("\n");
}

nlohmann::ordered_json to_json(const RenderProfile& p) {
    nlohmann::ordered_json bounces = nlohmann::ordered_json::array();
    const uint64_t camera = p.stats.bounce.empty() ? 0 : p.stats.bounce[0].items[kExtend];
    auto stage_ms = [&](const StageStats::Row& r) {
        nlohmann::ordered_json ms;
        for (int i : p.stages) ms[stage_name(stage_at(i))] = 1e3 * r.seconds[i];
        return ms;
    };
    for (size_t b = 0; b < p.stats.bounce.size(); ++b) {
        const StageStats::Row& r = p.stats.bounce[b];
        bounces.push_back({{"bounce", b},
                           {"extended", r.items[kExtend]},
                           {"occupancy", ratio(r.items[kExtend], camera)},
                           {"shadow_per_extended", ratio(r.items[kConnect], r.items[kExtend])},
                           {"ms", stage_ms(r)}});
    }
    StageStats::Row t = p.stats.total();
    nlohmann::ordered_json rates;
    for (int i : p.stages) rates[stage_name(stage_at(i))] = t.items[i] / t.seconds[i] * 1e-6;
    return {{"size", p.size},
            {"spp", p.spp},
            {"paths_in_flight", p.paths},
            {"seconds", p.seconds},
            {"samples_per_s", p.samples_per_s},
            {"bounces", bounces},
            {"total_ms", stage_ms(t)},
            {"mitems_per_s", rates}};
}
}  // namespace tide::bench
