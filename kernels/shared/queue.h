// queue_push: appends the slots of a work-group that want it to a queue, in work-item order,
// with one global atomic per group on the queue's counter (one atomic per work-item is
// serialized on CPUs: docs/pocl.md, Atomics): a serial scan in local memory by work-item 0.
// Every work-item of the group calls it (it has barriers); the local arrays are the kernel's
// (OpenCL 1.2 declares __local memory in the kernel only), TIDE_QUEUE_GROUP entries each.
#ifndef TIDE_SHARED_QUEUE_H
#define TIDE_SHARED_QUEUE_H
#include "compat.h"

#define TIDE_QUEUE_GROUP 64  // work-group size of the kernels that push (reqd_work_group_size)

#ifdef __OPENCL_C_VERSION__
TIDE_FN void queue_push(uint want, uint slot, __local uint* want_l, __local uint* off_l,
                        __local uint* base_l, __global uint* restrict queue,
                        volatile __global uint* count) {
    uint lid = get_local_id(0);
    want_l[lid] = want;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid == 0) {
        uint a = 0u;
        for (uint k = 0; k < TIDE_QUEUE_GROUP; ++k) {
            off_l[k] = a;
            a += want_l[k];
        }
        *base_l = a ? atomic_add(count, a) : 0u;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    if (want) queue[*base_l + off_l[lid]] = slot;
}
#endif
#endif
