// Host side of the path state: one device buffer per field of TIDE_PATH_STATE, in list order,
// which is also the order of the first kernel parameters of every stage (TIDE_PS_PARAMS).
#pragma once
#include <CL/opencl.hpp>
#include <cstddef>

#include "kernels/shared/path_state.h"

namespace tide {
struct PathStateBuffers {
#define TIDE_PS_BUFFER(type, name, doc) cl::Buffer name;
    TIDE_PATH_STATE(TIDE_PS_BUFFER)
#undef TIDE_PS_BUFFER

    static constexpr size_t bytes_per_path() {
        size_t bytes = 0;
#define TIDE_PS_BYTES(type, name, doc) bytes += sizeof(type);
        TIDE_PATH_STATE(TIDE_PS_BYTES)
#undef TIDE_PS_BYTES
        return bytes;
    }
    static constexpr int field_count() {
        int n = 0;
#define TIDE_PS_COUNT(type, name, doc) ++n;
        TIDE_PATH_STATE(TIDE_PS_COUNT)
#undef TIDE_PS_COUNT
        return n;
    }

    void allocate(const cl::Context& ctx, size_t paths) {
#define TIDE_PS_ALLOC(type, name, doc) \
    name = cl::Buffer(ctx, CL_MEM_READ_WRITE, paths * sizeof(type));
        TIDE_PATH_STATE(TIDE_PS_ALLOC)
#undef TIDE_PS_ALLOC
    }

    // Sets the path-state parameters 0 .. field_count() - 1 of a stage kernel.
    void set_args(cl::Kernel& k) const {
        cl_uint i = 0;
#define TIDE_PS_ARG(type, name, doc) k.setArg(i++, name);
        TIDE_PATH_STATE(TIDE_PS_ARG)
#undef TIDE_PS_ARG
    }
};
}  // namespace tide
