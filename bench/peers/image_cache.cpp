#include "peers/image_cache.h"

#include <pugixml.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cl/kernel_cache.h"
#include "error.h"

namespace tide::bench {
namespace fs = std::filesystem;

KeyHash& KeyHash::add(const std::string& bytes) {
    for (unsigned char c : bytes) h_ = (h_ ^ c) * 1099511628211ull;
    // A separator, so that ("ab", "c") and ("a", "bc") differ.
    h_ = (h_ ^ 0xffu) * 1099511628211ull;
    return *this;
}

KeyHash& KeyHash::add_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return add(in ? std::string(std::istreambuf_iterator<char>(in), {}) : "missing:" + path);
}

std::string KeyHash::hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
}

KeyHash& add_scene_files(KeyHash& key, const std::string& scene) {
    key.add_file(scene);
    pugi::xml_document doc;
    if (!doc.load_file(scene.c_str())) return key;
    const fs::path dir = fs::path(scene).parent_path();
    for (pugi::xpath_node n : doc.select_nodes("//*[@name='filename']"))
        key.add_file((dir / n.node().attribute("value").as_string()).string());
    return key;
}

std::string tide_build_id() {
    return KeyHash().add_file("/proc/self/exe").hex();
}

ImageCache::ImageCache() {
    std::string base = kernel_cache_dir();
    if (base.empty()) return;
    std::error_code ec;
    fs::create_directories(base + "/peers", ec);
    if (!ec) dir_ = base + "/peers";
}

std::string ImageCache::image_path(const std::string& key) const {
    return dir_ + "/" + key + ".exr";
}

bool ImageCache::load(const std::string& key, RgbImage& image, nlohmann::json& meta) const {
    if (!enabled()) return false;
    std::ifstream in(dir_ + "/" + key + ".json");
    if (!in) return false;
    meta = nlohmann::json::parse(in, nullptr, false);
    if (meta.is_discarded()) return false;
    try {
        image = read_rgb(image_path(key));
    } catch (const Error&) {
        return false;
    }
    return true;
}

void ImageCache::store(const std::string& key, const nlohmann::json& meta,
                       const RgbImage* image) const {
    if (!enabled()) return;
    if (image) write_rgb(image_path(key), *image);
    // The description last, written beside and renamed: a reader sees it only complete.
    const std::string path = dir_ + "/" + key + ".json", tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        out << meta.dump(2) << "\n";
        if (!out) throw Error("cannot write " + tmp);
    }
    fs::rename(tmp, path);
}
}  // namespace tide::bench
