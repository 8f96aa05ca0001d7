// `tide merge PART... -o OUT`: adds the exact film sums of partial renders (tide render
// --samples A:B, checkpoints, interrupted renders) into one image. The parts must be renders of
// the same scene with the same image-changing options (app/render_args.h, render_identity)
// and hold disjoint sample ranges; the result is bitwise the render of all their samples.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/output_check.h"
#include "app/partial.h"
#include "error.h"
#include "render/image_io.h"
#include "scene/scene.h"

namespace tide::app {
namespace {
struct MergeArgs {
    std::vector<std::string> parts, outputs;
    bool quiet = false;
};

void set_value(Metadata& md, const std::string& key, const std::string& value) {
    for (auto& [k, v] : md)
        if (k == key) {
            v = value;
            return;
        }
    md.emplace_back(key, value);
}

// Mitsuba's duv_dx and duv_dy scale with the spp of the render they come from (1 / sqrt(spp),
// docs/numerics.md "The aov integrator"): parts of fewer samples carry a larger scale than
// the whole render, so their sum is no render of the merged samples. Refused, naming the part.
void check_mergeable_aov(const Metadata& md, const std::string& file) {
    const std::string spec = metadata_value(md, "tide:aov");
    if (!spec.empty() && aov_uv_partials(parse_aov_spec(spec)))
        throw Error(file +
                    ": its aov layers include duv_dx or duv_dy, which scale with the "
                    "render's spp (Mitsuba's ray differentials), so parts of it cannot "
                    "be merged; render it whole, or continue it with --resume");
}

int run_merge(const MergeArgs& a) {
    check_outputs(a.outputs, "-o");
    FilmFile first = read_film_file(a.parts[0]);
    check_mergeable_aov(first.metadata, a.parts[0]);
    Film film = first.film;
    Ranges ranges = parse_ranges(metadata_value(first.metadata, "tide:sample_ranges"), a.parts[0]);
    std::string merged_names = a.parts[0];
    for (size_t i = 1; i < a.parts.size(); ++i) {
        FilmFile part = read_film_file(a.parts[i]);
        check_same_render(first.metadata, a.parts[0], part.metadata, a.parts[i]);
        if (part.film.width != film.width || part.film.height != film.height)
            throw Error(a.parts[i] + " is " + std::to_string(part.film.width) + "x" +
                        std::to_string(part.film.height) + ", " + a.parts[0] + " is " +
                        std::to_string(film.width) + "x" + std::to_string(film.height));
        Ranges r = parse_ranges(metadata_value(part.metadata, "tide:sample_ranges"), a.parts[i]);
        ranges = merge_ranges(ranges, merged_names, r, a.parts[i]);
        merged_names += ", " + a.parts[i];
        film.merge(part.film);
    }
    const uint64_t npix = film.size();
    Metadata md;
    for (const auto& kv : first.metadata)
        if (kv.first != "tide:render_time" && kv.first != "tide:device") md.push_back(kv);
    set_value(md, "tide:sample_ranges", format_ranges(ranges));
    // Whole samples A:B when the parts join into one range of whole samples.
    bool whole = ranges.size() == 1 && ranges[0].first % npix == 0 && ranges[0].second % npix == 0;
    set_value(md, "tide:samples",
              whole ? std::to_string(ranges[0].first / npix) + ":" +
                          std::to_string(ranges[0].second / npix)
                    : "-");
    set_value(md, "tide:partial", whole ? "0" : "1");
    set_value(md, "tide:spp", std::to_string(static_cast<double>(film.samples()) / npix));
    set_value(md, "tide:merged_from", std::to_string(a.parts.size()) + " parts");
    set_value(md, "tide:clamp_removed_fraction", std::to_string(film.clamp_report().fraction()));
    for (const std::string& out : a.outputs) {
        write_image(out, film, md);
        if (!a.quiet)
            std::printf("merged %zu parts (linear samples %s, %.2f spp) into %s\n", a.parts.size(),
                        format_ranges(ranges).c_str(), static_cast<double>(film.samples()) / npix,
                        out.c_str());
    }
    return 0;
}
}  // namespace

Command add_merge_command(CLI::App& app) {
    auto a = std::make_shared<MergeArgs>();
    CLI::App* merge = app.add_subcommand(
        "merge", "merge partial renders (.exr from tide render) by their exact sums");
    merge->add_option("parts", a->parts, "partial renders (.exr written by tide render)")
        ->required()
        ->check(CLI::ExistingFile);
    merge->add_option("-o,--out", a->outputs, "merged image (repeatable; .exr keeps the sums)")
        ->required();
    merge->add_flag("--quiet,-q", a->quiet, "print nothing but errors");
    return {merge, [a] { return run_merge(*a); }};
}
}  // namespace tide::app
