// tide: the command line. Each subcommand lives in its own file (app/commands.h).
#include <CL/opencl.hpp>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.h"
#include "error.h"

namespace {
// The subcommand named last on the command line: `tide bench` -> bench (`tide`: app).
const CLI::App* last_command(const CLI::App& app) {
    const CLI::App* c = &app;
    while (!c->get_subcommands().empty()) c = c->get_subcommands().front();
    return c;
}

// "tide bench" for bench.
std::string command_path(const CLI::App* c) {
    std::string path = c->get_name();
    for (const CLI::App* p = c->get_parent(); p; p = p->get_parent())
        path = p->get_name() + " " + path;
    return path;
}
}  // namespace

// Errors are one line "tide: error: ..." on stderr. Exit status 2 for a command line that is
// wrong (an unknown option, a value out of range: app/option_values.h; no subcommand: the usage
// and the subcommands first), as getopt's and argparse's tools do, and for an internal error;
// 1 for an error while running (a bad scene, a device's); tide compare: 1 when images differ.
int main(int argc, char** argv) {
    using namespace tide::app;
    CLI::App app{"tide: an OpenCL wavefront path tracer", "tide"};
    app.require_subcommand(1);
    std::vector<Command> commands = {add_render_command(app),  add_devices_command(app),
                                     add_info_command(app),    add_merge_command(app),
                                     add_compare_command(app), add_batch_command(app),
                                     add_bench_command(app),   add_plugins_command(app)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help
        const CLI::App* last = last_command(app);
        if (dynamic_cast<const CLI::RequiredError*>(&e) && !last->get_subcommands({}).empty()) {
            // `tide` or `tide bench` alone: its usage, and its subcommands with what each does.
            std::fprintf(stderr,
                         "%stide: error: a subcommand is required (%s SUBCOMMAND --help: its "
                         "options)\n",
                         app.help().c_str(), command_path(last).c_str());
            return 2;
        }
        std::fprintf(stderr, "tide: error: %s\n", e.what());
        return 2;
    }
    try {
        for (const Command& c : commands)
            if (*c.cli) return c.run();
        return 1;
    } catch (const tide::Error& e) {
        std::string msg = e.what();
        std::fprintf(stderr, "tide: error: %s\n", msg.c_str());
        return 1;
    } catch (const cl::Error& e) {
        std::fprintf(stderr, "tide: OpenCL error: %s (%d)\n", e.what(), e.err());
        return 1;
    } catch (const std::exception& e) {  // a bug, still reported rather than a crash
        std::fprintf(stderr, "tide: internal error: %s\n", e.what());
        return 2;
    }
}
