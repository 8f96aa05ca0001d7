// tide: the command line. Each subcommand lives in its own file (app/commands.h).
#include <CL/opencl.hpp>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <vector>

#include "app/commands.h"
#include "error.h"

int main(int argc, char** argv) {
    using namespace tide::app;
    CLI::App app{"tide: an OpenCL wavefront path tracer"};
    app.require_subcommand(1);
    std::vector<Command> commands = {add_render_command(app),  add_devices_command(app),
                                     add_info_command(app),    add_merge_command(app),
                                     add_compare_command(app), add_batch_command(app),
                                     add_bench_command(app)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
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
