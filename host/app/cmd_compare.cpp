// `tide compare A B`: OpenImageIO's idiff semantics through ImageBufAlgo::compare. A value
// fails when |A - B| > --fail and |A - B| / mean(|A|, |B|) > --failrelative; the images fail
// when more than --failpercent of the pixels fail or any difference exceeds --hardfail
// (warnings alike). The colour channels (R, G, B) are compared; for two Tide EXRs the exact
// film sums are compared too (--exact: they must be identical). With --variance VAR, B is a
// reference mean and VAR its per-sample variance, and the test is Mitsuba's render test
// instead (render/z_test.h). Exit status: 0 pass (or warn), 1 fail, 2 error (unreadable
// files, different sizes).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "app/commands.h"
#include "app/option_values.h"
#include "app/output_check.h"
#include "error.h"
#include "render/image_io.h"
#include "render/z_test.h"

namespace tide::app {
namespace {
struct CompareArgs {
    std::string a, b, diff, variance;
    double spp = 0.0;  // --spp; 0: the samples of A's film
    float fail = 1e-6f, fail_relative = 0.0f, fail_percent = 0.0f;
    float hard_fail = std::numeric_limits<float>::infinity();
    float warn = 1e-6f, warn_relative = 0.0f, warn_percent = 0.0f;
    float hard_warn = std::numeric_limits<float>::infinity();
    float scale = 1.0f;
    bool exact = false, quiet = false;
};

OIIO::ImageBuf read(const std::string& path) {
    OIIO::ImageBuf buf(path);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw Error(path + ": cannot read image (" + buf.geterror() + ")");
    return buf;
}

// The channels compared: R, G, B when present, else the first three (or fewer).
OIIO::ROI colour_roi(const OIIO::ImageBuf& buf, const std::string& path) {
    const OIIO::ImageSpec& s = buf.spec();
    OIIO::ROI roi = buf.roi();
    int r = s.channelindex("R");
    if (r >= 0 && s.channelindex("G") == r + 1 && s.channelindex("B") == r + 2) {
        roi.chbegin = r;
        roi.chend = r + 3;
    } else {
        roi.chbegin = 0;
        roi.chend = std::min(3, s.nchannels);
    }
    if (roi.nchannels() < 1) throw Error(path + ": no channels");
    return roi;
}

OIIO::ImageBuf colour_channels(const OIIO::ImageBuf& buf, const OIIO::ROI& roi) {
    std::vector<int> order;
    for (int c = roi.chbegin; c < roi.chend; ++c) order.push_back(c);
    return OIIO::ImageBufAlgo::channels(buf, roi.nchannels(), order);
}

// -1: not both Tide EXRs; 0: the sums (the film's and any AOV sums) differ; 1: identical.
int sums_identical(const std::string& a, const std::string& b) {
    try {
        Film fa = read_film_file(a).film, fb = read_film_file(b).film;
        return fa.size() == fb.size() &&
               std::memcmp(fa.pixels.data(), fb.pixels.data(), fa.size() * sizeof(FilmPixel)) ==
                   0 &&
               fa.aov == fb.aov;
    } catch (const Error&) {
        return -1;
    }
}

void check_same_size(const OIIO::ROI& ra, const std::string& a, const OIIO::ROI& rb,
                     const std::string& b) {
    if (ra.width() != rb.width() || ra.height() != rb.height() || ra.nchannels() != rb.nchannels())
        throw Error("images differ in size: " + a + " is " + std::to_string(ra.width()) + "x" +
                    std::to_string(ra.height()) + "x" + std::to_string(ra.nchannels()) + ", " + b +
                    " is " + std::to_string(rb.width()) + "x" + std::to_string(rb.height()) + "x" +
                    std::to_string(rb.nchannels()));
}

// The colour channels of an image file as RGB floats, row by row, and their ROI; `like` is the
// ROI of the first image, whose size this one must have.
std::vector<float> rgb_of(const std::string& path, const OIIO::ROI* like, OIIO::ROI& roi) {
    OIIO::ImageBuf buf = read(path);
    roi = colour_roi(buf, path);
    if (like) check_same_size(*like, "the image", roi, path);
    if (roi.nchannels() != 3)
        throw Error(path + ": " + std::to_string(roi.nchannels()) +
                    " colour channels (Mitsuba's test needs RGB)");
    std::vector<float> v(static_cast<size_t>(roi.npixels()) * 3);
    if (!buf.get_pixels(roi, OIIO::TypeDesc::FLOAT, v.data()))
        throw Error(path + ": " + buf.geterror());
    return v;
}

// The layers of a reference beyond its colour (an aov integrator's: NAME.T, NAME.X, ...): its
// channels grouped by the name before their last '.', in the file's order; film.* left out.
using Layers = std::vector<std::pair<std::string, std::vector<std::string>>>;
Layers layers_of(const OIIO::ImageSpec& s) {
    Layers layers;
    for (const std::string& name : s.channelnames) {
        const size_t dot = name.rfind('.');
        if (dot == std::string::npos || name.rfind("film.", 0) == 0) continue;
        const std::string layer = name.substr(0, dot);
        if (layers.empty() || layers.back().first != layer) layers.push_back({layer, {}});
        layers.back().second.push_back(name);
    }
    return layers;
}

// The named channels of an image, pixel by pixel; a missing one is an error.
std::vector<float> channel_values(const OIIO::ImageBuf& buf, const std::string& path,
                                  const std::vector<std::string>& names) {
    const size_t n = names.size(), npix = static_cast<size_t>(buf.roi().npixels());
    std::vector<float> v(npix * n), one(npix);
    for (size_t c = 0; c < n; ++c) {
        OIIO::ROI roi = buf.roi();
        roi.chbegin = buf.spec().channelindex(names[c]);
        if (roi.chbegin < 0) throw Error(path + ": no channel " + names[c] + " (the reference's)");
        roi.chend = roi.chbegin + 1;
        if (!buf.get_pixels(roi, OIIO::TypeDesc::FLOAT, one.data()))
            throw Error(path + ": " + buf.geterror());
        for (size_t i = 0; i < npix; ++i) v[i * n + c] = one[i];
    }
    return v;
}

// Mitsuba's render test on every layer of the reference B beyond its colour: prints each
// layer's result; whether all pass.
bool layers_pass(const CompareArgs& a, double spp) {
    OIIO::ImageBuf A = read(a.a), B = read(a.b), V = read(a.variance);
    bool pass = true;
    for (const auto& [layer, names] : layers_of(B.spec())) {
        ZTest t = z_test_layer(channel_values(A, a.a, names), names.size(), spp,
                               channel_values(B, a.b, names), channel_values(V, a.variance, names));
        if (!a.quiet)
            std::printf("  layer %s (%zu channels): %.2f%% passing (min p %.3g)\n", layer.c_str(),
                        names.size(), 100.0 * t.fraction(), t.min_p);
        pass = pass && t.pass();
    }
    return pass;
}

// Mitsuba's render test of A (rendered at --spp, else at its film's samples per pixel)
// against the reference mean B and per-sample variance --variance, on the colour and on every
// other layer B has (layers_pass).
int run_z_test(const CompareArgs& a) {
    if (!a.diff.empty()) check_outputs({a.diff}, "--diff");
    OIIO::ROI ra, rb, rv;
    std::vector<float> image = rgb_of(a.a, nullptr, ra), ref = rgb_of(a.b, &ra, rb),
                       var = rgb_of(a.variance, &ra, rv);
    double spp = a.spp;
    if (spp <= 0.0) {
        Film f;
        try {
            f = read_film_file(a.a).film;
        } catch (const Error&) {
            throw Error(a.a + " is not a Tide EXR: give its samples per pixel with --spp");
        }
        spp = static_cast<double>(f.samples()) / static_cast<double>(f.size());
    }
    ZTest t = z_test(image, spp, ref, var);
    if (!a.quiet) {
        std::printf(
            "Mitsuba's render test of \"%s\" at %.6g spp against \"%s\" (variance \"%s\")\n",
            a.a.c_str(), spp, a.b.c_str(), a.variance.c_str());
        std::printf("  pixel channels passing: %.2f%% (%.2f%% needed; alpha %.3g, min p %.3g)\n",
                    100.0 * t.fraction(), 100.0 * kZTestPassFraction, t.alpha, t.min_p);
        double rel = t.ref_mean_y != 0.0 ? t.mean_y / t.ref_mean_y - 1.0 : 0.0;
        double se = t.mean_y_se > 0.0 ? (t.mean_y - t.ref_mean_y) / t.mean_y_se : 0.0;
        std::printf("  mean Y %.6g against %.6g (%+.2f%%, %+.1f standard errors)\n", t.mean_y,
                    t.ref_mean_y, 100.0 * rel, se);
    }
    const bool pass = layers_pass(a, spp) && t.pass();
    if (!a.quiet) std::printf("%s\n", pass ? "PASS" : "FAILURE");
    if (!a.diff.empty()) {
        OIIO::ImageBuf d(OIIO::ImageSpec(ra.width(), ra.height(), 3, OIIO::TypeDesc::FLOAT));
        d.set_pixels(d.roi(), OIIO::TypeDesc::FLOAT, t.z.data());
        if (!d.write(a.diff)) throw Error(a.diff + ": cannot write (" + d.geterror() + ")");
        if (!a.quiet) std::printf("wrote %s (z of X, Y, Z per pixel)\n", a.diff.c_str());
    }
    return pass ? 0 : 1;
}

int run_compare(const CompareArgs& a) {
    if (!a.variance.empty()) return run_z_test(a);
    if (!a.diff.empty()) check_outputs({a.diff}, "--diff");
    OIIO::ImageBuf A = read(a.a), B = read(a.b);
    OIIO::ROI ra = colour_roi(A, a.a), rb = colour_roi(B, a.b);
    check_same_size(ra, a.a, rb, a.b);
    // Colour channels of both in buffers of their own, so that the channel ranges line up.
    OIIO::ImageBuf ca = colour_channels(A, ra), cb = colour_channels(B, rb);
    OIIO::ImageBufAlgo::CompareResults cr =
        OIIO::ImageBufAlgo::compare(ca, cb, a.fail, a.warn, a.fail_relative, a.warn_relative);
    // cr.error is also set when values fail: only a message means the comparison failed.
    if (cr.error && (ca.has_error() || cb.has_error()))
        throw Error("compare failed: " + ca.geterror() + cb.geterror());
    const double npels = static_cast<double>(ca.spec().image_pixels());
    const bool fail = cr.nfail > a.fail_percent / 100.0 * npels || cr.maxerror > a.hard_fail;
    const bool warn =
        !fail && (cr.nwarn > a.warn_percent / 100.0 * npels || cr.maxerror > a.hard_warn);
    const int exact = sums_identical(a.a, a.b);
    const bool exact_fail = a.exact && exact != 1;
    if (!a.quiet) {
        std::printf("Comparing \"%s\" and \"%s\"\n", a.a.c_str(), a.b.c_str());
        std::printf("  Mean error = %.6g\n  RMS error = %.6g\n  Peak SNR = %.6g\n", cr.meanerror,
                    cr.rms_error, cr.PSNR);
        char channel = cr.maxc >= 0 && cr.maxc < 3 ? "RGB"[cr.maxc] : '?';
        std::printf("  Max error  = %.6g @ (%d, %d, %c)\n", cr.maxerror, cr.maxx, cr.maxy, channel);
        std::printf("  %llu pixels (%.4g%%) over %g\n", static_cast<unsigned long long>(cr.nwarn),
                    100.0 * cr.nwarn / npels, a.warn);
        std::printf("  %llu pixels (%.4g%%) over %g\n", static_cast<unsigned long long>(cr.nfail),
                    100.0 * cr.nfail / npels, a.fail);
        if (exact >= 0)
            std::printf("  exact film sums: %s\n", exact ? "identical" : "differ");
        else if (a.exact)
            std::printf("  exact film sums: not both Tide EXRs\n");
        std::printf("%s\n", fail || exact_fail ? "FAILURE" : warn ? "WARNING" : "PASS");
    }
    if (!a.diff.empty() && (cr.maxerror > 0.0 || exact == 0)) {
        OIIO::ImageBuf d = OIIO::ImageBufAlgo::absdiff(ca, cb);
        if (a.scale != 1.0f) d = OIIO::ImageBufAlgo::mul(d, a.scale);
        if (!d.write(a.diff)) throw Error(a.diff + ": cannot write (" + d.geterror() + ")");
        if (!a.quiet) std::printf("wrote %s (|A - B| x %g)\n", a.diff.c_str(), a.scale);
    }
    return fail || exact_fail ? 1 : 0;
}
}  // namespace

Command add_compare_command(CLI::App& app) {
    auto a = std::make_shared<CompareArgs>();
    CLI::App* c = app.add_subcommand(
        "compare", "compare two images with idiff's thresholds (exit 0 pass, 1 fail, 2 error)");
    c->add_option("a", a->a, "first image")->required();
    c->add_option("b", a->b, "second image")->required();
    const Accepted threshold = Accepted::at_least(0.0), percent = Accepted::number(0.0, 100.0),
                   hard = Accepted::at_least(0.0).or_word("inf", "never");
    accept(c->add_option("--fail", a->fail, "failure threshold of |A - B| per value"), threshold)
        ->capture_default_str();
    accept(c->add_option("--failrelative", a->fail_relative,
                         "also required for failure: |A - B| / mean(|A|, |B|) above this (0: off)"),
           threshold)
        ->capture_default_str();
    accept(c->add_option("--failpercent", a->fail_percent,
                         "fail only when more than this percentage of pixels fail"),
           percent)
        ->capture_default_str();
    accept(c->add_option("--hardfail", a->hard_fail, "fail when any difference exceeds this"),
           hard);
    accept(c->add_option("--warn", a->warn, "warning threshold of |A - B| per value"), threshold)
        ->capture_default_str();
    accept(c->add_option("--warnrelative", a->warn_relative, "relative warning threshold (0: off)"),
           threshold)
        ->capture_default_str();
    accept(c->add_option("--warnpercent", a->warn_percent, "warn above this percentage of pixels"),
           percent)
        ->capture_default_str();
    accept(c->add_option("--hardwarn", a->hard_warn, "warn when any difference exceeds this"),
           hard);
    c->add_option("--diff", a->diff, "write |A - B| (scaled by --scale) here when they differ");
    accept(c->add_option("--scale", a->scale, "scale of the difference image"),
           Accepted::above(0.0))
        ->capture_default_str();
    c->add_flag("--exact", a->exact, "also fail unless both carry identical exact film sums");
    c->add_option("--variance", a->variance,
                  "B is a reference mean and this its per-sample variance: Mitsuba's render test "
                  "(per pixel channel z-test in XYZ, Sidak-corrected at 0.01, 99.75% must pass; "
                  "--diff writes the z values)");
    accept(c->add_option("--spp", a->spp,
                         "with --variance: A's samples per pixel (default: its film's)"),
           Accepted::above(0.0));
    c->add_flag("--quiet,-q", a->quiet, "print nothing but errors");
    // Errors exit 2, as idiff's do (not 1, which means the images differ).
    return {c, [a] {
                try {
                    return run_compare(*a);
                } catch (const Error& e) {
                    std::fprintf(stderr, "tide: error: %s\n", e.what());
                    return 2;
                }
            }};
}
}  // namespace tide::app
