// libFuzzer target: the PLY reader (Tide's header and layout checks, then Assimp), in memory.
// A tide::Error is the expected answer to bad input; anything else is a finding.
#include "error.h"
#include "fuzz_util.h"
#include "scene/ply_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        tide::load_ply_memory(tide::fuzz::bytes(data, size), "fuzz.ply");
    } catch (const tide::Error&) {
    }
    return 0;
}
