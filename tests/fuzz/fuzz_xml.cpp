// libFuzzer target: Mitsuba XML scenes (pugixml and Tide's parser) through a file, with a
// small mesh.obj and mesh.ply beside it for obj and ply shapes to load. A tide::Error is the
// expected answer to bad input; anything else is a finding.
#include "error.h"
#include "fuzz_util.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    tide::fuzz::write("mesh.obj",
                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nvt 1 0\nvt 1 1\n"
                      "vt 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
    tide::fuzz::write("mesh.ply",
                      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                      "property float y\nproperty float z\nproperty float nx\nproperty float ny\n"
                      "property float nz\nproperty float u\nproperty float v\nelement face 1\n"
                      "property list uchar int vertex_indices\nend_header\n"
                      "0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n3 0 1 2\n");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string path = tide::fuzz::write("fuzz.xml", tide::fuzz::bytes(data, size));
    try {
        tide::load_scene(path, {{"spp", "4"}});
    } catch (const tide::Error&) {
    }
    return 0;
}
