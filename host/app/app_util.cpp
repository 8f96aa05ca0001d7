// Helpers shared by the subcommands.
#include <cstdio>

#include "app/commands.h"
#include "error.h"

namespace tide::app {
std::map<std::string, std::string> parse_defines(const std::vector<std::string>& list) {
    std::map<std::string, std::string> out;
    for (const std::string& d : list) {
        size_t eq = d.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("-D " + d + ": expected name=value");
        out[d.substr(0, eq)] = d.substr(eq + 1);
    }
    return out;
}

std::string format_count(double v) {
    char buf[32];
    if (v >= 1e6)
        std::snprintf(buf, sizeof buf, "%.2fM", v / 1e6);
    else if (v >= 1e3)
        std::snprintf(buf, sizeof buf, "%.1fk", v / 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
}
}  // namespace tide::app
