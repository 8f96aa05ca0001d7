#include "throughput/opencl.h"

#include <numeric>

#include "error.h"
#include "render/wavefront.h"

namespace tide::bench {
extern const char* const kTraceCountersCl;  // trace_counters.cl, embedded at build time

namespace {
constexpr size_t kLocalSize = 64;  // as the wavefront launches every stage

template <class T>
void write(cl::CommandQueue& q, cl::Buffer& b, const std::vector<T>& v) {
    q.enqueueWriteBuffer(b, CL_TRUE, 0, v.size() * sizeof(T), v.data());
}
template <class T>
void fill(cl::CommandQueue& q, cl::Buffer& b, size_t n, T value) {
    write(q, b, std::vector<T>(n, value));
}
}  // namespace

ClTracer::ClTracer(const DeviceInfo& device, const DeviceScene& scene, size_t capacity)
    : capacity_(capacity) {
    context_ = cl::Context(device.device);
    queue_ = cl::CommandQueue(context_, device.device);
    // The render's options (scene features, default integrator), so the stage kernels are
    // compiled exactly as `tide render` compiles them.
    std::string options = scene.build_options() + IntegratorSettings{}.build_options(scene);
    cl::Program stages =
        build_program(context_, device.device, {"extend.cl", "connect.cl"}, options, &build_);
    extend_ = cl::Kernel(stages, "extend");
    connect_ = cl::Kernel(stages, "connect");
    cl::Program counters = build_program_source(
        context_, device.device,
        assemble_source_text("bench/throughput/trace_counters.cl", kTraceCountersCl),
        options + " -DTIDE_COUNTERS", &counters_build_);
    counters_ = cl::Kernel(counters, "trace_counters");

    scene_ = upload_scene(context_, scene);
    // The render's arguments (zeros for absent vertex attributes, as generic kernels get).
    args_ = scene_kernel_args(scene_, vertex_attributes(context_, scene_, scene, true), scene,
                              Camera{}, IntegratorSettings{});
    // Every path-state field (no TIDE_PS_GROUPS in the options): the batches set the far-clip
    // and clamp fields too; traversal is the same code whatever the fields.
    state_.allocate(context_, capacity, TIDE_PSG_ALL);
    std::vector<uint32_t> slots(capacity);
    std::iota(slots.begin(), slots.end(), 0u);
    slots_ =
        cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, capacity * 4, slots.data());
    visits_ = cl::Buffer(context_, CL_MEM_READ_WRITE, capacity * 4);
    tests_ = cl::Buffer(context_, CL_MEM_READ_WRITE, capacity * 4);
    Counters zero{};  // connect counts overflowing sums (none here)
    drops_ = cl::Buffer(context_, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, sizeof zero, &zero);
    args_.counters = drops_;
    // Every traversal kernel takes the path state, two per-batch or queue arguments, then
    // extend and connect their declared arguments (render/kernel_args.h) and trace_counters
    // the scene's nodes, triangles and primitive info.
    cl_uint a = state_.field_count();
    for (cl::Kernel* k : {&extend_, &connect_, &counters_}) state_.set_args(*k);
    extend_.setArg(a + 0, slots_);
    args_.set_extend(extend_, a + 2);
    connect_.setArg(a + 0, slots_);
    args_.set_connect(connect_, a + 2);
    counters_.setArg(a + 2, scene_.nodes);
    counters_.setArg(a + 3, scene_.tris);
    counters_.setArg(a + 4, scene_.prim_info);
    counters_.setArg(a + 5, visits_);
    counters_.setArg(a + 6, tests_);
}

void ClTracer::load(const RayBatch& b) {
    const size_t n = b.size();
    if (n > capacity_) throw Error("ray batch larger than the OpenCL path pool");
    batch_ = &b;
    if (b.any_hit) {
        write(queue_, state_.sh_org_x, b.ox);
        write(queue_, state_.sh_org_y, b.oy);
        write(queue_, state_.sh_org_z, b.oz);
        write(queue_, state_.sh_dir_x, b.dx);
        write(queue_, state_.sh_dir_y, b.dy);
        write(queue_, state_.sh_dir_z, b.dz);
        for (cl::Buffer* c : {&state_.sh_r, &state_.sh_g, &state_.sh_b}) fill(queue_, *c, n, 1.0f);
        for (cl::Buffer* c :
             {&state_.rad_r, &state_.rad_g, &state_.rad_b, &state_.sh_clamped, &state_.clamped})
            fill(queue_, *c, n, 0.0f);
    } else {
        write(queue_, state_.org_x, b.ox);
        write(queue_, state_.org_y, b.oy);
        write(queue_, state_.org_z, b.oz);
        write(queue_, state_.dir_x, b.dx);
        write(queue_, state_.dir_y, b.dy);
        write(queue_, state_.dir_z, b.dz);
        write(queue_, state_.tmax, b.tmax);
        fill(queue_, state_.depth, n, b.camera ? 0u : 1u);
    }
    cl_uint a = state_.field_count();
    (b.any_hit ? connect_ : extend_).setArg(a + 1, static_cast<cl_uint>(n));
    counters_.setArg(a + 0, static_cast<cl_uint>(n));
    counters_.setArg(a + 1, static_cast<cl_int>(b.any_hit ? 1 : 0));
}

void ClTracer::run() {
    if (!batch_) throw Error("ClTracer::run before load");
    size_t global = (batch_->size() + kLocalSize - 1) / kLocalSize * kLocalSize;
    queue_.enqueueNDRangeKernel(batch_->any_hit ? connect_ : extend_, cl::NullRange,
                                cl::NDRange(global), cl::NDRange(kLocalSize));
    queue_.finish();
}

void ClTracer::read(Hits& out) {
    const size_t n = batch_->size();
    out.resize(n);
    if (batch_->any_hit) {
        // connect adds sh_r = 1 to rad_r of every unoccluded ray, once per launch.
        std::vector<float> rad(n);
        queue_.enqueueReadBuffer(state_.rad_r, CL_TRUE, 0, n * 4, rad.data());
        for (size_t i = 0; i < n; ++i) {
            out.prim[i] = rad[i] > 0.0f ? TIDE_NO_HIT : 0u;
            out.t[i] = 1.0f;
        }
        return;
    }
    queue_.enqueueReadBuffer(state_.hit_t, CL_TRUE, 0, n * 4, out.t.data());
    queue_.enqueueReadBuffer(state_.hit_prim, CL_TRUE, 0, n * 4, out.prim.data());
}

TraceCounts ClTracer::counts() {
    const size_t n = batch_->size();
    size_t global = (n + kLocalSize - 1) / kLocalSize * kLocalSize;
    queue_.enqueueNDRangeKernel(counters_, cl::NullRange, cl::NDRange(global),
                                cl::NDRange(kLocalSize));
    std::vector<uint32_t> v(n), t(n);
    queue_.enqueueReadBuffer(visits_, CL_TRUE, 0, n * 4, v.data());
    queue_.enqueueReadBuffer(tests_, CL_TRUE, 0, n * 4, t.data());
    TraceCounts c;
    c.node_visits = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(n);
    c.tri_tests = std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(n);
    return c;
}
}  // namespace tide::bench
