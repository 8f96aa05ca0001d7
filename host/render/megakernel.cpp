#include "render/megakernel.h"

#include <string>

#include "cl/program.h"
#include "error.h"

namespace tide {
size_t Megakernel::bytes_per_path(uint32_t groups, Precision precision) {
    return PathStateBuffers::bytes_per_path(groups, real_bytes(precision));
}

Megakernel::Megakernel(const DeviceInfo& device, const DeviceScene& scene, const Camera& camera,
                       const IntegratorSettings& settings, const PipelineSettings& pipeline,
                       size_t paths, bool profile, uint64_t max_paths)
    : PipelineBase(camera, profile) {
    if (pipeline.sort != SortMode::Auto)
        throw Error(std::string("--sort ") + enum_name(pipeline.sort) +
                    ": the megakernel shades every path where it is (give --sort with "
                    "--pipeline wavefront only)");
    const uint32_t groups = path_state_groups(scene, settings, pipeline.kernels);
    const size_t per_path = bytes_per_path(groups, settings.precision);
    open(device, settings, per_path, paths, max_paths);
    cl::Program program =
        build_program(context_, device.device, {"megakernel.cl", "accumulate.cl"},
                      program_options(scene, settings, pipeline.kernels, groups), &build_);
    megakernel_ = cl::Kernel(program, stage_name(Stage::Megakernel));
    accumulate_ = cl::Kernel(program, stage_name(Stage::Accumulate));

    allocate(device, scene, settings, pipeline.kernels, groups, per_path);
    state_.set_args(megakernel_);
    state_.set_args(accumulate_);
    // Everything after n and wave_begin is the same for every wave.
    args_.set_megakernel(megakernel_, state_.field_count() + 2);
}

// One wave: every path from the camera to its end in one launch, then the film.
void Megakernel::run_wave(uint64_t begin, uint64_t wave) {
    const uint32_t n = static_cast<uint32_t>(wave);  // at most paths()
    cl_uint a = state_.field_count();
    megakernel_.setArg(a, n);
    megakernel_.setArg(a + 1, cl_ulong(begin));
    launch(megakernel_, Stage::Megakernel, n, 0, 0);
    accumulate(accumulate_, begin, n);
}
}  // namespace tide
