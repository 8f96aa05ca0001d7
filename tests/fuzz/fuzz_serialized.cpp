// libFuzzer target: Mitsuba's serialized meshes (header, end-of-file table, zlib stream), in
// memory, for the first and the second mesh. A tide::Error is the expected answer to bad input;
// anything else is a finding.
#include "error.h"
#include "fuzz_util.h"
#include "scene/serialized_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    for (int index : {0, 1}) {
        try {
            tide::load_serialized_memory(tide::fuzz::bytes(data, size), "fuzz.serialized", index);
        } catch (const tide::Error&) {
        }
    }
    return 0;
}
