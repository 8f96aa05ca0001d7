#include "convergence/configs.h"

#include <algorithm>

#include "error.h"

namespace tide::convergence {
namespace {
// The clamp of "clamp=on": an RGB length of 10, several times the brightest diffuse bounce
// of the suite's scenes, so it cuts fireflies but not the direct light.
constexpr float kClampOn = 10.0f;
}  // namespace

std::vector<Config> all_configs() {
    Config base;
    base.name = base.axis = "baseline";
    base.pipeline.sort = SortMode::None;
    std::vector<Config> out = {base};
    auto vary = [&](const std::string& axis, const std::string& value, auto&& set) {
        Config c = base;
        c.axis = axis;
        c.name = axis + "=" + value;
        set(c);
        out.push_back(c);
    };
    vary("estimator", enum_name(Estimator::Nee),
         [](Config& c) { c.integrator.estimator = Estimator::Nee; });
    vary("estimator", enum_name(Estimator::Bsdf),
         [](Config& c) { c.integrator.estimator = Estimator::Bsdf; });
    vary("hemisphere", name_of(kHemisphereNames, true),
         [](Config& c) { c.integrator.uniform_hemisphere = true; });
    vary("light-pick", enum_name(LightPick::Contribution),
         [](Config& c) { c.integrator.light_pick = LightPick::Contribution; });
    vary("light-pick", enum_name(LightPick::Uniform),
         [](Config& c) { c.integrator.light_pick = LightPick::Uniform; });
    vary("sampler", enum_name(Sampler::Sobol),
         [](Config& c) { c.integrator.sampler = Sampler::Sobol; });
    vary("sort", enum_name(SortMode::Type), [](Config& c) { c.pipeline.sort = SortMode::Type; });
    vary("sort", enum_name(SortMode::Material),
         [](Config& c) { c.pipeline.sort = SortMode::Material; });
    vary("clamp", "on", [](Config& c) { c.integrator.clamp = kClampOn; });
    return out;
}

std::vector<Config> select_configs(const std::vector<std::string>& names) {
    std::vector<Config> all = all_configs();
    if (names.empty()) return all;
    for (const std::string& n : names)
        if (std::none_of(all.begin(), all.end(), [&](const Config& c) { return c.name == n; })) {
            std::string known;
            for (const Config& c : all) known += (known.empty() ? "" : ", ") + c.name;
            throw Error("--configs: unknown configuration \"" + n + "\" (known: " + known + ")");
        }
    std::vector<Config> out;
    for (const Config& c : all)
        if (std::find(names.begin(), names.end(), c.name) != names.end()) out.push_back(c);
    return out;
}
}  // namespace tide::convergence
