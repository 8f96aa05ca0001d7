// Writing and reading images through OpenImageIO: the format follows the extension. Float
// formats (EXR) keep linear radiance and the render's metadata; 8-bit formats (PNG, JPEG) get
// sRGB. Files are written atomically: to a temporary file beside the target, then renamed.
//
// An EXR written by Tide also carries the film's exact sums losslessly, so partial renders
// can be merged and resumed bit for bit: beside the float R, G, B mean, 16 UINT channels
// film.<field>.lo / film.<field>.hi hold the low and high 32 bits of each 64-bit FilmPixel
// field (sum_r, sum_g, sum_b, sq_r, sq_g, sq_b, count, clamped; kernels/shared/scene_types.h).
// A scene in Mitsuba's moment integrator (metadata tide:moment = the nested integrator's name)
// adds its layers, made from those sums: NAME.R, G, B and m2_NAME.R, G, B.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "render/film.h"

namespace tide {
using Metadata = std::vector<std::pair<std::string, std::string>>;

// The value of `key` in `md`, or "" when absent.
std::string metadata_value(const Metadata& md, const std::string& key);

// Throws tide::Error on an unknown extension or a failed write.
void write_image(const std::string& path, const Film& film, const Metadata& metadata);

// The temporary file write_image writes first, beside `path` and with its extension, then
// renames to `path`: .STEM.tmpPID.EXT.
std::string temporary_image_path(const std::string& path);

// Why write_image(path, ...) would fail for a reason known before any rendering, or "": an
// extension OpenImageIO has no writer for, a path that is a directory, a directory that does
// not exist, or one where the temporary file cannot be created (it is created and removed).
std::string image_output_problem(const std::string& path);

// An EXR written by Tide: its exact film and its string attributes (those named tide:*).
struct FilmFile {
    Film film;
    Metadata metadata;
};
// Throws tide::Error when the file cannot be read or carries no film sums.
FilmFile read_film_file(const std::string& path);
}  // namespace tide
