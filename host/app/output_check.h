// Outputs checked before any work: a render that cannot write its image should fail at once,
// not after rendering for hours. Each file must have an extension OpenImageIO writes and a
// directory where the atomic write's temporary file can be created (render/image_io.h,
// image_output_problem). Used by tide render (its --out files, which --checkpoint also
// rewrites), tide merge -o, tide compare --diff and, for every job before the first starts,
// tide batch.
#pragma once
#include <string>
#include <vector>

namespace tide::app {
// "" when every path can be written; else one line naming each bad file and its reason,
// `option` before each ("--out /nonexistent-dir/x.exr: cannot write the image: no such directory
// /nonexistent-dir").
std::string output_problems(const std::vector<std::string>& paths, const std::string& option);

// Throws tide::Error with output_problems() when it is not empty.
void check_outputs(const std::vector<std::string>& paths, const std::string& option);
}  // namespace tide::app
