// `tide render [SCENE] [options]`: one render to one or more images. Options: app/render_args.h.
// --samples A:B renders a sample range for tide merge; --checkpoint writes the outputs so far
// every few seconds; SIGINT and SIGTERM stop after the wave in flight and write the outputs
// (marked partial); --resume continues a partial .exr bit for bit.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <unistd.h>

#include "app/commands.h"
#include "app/partial.h"
#include "app/render_args.h"
#include "app/render_job.h"
#include "cl/device.h"
#include "error.h"
#include "render/image_io.h"
#include "render/render.h"
#include "scene/scene.h"

namespace tide::app {
namespace {
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler stores g_stop");

extern "C" void on_stop_signal(int sig) {
    g_signal = sig;
    g_stop.store(true);
}

// Stops the render after the wave in flight on SIGINT or SIGTERM while it lives.
struct StopOnSignals {
    struct sigaction old_int {
    }, old_term{};
    StopOnSignals() {
        g_stop = false;
        g_signal = 0;
        struct sigaction sa {};
        sa.sa_handler = on_stop_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_int);
        sigaction(SIGTERM, &sa, &old_term);
    }
    ~StopOnSignals() {
        sigaction(SIGINT, &old_int, nullptr);
        sigaction(SIGTERM, &old_term, nullptr);
    }
};

int run_render(const RenderArgs& a) {
    DeviceInfo device = select_device(a.device);
    StopOnSignals signals;
    JobResult r = render_to_files(a, device, &g_stop);
    if (g_stop && !r.complete) {
        std::fprintf(stderr, "tide: stopped by signal %d at %.2f spp%s\n",
                     static_cast<int>(g_signal), r.spp,
                     a.outputs.empty() ? "" : "; the outputs are marked partial (--resume)");
        return 128 + static_cast<int>(g_signal);
    }
    return 0;
}
}  // namespace

Command add_render_command(CLI::App& app) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* render = app.add_subcommand("render", "render a scene to images");
    add_render_options(render, *a);
    render->add_option("--device", a->device, "device index or name substring (see tide devices)");
    return {render, [a, render] {
                note_given_options(render, *a);
                return run_render(*a);
            }};
}
}  // namespace tide::app
