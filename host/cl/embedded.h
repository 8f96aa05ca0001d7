// The kernels/ tree embedded in the binary at build time (cmake/embed_kernels.cmake).
#pragma once

namespace tide {
struct EmbeddedFile {
    const char* path;  // relative to kernels/, e.g. "shared/bvh.h"
    const char* text;
};
extern const EmbeddedFile kEmbeddedKernels[];
extern const int kEmbeddedKernelCount;
}  // namespace tide
