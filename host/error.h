// One error type for everything a user can get wrong (scene files, options, devices, memory).
// The command line prints what() on one line and exits non-zero.
#pragma once
#include <stdexcept>
#include <string>

namespace tide {
struct Error : std::runtime_error {
    using std::runtime_error::runtime_error;
};
}  // namespace tide
