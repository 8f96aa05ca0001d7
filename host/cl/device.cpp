#include "cl/device.h"

#include <algorithm>
#include <cctype>

#include "error.h"

namespace tide {
namespace {
std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}
std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\0' || std::isspace((unsigned char)s.back()))) s.pop_back();
    return s;
}
}  // namespace

std::vector<DeviceInfo> list_devices() {
    std::vector<DeviceInfo> out;
    std::vector<cl::Platform> platforms;
    if (cl::Platform::get(&platforms) != CL_SUCCESS) return out;
    for (const cl::Platform& p : platforms) {
        std::vector<cl::Device> devices;
        try {
            p.getDevices(CL_DEVICE_TYPE_ALL, &devices);
        } catch (const cl::Error&) {
            continue;  // a platform without devices
        }
        for (const cl::Device& d : devices) {
            DeviceInfo info;
            info.index = static_cast<int>(out.size());
            info.platform = p;
            info.device = d;
            info.platform_name = trim(p.getInfo<CL_PLATFORM_NAME>());
            info.name = trim(d.getInfo<CL_DEVICE_NAME>());
            info.c_version = trim(d.getInfo<CL_DEVICE_OPENCL_C_VERSION>());
            info.driver = trim(d.getInfo<CL_DRIVER_VERSION>());
            info.compute_units = d.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
            info.global_mem = d.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
            info.max_alloc = d.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
            info.is_gpu = (d.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU) != 0;
            out.push_back(info);
        }
    }
    return out;
}

DeviceInfo select_device(const std::string& spec) {
    std::vector<DeviceInfo> all;
    try {
        all = list_devices();
    } catch (const cl::Error& e) {
        throw Error(std::string("cannot list OpenCL devices: ") + e.what());
    }
    if (all.empty())
        throw Error("no OpenCL device found (is an ICD such as pocl-opencl-icd installed?)");
    if (spec.empty()) {
        for (const DeviceInfo& d : all)
            if (d.is_gpu) return d;
        return all.front();
    }
    std::string names;
    for (const DeviceInfo& d : all)
        names += (names.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.name;
    if (spec.size() < 9 &&
        std::all_of(spec.begin(), spec.end(), [](unsigned char c) { return std::isdigit(c); })) {
        size_t i = std::stoul(spec);
        if (i < all.size()) return all[i];
        throw Error("--device " + spec + ": no device with that index (devices: " + names + ")");
    }
    for (const DeviceInfo& d : all)
        if (lower(d.name).find(lower(spec)) != std::string::npos ||
            lower(d.platform_name).find(lower(spec)) != std::string::npos)
            return d;
    throw Error("--device " + spec + ": no device name contains it (devices: " + names + ")");
}
}  // namespace tide
