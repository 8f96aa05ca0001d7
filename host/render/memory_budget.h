// --memory MB: the path pool sized to fit a device-memory budget beside the scene and the film.
// Path state and queues cost Wavefront::bytes_per_path per path in flight (the path-state
// groups the scene and settings need; the megakernel: Megakernel::bytes_per_path, no queues);
// the scene's buffers
// and the film are fixed costs. A budget that leaves fewer than kMinPaths is an error naming
// every size.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "cl/device.h"
#include "scene/device_scene.h"

namespace tide {
struct RenderOptions;

constexpr size_t kMinPaths = 1024;             // below this a wave is mostly launch overhead
constexpr size_t kDefaultMaxPaths = 1u << 20;  // >= 1M rays per launch saturates PoCL

// "16.0 MiB", "12.5 KiB", "200 bytes".
std::string format_bytes(uint64_t bytes);

// Device bytes of the scene's buffers (BVH, primitives, materials, textures, lights).
uint64_t scene_bytes(const DeviceScene& scene);
// Device bytes of one film pixel: the FilmPixel, and with Mitsuba's aov integrator its AOV
// sums (kernels/shared/aov.h).
uint64_t film_pixel_bytes(const DeviceScene& scene);

// The pool of a pipeline whose paths cost `per_path` device bytes each, its largest buffer
// `field_bytes` per path (one path-state field): `paths` when given, else as many as fit in
// half the device's memory (the rest for the scene and the film) and its largest buffer, at
// most kDefaultMaxPaths and at most `max_paths` (the samples of the render: a larger pool would
// never fill). Throws tide::Error naming the sizes when `paths` cannot fit.
size_t pool_paths(const DeviceInfo& device, size_t per_path, size_t field_bytes, size_t paths,
                  uint64_t max_paths);

// The pool for `o.memory_budget` (bytes): as many paths as fit, at most the default pool
// (1M) and the render's samples; `o.paths` when given. Throws tide::Error when fewer than kMinPaths
// fit.
size_t paths_for_budget(const DeviceScene& scene, const Camera& camera, const RenderOptions& o,
                        const DeviceInfo& device);
}  // namespace tide
