// The subcommands of `tide`: each file adds one to the command line and returns what runs it.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tide::app {
struct Command {
    CLI::App* cli;             // the subcommand, for `if (*cli)` after parsing
    std::function<int()> run;  // its exit status; throws tide::Error on bad input
};

Command add_render_command(CLI::App& app);   // cmd_render.cpp
Command add_info_command(CLI::App& app);     // cmd_info.cpp
Command add_devices_command(CLI::App& app);  // cmd_info.cpp
Command add_plugins_command(CLI::App& app);  // cmd_info.cpp
Command add_merge_command(CLI::App& app);    // cmd_merge.cpp
Command add_compare_command(CLI::App& app);  // cmd_compare.cpp
Command add_batch_command(CLI::App& app);    // cmd_batch.cpp
Command add_bench_command(CLI::App& app);    // cmd_bench.cpp

// -D name=value pairs (a Mitsuba scene's $name parameters).
std::map<std::string, std::string> parse_defines(const std::vector<std::string>& list);
// 1234567 -> "1.23M", 12345 -> "12.3k".
std::string format_count(double v);
}  // namespace tide::app
