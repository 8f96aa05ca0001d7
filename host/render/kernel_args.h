// Host side of the stage kernels' shared arguments (kernels/shared/kernel_args.h): one member
// per entry of its groups, and per kernel list a binder that sets that kernel's arguments in
// the declared order, the conditional parts where their flag is set. Both pipelines own one.
#pragma once
#include <CL/opencl.hpp>

#include "kernels/shared/kernel_args.h"
#include "kernels/shared/scene_types.h"

// A member per entry: a device buffer, or the value (uint, Camera, LightInfo).
#define TIDE_KA_HOST_BUF(type) cl::Buffer
#define TIDE_KA_HOST_PTR(type) cl::Buffer
#define TIDE_KA_HOST_OUT(type) cl::Buffer
#define TIDE_KA_HOST_VAL(type) type
#define TIDE_KA_MEMBER(kind, type, name) TIDE_KA_HOST_##kind(type) name{};
#define TIDE_KA_SET(kind, type, name) k.setArg(a++, name);
#define TIDE_KA_HOST_IF(cond, ...) \
    if (cond) {                    \
        __VA_ARGS__                \
    }
// Sets the arguments of kernel list `list` of k from index a on; returns the next index.
#define TIDE_KA_BINDER(fn, list)                     \
    cl_uint fn(cl::Kernel& k, cl_uint a) const {     \
        list(TIDE_KA_SET, TIDE_KA_HOST_IF) return a; \
    }

namespace tide {
struct KernelArgs {
    TIDE_KA_GROUPS(TIDE_KA_MEMBER)
    bool blend = false;      // extend's blend part (kernels built with TIDE_BLEND)
    bool aov = false;        // accumulate's and regenerate's aov part (kernels built with TIDE_AOV)
    bool instanced = false;  // the traversal's instance table (kernels built with TIDE_INSTANCES)

    TIDE_KA_BINDER(set_generate, TIDE_KA_GENERATE)
    TIDE_KA_BINDER(set_extend, TIDE_KA_EXTEND)
    TIDE_KA_BINDER(set_shade, TIDE_KA_SHADE)
    TIDE_KA_BINDER(set_connect, TIDE_KA_CONNECT)
    TIDE_KA_BINDER(set_accumulate, TIDE_KA_ACCUMULATE)
    TIDE_KA_BINDER(set_regenerate, TIDE_KA_REGENERATE)
    TIDE_KA_BINDER(set_megakernel, TIDE_KA_MEGAKERNEL)
    TIDE_KA_BINDER(set_sort_count, TIDE_KA_SORT_COUNT)
    TIDE_KA_BINDER(set_sort_scan, TIDE_KA_SORT_SCAN)
    TIDE_KA_BINDER(set_sort_scatter, TIDE_KA_SORT_SCATTER)
};
}  // namespace tide
