// The kernel binary cache: programs built once are stored as device binaries
// (CL_PROGRAM_BINARIES) and loaded with clCreateProgramWithBinary next time.
//
// An entry's name is a 128-bit hash of everything that decides the binary: the assembled
// source, the build options, the device name and version and the driver version. Entries live
// in TIDE_CACHE_DIR, else $XDG_CACHE_HOME/tide, else ~/.cache/tide. The protocol for several
// processes at once: a writer writes a private temporary file in the same directory and
// renames it over the entry (rename is atomic), so a reader sees a whole entry or none; each
// entry carries its size and a checksum, and a corrupt or unloadable one is rebuilt from
// source and replaced.
//
// On PoCL with its own kernel cache on, Tide's is off by default (binary_cache_enabled): PoCL
// keeps each program it built keyed by source and options, and asking it for a program's
// binary makes it compile every kernel a second time, for any local size (docs/pocl.md).
#pragma once
#include <CL/opencl.hpp>
#include <string>
#include <vector>

namespace tide {
// The cache directory ("" when neither TIDE_CACHE_DIR, XDG_CACHE_HOME nor HOME is set).
std::string kernel_cache_dir();

// Whether Tide stores and loads this device's programs: TIDE_BINARY_CACHE `on`, `off` or
// `auto` (the default: off on PoCL unless POCL_KERNEL_CACHE=0, on elsewhere), and a cache
// directory. Throws tide::Error for another value of TIDE_BINARY_CACHE.
bool binary_cache_enabled(const cl::Device& device);

// Path of the entry for this build.
std::string kernel_cache_path(const cl::Device& device, const std::string& source,
                              const std::string& options);

// The binary stored at `path`, or empty when there is none or it is corrupt.
std::vector<unsigned char> read_cache_entry(const std::string& path);

// Stores `binary` at `path` atomically; false (and nothing stored) when that fails.
bool write_cache_entry(const std::string& path, const std::vector<unsigned char>& binary);
}  // namespace tide
