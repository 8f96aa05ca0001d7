#include "render/wavefront.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "cl/program.h"
#include "error.h"
#include "kernels/shared/aov.h"
#include "kernels/shared/queue.h"
#include "kernels/shared/sort.h"
#include "render/memory_budget.h"

namespace tide {
namespace {
constexpr size_t kLocalSize = 64;  // every stage; compact, generate and regenerate require it
static_assert(kLocalSize == TIDE_QUEUE_GROUP, "queue_push's work-group is every stage's");
static_assert(sizeof(PoolChunk) == 32, "PoolChunk layout differs between C++ and OpenCL");

// The stages to build: every stage but shade, those that need a sort only with one
// (needs_sort), and the shade kernels of the BRDF types present (docs/architecture.md: model only
// what a scene needs), or of every type for generic kernels.
std::vector<Stage> build_stages(const DeviceScene& scene, SortMode sort, KernelMode mode) {
    std::vector<Stage> stages;
    for (int i = 0; i < kStageCount; ++i) {
        Stage s = stage_at(i);
        if (is_wavefront_stage(s) && !is_shade_stage(s) &&
            (!needs_sort(s) || sort != SortMode::None))
            stages.push_back(s);
    }
    for (uint32_t t = 0; t < TIDE_BRDF_TYPES; ++t)
        if (mode == KernelMode::Generic ||
            std::find(scene.brdf_types.begin(), scene.brdf_types.end(), t) !=
                scene.brdf_types.end())
            stages.push_back(shade_stage(t));
    return stages;
}

uint32_t sort_blocks(uint32_t n) {
    return (n + TIDE_SORT_BLOCK - 1) / TIDE_SORT_BLOCK;
}
}  // namespace

// Double kernels need cl_khr_fp64 (OpenCL 1.2 makes double optional).
void require_fp64(const DeviceInfo& device) {
    const std::string ext = device.device.getInfo<CL_DEVICE_EXTENSIONS>();
    if (ext.find("cl_khr_fp64") == std::string::npos)
        throw Error("--precision double: device " + std::to_string(device.index) + " (" +
                    device.name + ", " + device.platform_name +
                    ") has no double precision (cl_khr_fp64)");
}

std::string IntegratorSettings::build_options(const DeviceScene& scene,
                                              bool fixed_light_count) const {
    const uint32_t light_count = scene.lights.count;
    // Picking by contribution bounds each light's cosine on the front of the shading normal;
    // rough glass (and a transmitting principled) takes light through its back as well, which
    // that bound would never pick.
    auto through = [](uint32_t t) {
        return t == TIDE_BRDF_ROUGH_DIELECTRIC || t == TIDE_BRDF_PRINCIPLED_TRANS ||
               t == TIDE_BRDF_PRINCIPLED_THIN;
    };
    if (light_pick == LightPick::Contribution &&
        std::any_of(scene.brdf_types.begin(), scene.brdf_types.end(), through))
        throw Error(
            "--light-pick contribution does not support a rough dielectric, a principled with "
            "spec_trans or a principledthin (they take light through their back, which the "
            "pick's cosine bound leaves out): use power or uniform");
    std::string o = " -DTIDE_ESTIMATOR=" + std::to_string(static_cast<int>(estimator));
    if (precision == Precision::Double) o += " -DTIDE_DOUBLE";
    if (light_pick == LightPick::Contribution && light_count <= kMaxContributionLights) {
        o += " -DTIDE_PICK_CONTRIBUTION";
        // A compile-time trip count lets small loops unroll (and the shade loop vectorize).
        if (fixed_light_count) o += " -DTIDE_LIGHT_COUNT=" + std::to_string(light_count) + "u";
    } else if (light_pick == LightPick::Contribution) {
        o += " -DTIDE_PICK_BVH";  // many lights: the light BVH keeps it logarithmic
    }
    if (spherical_triangles) o += " -DTIDE_SPHERICAL_TRIANGLES";
    if (sampler == Sampler::Sobol) o += " -DTIDE_SOBOL";
    if (std::isfinite(clamp)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " -DTIDE_CLAMP=%.9ef", clamp);
        o += buf;
    }
    return o;
}

StageStats::Row StageStats::total() const {
    Row t;
    for (const Row& r : bounce)
        for (int i = 0; i < kStageCount; ++i) {
            t.seconds[i] += r.seconds[i];
            t.items[i] += r.items[i];
            t.launches[i] += r.launches[i];
        }
    return t;
}

uint32_t path_state_groups(const SceneFeatures& f, const IntegratorSettings& s,
                           uint32_t light_count) {
    uint32_t g = 0;
    if (f.shading_normals) g |= TIDE_PSG_SHADING_NORMALS;
    if (f.textures) g |= TIDE_PSG_UV;
    if (s.estimator == Estimator::Mis) g |= TIDE_PSG_MIS;
    if (s.estimator == Estimator::Mis && s.light_pick == LightPick::Contribution && light_count > 0)
        g |= TIDE_PSG_PICK;
    if (std::isfinite(s.clamp)) g |= TIDE_PSG_CLAMP;
    if (s.estimator != Estimator::Bsdf) g |= TIDE_PSG_NEE;
    if (f.far_clip) g |= TIDE_PSG_FAR_CLIP;
    if (f.normal_map || f.bump_map || f.aniso_frame) g |= TIDE_PSG_DPDU;
    if (f.bump_map) g |= TIDE_PSG_DPDV;
    if (f.aov) g |= TIDE_PSG_AOV;
    if (f.mesh_attr) g |= TIDE_PSG_ATTR;
    return g;
}

uint32_t path_state_groups(const DeviceScene& scene, const IntegratorSettings& s, KernelMode mode) {
    return path_state_groups(
        mode == KernelMode::Generic ? scene.generic_features() : scene.features, s,
        scene.lights.count);
}

std::string program_options(const DeviceScene& scene, const IntegratorSettings& s, KernelMode mode,
                            uint32_t groups) {
    const bool generic = mode == KernelMode::Generic;
    return scene.build_options(generic) + s.build_options(scene, !generic) +
           " -DTIDE_PS_GROUPS=" + std::to_string(groups) + "u";
}

size_t Wavefront::bytes_per_path(uint32_t groups, SortMode sort, Precision precision,
                                 size_t film_pixel) {
    // Path state plus the slot index in both extension queues and the shadow queue, and in the
    // sorted queue with a sort (its histogram is per block of TIDE_SORT_BLOCK paths: ignored),
    // and the slot's film-layer pixel.
    size_t queues = sort == SortMode::None ? 3 : 4;
    return PathStateBuffers::bytes_per_path(groups, real_bytes(precision)) +
           queues * sizeof(uint32_t) + film_pixel;
}

Wavefront::PoolShape Wavefront::pool_shape(size_t paths, uint64_t npix) {
    PoolShape p;
    p.groups = static_cast<uint32_t>(std::min<uint64_t>(paths, npix));
    p.layers = static_cast<uint32_t>(std::max<uint64_t>(1, paths / npix));
    return p;
}

uint64_t Wavefront::wave_end(uint64_t begin, uint64_t end) const {
    const uint64_t round = static_cast<uint64_t>(shape_.layers) * film_pixels();
    const uint64_t rounds =
        std::clamp<uint64_t>((end - begin) / (kMinWaves * round), 1, kWaveRounds);
    return std::min(end, (begin / round + rounds) * round);
}

KernelArgs scene_kernel_args(const SceneBuffers& b, const VertexAttributes& va,
                             const DeviceScene& scene, const Camera& camera,
                             const IntegratorSettings& s) {
    KernelArgs a;
    a.cam = camera;
    a.nodes = b.nodes;
    a.tris = b.tris;
    a.prim_info = b.prim_info;
    a.instances = b.instances;
    a.instanced = scene.features.instances;
    a.tri_normals = va.normals;
    a.tri_uvs = va.uvs;
    a.prim_light = b.prim_light;
    a.mat_type = b.material_type;
    a.materials = b.materials;
    a.mat_count = scene.material_count;
    a.light_table = b.light_table;
    a.light_cdf = b.light_cdf;
    a.light_nodes = b.light_nodes;
    a.light_trail = b.light_trail;
    a.lights = scene.lights;
    a.tex_info = b.tex_info;
    a.tex_params = b.tex_params;
    a.texels = b.texels;
    a.tex_count = scene.texture_count;
    a.env_dist = b.env_dist;
    a.max_depth = s.max_depth;
    a.rr_depth = s.rr_depth;
    a.seed = s.seed;
    a.aov_ids = b.aov_ids;
    a.blend = scene.features.blend != 0;
    a.aov = scene.features.aov;
    return a;
}

namespace {

void allocate_film(const cl::Context& context, cl::CommandQueue& queue, size_t npix,
                   cl::Buffer& film, cl::Buffer& counters) {
    counters = cl::Buffer(context, CL_MEM_READ_WRITE, sizeof(Counters));
    film = cl::Buffer(context, CL_MEM_READ_WRITE, npix * sizeof(FilmPixel));
    // Writes, not clEnqueueFillBuffer: Oclgrind 21.10 does not count fills as initialization.
    Counters zero{};
    std::vector<FilmPixel> black(npix);
    queue.enqueueWriteBuffer(counters, CL_TRUE, 0, sizeof(Counters), &zero);
    queue.enqueueWriteBuffer(film, CL_TRUE, 0, npix * sizeof(FilmPixel), black.data());
}

// With Mitsuba's aov integrator (kernels/shared/aov.h), the per-pixel AOV sums (zero).
cl::Buffer allocate_aov(const cl::Context& context, cl::CommandQueue& queue, size_t npix) {
    std::vector<int64_t> zero(npix * TIDE_AOV_CHANNELS, 0);
    cl::Buffer film(context, CL_MEM_READ_WRITE, zero.size() * sizeof(int64_t));
    queue.enqueueWriteBuffer(film, CL_TRUE, 0, zero.size() * sizeof(int64_t), zero.data());
    return film;
}

Error allocation_error(const cl::Error& e, size_t paths, size_t bytes_per_path, size_t npix,
                       const DeviceInfo& device) {
    return Error(std::string("device memory allocation failed (") + e.what() + " " +
                 std::to_string(e.err()) + "): " + std::to_string(paths) + " paths x " +
                 std::to_string(bytes_per_path) + " bytes + film " +
                 format_bytes(npix * sizeof(FilmPixel)) + " on a device with " +
                 format_bytes(device.global_mem));
}
}  // namespace

void PipelineBase::open(const DeviceInfo& device, const IntegratorSettings& settings,
                        size_t bytes_per_path, size_t paths, uint64_t max_paths) {
    if (settings.precision == Precision::Double) require_fp64(device);
    paths_ = pool_paths(device, bytes_per_path, real_bytes(settings.precision), paths, max_paths);
    context_ = cl::Context(device.device);
    queue_ =
        cl::CommandQueue(context_, device.device,
                         profile_ ? CL_QUEUE_PROFILING_ENABLE : cl_command_queue_properties(0));
}

void PipelineBase::allocate(const DeviceInfo& device, const DeviceScene& scene,
                            const IntegratorSettings& settings, KernelMode mode, uint32_t groups,
                            size_t bytes_per_path, const std::function<void()>& more) {
    const size_t npix = film_pixels() * film_layers_;
    try {
        scene_ = upload_scene(context_, scene);
        VertexAttributes va =
            vertex_attributes(context_, scene_, scene, mode == KernelMode::Generic);
        args_ = scene_kernel_args(scene_, va, scene, camera_, settings);
        state_.allocate(context_, paths_, groups, real_bytes(settings.precision));
        if (more) more();
        allocate_film(context_, queue_, npix, args_.film, args_.counters);
        if (args_.aov) args_.aov_film = allocate_aov(context_, queue_, npix);
    } catch (const cl::Error& e) {
        throw allocation_error(e, paths_, bytes_per_path, npix, device);
    }
}

void PipelineBase::accumulate(cl::Kernel& k, uint64_t begin, uint32_t n) {
    cl_uint a = state_.field_count();
    cl_uint npix = camera_.width * camera_.height;
    k.setArg(a++, n);
    k.setArg(a++, cl_ulong(begin));
    k.setArg(a++, npix);
    args_.set_accumulate(k, a);
    launch(k, Stage::Accumulate, std::min(n, npix), 0, 0);
}

Wavefront::Wavefront(const DeviceInfo& device, const DeviceScene& scene, const Camera& camera,
                     const IntegratorSettings& settings, const PipelineSettings& pipeline,
                     size_t paths, bool profile, uint64_t max_paths)
    : PipelineBase(camera, profile), settings_(settings) {
    sort_ = pipeline.sort == SortMode::Auto ? default_sort(scene) : pipeline.sort;
    if (sort_ != SortMode::None) keys_ = make_sort_keys(sort_, scene.material_type);
    const uint32_t groups = path_state_groups(scene, settings, pipeline.kernels);
    bytes_per_path_ =
        Wavefront::bytes_per_path(groups, sort_, settings.precision, film_pixel_bytes(scene));
    open(device, settings, bytes_per_path_, paths, max_paths);
    shape_ = pool_shape(paths_, film_pixels());
    paths_ = shape_.slots();
    film_layers_ = shape_.layers;
    kernel_mode_ = pipeline.kernels;
    const std::vector<Stage> stages = build_stages(scene, sort_, kernel_mode_);
    std::vector<std::string> files;
    for (Stage s : stages) files.push_back(std::string(stage_name(s)) + ".cl");
    cl::Program program =
        build_program(context_, device.device, files,
                      program_options(scene, settings, kernel_mode_, groups), &build_);
    for (Stage s : stages) kernel(s) = cl::Kernel(program, stage_name(s));
    brdf_types_ = scene.brdf_types;

    allocate(device, scene, settings, kernel_mode_, groups, bytes_per_path_, [&] {
        for (cl::Buffer& q : queues_) q = cl::Buffer(context_, CL_MEM_READ_WRITE, paths_ * 4);
        shadow_queue_ = cl::Buffer(context_, CL_MEM_READ_WRITE, paths_ * 4);
        if (sort_ != SortMode::None) allocate_sort(scene);
    });
    for (cl::Kernel& k : kernels_)
        if (k()) state_.set_args(k);
}

// One wave: the bounce loop. Every stage reads and writes the path state of queued slots. The
// slots whose paths ended are refilled with their next samples of the wave (kernels/shared/
// pool.h) once they are half of the pool, so launches run at half the pool's size or more until
// the wave's last samples, and each refill's pass over the pool serves many ended paths.
void Wavefront::run_wave(uint64_t begin, uint64_t n) {
    const PoolChunk chunk = {
        begin, begin + n, shape_.groups, shape_.layers, static_cast<uint32_t>(film_pixels()), 0};
    bounce_ = 0;
    uint32_t count = generate(chunk);  // each slot's first camera ray of the wave
    size_t ended = 0;                  // paths ended since the last refill
    while (count > 0) {
        extend(count);                // closest hits
        shade(sort(count));           // emission, shadow ray, continuation or termination
        Counters c = compact(count);  // flags -> next extension queue, shadow queue
        connect(c.shadow_count);      // unoccluded shadow rays add their light
        swap_queues();
        ended += count - c.next_count;
        count = c.next_count;
        if (count == 0 || ended >= paths_ / 2) {
            count = regenerate(chunk);  // ended paths into the film, their slots restarted
            ended = 0;
        }
        ++bounce_;
    }
}

// Every slot of the pool: `stage` (generate or regenerate) with the chunk; the slots it leaves
// alive form the current queue, whose length it returns.
uint32_t Wavefront::fill(Stage stage, const PoolChunk& chunk) {
    static const cl_uint zero = 0;  // the queue's count
    queue_.enqueueWriteBuffer(args_.counters, CL_FALSE, 0, sizeof zero, &zero);
    cl::Kernel& k = kernel(stage);
    cl_uint a = state_.field_count();
    k.setArg(a++, queues_[current_]);
    k.setArg(a++, static_cast<cl_uint>(paths_));
    k.setArg(a++, chunk);
    if (stage == Stage::Generate)
        args_.set_generate(k, a);
    else
        args_.set_regenerate(k, a);
    launch(stage, static_cast<uint32_t>(paths_));
    cl_uint count = 0;
    queue_.enqueueReadBuffer(args_.counters, CL_TRUE, 0, sizeof count, &count);
    return count;
}

void Wavefront::extend(uint32_t n) {
    cl::Kernel& k = kernel(Stage::Extend);
    cl_uint a = state_.field_count();
    k.setArg(a++, queues_[current_]);
    k.setArg(a++, n);
    args_.set_extend(k, a);
    launch(Stage::Extend, n);
}

void Wavefront::allocate_sort(const DeviceScene& scene) {
    size_t blocks = sort_blocks(static_cast<uint32_t>(paths_));
    args_.sorted = cl::Buffer(context_, CL_MEM_READ_WRITE, paths_ * 4);
    args_.sort_hist = cl::Buffer(context_, CL_MEM_READ_WRITE, blocks * keys_.count * 4);
    args_.sort_totals = cl::Buffer(context_, CL_MEM_READ_WRITE, keys_.count * 4);
    args_.sort_offsets = cl::Buffer(context_, CL_MEM_READ_ONLY, keys_.count * 4);
    std::vector<uint32_t> of_material = keys_.of_material;
    of_material.resize(std::max<size_t>(1, scene.material_count));
    args_.mat_key = cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                               of_material.size() * 4, of_material.data());
    args_.miss_key = keys_.miss_key;
    args_.key_count = keys_.count;
    totals_.resize(keys_.count);
    offsets_.resize(keys_.count + 1);
}

// The counting sort of the current queue by shading key (kernels/sort_*.cl) and each shade
// kernel's range of the sorted queue, and the miss stage's (the miss key's); with --sort none,
// the whole current queue for every shade kernel and none for miss. The host reads the per-key
// counts once and writes back their exclusive scan, the start of each key's range.
Wavefront::ShadeRanges Wavefront::sort(uint32_t n) {
    ShadeRanges r;
    if (sort_ == SortMode::None) {
        for (uint32_t t : brdf_types_) r.type[t] = {&queues_[current_], 0, n};
        return r;  // escaped paths are shaded by the kernel of TIDE_MISS_TYPE
    }
    const cl_uint blocks = sort_blocks(n), a = state_.field_count();
    cl::Kernel& count = kernel(Stage::SortCount);
    count.setArg(a, queues_[current_]);
    count.setArg(a + 1, n);
    count.setArg(a + 2, blocks);
    args_.set_sort_count(count, a + 3);
    launch(Stage::SortCount, blocks);
    cl::Kernel& scan = kernel(Stage::SortScan);
    scan.setArg(a, blocks);
    args_.set_sort_scan(scan, a + 1);
    launch(Stage::SortScan, keys_.count);
    queue_.enqueueReadBuffer(args_.sort_totals, CL_TRUE, 0, keys_.count * 4, totals_.data());
    offsets_[0] = 0;
    for (uint32_t k = 0; k < keys_.count; ++k) offsets_[k + 1] = offsets_[k] + totals_[k];
    // offsets_ stays untouched until the next bounce's blocking read, so a non-blocking write.
    queue_.enqueueWriteBuffer(args_.sort_offsets, CL_FALSE, 0, keys_.count * 4, offsets_.data());
    cl::Kernel& scatter = kernel(Stage::SortScatter);
    scatter.setArg(a, queues_[current_]);
    scatter.setArg(a + 1, n);
    scatter.setArg(a + 2, blocks);
    args_.set_sort_scatter(scatter, a + 3);
    launch(Stage::SortScatter, blocks);
    for (uint32_t t : brdf_types_) {
        uint32_t b = offsets_[keys_.type_begin[t]], e = offsets_[keys_.type_begin[t + 1]];
        r.type[t] = {&args_.sorted, b, e - b};
    }
    r.miss = {&args_.sorted, offsets_[keys_.miss_key], totals_[keys_.miss_key]};
    return r;
}

// The miss stage, then one kernel per BRDF type in the scene, each shading its range of paths.
// A shade kernel reads queue[get_global_id(0)] for ids below its n, so a range [begin, begin +
// count) is a launch of count work-items at global offset begin with n = begin + count (the
// kernels need no range parameter: with --sort none, the offset is 0 and n the queue length).
void Wavefront::shade(const ShadeRanges& ranges) {
    if (ranges.miss.count > 0) shade_range(Stage::Miss, ranges.miss);
    for (uint32_t t : brdf_types_)
        if (ranges.type[t].count > 0) shade_range(shade_stage(t), ranges.type[t]);
}

void Wavefront::shade_range(Stage s, const ShadeRange& r) {
    cl::Kernel& k = kernel(s);
    cl_uint a = state_.field_count();
    k.setArg(a++, *r.queue);
    k.setArg(a++, r.begin + r.count);  // n: the end; work-item ids start at r.begin (the offset)
    args_.set_shade(k, a);
    launch(s, r.count, r.begin);
}

Counters Wavefront::compact(uint32_t n) {
    static const cl_uint zero[2] = {0, 0};  // reset the queue counts, keep the cumulative ones
    queue_.enqueueWriteBuffer(args_.counters, CL_FALSE, 0, sizeof zero, zero);
    cl::Kernel& k = kernel(Stage::Compact);
    cl_uint a = state_.field_count();
    k.setArg(a++, queues_[current_]);
    k.setArg(a++, n);
    k.setArg(a++, queues_[next_]);
    k.setArg(a++, shadow_queue_);
    k.setArg(a++, args_.counters);
    launch(Stage::Compact, n);
    Counters c{};
    queue_.enqueueReadBuffer(args_.counters, CL_TRUE, 0, sizeof(Counters), &c);
    return c;
}

void Wavefront::connect(uint32_t n) {
    if (n == 0) return;
    cl::Kernel& k = kernel(Stage::Connect);
    cl_uint a = state_.field_count();
    k.setArg(a++, shadow_queue_);
    k.setArg(a++, n);
    args_.set_connect(k, a);
    launch(Stage::Connect, n);
}

void PipelineBase::launch(cl::Kernel& k, Stage s, uint32_t n, uint32_t offset, uint32_t bounce) {
    if (stats_.bounce.size() <= bounce) stats_.bounce.resize(bounce + 1);
    StageStats::Row& row = stats_.bounce[bounce];
    size_t global = (n + kLocalSize - 1) / kLocalSize * kLocalSize;
    cl::Event ev;
    queue_.enqueueNDRangeKernel(k, offset ? cl::NDRange(offset) : cl::NullRange,
                                cl::NDRange(global), cl::NDRange(kLocalSize), nullptr,
                                profile_ ? &ev : nullptr);
    int i = static_cast<int>(s);
    row.items[i] += n;
    row.launches[i] += 1;
    if (profile_) {
        ev.wait();
        cl_ulong t0 = ev.getProfilingInfo<CL_PROFILING_COMMAND_START>();
        cl_ulong t1 = ev.getProfilingInfo<CL_PROFILING_COMMAND_END>();
        row.seconds[i] += static_cast<double>(t1 - t0) * 1e-9;
    }
}

// Each film layer read and added to the first: exact integer sums, so the same bits as one film.
Film PipelineBase::read_film() {
    const size_t npix = film_pixels();
    Film f;
    for (uint32_t l = 0; l < film_layers_; ++l) {
        Film layer;
        layer.width = static_cast<int>(camera_.width);
        layer.height = static_cast<int>(camera_.height);
        layer.pixels.resize(npix);
        queue_.enqueueReadBuffer(args_.film, CL_TRUE, l * npix * sizeof(FilmPixel),
                                 npix * sizeof(FilmPixel), layer.pixels.data());
        if (args_.aov) {
            const size_t channels = npix * TIDE_AOV_CHANNELS;
            layer.aov.resize(channels);
            queue_.enqueueReadBuffer(args_.aov_film, CL_TRUE, l * channels * sizeof(int64_t),
                                     channels * sizeof(int64_t), layer.aov.data());
        }
        if (l == 0)
            f = std::move(layer);
        else
            f.merge(layer);
    }
    return f;
}

DropCounts PipelineBase::drop_counts() {
    Counters c{};
    queue_.enqueueReadBuffer(args_.counters, CL_TRUE, 0, sizeof(Counters), &c);
    return {c.nan_shade, c.nan_connect, c.nan_accumulate, c.clamped};
}
}  // namespace tide
