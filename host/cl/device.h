// OpenCL device discovery and selection.
#pragma once
#include <CL/opencl.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace tide {
struct DeviceInfo {
    int index = 0;  // position in list_devices(), what --device N means
    cl::Platform platform;
    cl::Device device;
    std::string platform_name, name, c_version, driver;
    unsigned compute_units = 0;
    uint64_t global_mem = 0, max_alloc = 0;
    bool is_gpu = false;
};

// Every device of every platform, in platform order. Empty when no ICD is installed.
std::vector<DeviceInfo> list_devices();

// spec "" picks the first GPU, else the first device; a number picks by index; anything else
// picks the first device whose name or platform name contains it (case-insensitive).
// Throws tide::Error naming the devices there are when nothing matches.
DeviceInfo select_device(const std::string& spec);
}  // namespace tide
