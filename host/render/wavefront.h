// The wavefront integrator: path-state pool, queues and stage kernels on one device, and the
// bounce loop that launches them. A wave is a run of consecutive linear sample indices
// j = sample * npix + pixel. The megakernel traces one j per slot per wave; the wavefront's pool
// is persistent: a slot whose path ended takes its next sample of the wave (kernels/shared/
// pool.h), so a wave is several times the pool and every launch runs near the pool's size.
#pragma once
#include <CL/opencl.hpp>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cl/device.h"
#include "error.h"
#include "cl/program.h"
#include "cl/stage.h"
#include "kernels/shared/options.h"
#include "kernels/shared/pool.h"
#include "render/enum_names.h"
#include "render/film.h"
#include "render/kernel_args.h"
#include "render/path_state.h"
#include "render/sort_keys.h"
#include "scene/device_scene.h"

namespace tide {
// The names of the options' values (--estimator and the others, the printed summary and the
// EXR metadata): one table per enum, found by enum_name (render/enum_names.h).
// The estimator goes to the kernels as a number (-DTIDE_ESTIMATOR), kernels/shared/options.h.
enum class Estimator { Mis, Nee, Bsdf };
static_assert(static_cast<int>(Estimator::Mis) == TIDE_ESTIMATOR_MIS &&
                  static_cast<int>(Estimator::Nee) == TIDE_ESTIMATOR_NEE &&
                  static_cast<int>(Estimator::Bsdf) == TIDE_ESTIMATOR_BSDF,
              "Estimator's values are the kernels' TIDE_ESTIMATOR_*");
constexpr EnumName<Estimator> kEstimatorNames[] = {
    {Estimator::Mis, "mis"}, {Estimator::Nee, "nee"}, {Estimator::Bsdf, "bsdf"}};
constexpr const auto& enum_names(Estimator) {
    return kEstimatorNames;
}

enum class LightPick { Contribution, Power, Uniform };
constexpr EnumName<LightPick> kLightPickNames[] = {{LightPick::Contribution, "contribution"},
                                                   {LightPick::Power, "power"},
                                                   {LightPick::Uniform, "uniform"}};
constexpr const auto& enum_names(LightPick) {
    return kLightPickNames;
}

// The kernels' arithmetic (kernels/shared/compat.h, `real`): float, or double (-DTIDE_DOUBLE),
// the reference the float build's error is measured against; needs cl_khr_fp64.
enum class Precision { Float, Double };
constexpr EnumName<Precision> kPrecisionNames[] = {{Precision::Float, "float"},
                                                   {Precision::Double, "double"}};
constexpr const auto& enum_names(Precision) {
    return kPrecisionNames;
}
// Bytes of a `real` path-state field.
inline size_t real_bytes(Precision p) {
    return p == Precision::Double ? sizeof(double) : sizeof(float);
}
// Throws tide::Error naming the device where it has no cl_khr_fp64 (double kernels).
void require_fp64(const DeviceInfo& device);
// Where the uniforms come from (kernels/shared/sampler.h): a hash per (sample, dimension), or
// Owen-scrambled Sobol points (Burley 2020) per dimension group.
enum class Sampler { Independent, Sobol };
constexpr EnumName<Sampler> kSamplerNames[] = {{Sampler::Independent, "independent"},
                                               {Sampler::Sobol, "sobol"}};
constexpr const auto& enum_names(Sampler) {
    return kSamplerNames;
}
// The names of IntegratorSettings' uniform_hemisphere (--hemisphere) and spherical_triangles
// (--triangle-sampling), in the order --help lists them.
constexpr EnumName<bool> kHemisphereNames[] = {{false, "cosine"}, {true, "uniform"}};
constexpr EnumName<bool> kTriangleSamplingNames[] = {{true, "spherical"}, {false, "area"}};

struct IntegratorSettings {
    uint32_t max_depth = 16;  // Mitsuba's max_depth: 1 = emitters only, 2 = direct light
    uint32_t rr_depth = 5;    // bounce from which Russian roulette applies
    uint32_t seed = 0;
    Estimator estimator = Estimator::Mis;
    // By power: at equal time it beat picking by contribution on every scene measured (the
    // Cornell box, the Veach scene, 288 small lights; bench/equal_time.sh). Contribution
    // picking lowers the variance per sample (by about 30% with 288 lights) but costs more
    // time per shading point than that saves on PoCL, and stops the shade kernel's
    // vectorization.
    LightPick light_pick = LightPick::Power;
    float clamp = INFINITY;            // longest contribution; inf: no clamp (the kernels omit it)
    bool uniform_hemisphere = false;   // Lambert: uniform instead of cosine sampling
    bool spherical_triangles = false;  // triangle lights by solid angle (Arvo 1995)
    Precision precision = Precision::Float;
    Sampler sampler = Sampler::Independent;

    // -D options of the kernels for these settings and this scene's lights; with
    // `fixed_light_count` false (--kernels generic) the count is not a compile-time constant.
    std::string build_options(const DeviceScene& scene, bool fixed_light_count = true) const;
};

// The path-state groups (TIDE_PSG_*, kernels/shared/path_state.h) that kernels built for these
// features and settings need: a path carries only those fields.
uint32_t path_state_groups(const SceneFeatures& f, const IntegratorSettings& s,
                           uint32_t light_count);
// The same for a scene's kernels in a kernel mode (generic kernels have every feature).
uint32_t path_state_groups(const DeviceScene& scene, const IntegratorSettings& s, KernelMode mode);
// Every -D option of a pipeline's program (both pipelines build with the same): the scene's
// features, the settings and the path-state layout of `groups`.
std::string program_options(const DeviceScene& scene, const IntegratorSettings& s, KernelMode mode,
                            uint32_t groups);

// Picking by contribution loops over every light per shading point (as the lecture shows:
// Bikker, "BRDFs", docs/brdfs.md) up to this many lights (kernels/shared/lights.h); above, it
// descends the light BVH (host/scene/light_bvh.h).
constexpr uint32_t kMaxContributionLights = TIDE_MAX_CONTRIBUTION_LIGHTS;

// Per-stage totals, by bounce. Seconds come from OpenCL profiling events (only when
// profiling is on); items are the queue lengths launched (rays, paths).
// Per-stage drop counters of a render (kernels/shared/scene_types.h, Counters): samples
// whose NaN or Inf was caught in the shade kernels, in connect and in accumulate (each counted
// once, by the stage that produced it), and samples the firefly clamp cut.
struct DropCounts {
    uint32_t nan_shade = 0, nan_connect = 0, nan_accumulate = 0;
    uint32_t clamped = 0;
    uint64_t nan_total() const { return uint64_t(nan_shade) + nan_connect + nan_accumulate; }
};

struct StageStats {
    struct Row {
        std::array<double, kStageCount> seconds{};
        std::array<uint64_t, kStageCount> items{};
        std::array<uint64_t, kStageCount> launches{};
    };
    std::vector<Row> bounce;  // bounce[0]: camera rays (generate, accumulate count here too)
    Row total() const;
};

// The shared kernel arguments of a scene's buffers b (with its vertex attributes va), the
// camera and the settings; the film, counters and AOV sums are left to the caller (allocate).
KernelArgs scene_kernel_args(const SceneBuffers& b, const VertexAttributes& va,
                             const DeviceScene& scene, const Camera& camera,
                             const IntegratorSettings& s);

// What the two pipelines (Wavefront, Megakernel) share: the device's context and queue, the
// camera, the program's build report, the scene's buffers, the path state, the kernels'
// shared arguments (render/kernel_args.h: the scene's tables, the vertex attributes, the
// film, the counters, the AOV sums) and the stage totals. render() drives either pipeline
// through the same interface: paths, build_report, run_wave, finish, read_film, drop_counts,
// stats.
class PipelineBase {
  public:
    size_t paths() const { return paths_; }
    const BuildReport& build_report() const { return build_; }  // program build, cache hit
    void finish() { queue_.finish(); }                          // waits for the waves enqueued
    Film read_film();
    DropCounts drop_counts();  // dropped for NaN/Inf per stage and clamped, so far
    const StageStats& stats() const { return stats_; }

  protected:
    // The crop window's pixels: one film layer (the film has film_layers_ of them).
    size_t film_pixels() const { return static_cast<size_t>(camera_.width) * camera_.height; }
    PipelineBase(const Camera& camera, bool profile) : camera_(camera), profile_(profile) {}
    // Checks double support, sizes the pool from device memory (`paths` 0, at most
    // `max_paths`) at `bytes_per_path`, and makes the context and queue.
    void open(const DeviceInfo& device, const IntegratorSettings& settings, size_t bytes_per_path,
              size_t paths, uint64_t max_paths);
    // Uploads the scene, allocates the path state of `groups`, the film (black, film_layers_
    // layers), the counters (zero) and the AOV sums, and fills args_; `more` allocates the
    // pipeline's own buffers.
    // A failed allocation throws the error naming the sizes.
    void allocate(const DeviceInfo& device, const DeviceScene& scene,
                  const IntegratorSettings& settings, KernelMode mode, uint32_t groups,
                  size_t bytes_per_path, const std::function<void()>& more = {});
    // n work-items of k from id `offset`, in work-groups of 64, counted in bounce `bounce`
    // of the stats (with profiling, also the kernel's time, waiting for it).
    void launch(cl::Kernel& k, Stage s, uint32_t n, uint32_t offset, uint32_t bounce);
    // Adds the finished samples [begin, begin + n) of the path state into the film.
    void accumulate(cl::Kernel& k, uint64_t begin, uint32_t n);

    cl::Context context_;
    cl::CommandQueue queue_;
    Camera camera_;
    BuildReport build_;
    size_t paths_ = 0;
    uint32_t film_layers_ = 1;  // films the device adds into; read_film sums them
    bool profile_ = false;
    SceneBuffers scene_;
    PathStateBuffers state_;
    KernelArgs args_;  // tri_normals, tri_uvs: scene_'s, or zeros for generic kernels without them
    StageStats stats_;
};

class Wavefront : public PipelineBase {
  public:
    // `paths` is the pool size (paths in flight); 0 sizes it from device memory, to at most
    // `max_paths` (the samples of the render: a pool larger than them would never fill). The
    // pool is then shaped (pool_shape), which may make it a little smaller.
    Wavefront(const DeviceInfo& device, const DeviceScene& scene, const Camera& camera,
              const IntegratorSettings& settings, const PipelineSettings& pipeline, size_t paths,
              bool profile = false, uint64_t max_paths = UINT64_MAX);

    SortMode sort_mode() const { return sort_; }  // --sort resolved (never Auto)
    KernelMode kernel_mode() const { return kernel_mode_; }
    // Device memory per path in flight: the path state (its TIDE_PSG_* groups, its `real`
    // fields in the kernels' precision), the queues' slot indices and a film pixel of
    // `film_pixel` bytes (a slot's film layer, pool.h: at most one pixel per slot).
    static size_t bytes_per_path(uint32_t groups, SortMode sort, Precision precision,
                                 size_t film_pixel);
    size_t bytes_per_path() const { return bytes_per_path_; }

    // The pool's shape for `paths` slots and a crop window of npix pixels (pool.h): with at
    // least one slot per pixel, npix groups (a pixel each) of floor(paths / npix) layers, so
    // the film takes one pixel per slot and up to half of a pool below 2 npix goes unused;
    // with fewer slots than pixels, one layer of `paths` groups (ceil or floor of
    // npix / paths pixels each).
    struct PoolShape {
        uint32_t groups = 1, layers = 1;
        size_t slots() const { return static_cast<size_t>(groups) * layers; }
    };
    static PoolShape pool_shape(size_t paths, uint64_t npix);
    // Waves end on multiples of a round (one sample per pixel and layer, about the pool): up to
    // kWaveRounds rounds, so only a wave's last round drains the pool, and fewer where the
    // range is under kMinWaves waves of that, so that progress, checkpoints and the time limit
    // still come several times per render.
    static constexpr uint64_t kWaveRounds = 4, kMinWaves = 8;
    // The end of the wave that starts at linear sample `begin`, at most `end`.
    uint64_t wave_end(uint64_t begin, uint64_t end) const;
    // Traces linear samples [begin, begin + n) and adds them to the film.
    void run_wave(uint64_t begin, uint64_t n);

  private:
    // Where a shade kernel finds its paths: queue[begin, begin + count).
    struct ShadeRange {
        const cl::Buffer* queue = nullptr;
        uint32_t begin = 0, count = 0;
    };
    struct ShadeRanges {
        std::array<ShadeRange, TIDE_BRDF_TYPES> type;  // shade kernel t's
        ShadeRange miss;                               // the miss stage's
    };

    uint32_t fill(Stage stage, const PoolChunk& chunk);
    uint32_t generate(const PoolChunk& chunk) { return fill(Stage::Generate, chunk); }
    uint32_t regenerate(const PoolChunk& chunk) { return fill(Stage::Regenerate, chunk); }
    void extend(uint32_t n);
    void allocate_sort(const DeviceScene& scene);
    ShadeRanges sort(uint32_t n);
    void shade(const ShadeRanges& ranges);
    void shade_range(Stage s, const ShadeRange& r);
    Counters compact(uint32_t n);
    void connect(uint32_t n);
    void swap_queues() { std::swap(current_, next_); }
    void launch(Stage s, uint32_t n, uint32_t offset = 0) {  // n work-items from id `offset`
        PipelineBase::launch(kernel(s), s, n, offset, bounce_);
    }
    cl::Kernel& kernel(Stage s) { return kernels_[static_cast<int>(s)]; }

    IntegratorSettings settings_;
    PoolShape shape_;
    size_t bytes_per_path_ = 0;
    std::vector<uint32_t> brdf_types_;
    SortMode sort_ = SortMode::None;
    KernelMode kernel_mode_ = KernelMode::Specialized;
    SortKeys keys_;
    std::array<cl::Kernel, kStageCount> kernels_;
    cl::Buffer queues_[2], shadow_queue_;
    // --sort type, material: per key; offsets_ is written to args_.sort_offsets.
    std::vector<uint32_t> totals_, offsets_;
    int current_ = 0, next_ = 1;
    uint32_t bounce_ = 0;  // step of the wave's bounce loop, for the stats
};
}  // namespace tide
