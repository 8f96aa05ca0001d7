// `tide bench peers`: the high-spp images (the common reference, Tide's own) cached on disk
// in kernel_cache_dir()/peers as KEY.exr (RGB) and KEY.json (how it was made: spp, seconds,
// the variance of its mean). The key is a hash of everything the image depends on: the scene
// file and the files it names, the settings, and the renderer's version or build.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "peers/image_error.h"

namespace tide::bench {
// FNV-1a, 64 bits, as 16 hex digits.
class KeyHash {
  public:
    KeyHash& add(const std::string& bytes);
    KeyHash& add_file(const std::string& path);  // its bytes; a missing file adds its name
    std::string hex() const;

  private:
    uint64_t h_ = 1469598103934665603ull;
};

// The scene file's bytes and those of every file it names (filename properties).
KeyHash& add_scene_files(KeyHash& key, const std::string& scene);
// This executable's bytes: changes with any change of Tide's code.
std::string tide_build_id();

class ImageCache {
  public:
    ImageCache();  // kernel_cache_dir()/peers; disabled when there is no cache directory
    bool enabled() const { return !dir_.empty(); }
    std::string image_path(const std::string& key) const;  // where a renderer writes it
    // The image and its description, when both are there and readable.
    bool load(const std::string& key, RgbImage& image, nlohmann::json& meta) const;
    // Records `meta` for an image already written to image_path(key); or writes `image` there
    // first when given.
    void store(const std::string& key, const nlohmann::json& meta,
               const RgbImage* image = nullptr) const;

  private:
    std::string dir_;
};
}  // namespace tide::bench
