// Host side of the path state: one device buffer per field of TIDE_PATH_STATE whose group is
// in the layout's groups, in list order, which is also the order of the first kernel
// parameters of every stage (TIDE_PS_PARAMS, built with the same TIDE_PS_GROUPS). A field of
// type `real` is float, or double in kernels built with TIDE_DOUBLE (--precision double): its
// bytes come from real_bytes (4 or 8), not from the C++ `real`, which is always float.
#pragma once
#include <CL/opencl.hpp>
#include <cstddef>
#include <cstdint>

#include "kernels/shared/path_state.h"

// Bytes of one path-state field of type `type` (the X-macro's type token: uint or real).
#define TIDE_PS_SIZE_uint(real_bytes) sizeof(uint32_t)
#define TIDE_PS_SIZE_real(real_bytes) (real_bytes)
#define TIDE_PS_SIZE(type, real_bytes) TIDE_PS_SIZE_##type(real_bytes)

namespace tide {
struct PathStateBuffers {
#define TIDE_PS_BUFFER(type, name, group, doc) cl::Buffer name;
    TIDE_PATH_STATE(TIDE_PS_BUFFER)
#undef TIDE_PS_BUFFER
    uint32_t groups = TIDE_PSG_ALL;     // TIDE_PSG_* bits: the fields that exist
    size_t real_bytes = sizeof(float);  // bytes of a `real` field: 8 for double kernels

    static constexpr bool has(uint32_t groups, uint32_t group) {
        return group == TIDE_PSG_ALWAYS || (groups & group) != 0;
    }
    static constexpr size_t bytes_per_path(uint32_t groups, size_t real_bytes = sizeof(float)) {
        size_t bytes = 0;
#define TIDE_PS_BYTES(type, name, group, doc) \
    bytes += has(groups, TIDE_PSG_##group) ? TIDE_PS_SIZE(type, real_bytes) : 0;
        TIDE_PATH_STATE(TIDE_PS_BYTES)
#undef TIDE_PS_BYTES
        return bytes;
    }
    static constexpr int field_count(uint32_t groups) {
        int n = 0;
#define TIDE_PS_COUNT(type, name, group, doc) n += has(groups, TIDE_PSG_##group) ? 1 : 0;
        TIDE_PATH_STATE(TIDE_PS_COUNT)
#undef TIDE_PS_COUNT
        return n;
    }
    size_t bytes_per_path() const {
        return bytes_per_path(groups, real_bytes);
    }
    // The index of a stage kernel's first parameter after the path state.
    cl_uint field_count() const {
        return static_cast<cl_uint>(field_count(groups));
    }

    void allocate(const cl::Context& ctx, size_t paths, uint32_t with_groups,
                  size_t with_real_bytes = sizeof(float)) {
        groups = with_groups;
        real_bytes = with_real_bytes;
#define TIDE_PS_ALLOC(type, name, group, doc)                                               \
    name = has(groups, TIDE_PSG_##group)                                                    \
               ? cl::Buffer(ctx, CL_MEM_READ_WRITE, paths * TIDE_PS_SIZE(type, real_bytes)) \
               : cl::Buffer();
        TIDE_PATH_STATE(TIDE_PS_ALLOC)
#undef TIDE_PS_ALLOC
    }

    // Sets the path-state parameters 0 .. field_count() - 1 of a stage kernel.
    void set_args(cl::Kernel& k) const {
        cl_uint i = 0;
#define TIDE_PS_ARG(type, name, group, doc) \
    if (has(groups, TIDE_PSG_##group)) k.setArg(i++, name);
        TIDE_PATH_STATE(TIDE_PS_ARG)
#undef TIDE_PS_ARG
    }
};
}  // namespace tide
