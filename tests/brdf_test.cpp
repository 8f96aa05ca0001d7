// The BRDF models on the device (tests/kernels/brdf_test.cl calls the shade kernels' functions):
// chi-square goodness of fit of sample() against pdf(), the sample record against the test's
// own formulas of f cos and pdf (ref::reference), reciprocity, energy (directional albedo),
// stability on hard inputs, and negative controls.
// To see why a chi-square case fails: TIDE_CHI2_DEBUG=1 prints expected and observed totals and
// the pooled counts, TIDE_CHI2_BINS=1 (with it) the bins contributing more than 9, and
// TIDE_CHI2_POOL=1 the pooled bins holding more samples than expected; TIDE_CHI2_ONLY=PREFIX
// runs SamplesFollowPdf's cases whose label starts with PREFIX alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include "cl/program.h"
#include "kernels/shared/brdf.h"
#include "scene/device_scene.h"
#include "scene/materials.h"
#include "scene/rough_coat.h"
#include "test_util.h"

namespace tide {
namespace {
constexpr uint32_t kSamples = 1u << 20;  // about 1M per case
constexpr double kAlpha = 0.01;          // family-wise significance of each test

struct Device {
    DeviceInfo info;
    cl::Context ctx;
    cl::CommandQueue q;
    cl::Program program;
    static Device& get() {
        static Device d;
        return d;
    }
    // Built on first use: only the negative controls need it (one build fewer for every other
    // test when the kernel cache is empty).
    const cl::Program& wrong_phong() {
        if (!wrong_phong_)
            wrong_phong_ = build_program_source(
                ctx, info.device, src_,
                "-DTIDE_BECKMANN=0xffffffffu -DTIDE_PRINCIPLED -DTIDE_TEST_WRONG_PHONG_PDF");
        return *wrong_phong_;
    }

  private:
    std::string src_;
    std::optional<cl::Program> wrong_phong_;
    Device() {
        info = test::device();
        ctx = cl::Context(info.device);
        q = cl::CommandQueue(ctx, info.device);
        std::ifstream f(TIDE_TEST_KERNEL_DIR "/brdf_test.cl");
        std::stringstream ss;
        ss << f.rdbuf();
        src_ = assemble_source_text("tests/kernels/brdf_test.cl", ss.str());
        program = build_program_source(ctx, info.device, src_,
                                       "-DTIDE_BECKMANN=0xffffffffu -DTIDE_PRINCIPLED");
    }
};

// m as the test kernels read it: a one-row material table (the layout of
// kernels/shared/scene_types.h), with a rough plastic's coat table or a principled material's
// parameter table after it, and its type word.
struct MaterialRow {
    cl::Buffer table;
    uint32_t word;
};
MaterialRow material_row(const cl::Context& ctx, const BrdfParams& m) {
    std::vector<float> t(TIDE_MAT_FIELDS, 0.0f);
    const Vec3* v[4] = {&m.kd, &m.ks, &m.eta, &m.k};
    const uint32_t field[4] = {TIDE_MAT_ALBEDO, TIDE_MAT_SPEC, TIDE_MAT_ETA, TIDE_MAT_K};
    for (int j = 0; j < 4; ++j) {
        t[field[j]] = v[j]->x;
        t[field[j] + 1] = v[j]->y;
        t[field[j] + 2] = v[j]->z;
    }
    t[TIDE_MAT_EXPONENT] = m.exponent;
    t[TIDE_MAT_ALPHA] = m.ax;
    t[TIDE_MAT_ALPHA + 1] = m.ay;
    t[TIDE_MAT_IOR] = m.ior;
    t[TIDE_MAT_ALBEDO_TEX] = t[TIDE_MAT_SPEC_TEX] = -1.0f;
    if (m.type == TIDE_BRDF_ROUGH_PLASTIC) {
        t[TIDE_MAT_COAT] = static_cast<float>(t.size());
        t.insert(t.end(), m.coat, m.coat + TIDE_COAT_TABLE_SIZE);
    }
    if (is_principled(m.type)) {  // its parameter table (read with -DTIDE_PRINCIPLED)
        t[TIDE_MAT_PRINCIPLED] = static_cast<float>(t.size());
        t.insert(t.end(), m.coat, m.coat + TIDE_PRN_TABLE_SIZE);
    }
    return {cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, 4 * t.size(), t.data()),
            m.type | (m.flags << 8)};
}

Vec3 incidence(float degrees) {
    float t = degrees * TIDE_PI / 180.0f;
    return vec3(std::sin(t), 0.0f, std::cos(t));
}

struct Samples {
    std::vector<float> wi, weight, pdf, pdf_again, eval;
    std::vector<uint32_t> lobe;
};

size_t pad(size_t n) {
    return (n + 63) / 64 * 64;
}

Samples draw(const cl::Program& prog, const BrdfParams& m, Vec3 wo, uint32_t n, uint32_t seed) {
    Device& d = Device::get();
    Samples s;
    s.wi.resize(3 * n);
    s.weight.resize(3 * n);
    s.eval.resize(3 * n);
    s.pdf.resize(n);
    s.pdf_again.resize(n);
    s.lobe.resize(n);
    cl::Buffer wi(d.ctx, CL_MEM_WRITE_ONLY, 12 * n), w(d.ctx, CL_MEM_WRITE_ONLY, 12 * n),
        pdf(d.ctx, CL_MEM_WRITE_ONLY, 4 * n), lobe(d.ctx, CL_MEM_WRITE_ONLY, 4 * n),
        pdf2(d.ctx, CL_MEM_WRITE_ONLY, 4 * n), ev(d.ctx, CL_MEM_WRITE_ONLY, 12 * n);
    cl::Kernel k(prog, "sample_brdf");
    MaterialRow row = material_row(d.ctx, m);
    int a = 0;
    k.setArg(a++, row.table);
    k.setArg(a++, row.word);
    k.setArg(a++, wo.x);
    k.setArg(a++, wo.y);
    k.setArg(a++, wo.z);
    k.setArg(a++, seed);
    k.setArg(a++, n);
    for (cl::Buffer* b : {&wi, &w, &pdf, &lobe, &pdf2, &ev}) k.setArg(a++, *b);
    d.q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(pad(n)), cl::NDRange(64));
    d.q.enqueueReadBuffer(wi, CL_FALSE, 0, 12 * n, s.wi.data());
    d.q.enqueueReadBuffer(w, CL_FALSE, 0, 12 * n, s.weight.data());
    d.q.enqueueReadBuffer(ev, CL_FALSE, 0, 12 * n, s.eval.data());
    d.q.enqueueReadBuffer(pdf, CL_FALSE, 0, 4 * n, s.pdf.data());
    d.q.enqueueReadBuffer(pdf2, CL_FALSE, 0, 4 * n, s.pdf_again.data());
    d.q.enqueueReadBuffer(lobe, CL_TRUE, 0, 4 * n, s.lobe.data());
    return s;
}

// fast_exp and fast_log (kernels/shared/fastmath.h, Tide's own so that shade kernels vectorize)
// on the device and in C++, against the C library in double: relative error below 3e-7 (a few
// ulps) over the float range, exact special values.
TEST(FastMath, ExpAndLogMatchTheLibrary) {
    Device& d = Device::get();
    std::vector<float> x;
    for (float v = 1e-38f; v < 3e38f; v *= 1.0137f) x.push_back(v);    // log's domain, all octaves
    for (float v = -87.0f; v <= 88.0f; v += 0.01173f) x.push_back(v);  // exp's
    for (float v : {1.0f, 2.0f, 0.5f, 1.0f + 1e-7f, 1.0f - 6e-8f, 1e-45f, 3e-39f}) x.push_back(v);
    const uint32_t n = static_cast<uint32_t>(x.size());
    std::vector<float> e(n), l(n);
    cl::Buffer bx(d.ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, 4 * n, x.data());
    cl::Buffer be(d.ctx, CL_MEM_WRITE_ONLY, 4 * n), bl(d.ctx, CL_MEM_WRITE_ONLY, 4 * n);
    cl::Kernel k(d.program, "fast_math");
    k.setArg(0, n);
    k.setArg(1, bx);
    k.setArg(2, be);
    k.setArg(3, bl);
    d.q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(pad(n)), cl::NDRange(64));
    d.q.enqueueReadBuffer(be, CL_FALSE, 0, 4 * n, e.data());
    d.q.enqueueReadBuffer(bl, CL_TRUE, 0, 4 * n, l.data());
    auto rel = [](double got, double want) {
        return std::abs(got - want) / std::max(std::abs(want), 1e-300);
    };
    double worst_exp = 0.0, worst_log = 0.0;
    for (uint32_t i = 0; i < n; ++i) {
        double want_e = std::exp(static_cast<double>(x[i]));
        if (want_e >= 1.2e-38 && want_e < 3.4e38) {
            worst_exp = std::max({worst_exp, rel(e[i], want_e), rel(fast_exp(x[i]), want_e)});
        }
        if (x[i] > 0.0f) {
            double want_l = std::log(static_cast<double>(x[i]));
            // Near x = 1 the absolute error is what float arguments allow.
            double tol_scale = std::max(std::abs(want_l), 1e-7);
            worst_log = std::max({worst_log, std::abs(l[i] - want_l) / tol_scale,
                                  std::abs(fast_log(x[i]) - want_l) / tol_scale});
        }
    }
    EXPECT_LT(worst_exp, 3e-7);
    EXPECT_LT(worst_log, 3e-7);
    EXPECT_EQ(fast_exp(-100.0f), 0.0f);
    EXPECT_EQ(fast_exp(100.0f), INFINITY);
    EXPECT_TRUE(std::isnan(fast_exp(NAN)));
    EXPECT_EQ(fast_log(0.0f), -INFINITY);
    EXPECT_EQ(fast_log(INFINITY), INFINITY);
    EXPECT_TRUE(std::isnan(fast_log(-1.0f)));
    EXPECT_TRUE(std::isnan(fast_log(NAN)));
    EXPECT_EQ(fast_log(1.0f), 0.0f);
    EXPECT_EQ(fast_exp(0.0f), 1.0f);
    // atan2 and acos (environment-map coordinates), C++ build: absolute error below 3e-7 rad.
    double worst_angle = 0.0;
    for (int i = 0; i < 100000; ++i) {
        float a = -3.2f + 6.4f * i / 100000.0f;
        float y = std::sin(a), x = std::cos(a), c = -1.0f + 2.0f * i / 99999.0f;
        worst_angle = std::max({worst_angle, std::abs(fast_atan2(y, x) - std::atan2(double(y), x)),
                                std::abs(fast_acos(c) - std::acos(double(c)))});
    }
    EXPECT_LT(worst_angle, 3e-7);
    EXPECT_EQ(fast_atan2(0.0f, 0.0f), 0.0f);
    EXPECT_FLOAT_EQ(fast_acos(-1.0f), TIDE_PI);
    // erf (the Gaussian pixel filter's CDF), C++ build: absolute error below 3e-7, odd, and
    // its inverse (erf_inv, special.h) recovers x to 1e-5 where erf is not flat (|x| < 2).
    double worst_erf = 0.0, worst_inverse = 0.0;
    for (int i = 0; i <= 100000; ++i) {
        float v = -6.0f + 12.0f * i / 100000.0f;
        worst_erf = std::max(worst_erf, std::abs(fast_erf(v) - std::erf(double(v))));
        if (std::abs(v) < 2.0f)
            worst_inverse = std::max(worst_inverse, double(std::abs(erf_inv(fast_erf(v)) - v)));
    }
    EXPECT_LT(worst_erf, 3e-7);
    EXPECT_LT(worst_inverse, 1e-5);
    EXPECT_EQ(fast_erf(0.0f), 0.0f);
    EXPECT_EQ(fast_erf(-1.5f), -fast_erf(1.5f));
}

// eval and pdf on the device at given direction pairs.
void eval_device(const cl::Program& prog, const BrdfParams& m, const std::vector<float>& wo,
                 const std::vector<float>& wi, std::vector<float>& eval, std::vector<float>& pdf) {
    Device& d = Device::get();
    uint32_t n = static_cast<uint32_t>(wi.size() / 3);
    eval.resize(3 * n);
    pdf.resize(n);
    cl::Buffer bo(d.ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, 12 * n, (void*)wo.data());
    cl::Buffer bi(d.ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, 12 * n, (void*)wi.data());
    cl::Buffer be(d.ctx, CL_MEM_WRITE_ONLY, 12 * n), bp(d.ctx, CL_MEM_WRITE_ONLY, 4 * n);
    cl::Kernel k(prog, "eval_brdf");
    MaterialRow row = material_row(d.ctx, m);
    int a = 0;
    k.setArg(a++, row.table);
    k.setArg(a++, row.word);
    k.setArg(a++, n);
    for (cl::Buffer* b : {&bo, &bi, &be, &bp}) k.setArg(a++, *b);
    d.q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(pad(n)), cl::NDRange(64));
    d.q.enqueueReadBuffer(be, CL_FALSE, 0, 12 * n, eval.data());
    d.q.enqueueReadBuffer(bp, CL_TRUE, 0, 4 * n, pdf.data());
}

// Chi-square of the non-delta samples against N x the pdf integrated over bins of
// (r = 1 - cos(angle to an axis), phi around it), r in geometric bins from 1e-9 to 2 (plus
// [0, 1e-9)), so lobes of any width get many bins. Microfacet models are binned by their half
// vector h = normalize(wo + wi) around the normal, where even grazing lobes are round; the
// density there is pdf(wi) 4 |wo.h|. Each bin is integrated with an 8 x 32 midpoint rule in
// (log r, phi), 256 x 256 where the horizon (pdf discontinuity) crosses it. Bins expecting fewer
// than 5 are pooled. Returns the p-value (Wilson-Hilferty approximation of the chi-square
// tail), or -1 if a sample lies where pdf(wo, wi) is zero.
//
// With `equal_area`, the bins are Mitsuba 3's instead: equal solid angle in (cos theta, phi)
// around the normal of wi-space, 20 x 40 over the sphere, each integrated 16 x 64; usable for
// the wider lobes only (a sharp lobe inside one coarse bin cannot be integrated this way).
//
// Binning kGlass (the rough dielectric, whose samples cover the whole sphere): two sets of
// such bins over the microfacet normal d, turned to wo's side (wo.d > 0) around
// axis = (0, 0, sign(wo.z)): reflected directions wi = reflect(wo, d) on wo's side of the
// surface (dwi / dd = 4 wo.d), and refracted ones wi = refract(wo, d) on the other side, with
// eta the index of wi's side over wo's and dwi / dd = (wo.d + eta wi.d)^2 / (eta^2 |wi.d|)
// (docs/brdfs.md, "Rough dielectric"). A sample is binned by the normal its wi gives: normalize(wo
// + wi), or normalize(wo + eta wi) turned to wo.
enum Binning { kDirection = 0, kHalf = 1, kGlass = 2 };
double chi_square(const cl::Program& prog, const BrdfParams& m, Vec3 wo, Vec3 axis, int binning,
                  const Samples& s, std::string* why, bool equal_area = false) {
    const bool half = binning == kHalf, glass = binning == kGlass;
    const int G = glass ? 2 : 1;  // bin sets: glass reflects (0) and refracts (1)
    const double eta = wo.z > 0.0f ? m.ior : 1.0 / m.ior;
    const int R = equal_area ? 20 : 24, P = equal_area ? 40 : 16, S = equal_area ? 16 : 8, SF = 256;
    std::vector<double> edge(R + 1);
    edge[0] = 0.0;
    for (int k = 1; k <= R; ++k)
        edge[k] = equal_area ? 2.0 * k / R : 2.0 * std::pow(1e-9 / 2.0, double(R - k) / (R - 1));
    Frame fr = frame_from_normal(axis);
    // The na x nb midpoint rule in bin (k, jp): fn(direction, solid angle) per sub-point.
    // The radii and azimuths are computed once per row and column (the grid is separable).
    std::vector<double> rs, ws, cphi, sphi;
    auto grid = [&](int k, int jp, int na, int nb, auto&& fn) {
        rs.resize(na);
        ws.resize(na);
        for (int a = 0; a < na; ++a) {
            double r, w;
            if (equal_area) {
                r = edge[k] + (edge[k + 1] - edge[k]) * (a + 0.5) / na;
                w = (edge[k + 1] - edge[k]) / na;
            } else if (k == 0) {
                r = edge[1] * (a + 0.5) / na;
                w = edge[1] / na;
            } else {
                double l0 = std::log(edge[k]), l1 = std::log(edge[k + 1]);
                r = std::exp(l0 + (l1 - l0) * (a + 0.5) / na);
                w = r * (l1 - l0) / na;
            }
            rs[a] = r;
            ws[a] = w * (2.0 * M_PI / (P * nb));
        }
        cphi.resize(nb);
        sphi.resize(nb);
        for (int b = 0; b < nb; ++b) {
            double phi = 2.0 * M_PI * (jp + (b + 0.5) / nb) / P;
            cphi[b] = std::cos(phi);
            sphi[b] = std::sin(phi);
        }
        for (int a = 0; a < na; ++a) {
            double c = 1.0 - rs[a], st = std::sqrt(std::max(0.0, rs[a] * (2.0 - rs[a])));
            for (int b = 0; b < nb; ++b)
                fn(frame_to_world(fr, vec3(float(st * cphi[b]), float(st * sphi[b]), float(c))),
                   ws[a]);
        }
    };
    // From a binned direction to wi and the Jacobian dwi / d(binned); 0 where d gives no wi.
    auto to_wi = [&](Vec3 d, Vec3& wi, int g) {
        if (glass) {
            double c = v_dot(wo, d);
            if (!(c > 0.0)) return 0.0;
            if (g == 0) {
                wi = v_sub(v_scale(d, 2.0f * float(c)), wo);
                return wi.z * wo.z > 0.0f ? 4.0 * c : 0.0;
            }
            double sin2_t = (1.0 - c * c) / (eta * eta);
            if (sin2_t >= 1.0) return 0.0;  // total internal reflection
            double cos_t = std::sqrt(1.0 - sin2_t), k = c / eta - cos_t;
            wi = vec3(float(-wo.x / eta + d.x * k), float(-wo.y / eta + d.y * k),
                      float(-wo.z / eta + d.z * k));
            if (!(wi.z * wo.z < 0.0f)) return 0.0;
            return (c - eta * cos_t) * (c - eta * cos_t) / (eta * eta * cos_t);
        }
        if (!half) {
            wi = d;
            return 1.0;
        }
        float vh = v_dot(wo, d);
        wi = v_sub(v_scale(d, 2.0f * vh), wo);
        return vh > 0.0f ? 4.0 * vh : 0.0;
    };
    std::vector<float> wos, wis;
    std::vector<double> dw;
    std::vector<int> bin_of;
    for (int g = 0; g < G; ++g)
        for (int k = 0; k < R; ++k)
            for (int jp = 0; jp < P; ++jp) {
                // The horizon (where the density jumps to 0) is looked for on a fine grid;
                // bins it crosses get the fine rule, the others a coarse one.
                int above = 0, below = 0;
                grid(k, jp, 32, 256, [&](Vec3 d, double) {
                    Vec3 wi;
                    bool in = to_wi(d, wi, g) > 0.0 && (glass || wi.z > 0.0f);
                    (in ? above : below)++;
                });
                int na = above && below ? SF : S, nb = above && below ? SF : 4 * S;
                grid(k, jp, na, nb, [&](Vec3 d, double w) {
                    Vec3 wi = vec3(0.0f, 0.0f, 1.0f);
                    w *= to_wi(d, wi, g);
                    wos.insert(wos.end(), {wo.x, wo.y, wo.z});
                    wis.insert(wis.end(), {wi.x, wi.y, wi.z});
                    dw.push_back(w);
                    bin_of.push_back((g * R + k) * P + jp);
                });
            }
    std::vector<float> ev, pdf;
    eval_device(prog, m, wos, wis, ev, pdf);
    const size_t n = s.pdf.size();
    std::vector<double> expected(G * R * P, 0.0), observed(G * R * P, 0.0);
    for (size_t i = 0; i < pdf.size(); ++i) expected[bin_of[i]] += n * pdf[i] * dw[i];
    for (size_t i = 0; i < n; ++i) {
        if (s.lobe[i] == 0 || (s.lobe[i] & TIDE_LOBE_DELTA)) continue;
        if (!(s.pdf_again[i] > 0.0f)) {  // a sample where the density is zero
            if (why)
                *why = "sample " + std::to_string(i) + " where pdf(wo, wi) is 0 (sampled pdf " +
                       std::to_string(s.pdf[i]) + ", wi " + std::to_string(s.wi[3 * i]) + " " +
                       std::to_string(s.wi[3 * i + 1]) + " " + std::to_string(s.wi[3 * i + 2]) +
                       ")";
            return -1.0;
        }
        Vec3 w = vec3(s.wi[3 * i], s.wi[3 * i + 1], s.wi[3 * i + 2]);
        int g = glass && w.z * wo.z < 0.0f;
        if (half || (glass && !g)) w = v_normalize(v_add(w, wo));
        if (g) {  // the refraction's normal, turned to wo
            w = v_normalize(v_add(wo, v_scale(w, float(eta))));
            if (v_dot(w, wo) < 0.0f) w = v_scale(w, -1.0f);
        }
        // 1 - cos: from the difference near the axis (exact there), from cos itself in the
        // equal-area bins, whose edge at the horizon must see cos > 0 as above it.
        double r = equal_area ? 1.0 - double(v_dot(w, axis)) : 0.5 * v_length2(v_sub(w, axis));
        Vec3 l = frame_to_local(fr, w);
        double phi = std::atan2(l.y, l.x);
        if (phi < 0.0) phi += 2.0 * M_PI;
        int k = int(std::upper_bound(edge.begin(), edge.end(), r) - edge.begin()) - 1;
        k = std::clamp(k, 0, R - 1);
        int j = std::clamp(int(phi / (2.0 * M_PI) * P), 0, P - 1);
        observed[(g * R + k) * P + j] += 1.0;
    }
    if (std::getenv("TIDE_CHI2_DEBUG")) {
        double te = 0, to = 0;
        for (int b = 0; b < G * R * P; ++b) te += expected[b], to += observed[b];
        std::printf("  totals: expected %.1f observed %.0f\n", te, to);
    }
    double chi2 = 0.0, pool_e = 0.0, pool_o = 0.0;
    int dof = -1;
    for (int b = 0; b < G * R * P; ++b) {
        if (expected[b] < 5.0) {
            if (std::getenv("TIDE_CHI2_POOL") && observed[b] > expected[b] + 3)
                std::printf("  pool bin k=%d j=%d E=%.2f O=%.0f\n", b / P, b % P, expected[b],
                            observed[b]);
            pool_e += expected[b];
            pool_o += observed[b];
        } else {
            double c = (observed[b] - expected[b]) * (observed[b] - expected[b]) / expected[b];
            if (std::getenv("TIDE_CHI2_DEBUG") && c > 9.0 && std::getenv("TIDE_CHI2_BINS"))
                std::printf("  bin k=%d j=%d O=%.0f E=%.1f\n", b / P, b % P, observed[b],
                            expected[b]);
            chi2 += c;
            ++dof;
        }
    }
    if (std::getenv("TIDE_CHI2_DEBUG")) std::printf("  pooled: E %.2f O %.0f\n", pool_e, pool_o);
    if (pool_e > 0.0 || pool_o > 0.0) {
        chi2 += (pool_o - pool_e) * (pool_o - pool_e) / std::max(pool_e, 1e-9);
        ++dof;
    }
    if (why) *why = "chi2 " + std::to_string(chi2) + " dof " + std::to_string(dof);
    return test::chi_square_p(chi2, dof);
}

struct Case {
    std::string label;
    SceneMaterial material;
    float degrees;
    std::string model() const {
        return label.substr(
            0, label.find_first_of("@=") - (label.find('=') < label.find('@') ? 2 : 1));
    }
};

// Per-model summary lines printed by the tests (the figures of the closing notes).
void print_table(const char* title, const std::map<std::string, std::pair<double, double>>& t) {
    std::printf("%s\n", title);
    for (const auto& [model, v] : t)
        std::printf("  %-28s %.4g  %.4g\n", model.c_str(), v.first, v.second);
}

std::vector<Case> with_angles(const std::string& label, const SceneMaterial& m) {
    std::vector<Case> out;
    for (float deg : {0.0f, 45.0f, 80.0f, 89.9f})
        out.push_back({label + " @" + std::to_string(deg).substr(0, 4), m, deg});
    return out;
}

// Rough glass, seen from outside (0 to 89.9 degrees) and from inside (wo.z < 0: 180 degrees is
// normal incidence from inside, 135 and 95 beyond the critical angle of 1.5, where most light
// is totally reflected): GGX and Beckmann, isotropic and anisotropic, index 1.5 in air, and a
// tinted one (reflection ks, transmission kd) of index 1.33.
std::vector<Case> rough_glass_cases() {
    std::vector<Case> c;
    auto add = [&](const std::string& label, const SceneMaterial& m) {
        for (float deg : {0.0f, 45.0f, 80.0f, 89.9f, 180.0f, 160.0f, 135.0f, 95.0f})
            c.push_back({label + " @" + std::to_string(deg).substr(0, 4), m, deg});
    };
    for (float r : {0.01f, 0.1f, 0.5f}) {
        std::string e = std::to_string(r).substr(0, 4);
        add("rough glass ggx a=" + e, rough_dielectric("g", 1.5f, r, r));
        add("rough glass beckmann a=" + e, rough_dielectric("b", 1.5f, r, r, true));
    }
    add("rough glass ggx aniso 0.05x0.4", rough_dielectric("ga", 1.5f, 0.05f, 0.4f));
    add("rough glass beckmann aniso 0.4x0.1", rough_dielectric("ba", 1.5f, 0.4f, 0.1f, true));
    add("rough glass tinted ggx a=0.3",
        rough_dielectric("gt", 1.33f, 0.3f, 0.3f, false, glm::vec3(0.9f, 0.6f, 0.3f),
                         glm::vec3(0.2f, 0.5f, 0.8f)));
    return c;
}

// Every case of every model with a non-delta lobe.
std::vector<Case> smooth_cases() {
    std::vector<Case> c, t;
    auto add = [&](std::vector<Case> v) { c.insert(c.end(), v.begin(), v.end()); };
    add(with_angles("lambert cos", lambert("l", glm::vec3(0.8f))));
    SceneMaterial uni = lambert("u", glm::vec3(0.8f));
    uni.flags = TIDE_BRDF_F_UNIFORM;
    add(with_angles("lambert uniform", uni));
    for (float a : {1.0f, 10.0f, 50.0f, 500.0f, 50000.0f}) {
        std::string e = std::to_string(int(a));
        add(with_angles("phong a=" + e, phong("p", glm::vec3(0.3f), glm::vec3(0.7f), a)));
        add(with_angles("blinn-phong gold a=" + e, blinn_phong("b", metal("gold"), a)));
    }
    add(with_angles("blinn-phong copper exact a=50",
                    blinn_phong("b", metal("copper"), 50.0f, true)));
    for (float r : {0.01f, 0.1f, 0.5f, 1.0f}) {
        std::string e = std::to_string(r).substr(0, 4);
        add(with_angles("ggx a=" + e, rough_conductor("g", metal("silver"), r, r)));
        add(with_angles("beckmann a=" + e, rough_conductor("k", metal("aluminium"), r, r, true)));
        add(with_angles("rough plastic a=" + e, rough_plastic("r", glm::vec3(0.5f), 1.5f, r)));
    }
    for (float r : {0.1f, 0.5f})
        add(with_angles("beckmann plastic a=" + std::to_string(r).substr(0, 4),
                        rough_plastic("rb", glm::vec3(0.5f), 1.5f, r, true)));
    add(with_angles("ggx aniso 0.05x0.5", rough_conductor("g", metal("gold"), 0.05f, 0.5f)));
    add(with_angles("beckmann aniso 0.5x0.05",
                    rough_conductor("k", metal("iron"), 0.5f, 0.05f, true)));
    add(with_angles("plastic", plastic("s", glm::vec3(0.6f), 1.5f)));
    SceneMaterial nonlinear = plastic("n", glm::vec3(0.9f, 0.5f, 0.1f), 1.33f);
    nonlinear.flags |= TIDE_BRDF_F_NONLINEAR;
    add(with_angles("nonlinear plastic", nonlinear));
    for (const Case& g : rough_glass_cases()) c.push_back(g);
    return c;
}

// Binning: microfacet models by half vector around the normal (rough glass by the microfacet
// normals of its reflection and refraction, around the normal on wo's side), Phong around the
// mirror direction, the rest around the normal.
int binning(const BrdfParams& m) {
    if (m.type == TIDE_BRDF_ROUGH_DIELECTRIC || m.type == TIDE_BRDF_PRINCIPLED_TRANS) return kGlass;
    return m.type == TIDE_BRDF_BLINN_PHONG || m.type == TIDE_BRDF_ROUGH_CONDUCTOR ||
                   m.type == TIDE_BRDF_ROUGH_PLASTIC || m.type == TIDE_BRDF_PRINCIPLED
               ? kHalf
               : kDirection;
}
Vec3 lobe_axis(const BrdfParams& m, Vec3 wo) {
    if (m.type == TIDE_BRDF_ROUGH_DIELECTRIC || m.type == TIDE_BRDF_PRINCIPLED_TRANS)
        return vec3(0, 0, wo.z < 0.0f ? -1.0f : 1.0f);
    return m.type == TIDE_BRDF_PHONG ? reflect_z(wo) : vec3(0, 0, 1);
}

// The chi-square p-value of kSamples samples of case c drawn with `seed`.
double case_chi_square(const Case& c, uint32_t seed, std::string* why) {
    BrdfParams m = brdf_params(c.material);
    Vec3 wo = incidence(c.degrees);
    Samples s = draw(Device::get().program, m, wo, kSamples, seed);
    return chi_square(Device::get().program, m, wo, lobe_axis(m, wo), binning(m), s, why);
}

// The cases of smooth_cases() in groups, one test each so that CTest runs them side by side
// (BrdfChiSquare/Group.SamplesFollowPdf/<group>): the opaque models, and rough glass (the
// costliest, binned over the whole sphere) in three parts. Each group is Sidak-corrected to
// family-wise significance kAlpha over its own cases; a case keeps its seed, 1000 + its index.
struct ChiGroup {
    std::string name;
    size_t first, count;
};
std::vector<ChiGroup> chi_groups() {
    size_t all = smooth_cases().size(), glass = rough_glass_cases().size();
    size_t opaque = all - glass, third = (glass + 2) / 3;
    std::vector<ChiGroup> g = {{"opaque", 0, opaque}};
    for (size_t k = 0; k < 3; ++k) {
        size_t first = opaque + k * third;
        g.push_back({"rough_glass_" + std::to_string(k + 1), first,
                     std::min(third, all - std::min(all, first))});
    }
    return g;
}
void PrintTo(const ChiGroup& g, std::ostream* os) {
    *os << g.name << ": cases " << g.first << " to " << g.first + g.count - 1;
}
class Group : public ::testing::TestWithParam<ChiGroup> {};
TEST_P(Group, SamplesFollowPdf) {
    std::vector<Case> cases = smooth_cases();
    const ChiGroup& group = GetParam();
    ASSERT_GT(group.count, 0u);
    const double alpha = 1.0 - std::pow(1.0 - kAlpha, 1.0 / group.count);
    double min_p = 1.0;
    std::string min_label;
    std::map<std::string, std::pair<double, double>> per_model;  // smallest p, cases
    const char* only = std::getenv("TIDE_CHI2_ONLY");  // a label's prefix: only those cases
    for (size_t i = group.first; i < group.first + group.count; ++i) {
        if (only && cases[i].label.rfind(only, 0) != 0) continue;
        std::string why;
        double p = case_chi_square(cases[i], 1000 + i, &why);
        EXPECT_GE(p, alpha) << cases[i].label << ": p " << p << " (" << why << ")";
        if (p < min_p) {
            min_p = p;
            min_label = cases[i].label;
        }
        auto it = per_model.emplace(cases[i].model(), std::make_pair(1.0, 0.0)).first;
        it->second.first = std::min(it->second.first, p);
        it->second.second += 1.0;
    }
    print_table("smallest chi-square p-value, cases, per model:", per_model);
    std::printf("chi-square: %zu cases, per-case alpha %.2e, smallest p %.3g (%s)\n", group.count,
                alpha, min_p, min_label.c_str());
}
INSTANTIATE_TEST_SUITE_P(BrdfChiSquare, Group, ::testing::ValuesIn(chi_groups()),
                         [](const ::testing::TestParamInfo<ChiGroup>& info) {
                             return info.param.name;
                         });
// Control of the grouping: every case is in exactly one group.
TEST(BrdfChiSquare, GroupsCoverEveryCaseOnce) {
    size_t next = 0;
    for (const ChiGroup& g : chi_groups()) {
        EXPECT_EQ(g.first, next) << g.name;
        next = g.first + g.count;
    }
    EXPECT_EQ(next, smooth_cases().size());
}

// The quick subset's chi-square (ctest -L quick): one case per model (BRDF type, and GGX and
// Beckmann apart), the first of its table at 45 degrees, with seeds of its own
// (SamplesFollowPdf above runs them all).
TEST(BrdfChiSquare, SamplesFollowPdfOneCasePerModel) {
    std::vector<Case> cases;
    std::set<uint32_t> models;
    for (const Case& c : smooth_cases()) {
        uint32_t model = c.material.type | (c.material.flags & TIDE_BRDF_F_BECKMANN) << 8;
        if (c.degrees == 45.0f && models.insert(model).second) cases.push_back(c);
    }
    const double alpha = 1.0 - std::pow(1.0 - kAlpha, 1.0 / cases.size());
    for (size_t i = 0; i < cases.size(); ++i) {
        std::string why;
        double p = case_chi_square(cases[i], 9000 + i, &why);
        EXPECT_GE(p, alpha) << cases[i].label << ": p " << p << " (" << why << ")";
        std::printf("%-36s p %.3g\n", cases[i].label.c_str(), p);
    }
    EXPECT_EQ(cases.size(), 10u);  // rough plastic and rough glass: GGX and Beckmann
}

// The same goodness-of-fit test with Mitsuba 3's binning (equal solid angle in (cos theta,
// phi)), for the cases whose lobes are wide enough to integrate over such bins.
TEST(BrdfChiSquare, EqualSolidAngleBinsForWideLobes) {
    std::vector<Case> cases;
    for (const Case& c : smooth_cases()) {
        const SceneMaterial& m = c.material;
        bool sharp = ((m.type == TIDE_BRDF_PHONG || m.type == TIDE_BRDF_BLINN_PHONG) &&
                      m.exponent > 10.0f) ||
                     ((m.type == TIDE_BRDF_ROUGH_CONDUCTOR || m.type == TIDE_BRDF_ROUGH_PLASTIC) &&
                      std::min(m.alpha_x, m.alpha_y) < 0.1f);
        // Rough glass: refraction into glass narrows the lobe (to a third of its normals' width
        // at normal incidence), too sharp for these coarse bins at any roughness tested here;
        // its chi-square is SamplesFollowPdf's, binned by microfacet normal.
        if (!sharp && m.type != TIDE_BRDF_ROUGH_DIELECTRIC) cases.push_back(c);
    }
    const double alpha = 1.0 - std::pow(1.0 - kAlpha, 1.0 / cases.size());
    double min_p = 1.0;
    for (size_t i = 0; i < cases.size(); ++i) {
        BrdfParams m = brdf_params(cases[i].material);
        Vec3 wo = incidence(cases[i].degrees);
        Samples s = draw(Device::get().program, m, wo, kSamples, 5000 + i);
        std::string why;
        double p = chi_square(Device::get().program, m, wo, vec3(0, 0, 1), false, s, &why, true);
        EXPECT_GE(p, alpha) << cases[i].label << ": p " << p << " (" << why << ")";
        min_p = std::min(min_p, p);
    }
    std::printf("equal-solid-angle chi-square: %zu cases, per-case alpha %.2e, smallest p %.3g\n",
                cases.size(), alpha, min_p);
}

// The density (a + 2) / (2 pi) that the lecture (Bikker, "BRDFs", docs/brdfs.md) gives for
// the modified-Phong lobe is not the density its sampler follows ((a + 1) / (2 pi)): built
// with that pdf, the same test must reject it.
TEST(BrdfChiSquare, RejectsTheLecturesPhongDensity) {
    const double alpha = 1.0 - std::pow(1.0 - kAlpha, 1.0 / 2.0);
    for (float a : {1.0f, 10.0f}) {
        const cl::Program& wrong = Device::get().wrong_phong();
        BrdfParams m = brdf_params(phong("p", glm::vec3(0.3f), glm::vec3(0.7f), a));
        Vec3 wo = incidence(30.0f);
        Samples s = draw(wrong, m, wo, kSamples, 7);
        double p = chi_square(wrong, m, wo, lobe_axis(m, wo), false, s, nullptr);
        EXPECT_LT(p, alpha) << "exponent " << a << ": the wrong density was not rejected";
    }
}
// All cases, delta models included, for the consistency and energy tests.
std::vector<Case> all_cases() {
    std::vector<Case> c = smooth_cases();
    std::vector<Case> more = with_angles("mirror", mirror("m"));
    c.insert(c.end(), more.begin(), more.end());
    for (float ior : {1.5f, 1.0f / 1.5f}) {  // from outside, and from inside (total reflection)
        more =
            with_angles("dielectric ior " + std::to_string(ior).substr(0, 4), dielectric("d", ior));
        c.insert(c.end(), more.begin(), more.end());
    }
    more = with_angles("phong delta a=1e8", phong("p", glm::vec3(0.3f), glm::vec3(0.7f), 1e8f));
    c.insert(c.end(), more.begin(), more.end());
    return c;
}

// ---- Reference f cos and pdf, for the weight test below -----------------------------------
// Each model's f cos(theta_i) and sampling density, written out here in double from the
// formulas of the models' header comments (kernels/shared/brdf_*.h) and the papers they cite;
// nothing of kernels/shared is called, so a slip in the device's arithmetic (of eval, of pdf,
// or of the sample record built from them) shows as a difference.
namespace ref {
using glm::dvec3;
constexpr double kPi = 3.14159265358979323846;

dvec3 rgb(Vec3 v) {
    return dvec3(v.x, v.y, v.z);
}
double lum(dvec3 c) {
    return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}
// Unpolarised Fresnel reflectance from outside (index 1) into a medium of complex index n at
// cos_i > 0, from the amplitude coefficients: with n cos_t = sqrt(n^2 - sin_i^2),
// r_s = (cos_i - n cos_t) / (cos_i + n cos_t), r_p = (n^2 cos_i - n cos_t) / (n^2 cos_i + n cos_t).
double fresnel(double cos_i, std::complex<double> n) {
    std::complex<double> nct = std::sqrt(n * n - (1.0 - cos_i * cos_i));
    std::complex<double> rs = (cos_i - nct) / (cos_i + nct);
    std::complex<double> rp = (n * n * cos_i - nct) / (n * n * cos_i + nct);
    return 0.5 * (std::norm(rs) + std::norm(rp));
}
dvec3 fresnel_metal(const BrdfParams& m, double c) {
    if (m.flags & TIDE_BRDF_F_CONDUCTOR)
        return dvec3(fresnel(c, {m.eta.x, m.k.x}), fresnel(c, {m.eta.y, m.k.y}),
                     fresnel(c, {m.eta.z, m.k.z}));
    dvec3 f0 = rgb(m.ks);
    return f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0);  // Schlick
}
// Anisotropic GGX or Beckmann: D(h) and Smith's Lambda(w) (Heitz 2014, "Understanding the
// masking-shadowing function"), alpha^2 tan^2 = (ax^2 x^2 + ay^2 y^2) / z^2 for w, and
// (x^2 / ax^2 + y^2 / ay^2) / z^2 = tan^2 / alpha^2 for h.
double mf_d(double ax, double ay, bool beckmann, dvec3 h) {
    double e = (h.x * h.x / (ax * ax) + h.y * h.y / (ay * ay)) / (h.z * h.z);
    double z4 = h.z * h.z * h.z * h.z;
    return beckmann ? std::exp(-e) / (kPi * ax * ay * z4)
                    : 1.0 / (kPi * ax * ay * z4 * (1.0 + e) * (1.0 + e));
}
double mf_lambda(double ax, double ay, bool beckmann, dvec3 w) {
    double t2 = (ax * ax * w.x * w.x + ay * ay * w.y * w.y) / (w.z * w.z);
    if (t2 == 0.0) return 0.0;
    if (!beckmann) return 0.5 * t2 / (std::sqrt(1.0 + t2) + 1.0);  // (sqrt(1 + t2) - 1) / 2
    double a = 1.0 / std::sqrt(t2);
    return 0.5 * (std::erf(a) - 1.0) + std::exp(-a * a) / (2.0 * a * std::sqrt(kPi));
}

struct FcosPdf {
    dvec3 f_cos{0.0};
    double pdf = 0.0;
    // What float rounding alone may change them by, where that exceeds the check's relative
    // tolerance (the Phong lobe far from its axis, below).
    dvec3 f_cos_err{0.0};
    double pdf_err = 0.0;
};

// Microfacet reflection with visible-normal sampling: f cos = F D G2 / (4 cos_o), pdf =
// G1(wo) D / (4 cos_o) (the half-vector density G1 (wo.h) D / cos_o over 4 wo.h).
void add_visible_normal_lobe(FcosPdf& r, dvec3 fresnel, double ax, double ay, bool beckmann,
                             dvec3 wo, dvec3 wi, double lobe_prob) {
    dvec3 h = glm::normalize(wo + wi);
    double d = mf_d(ax, ay, beckmann, h);
    double lo = mf_lambda(ax, ay, beckmann, wo), li = mf_lambda(ax, ay, beckmann, wi);
    double g = 1.0 / ((1.0 + lo) * (1.0 + li));  // Smith's G2, separable: G1(wo) G1(wi)
    r.f_cos += fresnel * d * g / (4.0 * wo.z);
    r.pdf += lobe_prob * d / (1.0 + lo) / (4.0 * wo.z);
}

// Mitsuba's fits of the diffuse Fresnel reflectance (Egan and Hilgeman for eta < 1, d'Eon and
// Irving above), which its plastics use; PlasticFit checks them against the integral.
double mitsuba_fdr(double eta) {
    if (eta < 1.0) return -1.4399 * eta * eta + 0.7099 * eta + 0.6681 + 0.0636 / eta;
    double i = 1.0 / eta;
    return 0.919317 - 3.4793 * i + 6.75335 * i * i - 7.80989 * std::pow(i, 3) +
           4.98554 * std::pow(i, 4) - 1.36881 * std::pow(i, 5);
}

// Unpolarised Fresnel reflectance of a dielectric interface, from the side of index n1 at
// cos_i > 0 into index n2 (1 at total internal reflection).
double fresnel_dielectric(double cos_i, double n1, double n2) {
    double s2 = (n1 / n2) * (n1 / n2) * (1.0 - cos_i * cos_i);
    if (s2 >= 1.0) return 1.0;
    double ct = std::sqrt(1.0 - s2);
    double rs = (n1 * cos_i - n2 * ct) / (n1 * cos_i + n2 * ct);
    double rp = (n2 * cos_i - n1 * ct) / (n2 * cos_i + n1 * ct);
    return 0.5 * (rs * rs + rp * rp);
}

// Rough glass (docs/brdfs.md, "Rough dielectric": Mitsuba 3's separable G and its radiance
// scaling), written from the indices: n_o and n_i on the
// sides of wo and wi (1 outside, ior inside: wo.z < 0 is inside). The microfacet normal is
// the generalised half vector -(n_o wo + n_i wi), or wo + wi for reflection, turned to +z;
// each direction must lie on the side of it that its macro cosine gives.
//   reflection  f cos = ks F D G1(wo) G1(wi) / (4 |cos_o|)
//   refraction  f cos = kd (n_o / n_i)^2 (1 - F) D G1 G1 n_i^2 |wo.h| |wi.h|
//                       / (|cos_o| (n_o wo.h + n_i wi.h)^2)
//   pdf         D_wo(h) F / (4 |wo.h|), D_wo(h) (1 - F) n_i^2 |wi.h| / (n_o wo.h + n_i wi.h)^2
// with D_wo(h) = G1(wo) |wo.h| D(h) / |cos_o| (visible normals) and F the Fresnel term at
// wo.h from wo's side.
FcosPdf rough_glass(const BrdfParams& m, dvec3 wo, dvec3 wi) {
    FcosPdf r;
    if (wo.z == 0.0 || wi.z == 0.0) return r;
    const bool beckmann = (m.flags & TIDE_BRDF_F_BECKMANN) != 0;
    const double ax = std::max(double(m.ax), 1e-4), ay = std::max(double(m.ay), 1e-4);
    const double no = wo.z > 0.0 ? 1.0 : m.ior, ni = wi.z > 0.0 ? 1.0 : m.ior;
    const bool reflect = wo.z * wi.z > 0.0;
    dvec3 h = reflect ? wo + wi : -(no * wo + ni * wi);
    if (glm::length(h) == 0.0) return r;
    h = glm::normalize(h);
    if (h.z < 0.0) h = -h;
    const double vh = glm::dot(wo, h), lh = glm::dot(wi, h);
    if (!(vh * wo.z > 0.0 && lh * wi.z > 0.0)) return r;  // a facet seen from behind
    const double d = mf_d(ax, ay, beckmann, h);
    const double g1o = 1.0 / (1.0 + mf_lambda(ax, ay, beckmann, wo)),
                 g1i = 1.0 / (1.0 + mf_lambda(ax, ay, beckmann, wi));
    const double n_far = wo.z > 0.0 ? m.ior : 1.0;
    const double f = fresnel_dielectric(std::fabs(vh), no, n_far);
    // Near the critical angle F has a square-root edge, so the device's float wo.h (good to a
    // few ulps, 3e-7) moves F, and 1 - F, by far more than 1e-3 relative: that is allowed.
    double df = 0.0;
    for (double e : {-3e-7, 3e-7})
        df = std::max(
            df, std::fabs(fresnel_dielectric(std::min(1.0, std::fabs(vh) + e), no, n_far) - f));
    const double d_wo = g1o * std::fabs(vh) * d / std::fabs(wo.z);
    if (reflect) {
        r.f_cos = rgb(m.ks) * (f * d * g1o * g1i / (4.0 * std::fabs(wo.z)));
        r.pdf = d_wo * f / (4.0 * std::fabs(vh));
    } else {
        const double den = no * vh + ni * lh;
        r.f_cos = rgb(m.kd) * ((no / ni) * (no / ni) * (1.0 - f) * d * g1o * g1i * ni * ni *
                               std::fabs(vh * lh) / (std::fabs(wo.z) * den * den));
        r.pdf = d_wo * (1.0 - f) * ni * ni * std::fabs(lh) / (den * den);
    }
    const double rel = df / std::max(reflect ? f : 1.0 - f, 1e-300);
    r.f_cos_err = r.f_cos * rel;
    r.pdf_err = r.pdf * rel;
    return r;
}

FcosPdf reference(const BrdfParams& m, Vec3 wo_f, Vec3 wi_f) {
    // The directions as given (unit to float rounding): h = normalize(wo + wi) of them, as the
    // device has it; near grazing, where wo + wi cancels, normalising wi first would move h by
    // far more than the device's rounding does.
    FcosPdf r;
    dvec3 wo = rgb(wo_f), wi = rgb(wi_f);
    if (m.type == TIDE_BRDF_ROUGH_DIELECTRIC) return rough_glass(m, wo, wi);
    if (wo.z <= 0.0 || wi.z <= 0.0) return r;
    const dvec3 kd = rgb(m.kd), ks = rgb(m.ks);
    const double a = m.exponent;
    switch (m.type) {
        case TIDE_BRDF_LAMBERT:  // f = kd / pi; cosine or uniform hemisphere
            r.f_cos = kd / kPi * wi.z;
            r.pdf = (m.flags & TIDE_BRDF_F_UNIFORM) ? 1.0 / (2.0 * kPi) : wi.z / kPi;
            break;
        case TIDE_BRDF_PHONG: {
            // f = kd / pi + ks (a + 2) / (2 pi) cos^a(alpha); the lobe is sampled with density
            // (a + 1) / (2 pi) cos^a(alpha) with probability lum(ks) / (lum(ks) + lum(kd)),
            // else cosine-weighted.
            // cos(alpha) of the normalised directions: cos^50000 would amplify their float
            // lengths' rounding 50000-fold.
            double c = glm::dot(glm::normalize(wi), glm::normalize(dvec3(-wo.x, -wo.y, wo.z)));
            double lobe = c > 0.0 && a < 1e7 ? std::pow(c, a) : 0.0;  // 1e7: a delta lobe
            double ps = lum(ks) / (lum(ks) + lum(kd));
            r.f_cos = (kd / kPi + ks * (a + 2.0) / (2.0 * kPi) * lobe) * wi.z;
            r.pdf = ps * (a + 1.0) / (2.0 * kPi) * lobe + (1.0 - ps) * wi.z / kPi;
            // cos^2(alpha) in float is uncertain by some ulps of 1 (the device has it as
            // 1 - sin^2): 2.4e-7 in cos^2 changes cos^a by (a / 2) 2.4e-7 / cos^2 relative,
            // which near alpha = 90 degrees (a = 1, 10) is more than 1e-3.
            double lobe_err = c > 0.0 ? lobe * 0.5 * a * 2.4e-7 / (c * c) : 0.0;
            r.f_cos_err = ks * (a + 2.0) / (2.0 * kPi) * lobe_err * wi.z;
            r.pdf_err = ps * (a + 1.0) / (2.0 * kPi) * lobe_err;
            break;
        }
        case TIDE_BRDF_BLINN_PHONG: {
            // f cos = F D G / (4 cos_o), D = (a + 2) / (2 pi) cos^a(theta_h), Cook-Torrance
            // G = min(1, 2 nh nv / vh, 2 nh nl / vh); half vectors with density D cos(theta_h).
            dvec3 h = glm::normalize(wo + wi);
            double vh = glm::dot(wo, h);
            double d = (a + 2.0) / (2.0 * kPi) * std::pow(h.z, a);
            double g = std::min({1.0, 2.0 * h.z * wo.z / vh, 2.0 * h.z * wi.z / vh});
            r.f_cos = fresnel_metal(m, vh) * d * g / (4.0 * wo.z);
            r.pdf = d * h.z / (4.0 * vh);
            break;
        }
        case TIDE_BRDF_ROUGH_CONDUCTOR: {
            dvec3 h = glm::normalize(wo + wi);
            add_visible_normal_lobe(r, fresnel_metal(m, glm::dot(wo, h)), m.ax, m.ay,
                                    (m.flags & TIDE_BRDF_F_BECKMANN) != 0, wo, wi, 1.0);
            break;
        }
        case TIDE_BRDF_PLASTIC:
        case TIDE_BRDF_ROUGH_PLASTIC: {
            // Base kd' / pi T(cos_i) T(cos_o) / ior^2, kd' = kd / (1 - R) (or kd / (1 - kd R),
            // nonlinear), cosine-weighted: T = 1 - F and R = Mitsuba's Fdr fit for the smooth
            // coat, T (linear between nodes) and R from the coat table for the rough one. The
            // coat (GGX or Beckmann, separable G, dielectric F(wo.h)) picked with probability
            // F(cos_o) / (F(cos_o) + (1 - F(cos_o)) lum(kd)), a delta reflection for the
            // smooth coat (not part of f).
            const bool rough = m.type == TIDE_BRDF_ROUGH_PLASTIC;
            double fo = fresnel(wo.z, m.ior), fi = fresnel(wi.z, m.ior);
            double pc = fo / (fo + (1.0 - fo) * lum(kd));
            auto table = [&](double mu) {
                double x = mu * (TIDE_COAT_RES - 1);
                uint32_t j = std::min(static_cast<uint32_t>(x), TIDE_COAT_RES - 2);
                return m.coat[j] + (x - j) * (double(m.coat[j + 1]) - m.coat[j]);
            };
            double t = rough ? table(wi.z) * table(wo.z) : (1.0 - fi) * (1.0 - fo);
            double fdr = rough ? m.coat[TIDE_COAT_RES] : mitsuba_fdr(1.0 / m.ior);
            dvec3 kd_in =
                (m.flags & TIDE_BRDF_F_NONLINEAR) ? kd / (1.0 - kd * fdr) : kd / (1.0 - fdr);
            r.f_cos = kd_in / kPi * t / (double(m.ior) * m.ior) * wi.z;
            r.pdf = (1.0 - pc) * wi.z / kPi;
            if (rough) {
                double fh = fresnel(glm::dot(wo, glm::normalize(wo + wi)), m.ior);
                add_visible_normal_lobe(r, dvec3(fh), m.ax, m.ay,
                                        (m.flags & TIDE_BRDF_F_BECKMANN) != 0, wo, wi, pc);
            }
            break;
        }
        default:
            break;  // mirror, dielectric: delta lobes only
    }
    return r;
}
}  // namespace ref

// The non-delta samples of `s` (drawn at wo) against the reference: the weight against its
// f cos / pdf, the record's pdf and pdf(wo, wi) against its pdf, eval(wo, wi) against its
// f cos, each within `tol` relative (per channel, plus 1e-6 of the largest channel, plus the
// reference's float-rounding allowance where it has one). A sample the reference gives no
// density fails.
struct WeightCheck {
    size_t checked = 0, bad = 0;
    double worst_weight = 0.0, worst_pdf = 0.0, worst_eval = 0.0;  // relative errors
    std::string first_bad;
    bool passed() const { return checked > 0 && bad == 0; }
};
constexpr double kWeightTol = 1e-3;

WeightCheck check_weights(const BrdfParams& m, Vec3 wo, const Samples& s, double tol = kWeightTol) {
    WeightCheck c;
    // Error relative to want (allowance `err` taken off first), per channel, largest.
    auto rel3 = [](const float* got, glm::dvec3 want, glm::dvec3 err) {
        double e = 0.0, big = std::max({std::fabs(want.x), std::fabs(want.y), std::fabs(want.z)});
        for (int k = 0; k < 3; ++k)
            e = std::max(e, std::max(0.0, std::fabs(got[k] - want[k]) - err[k]) /
                                (std::fabs(want[k]) + 1e-6 * big));
        return big > 0.0 ? e : (got[0] == 0.0f && got[1] == 0.0f && got[2] == 0.0f ? 0.0 : 1e30);
    };
    for (size_t i = 0; i < s.pdf.size(); ++i) {
        if (s.lobe[i] == 0 || (s.lobe[i] & TIDE_LOBE_DELTA)) continue;
        ++c.checked;
        Vec3 wi = vec3(s.wi[3 * i], s.wi[3 * i + 1], s.wi[3 * i + 2]);
        ref::FcosPdf r = ref::reference(m, wo, wi);
        // weight = f cos / pdf: relative allowances add.
        glm::dvec3 w = r.f_cos / r.pdf,
                   w_err = w * (r.f_cos_err / glm::max(r.f_cos, 1e-300) + r.pdf_err / r.pdf);
        if (wi.z * wo.z < 0.0f) {  // a refraction: the test kernel takes its 1 / eta^2 out
            double e = wo.z > 0.0f ? m.ior : 1.0 / m.ior;
            w *= e * e;
            w_err *= e * e;
        }
        double ew = r.pdf > 0.0 ? rel3(&s.weight[3 * i], w, w_err) : 1e30;
        auto relp = [&](float got) {
            return r.pdf > 0.0 ? std::max(0.0, std::fabs(got - r.pdf) - r.pdf_err) / r.pdf : 1e30;
        };
        double ep = std::max(relp(s.pdf[i]), relp(s.pdf_again[i]));  // the record's, brdf_pdf's
        double ee = rel3(&s.eval[3 * i], r.f_cos, r.f_cos_err);
        c.worst_weight = std::max(c.worst_weight, ew);
        c.worst_pdf = std::max(c.worst_pdf, ep);
        c.worst_eval = std::max(c.worst_eval, ee);
        if (ew > tol || ep > tol || ee > tol) {
            if (c.bad++ == 0) {
                std::ostringstream o;
                o << "sample " << i << " wi (" << wi.x << ", " << wi.y << ", " << wi.z
                  << "): weight " << s.weight[3 * i] << " reference "
                  << (r.pdf > 0.0 ? r.f_cos.x / r.pdf : 0.0) << ", pdf " << s.pdf[i]
                  << " reference " << r.pdf << ", eval " << s.eval[3 * i] << " reference "
                  << r.f_cos.x;
                c.first_bad = o.str();
            }
        }
    }
    return c;
}

// The sample record against the reference: weight = f cos / pdf, the record's pdf, and
// pdf(wo, wi) and eval(wo, wi) at the sampled direction within 1e-3 relative, over 1e5
// samples per case (non-delta lobes), f and pdf from the test's own formulas
// (ref::reference above), not from brdf_eval and brdf_pdf. Measured here: at most 3e-5.
TEST(BrdfConsistency, SampleWeightIsReferenceFCosOverPdf) {
    std::map<std::string, std::pair<double, double>> worst;  // per model: weight, pdf+eval
    for (const Case& c : smooth_cases()) {
        BrdfParams m = brdf_params(c.material);
        Vec3 wo = incidence(c.degrees);
        Samples s = draw(Device::get().program, m, wo, 100000, 77);
        WeightCheck w = check_weights(m, wo, s);
        EXPECT_TRUE(w.passed()) << c.label << ": " << w.bad << " of " << w.checked
                                << " samples differ from the reference; first: " << w.first_bad;
        EXPECT_GT(w.checked, 100u) << c.label;
        auto it = worst.emplace(c.model(), std::make_pair(0.0, 0.0)).first;
        it->second.first = std::max(it->second.first, w.worst_weight);
        it->second.second = std::max({it->second.second, w.worst_pdf, w.worst_eval});
    }
    print_table("largest relative error against the reference, per model (weight, pdf/eval):",
                worst);
}

// Controls: the same check rejects a weight 2% off (every case at 45 degrees, nearly every
// sample), and the lecture's Phong density (a + 2) / (2 pi) (built with
// -DTIDE_TEST_WRONG_PHONG_PDF), whose records are self-consistent: weight = eval / pdf, all
// that the test this one replaced compared, so that test could not fail on them.
TEST(BrdfConsistency, ReferenceCheckRejectsWrongWeights) {
    for (const Case& c : smooth_cases()) {
        if (c.degrees != 45.0f) continue;
        BrdfParams m = brdf_params(c.material);
        Vec3 wo = incidence(c.degrees);
        Samples s = draw(Device::get().program, m, wo, 20000, 78);
        ASSERT_TRUE(check_weights(m, wo, s).passed()) << c.label;
        for (float& w : s.weight) w *= 1.02f;
        WeightCheck w = check_weights(m, wo, s);
        EXPECT_FALSE(w.passed()) << c.label << ": weight x 1.02 not rejected";
        EXPECT_GE(w.bad, w.checked * 99 / 100) << c.label;  // nearly all of its samples
    }
    for (float a : {1.0f, 10.0f}) {
        BrdfParams m = brdf_params(phong("p", glm::vec3(0.3f), glm::vec3(0.7f), a));
        Vec3 wo = incidence(30.0f);
        Samples s = draw(Device::get().wrong_phong(), m, wo, 20000, 79);
        int inconsistent = 0;
        for (size_t i = 0; i < s.pdf.size(); ++i) {
            if (s.lobe[i] == 0) continue;
            float expect = s.eval[3 * i] / s.pdf[i];
            inconsistent += std::fabs(s.weight[3 * i] - expect) > 1e-3f * expect;
        }
        EXPECT_EQ(inconsistent, 0) << "exponent " << a << ": the wrong records are consistent";
        WeightCheck w = check_weights(m, wo, s);
        EXPECT_FALSE(w.passed()) << "exponent " << a << ": the lecture's density not rejected";
        std::printf(
            "lecture's Phong density, a = %g: %zu of %zu samples rejected, largest "
            "weight error %.3g\n",
            a, w.bad, w.checked, w.worst_weight);
    }
}

// n random direction pairs (a[i], b[i]) as xyz triples, |z| >= 0.02: above the surface, or
// with both_sides on either side (a sign drawn after each direction's z and phi).
void random_pairs(std::mt19937& rng, int n, bool both_sides, std::vector<float>& a,
                  std::vector<float>& b) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < n; ++i)
        for (std::vector<float>* v : {&a, &b}) {
            float z = 0.02f + 0.98f * u(rng), r = std::sqrt(1.0f - z * z),
                  phi = 2.0f * TIDE_PI * u(rng);
            if (both_sides && u(rng) < 0.5f) z = -z;
            v->insert(v->end(), {r * std::cos(phi), r * std::sin(phi), z});
        }
}

// Helmholtz reciprocity: f(wo, wi) = f(wi, wo) (f = eval / cos_i), 1e-4 relative, on random
// pairs of directions above the horizon.
TEST(BrdfReciprocity, EvalIsSymmetric) {
    std::mt19937 rng(5);
    const int n = 20000;
    std::vector<float> a, b;
    random_pairs(rng, n, false, a, b);
    for (const Case& c : smooth_cases()) {
        if (c.degrees != 0.0f) continue;  // directions are random: one case per material
        BrdfParams m = brdf_params(c.material);
        std::vector<float> fab, fba, pab, pba;
        eval_device(Device::get().program, m, a, b, fab, pab);
        eval_device(Device::get().program, m, b, a, fba, pba);
        int bad = 0;
        float peak = 0.0f;
        for (float v : fab) peak = std::max(peak, v);
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) {
                float f1 = fab[3 * i + k] / b[3 * i + 2], f2 = fba[3 * i + k] / a[3 * i + 2];
                if (std::fabs(f1 - f2) > 1e-4f * std::max(f1, f2) + 1e-7f * peak && ++bad <= 3)
                    ADD_FAILURE() << c.label << ": f(wo, wi) " << f1 << " f(wi, wo) " << f2;
            }
        EXPECT_EQ(bad, 0) << c.label;
    }
}

// Rough glass is reciprocal in the adjoint-correct form (docs/brdfs.md): refraction carries
// radiance's 1 / eta^2, so it is f(wo, wi) / n_o^2 that is symmetric, n_o the index on wo's
// side (ior inside, 1 outside); for reflection that is f itself. Random pairs over the whole
// sphere (|z| >= 0.02), 1e-4 relative, every rough glass material. The control: the plain
// symmetry f(wo, wi) = f(wi, wo) fails on most refracted pairs.
TEST(BrdfReciprocity, RoughGlassIsReciprocalOverIndexSquared) {
    std::mt19937 rng(6);
    const int n = 20000;
    std::vector<float> a, b;
    random_pairs(rng, n, true, a, b);
    for (const Case& c : rough_glass_cases()) {
        if (c.degrees != 0.0f) continue;  // directions are random: one case per material
        BrdfParams m = brdf_params(c.material);
        std::vector<float> fab, fba, pab, pba;
        eval_device(Device::get().program, m, a, b, fab, pab);
        eval_device(Device::get().program, m, b, a, fba, pba);
        int bad = 0, plain_bad = 0, refracted = 0, nonzero = 0;
        float peak = 0.0f;
        for (float v : fab) peak = std::max(peak, v);
        for (int i = 0; i < n; ++i) {
            Vec3 wa = vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]),
                 wb = vec3(b[3 * i], b[3 * i + 1], b[3 * i + 2]);
            float na2 = wa.z > 0.0f ? 1.0f : m.ior * m.ior,
                  nb2 = wb.z > 0.0f ? 1.0f : m.ior * m.ior;
            // Near the critical angle float F is uncertain (ref::rough_glass): allowed.
            ref::FcosPdf rab = ref::reference(m, wa, wb), rba = ref::reference(m, wb, wa);
            double allow = 1e-4 + rab.f_cos_err.x / std::max(rab.f_cos.x, 1e-300) +
                           rba.f_cos_err.x / std::max(rba.f_cos.x, 1e-300);
            bool pair_nonzero = false, pair_plain_bad = false;
            for (int k = 0; k < 3; ++k) {
                float f1 = fab[3 * i + k] / std::fabs(wb.z), f2 = fba[3 * i + k] / std::fabs(wa.z);
                pair_nonzero = pair_nonzero || fab[3 * i + k] > 1e-5f * peak;
                float g1 = f1 / na2, g2 = f2 / nb2;  // f / n_o^2, n_o the viewer's side
                if (std::fabs(g1 - g2) > allow * std::max(g1, g2) + 1e-7f * peak && ++bad <= 3)
                    ADD_FAILURE() << c.label << ": f(wo, wi) / n_o^2 " << g1
                                  << ", f(wi, wo) / n_i^2 " << g2 << " (wo.z " << wa.z << ", wi.z "
                                  << wb.z << ")";
                pair_plain_bad = pair_plain_bad || std::fabs(f1 - f2) > 1e-4f * std::max(f1, f2);
            }
            nonzero += pair_nonzero;
            refracted += pair_nonzero && wa.z * wb.z < 0.0f;
            plain_bad += pair_nonzero && wa.z * wb.z < 0.0f && pair_plain_bad;
        }
        EXPECT_EQ(bad, 0) << c.label;
        // Pairs carrying light (f cos above 1e-5 of the peak): random pairs rarely meet a sharp
        // lobe, so the checks below need a rough one.
        if (m.ax < 0.1f || m.ay < 0.1f) continue;
        EXPECT_GT(nonzero, n / 50) << c.label;
        EXPECT_GT(refracted, n / 200) << c.label;
        // The control: every such refracted pair fails the plain symmetry (by eta^2).
        EXPECT_EQ(plain_bad, refracted) << c.label << ": the plain symmetry was not rejected";
    }
}

// The visible-normal integral of rough glass's albedo, in double (the test's own formulas): a
// ray from wo meets a visible normal h (density D_wo(h)), reflects with F(wo.h) or refracts,
// and leaves unless the facets mask it, with probability G1(w) of its direction w. Midpoint rule
// over h in (theta, phi), theta = atan(alpha tan(pi x / 2)) so that the lobe gets the nodes;
// *norm gets the integral of D_wo itself (1 but for the rule's error).
double glass_albedo_integral(const BrdfParams& m, glm::dvec3 wo, double* norm) {
    using glm::dvec3;
    using namespace ref;
    const bool beckmann = (m.flags & TIDE_BRDF_F_BECKMANN) != 0;
    const double ax = m.ax, ay = m.ay, side = wo.z > 0.0 ? 1.0 : -1.0;
    const double ng = std::sqrt(ax * ay), n1 = wo.z > 0.0 ? 1.0 : m.ior,
                 n2 = wo.z > 0.0 ? m.ior : 1.0, eta = n2 / n1;
    auto g1 = [&](dvec3 w, dvec3 h) {
        if (glm::dot(w, h) * w.z <= 0.0) return 0.0;
        return 1.0 / (1.0 + mf_lambda(ax, ay, beckmann, w));
    };
    const int NT = 3000, NP = 720;
    double sum = 0.0, total = 0.0;
    for (int i = 0; i < NT; ++i) {
        double x = (i + 0.5) / NT, t = std::tan(0.5 * kPi * x);
        double theta = std::atan(ng * t);
        double dtheta = ng * 0.5 * kPi * (1.0 + t * t) / (1.0 + ng * ng * t * t) / NT;
        for (int j = 0; j < NP; ++j) {
            double phi = 2.0 * kPi * (j + 0.5) / NP;
            dvec3 h(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                    std::cos(theta));
            double c = glm::dot(wo, h) * side;  // wo.h on wo's side
            if (c <= 0.0) continue;
            double dw = std::sin(theta) * dtheta * 2.0 * kPi / NP;
            double p = g1(wo, h) * c * mf_d(ax, ay, beckmann, h) / std::fabs(wo.z) * dw;
            total += p;
            double f = fresnel_dielectric(c, n1, n2);
            dvec3 hv = h * side, wr = 2.0 * c * hv - wo;
            double e = wr.z * wo.z > 0.0 ? f * g1(wr, h) : 0.0;
            double s2 = (1.0 - c * c) / (eta * eta);
            if (s2 < 1.0) {
                dvec3 wt = -wo / eta + hv * (c / eta - std::sqrt(1.0 - s2));
                if (wt.z * wo.z < 0.0) e += (1.0 - f) * g1(wt, h);
            }
            sum += p * e;
        }
    }
    *norm = total;
    return sum;
}

// Energy of rough glass with specular_reflectance and specular_transmittance 1: the sampled
// albedo (1M samples, the refraction's 1 / eta^2 taken out) is what the microfacet model keeps,
// the visible-normal integral above, within z standard errors (family-wise 0.01 over the
// cases) plus the rule's error; the single-scattering model loses only what masking removes.
// At alpha 1e-4 (the smooth limit) it is lossless to 1e-3 from outside and inside, total
// internal reflection included. The control: a lossless albedo of 1 is rejected for the rough
// cases at grazing incidence, where masking removes the most.
TEST(BrdfEnergy, RoughGlassLosesOnlyWhatMaskingRemoves) {
    struct G {
        float ax, ay;
        bool beckmann;
    };
    const G gs[] = {{0.1f, 0.1f, false}, {0.5f, 0.5f, false}, {1.0f, 1.0f, false},
                    {0.3f, 0.3f, true},  {0.8f, 0.8f, true},  {0.2f, 0.6f, false}};
    const float degs[] = {0.0f, 60.0f, 85.0f, 180.0f, 150.0f, 120.0f, 95.0f};
    const int cases = int(std::size(gs) * std::size(degs));
    const double z = test::sidak_z(0.01, cases);
    int rejected_lossless = 0, grazing_rough = 0;
    for (const G& g : gs)
        for (float deg : degs) {
            BrdfParams m = brdf_params(rough_dielectric("e", 1.5f, g.ax, g.ay, g.beckmann));
            Vec3 wo = incidence(deg);
            Samples s = draw(Device::get().program, m, wo, kSamples, 300 + int(deg));
            double sum = 0.0, sq = 0.0;
            for (size_t i = 0; i < s.pdf.size(); ++i) {
                double w = s.weight[3 * i];
                sum += w;
                sq += w * w;
            }
            double N = s.pdf.size(), mean = sum / N;
            double se = std::sqrt(std::max(0.0, sq / N - mean * mean) / (N - 1.0));
            double norm = 0.0, want = glass_albedo_integral(m, ref::rgb(wo), &norm);
            std::string what = "alpha " + std::to_string(g.ax) + "x" + std::to_string(g.ay) +
                               (g.beckmann ? " beckmann" : " ggx") + " @" + std::to_string(deg);
            EXPECT_NEAR(norm, 1.0, 2e-3) << what << ": the rule's error";
            EXPECT_NEAR(mean, want, z * se + 2e-3) << what;
            EXPECT_LE(mean, 1.0 + z * se) << what;
            if (deg == 85.0f || deg == 95.0f) {
                ++grazing_rough;
                rejected_lossless += std::fabs(mean - 1.0) > z * se + 2e-3;
            }
            std::printf("%-34s albedo %.5f +- %.5f, integral %.5f\n", what.c_str(), mean, se, want);
        }
    EXPECT_GE(rejected_lossless, grazing_rough - 1) << "control: lossless not rejected";
    for (bool beckmann : {false, true})
        for (float deg : {0.0f, 45.0f, 80.0f, 180.0f, 150.0f, 120.0f}) {
            BrdfParams m = brdf_params(rough_dielectric("s", 1.5f, 1e-4f, 1e-4f, beckmann));
            Samples s = draw(Device::get().program, m, incidence(deg), kSamples, 400 + int(deg));
            double sum = 0.0;
            size_t failed = 0;
            for (size_t i = 0; i < s.pdf.size(); ++i) {
                sum += s.weight[3 * i];
                failed += s.lobe[i] == 0;
            }
            EXPECT_NEAR(sum / s.pdf.size(), 1.0, 1e-3)
                << (beckmann ? "beckmann" : "ggx") << " alpha 1e-4 @" << deg << ", " << failed
                << " failed samples";
        }
}

// Energy: the directional albedo E[weight] (1M samples) is at most 1 + 3 standard errors for
// every model, parameter and angle; lossless models (mirror, dielectric R + T, with the
// refraction's 1 / eta^2 taken out) reach 1 within 3 standard errors; modified Phong with
// kd + ks = 1 reaches kd + ks at normal incidence.
TEST(BrdfEnergy, AlbedoNeverExceedsOne) {
    double lo = 1e9, hi = 0.0;
    std::map<std::string, std::pair<double, double>> range;  // per model: min, max albedo
    for (const Case& c : all_cases()) {
        BrdfParams m = brdf_params(c.material);
        Samples s = draw(Device::get().program, m, incidence(c.degrees), kSamples, 99);
        for (int k = 0; k < 3; ++k) {
            double sum = 0.0, sq = 0.0;
            for (size_t i = 0; i < s.pdf.size(); ++i) {
                double w = s.weight[3 * i + k];
                sum += w;
                sq += w * w;
            }
            double n = s.pdf.size(), mean = sum / n;
            double se = std::sqrt(std::max(0.0, sq / n - mean * mean) / (n - 1.0));
            EXPECT_LE(mean, 1.0 + 3.0 * se + 1e-6) << c.label << " channel " << k;
            bool lossless = m.type == TIDE_BRDF_MIRROR || m.type == TIDE_BRDF_DIELECTRIC;
            bool phong_normal = m.type == TIDE_BRDF_PHONG && c.degrees == 0.0f;
            if (lossless || phong_normal)
                EXPECT_NEAR(mean, 1.0, 3.0 * se + 1e-5) << c.label << " channel " << k;
            lo = std::min(lo, mean);
            hi = std::max(hi, mean);
            auto it = range.emplace(c.model(), std::make_pair(1e9, 0.0)).first;
            it->second.first = std::min(it->second.first, mean);
            it->second.second = std::max(it->second.second, mean);
        }
    }
    std::printf("directional albedo over all cases and channels: %.4f .. %.4f\n", lo, hi);
    print_table("directional albedo range per model (all angles, parameters, channels):", range);
}

// Stability: 1e6 random (wo, wi, parameters) per model, a third of them within 1e-3 of the
// horizon, exponents up to 1e6 and roughness down to 1e-4: no NaN, Inf or negative value.
TEST(BrdfStability, NoNanInfOrNegativeOnHardInputs) {
    Device& d = Device::get();
    const uint32_t n = 1000000;
    cl::Buffer out(d.ctx, CL_MEM_WRITE_ONLY, 4 * n);
    std::vector<uint32_t> flags(n);
    // A rough plastic reads its coat from this table (alpha 0.0001, the steepest).
    const std::vector<float>& t = coat_table(rough_plastic("r", glm::vec3(0.5f), 3.0f, 1e-4f));
    cl::Buffer coat(d.ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, 4 * t.size(),
                    const_cast<float*>(t.data()));
    // A principled reads its parameters there: every lobe on, the sharpest clearcoat.
    Principled hard;
    hard.roughness = 0.0f;
    hard.metallic = 0.3f;
    hard.spec_trans = 0.6f;
    hard.spec_tint = hard.sheen = hard.sheen_tint = hard.flatness = 0.5f;
    hard.clearcoat = hard.clearcoat_gloss = hard.diff_trans = 1.0f;
    auto table = [&](const SceneMaterial& m) {
        const float* t = principled_table(m);
        return cl::Buffer(d.ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, 4 * TIDE_PRN_TABLE_SIZE,
                          const_cast<float*>(t));
    };
    cl::Buffer params = table(principled("h", hard)), thin = table(principled_thin("t", hard));
    for (uint32_t type = 0; type < TIDE_BRDF_TYPES; ++type) {
        cl::Kernel k(d.program, "stress_brdf");
        k.setArg(0, type);
        k.setArg(1, 31u + type);
        k.setArg(2, n);
        k.setArg(3, type == TIDE_BRDF_PRINCIPLED_THIN ? thin : is_principled(type) ? params : coat);
        k.setArg(4, out);
        d.q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(pad(n)), cl::NDRange(64));
        d.q.enqueueReadBuffer(out, CL_TRUE, 0, 4 * n, flags.data());
        int bad[3] = {0, 0, 0};
        for (uint32_t f : flags)
            for (int b = 0; b < 3; ++b) bad[b] += (f >> b) & 1u;
        EXPECT_EQ(bad[0], 0) << "type " << type << ": eval";
        EXPECT_EQ(bad[1], 0) << "type " << type << ": pdf";
        EXPECT_EQ(bad[2], 0) << "type " << type << ": sample";
    }
}
// The plastics' internal scattering uses Mitsuba's fits of the diffuse Fresnel reflectance
// Fdr(eta) = 2 int_0^1 F(mu) mu dmu; they stay within 0.6% of the integral (midpoint rule,
// 1e5 steps) from eta 1/2 to 2. The control: a fit with one coefficient 1% off misses it.
TEST(PlasticFit, DiffuseFresnelFitsTheIntegral) {
    auto integral = [](double eta) {
        const int n = 100000;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) {
            double mu = (i + 0.5) / n;
            sum += 2.0 * mu * ref::fresnel(mu, eta);
        }
        return sum / n;
    };
    for (double eta : {0.5, 0.67, 0.75, 0.9, 1.1, 1.33, 1.5, 1.7, 2.0}) {
        double exact = integral(eta);
        EXPECT_NEAR(ref::mitsuba_fdr(eta), exact, 6e-3 * exact) << "eta " << eta;
        double off = eta < 1.0 ? ref::mitsuba_fdr(eta) + 0.01 * 0.6681
                               : ref::mitsuba_fdr(eta) + 0.01 * 0.919317;
        EXPECT_GT(std::abs(off - exact), 6e-3 * exact) << "control, eta " << eta;
    }
}
// The rough plastic's coat table (host/scene/rough_coat.cpp) against Mitsuba 3.9.1's: T(mu) at
// nodes 1, 8, 16, 32, 48, 63 of 64 and the inside's diffuse reflectance R, read back from
// Mitsuba's roughplastic eval (its diffuse part is kd' T(mu_o) T(1) / (pi eta^2) mu_o, with kd'
// = kd / (1 - R), or kd / (1 - kd R) when nonlinear). Within 1e-3: two quadratures of the same
// integrals, Mitsuba's rational Beckmann G1 against the exact one. The control: the table of a
// coat 10% rougher misses by more.
TEST(RoughCoat, TableMatchesMitsuba) {
    struct Row {
        float alpha, eta;
        bool beckmann;
        double r, t[6];
    };
    const Row rows[] = {
        {0.1f, 1.5f, false, 0.551894, {0.569286, 0.637014, 0.767430, 0.908957, 0.951172, 0.959559}},
        {0.3f, 1.5f, true, 0.529971, {0.685562, 0.745755, 0.808126, 0.903617, 0.948863, 0.959772}},
        {0.05f,
         1.33f,
         true,
         0.463027,
         {0.266503, 0.557989, 0.783581, 0.942565, 0.975549, 0.979940}},
        {0.5f,
         1.7f,
         false,
         0.375879,
         {0.555121, 0.644029, 0.719145, 0.819171, 0.879260, 0.910760}}};
    const int node[6] = {1, 8, 16, 32, 48, 63};
    for (const Row& w : rows) {
        const std::vector<float>& t = rough_coat_table(w.alpha, w.eta, w.beckmann);
        const std::vector<float>& off = rough_coat_table(1.1f * w.alpha, w.eta, w.beckmann);
        double worst = std::abs(t[TIDE_COAT_RES] - w.r),
               worst_off = std::abs(off[TIDE_COAT_RES] - w.r);
        for (int j = 0; j < 6; ++j) {
            worst = std::max(worst, std::abs(t[node[j]] - w.t[j]));
            worst_off = std::max(worst_off, std::abs(off[node[j]] - w.t[j]));
        }
        EXPECT_LT(worst, 1e-3) << "alpha " << w.alpha << " eta " << w.eta;
        EXPECT_GT(worst_off, 1e-3) << "control, alpha " << w.alpha << " eta " << w.eta;
        std::printf("coat alpha %.2f eta %.2f %s: |Tide - Mitsuba| <= %.1e (10%% rougher: %.1e)\n",
                    w.alpha, w.eta, w.beckmann ? "beckmann" : "ggx", worst, worst_off);
    }
}
// ---- Mitsuba's principled (brdf_principled.h; its values against Mitsuba's: principled_test) ----
// Opaque: an anisotropic tinted metal, and sheen, flatness and a clearcoat over a diffuse base;
// transmissive: mostly refracting with a clearcoat, seen from outside and inside (180: normal
// incidence from inside, 135: beyond the critical angle).
std::vector<Case> principled_cases() {
    std::vector<Case> c;
    Principled metal;
    metal.base_color = glm::vec3(0.9f, 0.6f, 0.3f);
    metal.roughness = 0.3f;
    metal.metallic = 0.8f;
    metal.spec_tint = 0.4f;
    metal.anisotropic = 0.6f;
    Principled coat;
    coat.base_color = glm::vec3(0.2f, 0.4f, 0.7f);
    coat.roughness = 0.6f;
    coat.sheen = 1.0f;
    coat.sheen_tint = 0.5f;
    coat.flatness = 0.3f;
    coat.clearcoat = 1.0f;
    coat.clearcoat_gloss = 0.5f;
    Principled glass;
    glass.base_color = glm::vec3(0.9f, 0.8f, 0.6f);
    glass.roughness = 0.35f;
    glass.spec_trans = 0.7f;
    glass.eta = 1.45f;
    glass.clearcoat = 0.5f;
    for (float deg : {0.0f, 45.0f, 80.0f}) {
        std::string a = " @" + std::to_string(deg).substr(0, 4);
        c.push_back({"principled metal" + a, principled("pm", metal), deg});
        c.push_back({"principled coat sheen" + a, principled("pc", coat), deg});
    }
    for (float deg : {0.0f, 45.0f, 80.0f, 180.0f, 135.0f})
        c.push_back({"principled glass @" + std::to_string(deg).substr(0, 4),
                     principled("pg", glass), deg});
    // principledthin: every lobe, from both sides, binned by direction over the sphere around
    // the normal. Not at normal incidence: the straight-through lobe then sits at the far pole
    // of those bins, too coarse there to integrate it (expected counts 4 to 9% low in the last
    // ring, the totals within 1e-4).
    Principled thin;
    thin.base_color = glm::vec3(0.8f, 0.5f, 0.3f);
    thin.roughness = 0.4f;
    thin.spec_trans = 0.5f;
    thin.spec_tint = 0.3f;
    thin.sheen = 0.5f;
    thin.eta = 1.4f;
    thin.diff_trans = 0.8f;
    thin.anisotropic = 0.4f;
    for (float deg : {30.0f, 45.0f, 80.0f, 135.0f})
        c.push_back({"principled thin @" + std::to_string(deg).substr(0, 4),
                     principled_thin("pt", thin), deg});
    return c;
}

TEST(BrdfChiSquare, PrincipledSamplesFollowPdf) {
    std::vector<Case> cases = principled_cases();
    const double alpha = 1.0 - std::pow(1.0 - kAlpha, 1.0 / cases.size());
    for (size_t i = 0; i < cases.size(); ++i) {
        std::string why;
        double p = case_chi_square(cases[i], 11000 + i, &why);
        EXPECT_GE(p, alpha) << cases[i].label << ": p " << p << " (" << why << ")";
        std::printf("%-36s p %.3g\n", cases[i].label.c_str(), p);
    }
}

// The sample record is eval / pdf at the sampled direction, its pdf that of brdf_pdf, within
// 1e-3 relative (eval and pdf themselves are checked against Mitsuba's in principled_test).
TEST(BrdfConsistency, PrincipledWeightIsEvalOverPdf) {
    for (const Case& c : principled_cases()) {
        BrdfParams m = brdf_params(c.material);
        Vec3 wo = incidence(c.degrees);
        Samples s = draw(Device::get().program, m, wo, 100000, 81);
        size_t checked = 0, bad = 0;
        for (size_t i = 0; i < s.pdf.size(); ++i) {
            if (s.lobe[i] == 0) continue;
            ++checked;
            bool bent = m.type == TIDE_BRDF_PRINCIPLED_TRANS && s.wi[3 * i + 2] * wo.z < 0.0f;
            float e2 = bent ? (wo.z > 0.0f ? m.ior : 1.0f / m.ior) : 1.0f;
            bool ok = std::fabs(s.pdf[i] - s.pdf_again[i]) <= 1e-3f * s.pdf_again[i];
            for (int k = 0; k < 3; ++k) {
                float want = s.eval[3 * i + k] / s.pdf_again[i] * e2 * e2;
                ok = ok && std::fabs(s.weight[3 * i + k] - want) <= 1e-3f * want + 1e-7f;
            }
            bad += !ok;
        }
        EXPECT_GT(checked, 50000u) << c.label;
        EXPECT_EQ(bad, 0u) << c.label;
    }
}

// Reciprocity: the opaque lobes are symmetric; refraction in the rough glass's form
// (f / n_o^2 symmetric, RoughGlassIsReciprocalOverIndexSquared), 1e-4 relative on random pairs,
// 1e-3 for refracted ones (float's F near the critical angle: 2e-4 measured at wi.z 0.035).
TEST(BrdfReciprocity, PrincipledIsReciprocal) {
    std::mt19937 rng(8);
    const int n = 20000;
    std::vector<float> a, b;
    random_pairs(rng, n, true, a, b);
    for (const Case& c : principled_cases()) {
        // principledthin is not: its transmission counts where wi leaves the facet from behind,
        // a condition on wi's cosine that swapping the pair turns into one on wo's (Mitsuba's).
        if (c.degrees != 0.0f || c.material.type == TIDE_BRDF_PRINCIPLED_THIN) continue;
        BrdfParams m = brdf_params(c.material);
        std::vector<float> fab, fba, pab, pba;
        eval_device(Device::get().program, m, a, b, fab, pab);
        eval_device(Device::get().program, m, b, a, fba, pba);
        float peak = 0.0f;
        for (float v : fab) peak = std::max(peak, v);
        int bad = 0, nonzero = 0;
        for (int i = 0; i < n; ++i) {
            float za = a[3 * i + 2], zb = b[3 * i + 2];
            float na2 = za > 0.0f ? 1.0f : m.ior * m.ior, nb2 = zb > 0.0f ? 1.0f : m.ior * m.ior;
            for (int k = 0; k < 3; ++k) {
                float g1 = fab[3 * i + k] / std::fabs(zb) / na2,
                      g2 = fba[3 * i + k] / std::fabs(za) / nb2;
                nonzero += k == 0 && fab[3 * i] > 1e-5f * peak;
                if (std::fabs(g1 - g2) >
                        (za * zb < 0.0f ? 1e-3f : 1e-4f) * std::max(g1, g2) + 1e-7f * peak &&
                    ++bad <= 3)
                    ADD_FAILURE() << c.label << ": " << g1 << " against " << g2 << " (wo.z " << za
                                  << ", wi.z " << zb << ")";
            }
        }
        EXPECT_EQ(bad, 0) << c.label;
        EXPECT_GT(nonzero, n / 20) << c.label;
    }
}
}  // namespace
}  // namespace tide
