// The reference image of one bench scene: a render of many samples (at least 16x the bench's
// largest count) with the baseline settings, cached as a Tide EXR (exact sums, so its mean and
// variance) under a key hashing the kernel sources, the scene file's bytes and every option
// that changes the image. A changed kernel, scene or option gives another key: a new render.
#pragma once
#include <string>

#include "cl/device.h"
#include "render/film.h"
#include "render/image_error.h"
#include "render/render.h"
#include "scene/scene.h"

namespace tide::convergence {
struct Reference {
    Film film;
    std::string key, path;
    bool cached = false;  // read from the cache (else rendered now and stored)
    uint32_t spp = 0;
    double seconds = 0.0;  // render time (when rendered now)
    ImageError own;        // what its own noise adds to an error measured against it
};

// The cache key: a 64-bit FNV-1a hash (hex) of the kernel files (as the build sees them:
// embedded, or TIDE_KERNEL_DIR's), the scene (a file's bytes, a built-in scene's name and the
// version of tide) and the options.
std::string reference_key(const std::string& scene_spec, const RenderOptions& options);

// The reference of `scene` (loaded from `scene_spec`) for `options` (their spp is the
// reference's), from `cache_dir` when there, else rendered and stored there. Throws
// tide::Error when the cache directory cannot be written.
Reference get_reference(const std::string& scene_spec, const Scene& scene, const DeviceInfo& device,
                        const RenderOptions& options, const std::string& cache_dir);
}  // namespace tide::convergence
