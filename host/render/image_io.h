// Writing images through OpenImageIO: the format follows the extension. Float formats (EXR)
// keep linear radiance and the render's metadata; 8-bit formats (PNG, JPEG) get sRGB.
// Files are written atomically: to a temporary file beside the target, then renamed.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "render/film.h"

namespace tide {
using Metadata = std::vector<std::pair<std::string, std::string>>;

// Throws tide::Error on an unknown extension or a failed write.
void write_image(const std::string& path, const Film& film, const Metadata& metadata);
}  // namespace tide
