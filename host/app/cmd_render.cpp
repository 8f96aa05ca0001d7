// `tide render [SCENE] [options]`: one render to one or more images. Options: app/render_args.h.
// --samples A:B renders a sample range for tide merge; --checkpoint writes the outputs so far
// every few seconds; SIGINT and SIGTERM stop after the wave in flight and write the outputs
// (marked partial); --resume continues a partial .exr bit for bit.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/output_check.h"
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
int run_render(const RenderArgs& a) {
    check_outputs(a.outputs, "--out");  // before the device, the scene and the kernels
    DeviceInfo device = select_device(a.device);
    StopOnSignals signals;
    JobResult r = render_to_files(a, device, signals.flag());
    if (signals.stopped() && !r.complete) {
        std::fprintf(stderr, "tide: stopped by signal %d at %.2f spp%s\n", signals.signal(), r.spp,
                     a.outputs.empty() ? "" : "; the outputs are marked partial (--resume)");
        return 128 + signals.signal();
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
