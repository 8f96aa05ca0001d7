// The configurations `tide bench convergence` compares: a baseline (Tide's defaults, but the
// sort fixed to none) and variations along one axis each: estimator, hemisphere sampling,
// light pick, sampler, sort mode, firefly clamp.
#pragma once
#include <string>
#include <vector>

#include "render/render.h"

namespace tide::convergence {
struct Config {
    std::string name;               // "baseline" or "axis=value", e.g. "sampler=sobol"
    std::string axis;               // "baseline", "estimator", "hemisphere", ...
    IntegratorSettings integrator;  // seed and depths left to the caller
    PipelineSettings pipeline;
};

// Every configuration, the baseline first.
std::vector<Config> all_configs();

// The configurations named (every one when `names` is empty), in the order of all_configs().
// Throws tide::Error naming an unknown configuration and listing the known ones.
std::vector<Config> select_configs(const std::vector<std::string>& names);
}  // namespace tide::convergence
