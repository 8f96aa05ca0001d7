// libFuzzer target: OBJ scenes (tinyobjloader, Tide's checks and MTL mapping) through a file,
// since the reader quotes file lines in its messages. A line "#fuzz-mtl" splits the input: what
// follows becomes fuzz.mtl beside it, for "mtllib fuzz.mtl". A tide::Error is the expected
// answer to bad input; anything else is a finding.
#include "error.h"
#include "fuzz_util.h"
#include "scene/obj_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string in = tide::fuzz::bytes(data, size), mtl;
    const std::string mark = "\n#fuzz-mtl\n";
    size_t cut = in.find(mark);
    if (cut != std::string::npos) {
        mtl = in.substr(cut + mark.size());
        in.resize(cut + 1);
    }
    tide::fuzz::write("fuzz.mtl", mtl);  // always, so no input sees an earlier one's MTL
    std::string path = tide::fuzz::write("fuzz.obj", in);
    try {
        tide::load_obj(path);
    } catch (const tide::Error&) {
    }
    return 0;
}
