#include "render/megakernel.h"

#include <algorithm>
#include <string>
#include <vector>

#include "cl/program.h"
#include "error.h"
#include "render/memory_budget.h"

namespace tide {
size_t Megakernel::bytes_per_path(uint32_t groups, Precision precision) {
    return PathStateBuffers::bytes_per_path(groups, real_bytes(precision));
}

Megakernel::Megakernel(const DeviceInfo& device, const DeviceScene& scene, const Camera& camera,
                       const IntegratorSettings& settings, const PipelineSettings& pipeline,
                       size_t paths, bool profile, uint64_t max_paths)
    : camera_(camera), profile_(profile) {
    if (pipeline.sort != SortMode::Auto)
        throw Error(std::string("--sort ") + enum_name(pipeline.sort) +
                    ": the megakernel shades every path where it is (give --sort with "
                    "--pipeline wavefront only)");
    const bool generic = pipeline.kernels == KernelMode::Generic;
    const uint32_t groups = path_state_groups(scene, settings, pipeline.kernels);
    if (settings.precision == Precision::Double) require_fp64(device);
    const size_t per_path = bytes_per_path(groups, settings.precision);
    paths_ = pool_paths(device, per_path, real_bytes(settings.precision), paths, max_paths);
    context_ = cl::Context(device.device);
    queue_ = cl::CommandQueue(context_, device.device,
                              profile ? CL_QUEUE_PROFILING_ENABLE : cl_command_queue_properties(0));
    cl::Program program =
        build_program(context_, device.device, {"megakernel.cl", "accumulate.cl"},
                      program_options(scene, settings, pipeline.kernels, groups), &build_);
    megakernel_ = cl::Kernel(program, stage_name(Stage::Megakernel));
    accumulate_ = cl::Kernel(program, stage_name(Stage::Accumulate));

    size_t npix = static_cast<size_t>(camera.width) * camera.height;
    try {
        scene_ = upload_scene(context_, scene);
        VertexAttributes va = vertex_attributes(context_, scene_, scene, generic);
        tri_normals_ = va.normals;
        tri_uvs_ = va.uvs;
        state_.allocate(context_, paths_, groups, real_bytes(settings.precision));
        allocate_film(context_, queue_, npix, film_, counters_);
        aov_ = allocate_aov(context_, queue_, npix, scene, scene_);
    } catch (const cl::Error& e) {
        throw allocation_error(e, paths_, per_path, npix, device);
    }
    state_.set_args(megakernel_);
    state_.set_args(accumulate_);
    // Everything after n and wave_begin is the same for every wave.
    cl_uint a = state_.field_count() + 2;
    cl::Kernel& k = megakernel_;
    k.setArg(a++, camera_);
    k.setArg(a++, scene_.nodes);
    k.setArg(a++, scene_.tris);
    k.setArg(a++, scene_.prim_info);
    k.setArg(a++, tri_normals_);
    k.setArg(a++, tri_uvs_);
    k.setArg(a++, scene_.prim_light);
    k.setArg(a++, scene_.material_type);
    k.setArg(a++, scene_.materials);
    k.setArg(a++, cl_uint(scene.material_count));
    k.setArg(a++, scene_.light_table);
    k.setArg(a++, scene_.light_cdf);
    k.setArg(a++, scene_.light_nodes);
    k.setArg(a++, scene_.light_trail);
    k.setArg(a++, scene.lights);
    k.setArg(a++, scene_.tex_info);
    k.setArg(a++, scene_.tex_params);
    k.setArg(a++, scene_.texels);
    k.setArg(a++, cl_uint(scene.texture_count));
    k.setArg(a++, scene_.env_dist);
    k.setArg(a++, settings.max_depth);
    k.setArg(a++, settings.rr_depth);
    k.setArg(a++, settings.seed);
    k.setArg(a++, counters_);
}

// One wave: every path from the camera to its end in one launch, then the film.
void Megakernel::run_wave(uint64_t begin, uint32_t n) {
    cl_uint a = state_.field_count();
    megakernel_.setArg(a, n);
    megakernel_.setArg(a + 1, cl_ulong(begin));
    launch(Stage::Megakernel, megakernel_, n);
    cl_uint npix = camera_.width * camera_.height;
    set_accumulate_args(accumulate_, a, n, begin, npix, film_, counters_, aov_);
    launch(Stage::Accumulate, accumulate_, std::min(n, npix));
}

void Megakernel::launch(Stage s, cl::Kernel& k, uint32_t n) {
    if (stats_.bounce.empty()) stats_.bounce.resize(1);
    launch_stage(queue_, k, s, n, 0, profile_, stats_.bounce[0]);
}

Film Megakernel::read_film() {
    return read_device_film(queue_, film_, camera_, aov_);
}

DropCounts Megakernel::drop_counts() {
    return read_drop_counts(queue_, counters_);
}
}  // namespace tide
