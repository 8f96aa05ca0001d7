// The results of `tide bench convergence` and their outputs: CSV (one row per point), JSON
// (everything, the references included) and summary.md (configurations ranked at equal time).
#pragma once
#include <string>
#include <vector>

#include "convergence/reference.h"

namespace tide::convergence {
struct ConvergencePoint {
    uint32_t spp = 0;
    double seconds = 0.0;  // render time of samples [0, spp) (waves; no compile, no upload)
    double mse = 0.0, rel_mse = 0.0;
    double efficiency() const { return mse > 0.0 && seconds > 0.0 ? 1.0 / (mse * seconds) : 0.0; }
};

struct ConfigResult {
    std::string name, axis;
    std::vector<ConvergencePoint> points;  // by doubling spp
};

struct SceneResult {
    std::string scene;  // as given to --scenes
    int width = 0, height = 0;
    uint32_t max_depth = 0;
    Reference reference;
    std::vector<ConfigResult> configs;
};

// A configuration's MSE and relMSE at `seconds`: interpolated linearly in log(error) against
// log(time) between the points around it; before the first or after the last point,
// extrapolated from the nearest one with slope -1 (error proportional to 1 / time, as
// Monte Carlo converges).
ConvergencePoint at_time(const ConfigResult& c, double seconds);

// The common time of a scene's ranking: the shortest of the configurations' longest times,
// so that each configuration is interpolated there, none extrapolated beyond its data.
double equal_time(const SceneResult& s);

void write_csv(const std::string& path, const std::vector<SceneResult>& results);
void write_json(const std::string& path, const std::vector<SceneResult>& results,
                const std::string& command);
void write_summary(const std::string& path, const std::vector<SceneResult>& results,
                   const std::string& command, const std::string& device);
}  // namespace tide::convergence
