#include "convergence/reference.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cl/embedded.h"
#include "cl/program.h"
#include "error.h"
#include "render/image_io.h"

namespace tide::convergence {
namespace {
struct Fnv {
    uint64_t h = 1469598103934665603ull;
    void add(const std::string& s) {
        for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
        h = (h ^ 0xffu) * 1099511628211ull;  // a separator: "ab" + "c" differs from "a" + "bc"
    }
    std::string hex() const {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
        return buf;
    }
};

std::string option_string(const RenderOptions& o) {
    const IntegratorSettings& s = o.integrator;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "size %dx%d spp %u first %u seed %u depth %u rr %u estimator %d pick %d "
                  "hemisphere %d triangles %d clamp %.9g sampler %d",
                  o.width, o.height, o.spp, o.first_sample, s.seed, s.max_depth, s.rr_depth,
                  static_cast<int>(s.estimator), static_cast<int>(s.light_pick),
                  s.uniform_hemisphere ? 1 : 0, s.spherical_triangles ? 1 : 0, s.clamp,
                  static_cast<int>(s.sampler));
    return buf;
}

std::string stem_of(const std::string& spec) {
    std::string stem = std::filesystem::path(spec).stem().string();
    for (char& c : stem)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
    return stem.empty() ? "scene" : stem;
}
}  // namespace

std::string reference_key(const std::string& scene_spec, const RenderOptions& options) {
    Fnv f;
    f.add("tide bench convergence reference 1");
    for (int i = 0; i < kEmbeddedKernelCount; ++i) {
        f.add(kEmbeddedKernels[i].path);
        f.add(kernel_file(kEmbeddedKernels[i].path));
    }
    std::ifstream in(scene_spec, std::ios::binary);
    if (in)
        f.add(std::string(std::istreambuf_iterator<char>(in), {}));
    else
        f.add(std::string("built-in ") + scene_spec + " " + TIDE_VERSION);
    f.add(option_string(options));
    return f.hex();
}

Reference get_reference(const std::string& scene_spec, const Scene& scene, const DeviceInfo& device,
                        const RenderOptions& options, const std::string& cache_dir) {
    Reference ref;
    ref.key = reference_key(scene_spec, options);
    ref.spp = options.spp;
    ref.path = (std::filesystem::path(cache_dir) / (stem_of(scene_spec) + "-" + ref.key + ".exr"))
                   .string();
    if (std::filesystem::exists(ref.path)) {
        try {
            FilmFile f = read_film_file(ref.path);
            if (metadata_value(f.metadata, "tide:convergence_key") == ref.key &&
                f.film.width == options.width && f.film.height == options.height) {
                ref.film = std::move(f.film);
                ref.cached = true;
            }
        } catch (const Error& e) {
            std::fprintf(stderr, "reference %s unreadable (%s): rendering it again\n",
                         ref.path.c_str(), e.what());
        }
    }
    if (!ref.cached) {
        RenderResult r = render(scene, device, options);
        ref.film = std::move(r.film);
        ref.seconds = r.seconds;
        std::error_code ec;
        std::filesystem::create_directories(cache_dir, ec);
        if (ec) throw Error("--cache " + cache_dir + ": cannot create it: " + ec.message());
        write_image(ref.path, ref.film,
                    {{"tide:convergence_key", ref.key},
                     {"tide:scene", scene_spec},
                     {"tide:options", option_string(options)},
                     {"tide:render_seconds", std::to_string(r.seconds)}});
    }
    ref.own = reference_error(ref.film);
    return ref;
}
}  // namespace tide::convergence
