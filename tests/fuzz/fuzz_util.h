// Shared by the fuzz targets: a private temporary directory for readers that take a path.
#pragma once
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace tide::fuzz {
// Created on first use, removed when the process exits.
inline const std::filesystem::path& dir() {
    static const std::filesystem::path d = [] {
        std::string t = (std::filesystem::temp_directory_path() / "tide_fuzz_XXXXXX").string();
        if (!mkdtemp(t.data())) {
            std::perror("tide fuzz: mkdtemp");
            std::abort();
        }
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(dir(), ec);
        });
        return std::filesystem::path(t);
    }();
    return d;
}

inline std::string write(const std::string& name, const std::string& bytes) {
    std::filesystem::path p = dir() / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
}

inline std::string bytes(const uint8_t* data, size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}
}  // namespace tide::fuzz
