#include "scene/device_scene.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>
#include <glm/gtc/constants.hpp>

#include "error.h"
#include "kernels/shared/blend.h"
// The kernels' lookup (textured emitters' powers); tex_taps passes the tables it does not read.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include "kernels/shared/texture.h"
#pragma GCC diagnostic pop
#include "scene/rough_coat.h"

namespace tide {
namespace {
using Row = std::array<float, TIDE_LIGHT_FIELDS_SMOOTH>;  // the first TIDE_LIGHT_FIELDS, or all
constexpr double kPi = glm::pi<double>();
// The pi of the light powers (picking weights only, so any positive scale is unbiased): pi to
// nine digits, as they have always used it; with kPi a light BVH's float powers round apart and
// `many-lights.xml --light-pick contribution` changes bit for bit.
constexpr double kPowerPi = 3.14159265;

float mean(const glm::vec3& c) {
    return (c.r + c.g + c.b) / 3.0f;
}
bool positive(const glm::vec3& c) {
    return glm::max(c.r, glm::max(c.g, c.b)) > 0.0f;
}
void put(Row& row, uint32_t field, const glm::vec3& v) {
    for (int c = 0; c < 3; ++c) row[field + c] = v[c];
}
// An empty light row: no texture.
Row light_row() {
    Row row{};
    row[TIDE_LIGHT_TEX] = -1.0f;
    return row;
}

// The value of texture id at (u, v) by the kernels' lookup (kernels/shared/texture.h).
glm::vec3 texture_at(const DeviceScene& d, uint32_t id, float u, float v) {
    Vec3 c = tex_eval(d.tex_info.data(), d.tex_params.data(), d.texels.data(), d.texture_count,
                      nullptr, id, u, v);
    return glm::vec3(c.x, c.y, c.z);
}
// The mean of texture id over the uv triangle (a, b, c): its values at the centroids of the
// n^2 equal triangles of an n-fold subdivision.
glm::vec3 texture_mean_over(const DeviceScene& d, uint32_t id, glm::vec2 a, glm::vec2 b,
                            glm::vec2 c) {
    const int n = 16;
    glm::dvec3 sum(0.0);
    auto at = [&](double b1, double b2) {
        glm::vec2 uv = float(1.0 - b1 - b2) * a + float(b1) * b + float(b2) * c;
        sum += glm::dvec3(texture_at(d, id, uv.x, uv.y));
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; i + j < n; ++j) {
            at((i + 1.0 / 3.0) / n, (j + 1.0 / 3.0) / n);
            if (i + j + 1 < n) at((i + 2.0 / 3.0) / n, (j + 2.0 / 3.0) / n);
        }
    return glm::vec3(sum / double(n * n));
}
// The mean of texture id over a sphere in Mitsuba's parameterization (u = phi / 2 pi,
// v = theta / pi): a grid in (u, v) weighted by sin(theta).
glm::vec3 texture_mean_sphere(const DeviceScene& d, uint32_t id) {
    const int nu = 64, nv = 32;
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (int j = 0; j < nv; ++j) {
        double v = (j + 0.5) / nv, w = std::sin(kPi * v);
        for (int i = 0; i < nu; ++i)
            sum += w * glm::dvec3(texture_at(d, id, float((i + 0.5) / nu), float(v)));
        weight += w * nu;
    }
    return glm::vec3(sum / weight);
}

// Sphere record in a Triangle (scene_types.h): centre, radius, normal sign, the rotation of its
// texture frame.
Triangle sphere_record(const SceneSphere& s) {
    Triangle t{};
    t.v0x = s.center.x;
    t.v0y = s.center.y;
    t.v0z = s.center.z;
    t.v1x = s.radius;
    t.v1y = s.flip_normals ? -1.0f : 1.0f;
    t.v1z = s.rotation.x;
    t.v2x = s.rotation.y;
    t.v2y = s.rotation.z;
    t.v2z = s.rotation.w;
    return t;
}

// Light rows and their power, the weight of light picking: by emitted power for now (area x
// pi x mean radiance; 4 pi x mean intensity; the environment's power onto the scene's
// bounding sphere), never zero for a light that emits.
struct LightRows {
    std::vector<Row> rows;
    std::vector<double> power;
    uint32_t of_kind[TIDE_LIGHT_KIND_COUNT] = {};
    std::vector<LightBounds> bounds;  // of the finite lights, for the light BVH
    uint32_t add(uint32_t kind, Row row, double p) {
        row[TIDE_LIGHT_KIND] = static_cast<float>(kind);
        rows.push_back(row);
        power.push_back(std::max(p, 1e-30));
        of_kind[kind]++;
        uint32_t id = static_cast<uint32_t>(rows.size() - 1);
        if (kind != TIDE_LIGHT_ENV) bounds.push_back(light_bounds(kind, row, power.back(), id));
        return id;
    }
    static LightBounds light_bounds(uint32_t kind, const Row& r, double p, uint32_t id) {
        LightBounds b;
        glm::vec3 pos(r[TIDE_LIGHT_P], r[TIDE_LIGHT_P + 1], r[TIDE_LIGHT_P + 2]);
        b.lo = b.hi = pos;
        b.axis = glm::vec3(0, 0, 1);
        b.cos_o = -1.0f;  // spheres and points radiate in every direction
        b.power = static_cast<float>(p);
        b.row = id;
        if (kind == TIDE_LIGHT_TRIANGLE) {
            for (uint32_t e : {TIDE_LIGHT_E1, TIDE_LIGHT_E2}) {
                glm::vec3 v = pos + glm::vec3(r[e], r[e + 1], r[e + 2]);
                b.lo = glm::min(b.lo, v);
                b.hi = glm::max(b.hi, v);
            }
            b.axis = glm::vec3(r[TIDE_LIGHT_N], r[TIDE_LIGHT_N + 1], r[TIDE_LIGHT_N + 2]);
            b.cos_o = 1.0f;
            // With vertex normals (TIDE_EMIT_SMOOTH) it emits where its shading normal faces,
            // on either side of its plane: bounded as emitting in every direction.
            for (uint32_t f = TIDE_LIGHT_VN; f < TIDE_LIGHT_FIELDS_SMOOTH; ++f)
                if (r[f] != 0.0f) b.cos_o = -1.0f;
        } else if (kind == TIDE_LIGHT_SPHERE) {
            b.lo -= glm::vec3(r[TIDE_LIGHT_E1]);
            b.hi += glm::vec3(r[TIDE_LIGHT_E1]);
        } else if (kind == TIDE_LIGHT_DIRECTIONAL) {  // it reaches the whole scene: its bounds
            glm::vec3 half(r[TIDE_LIGHT_E1], r[TIDE_LIGHT_E1 + 1], r[TIDE_LIGHT_E1 + 2]);
            b.lo = pos - half;
            b.hi = pos + half;
        }
        return b;
    }
};

void check_texture(const Scene& scene, int32_t t, const std::string& what) {
    if (t < -1 || t >= static_cast<int32_t>(scene.textures.size()))
        throw Error("scene '" + scene.name + "': " + what + " uses texture " + std::to_string(t) +
                    " of " + std::to_string(scene.textures.size()));
}

void pack_textures(const Scene& scene, DeviceScene& d) {
    uint32_t n = static_cast<uint32_t>(scene.textures.size());
    d.texture_count = n;
    d.tex_info.assign(TIDE_TEXI_FIELDS * n, 0u);
    d.tex_params.assign(TIDE_TEXF_FIELDS * n, 0.0f);
    for (uint32_t i = 0; i < n; ++i) {
        const SceneTexture& t = scene.textures[i];
        bool env = static_cast<int32_t>(i) == scene.environment.texture;
        uint32_t flags = (t.nearest ? TIDE_TEX_F_NEAREST : 0u) |
                         (t.clamp ? TIDE_TEX_F_CLAMP_U | TIDE_TEX_F_CLAMP_V : 0u) |
                         (t.mirror ? TIDE_TEX_F_MIRROR : 0u) | (env ? TIDE_TEX_F_CLAMP_V : 0u);
        uint32_t kind = t.kind == SceneTexture::Bitmap         ? TIDE_TEX_BITMAP
                        : t.kind == SceneTexture::Checkerboard ? TIDE_TEX_CHECKERBOARD
                                                               : TIDE_TEX_ATTRIBUTE;
        if (kind == TIDE_TEX_BITMAP &&
            (t.width <= 0 || t.height <= 0 || t.rgb.size() != size_t(t.width) * t.height * 3))
            throw Error("texture '" + t.name + "': pixel data does not match its size");
        TIDE_SOA(d.tex_info, n, TIDE_TEXI_KIND, i) = kind;
        if (t.mirror) d.features.tex_mirror = true;
        TIDE_SOA(d.tex_info, n, TIDE_TEXI_OFFSET, i) = static_cast<uint32_t>(d.texels.size());
        TIDE_SOA(d.tex_info, n, TIDE_TEXI_WIDTH, i) = static_cast<uint32_t>(t.width);
        TIDE_SOA(d.tex_info, n, TIDE_TEXI_HEIGHT, i) = static_cast<uint32_t>(t.height);
        TIDE_SOA(d.tex_info, n, TIDE_TEXI_FLAGS, i) = flags;
        if (kind == TIDE_TEX_BITMAP) d.texels.insert(d.texels.end(), t.rgb.begin(), t.rgb.end());
        if (d.texels.size() > UINT32_MAX) throw Error("textures: more than 2^32 texel values");
        const glm::mat3& m = t.to_uv;
        const float uv[6] = {m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1]};
        for (uint32_t c = 0; c < 3; ++c) {
            TIDE_SOA(d.tex_params, n, TIDE_TEXF_COLOR0 + c, i) = t.color0[c];
            TIDE_SOA(d.tex_params, n, TIDE_TEXF_COLOR1 + c, i) = t.color1[c];
        }
        for (uint32_t c = 0; c < 6; ++c) TIDE_SOA(d.tex_params, n, TIDE_TEXF_UV + c, i) = uv[c];
    }
    // A checkerboard still reads texel 0 (kernels/shared/texture.h: straight-line code).
    if (d.texels.size() < 3) d.texels.resize(3, 0.0f);
}

// The blends' nesting depth (TIDE_BLEND: 1 for a blend of models, 0 without a blend). A
// blend's components come after it (Scene::add_blend_components), so the tree has no cycle.
uint32_t blend_levels(const Scene& scene) {
    const size_t n = scene.materials.size();
    std::vector<uint32_t> levels(n, 0u);
    uint32_t deepest = 0;
    for (size_t i = n; i-- > 0;) {
        const SceneMaterial& m = scene.materials[i];
        if (m.blend_index[0] < 0) continue;
        for (int32_t c : m.blend_index) {
            if (c <= static_cast<int32_t>(i) || c >= static_cast<int32_t>(n))
                throw Error("material '" + m.name + "': blend component " + std::to_string(c) +
                            " must be a later material (of " + std::to_string(n) + ")");
            levels[i] = std::max(levels[i], levels[c] + 1u);
        }
        deepest = std::max(deepest, levels[i]);
    }
    return deepest;
}

// A microfacet model with anisotropic roughness: its axes follow dp/du (TIDE_BRDF_F_ANISO).
bool anisotropic(const SceneMaterial& m) {
    const bool microfacet = m.type == TIDE_BRDF_ROUGH_CONDUCTOR ||
                            m.type == TIDE_BRDF_ROUGH_DIELECTRIC || is_principled(m.type);
    return microfacet && (m.alpha_x != m.alpha_y || m.alpha_x_tex != m.alpha_y_tex);
}

void pack_materials(const Scene& scene, DeviceScene& d) {
    d.material_count = static_cast<uint32_t>(scene.materials.size());
    d.materials.assign(TIDE_MAT_FIELDS * d.material_count, 0.0f);
    d.features.blend = blend_levels(scene);
    for (uint32_t i = 0; i < d.material_count; ++i) {
        const SceneMaterial& m = scene.materials[i];
        check_texture(scene, m.blend_tex, "material '" + m.name + "'");
        check_texture(scene, m.albedo_tex, "material '" + m.name + "'");
        check_texture(scene, m.specular_tex, "material '" + m.name + "'");
        check_texture(scene, m.opacity_tex, "material '" + m.name + "'");
        check_texture(scene, m.map_tex, "material '" + m.name + "'");
        check_texture(scene, m.alpha_x_tex, "material '" + m.name + "'");
        check_texture(scene, m.alpha_y_tex, "material '" + m.name + "'");
        check_texture(scene, m.emission_tex, "material '" + m.name + "'");
        const bool aniso = anisotropic(m);
        d.material_type.push_back(pack_material(m, d.materials, d.material_count, i) |
                                  (aniso ? TIDE_BRDF_F_ANISO << 8 : 0u));
        if (aniso) d.features.aniso_frame = d.features.textures = true;  // dp/du from the uvs
        const bool alpha_tex = m.alpha_x_tex >= 0 || m.alpha_y_tex >= 0;
        if (m.albedo_tex >= 0 || m.specular_tex >= 0 || m.opacity_tex >= 0 || m.map_tex >= 0 ||
            alpha_tex || m.blend_tex >= 0)
            d.features.textures = true;
        if (alpha_tex) d.features.alpha_tex = true;
        for (int32_t t : {m.albedo_tex, m.specular_tex})
            if (t >= 0 && scene.textures[t].kind == SceneTexture::MeshAttribute)
                d.features.mesh_attr = true;
        for (int32_t t : {m.opacity_tex, m.map_tex, m.alpha_x_tex, m.alpha_y_tex})
            if (t >= 0 && scene.textures[t].kind == SceneTexture::MeshAttribute)
                throw Error("material '" + m.name +
                            "': a mesh attribute is read only as a colour (kd or ks)");
        if (m.emission_tex >= 0) d.features.textures = d.features.emit_tex = true;
        if (m.opacity < 1.0f || m.opacity_tex >= 0) d.features.mask = true;
        if (m.flags & TIDE_BRDF_F_NORMAL_MAP) d.features.normal_map = true;
        if (m.flags & TIDE_BRDF_F_BUMP_MAP) d.features.bump_map = true;
        if ((m.opacity < 1.0f || m.opacity_tex >= 0) &&
            (m.flags & (TIDE_BRDF_F_NORMAL_MAP | TIDE_BRDF_F_BUMP_MAP)))
            d.features.mask_perturb = true;
        if (is_principled(m.type)) d.features.principled = true;
        if ((m.type == TIDE_BRDF_ROUGH_CONDUCTOR || m.type == TIDE_BRDF_ROUGH_PLASTIC ||
             m.type == TIDE_BRDF_ROUGH_DIELECTRIC) &&
            (m.flags & TIDE_BRDF_F_BECKMANN))
            d.features.beckmann |= 1u << m.type;
    }
}

// Sampling distribution of an environment map (layout in kernels/shared/lights.h): texel
// weights luminance x sin(theta), each the largest of its 3 x 3 neighbourhood (bilinear
// filtering spreads light one texel) plus a floor of 1e-4 of the mean, so no direction that
// can carry light has density zero.
std::vector<float> env_distribution(const SceneTexture& t) {
    const int w = t.width, h = t.height;
    auto lum = [&](int x, int y) {
        x = (x % w + w) % w;
        y = std::clamp(y, 0, h - 1);
        const float* p = &t.rgb[3 * (size_t(y) * w + x)];
        return std::max(0.0f, 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]);
    };
    std::vector<double> weight(size_t(w) * h);
    double total = 0.0;
    for (int y = 0; y < h; ++y) {
        double st = std::sin(kPi * (y + 0.5) / h);
        for (int x = 0; x < w; ++x) {
            float m = 0.0f;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) m = std::max(m, lum(x + dx, y + dy));
            weight[size_t(y) * w + x] = m * st;
            total += m * st;
        }
    }
    double floor = total > 0.0 ? 1e-4 * total / weight.size() : 1.0;
    total = 0.0;
    for (double& v : weight) total += (v += floor);
    std::vector<float> out(size_t(h) + 2 * size_t(w) * h);
    double cum_rows = 0.0;
    for (int y = 0; y < h; ++y) {
        double row = 0.0;
        for (int x = 0; x < w; ++x) row += weight[size_t(y) * w + x];
        double cum = 0.0;
        for (int x = 0; x < w; ++x) {
            cum += weight[size_t(y) * w + x];
            out[h + size_t(y) * w + x] = static_cast<float>(cum / row);
            out[h + size_t(w) * h + size_t(y) * w + x] =
                static_cast<float>(weight[size_t(y) * w + x] / total);
        }
        out[h + size_t(y) * w + w - 1] = 1.0f;
        cum_rows += row;
        out[y] = static_cast<float>(cum_rows / total);
    }
    out[h - 1] = 1.0f;
    return out;
}

// The environment's row and its map frame; its power is that of radiance L arriving at a
// sphere of radius R from all directions, pi^2 R^2 L.
void add_environment(const Scene& scene, DeviceScene& d, LightRows& lights, float radius) {
    const SceneEnvironment& env = scene.environment;
    d.lights.env_light = TIDE_NO_LIGHT;
    d.lights.env_tex = -1;
    if (!env.present) return;
    check_texture(scene, env.texture, "the environment");
    glm::vec3 level = env.radiance;
    Row row = light_row();
    if (env.texture >= 0) {
        const SceneTexture& t = scene.textures[env.texture];
        if (t.kind != SceneTexture::Bitmap) throw Error("the environment map must be a bitmap");
        glm::dvec3 sum(0.0);
        for (size_t k = 0; k + 2 < t.rgb.size(); k += 3)
            sum += glm::dvec3(t.rgb[k], t.rgb[k + 1], t.rgb[k + 2]);
        level = glm::vec3(sum / double(std::max<size_t>(1, t.rgb.size() / 3))) * env.scale;
        put(row, TIDE_LIGHT_EMIT, glm::vec3(env.scale));
        d.lights.env_tex = env.texture;
        d.features.env_map = true;
        d.features.textures = true;
        // The rotation part of to_world (Gram-Schmidt), inverted by transposing.
        glm::mat3 rot(env.to_world);
        rot[0] = glm::normalize(rot[0]);
        rot[1] = glm::normalize(rot[1] - glm::dot(rot[1], rot[0]) * rot[0]);
        rot[2] = glm::cross(rot[0], rot[1]);
        float* m = &d.lights.env_m00;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) m[3 * r + c] = rot[r][c];  // row r of the transpose
        d.env_dist = env_distribution(t);
    } else {
        put(row, TIDE_LIGHT_EMIT, env.radiance);
    }
    if (!positive(level) && env.texture < 0) return;  // a black environment is no light
    d.features.environment = true;
    double p = kPi * kPi * radius * radius * mean(level);
    d.lights.env_light = lights.add(TIDE_LIGHT_ENV, row, p);
}
}  // namespace

std::string aov_differential_options(const Camera& cam, uint32_t spp) {
    // Mitsuba's perspective sensor: the rays of the next pixel in x and y have the directions
    // d / (d . fwd) + dx and + dy (kernels/shared/generate_path.h: one pixel moves s by
    // 1 / film_width, t by 1 / film_height), scaled by 1 / sqrt(spp) about the ray
    // (docs/numerics.md, "The aov integrator").
    const float w = static_cast<float>(cam.film_width), h = static_cast<float>(cam.film_height);
    const float dx[3] = {cam.right_x * 2.0f / w, cam.right_y * 2.0f / w, cam.right_z * 2.0f / w};
    const float dy[3] = {-cam.up_x * 2.0f / h, -cam.up_y * 2.0f / h, -cam.up_z * 2.0f / h};
    const float fwd[3] = {cam.fwd_x, cam.fwd_y, cam.fwd_z};
    auto num = [](double v) {
        char b[40];
        std::snprintf(b, sizeof b, "%.9g", v);
        std::string t = b;
        if (t.find_first_of(".e") == std::string::npos) t += ".0";
        return t + "f";
    };
    std::string o;
    const char* axis = "XYZ";
    for (int i = 0; i < 3; ++i) {
        o += std::string(" -DTIDE_AOV_DX_") + axis[i] + "=" + num(dx[i]);
        o += std::string(" -DTIDE_AOV_DY_") + axis[i] + "=" + num(dy[i]);
        o += std::string(" -DTIDE_AOV_FWD_") + axis[i] + "=" + num(fwd[i]);
    }
    return o + " -DTIDE_AOV_DIFF_SCALE=" + num(1.0 / std::sqrt(static_cast<double>(spp)));
}

std::string DeviceScene::build_options(bool generic) const {
    const SceneFeatures f = generic ? generic_features() : features;
    uint32_t pow2 = 1;
    while (pow2 < lights.count) pow2 <<= 1;
    if (generic) pow2 = 1u << 31;  // light_pick's search then covers any light count
    std::string o = "-DTIDE_LIGHT_POW2=" + std::to_string(pow2) +
                    "u -DTIDE_MISS_TYPE=" + std::to_string(brdf_types.front()) +
                    "u -DTIDE_LIGHT_KINDS=" + std::to_string(f.light_kinds) + "u";
    // The traversal stack: the tree's need rounded up to a power of two (at least 8), so that
    // scenes of similar trees share programs; generic kernels keep the bound for any tree
    // (kernels/shared/bvh.h).
    if (!generic) {
        int stack = 8;
        while (stack < bvh.stack) stack *= 2;
        o += " -DTIDE_BVH_STACK=" + std::to_string(std::min(stack, TIDE_BVH_STACK));
    }
    if (f.spheres) o += " -DTIDE_SPHERES";
    if (f.shading_normals) o += " -DTIDE_SHADING_NORMALS";
    // The rule only matters with vertex normals: other scenes keep the same kernels either way.
    if (f.shading_normals && f.tide_normals) o += " -DTIDE_TIDE_NORMALS";
    if (f.textures) o += " -DTIDE_TEXTURES";
    if (f.environment) o += " -DTIDE_ENVIRONMENT";
    if (f.env_map) o += " -DTIDE_ENV_MAP";
    if (f.gaussian_filter) o += " -DTIDE_FILTER_GAUSSIAN";
    if (f.beckmann) o += " -DTIDE_BECKMANN=" + std::to_string(f.beckmann) + "u";
    if (f.hide_emitters) o += " -DTIDE_HIDE_EMITTERS";
    if (f.orthographic) o += " -DTIDE_ORTHOGRAPHIC";
    if (f.thin_lens) o += " -DTIDE_THIN_LENS";
    if (f.one_sided) o += " -DTIDE_ONE_SIDED";
    if (f.two_bsdfs) o += " -DTIDE_TWO_BSDFS";
    if (f.alpha_tex) o += " -DTIDE_ALPHA_TEX";
    if (f.mesh_attr) o += " -DTIDE_MESH_ATTR";
    if (f.tex_mirror) o += " -DTIDE_TEX_MIRROR";
    if (f.sphere_frames) o += " -DTIDE_SPHERE_FRAMES";
    if (f.mask) o += " -DTIDE_MASK";
    if (f.mask_seen) o += " -DTIDE_MASK_SEEN";
    if (f.mask_perturb) o += " -DTIDE_MASK_PERTURB";
    if (f.normal_map) o += " -DTIDE_NORMAL_MAP";
    if (f.bump_map) o += " -DTIDE_BUMP_MAP";
    if (f.principled) o += " -DTIDE_PRINCIPLED";
    if (f.aov) o += " -DTIDE_AOV" + f.aov_packed;
    if (f.blend) o += " -DTIDE_BLEND=" + std::to_string(f.blend) + "u";
    if (f.emit_tex) o += " -DTIDE_EMIT_TEX";
    if (f.emit_smooth && f.shading_normals && !f.tide_normals) o += " -DTIDE_EMIT_SMOOTH";
    if (f.spot_tex) o += " -DTIDE_SPOT_TEX";
    if (f.instances) o += " -DTIDE_INSTANCES";
    if (f.aniso_frame) o += " -DTIDE_ANISO_FRAME";
    if (f.env_map && !generic) {  // the sampling search's steps (kernels/shared/lights.h)
        uint32_t id = static_cast<uint32_t>(lights.env_tex), n = texture_count, env_pow2 = 1;
        uint32_t size = std::max(TIDE_SOA(tex_info, n, TIDE_TEXI_WIDTH, id),
                                 TIDE_SOA(tex_info, n, TIDE_TEXI_HEIGHT, id));
        while (env_pow2 < size) env_pow2 <<= 1;
        o += " -DTIDE_ENV_POW2=" + std::to_string(env_pow2) + "u";
    }
    return o;
}

// The environment, its map, the pixel filter and instancing stay the scene's: they decide what
// is rendered (the environment code reads the scene's environment row, which a scene without
// one lacks; an instanced scene's top-level tree holds instance records), not how general the
// code is. The host then uploads zero vertex normals and uvs for scenes
// without them (Wavefront), which give the geometric normal and texture coordinate 0.
SceneFeatures DeviceScene::generic_features() const {
    SceneFeatures f = features;
    f.spheres = f.shading_normals = f.textures = f.far_clip = f.one_sided = f.tex_mirror = true;
    f.two_bsdfs = f.alpha_tex = true;
    f.sphere_frames = f.normal_map = f.bump_map = f.principled = f.aniso_frame = true;
    f.emit_tex = f.spot_tex = true;
    f.beckmann = (1u << TIDE_BRDF_ROUGH_CONDUCTOR) | (1u << TIDE_BRDF_ROUGH_PLASTIC) |
                 (1u << TIDE_BRDF_ROUGH_DIELECTRIC);
    f.light_kinds = TIDE_LIGHT_KINDS_ALL;
    return f;
}

std::string DeviceScene::feature_list() const {
    std::string s;
    auto add = [&](bool on, const char* name) {
        if (on) s += (s.empty() ? "" : ", ") + std::string(name);
    };
    add(features.spheres, "analytic spheres");
    add(features.shading_normals,
        features.tide_normals ? "shading normals (Tide's rule)" : "shading normals");
    add(features.textures, "textures");
    add(features.environment, features.env_map ? "environment map" : "constant environment");
    add(features.gaussian_filter, "Gaussian pixel filter");
    add(features.beckmann != 0, "Beckmann microfacets");
    add(features.far_clip, "far clip");
    add(features.hide_emitters, "emitters hidden from the camera");
    add(features.orthographic, "orthographic camera");
    add(features.thin_lens, "thin-lens camera");
    add(features.one_sided, "one-sided materials");
    add(features.two_bsdfs, "a BSDF per side");
    add(features.alpha_tex, "textured roughness");
    add(features.mesh_attr, "mesh attributes");
    add(features.tex_mirror, "mirrored textures");
    add(features.sphere_frames, "rotated sphere textures");
    add(features.mask, "null or masked materials");
    add(features.normal_map, "normal maps");
    add(features.bump_map, "bump maps");
    add(features.mask_perturb, "masks around normal or bump maps");
    add(features.principled, "principled materials");
    add(features.aov, "aov layers");
    add(features.blend != 0, "blended materials");
    add(features.emit_tex, "textured area emitters");
    add(features.emit_smooth, "smooth area emitters (Mitsuba's shading normal)");
    add(features.spot_tex, "textured spots");
    add(features.instances, "instances");
    add(features.aniso_frame, "anisotropic frames by dp/du");
    return s.empty() ? "none beyond triangles" : s;
}

namespace {
void check_scene(const Scene& scene) {
    if (scene.triangles.empty() && scene.spheres.empty())
        throw Error("scene '" + scene.name + "' has no shapes");
    if (scene.material_of.size() != scene.triangles.size() ||
        (!scene.shading.empty() && scene.shading.size() != scene.triangles.size()))
        throw Error("scene '" + scene.name + "': per-triangle lists do not match the triangles");
    for (const SceneSphere& s : scene.spheres)
        if (!(s.radius > 0.0f) || !std::isfinite(s.radius))
            throw Error("scene '" + scene.name + "': sphere with radius " +
                        std::to_string(s.radius));
}

// The primitive records (the triangles, then the spheres) in leaf order of the BVH built over
// them, with the build time.
void build_primitives(const Scene& scene, DeviceScene& d) {
    std::vector<Triangle> prims = scene.triangles;
    std::vector<PrimBounds> bounds(scene.triangles.size());
    for (const SceneSphere& s : scene.spheres) {
        prims.push_back(sphere_record(s));
        bounds.push_back({s.center - glm::vec3(s.radius), s.center + glm::vec3(s.radius)});
    }
    auto t0 = std::chrono::steady_clock::now();
    if (scene.instances.empty()) {
        d.bvh = build_bvh(prims, BvhOptions{}, d.features.spheres ? &bounds : nullptr);
    } else {  // each group under its own tree, placed by its instances (bvh/bvh.h)
        const uint32_t ntri = static_cast<uint32_t>(scene.triangles.size());
        std::vector<uint32_t> group_of(prims.size(), kNoGroup);
        for (uint32_t g = 0; g < scene.groups.size(); ++g) {
            const SceneGroup& sg = scene.groups[g];
            std::fill(group_of.begin() + sg.tri_begin, group_of.begin() + sg.tri_end, g);
            std::fill(group_of.begin() + ntri + sg.sphere_begin,
                      group_of.begin() + ntri + sg.sphere_end, g);
        }
        std::vector<BvhInstance> placed;
        for (const SceneInstance& in : scene.instances) placed.push_back({in.group, in.to_world});
        d.bvh = build_two_level(prims, d.features.spheres ? &bounds : nullptr, group_of,
                                static_cast<uint32_t>(scene.groups.size()), placed);
    }
    d.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The scene's extent from its box (lo, hi): the lights' scene diameter, and whether the
// camera's far clip cuts the scene. Returns the diameter of the box.
float scene_extent(const Scene& scene, glm::vec3 lo, glm::vec3 hi, DeviceScene& d) {
    float diameter = std::max(glm::length(hi - lo), 1e-6f);
    // The far clip matters only where it cuts the scene: some corner of its bounds lies farther
    // from the camera (with a margin for rounding).
    float farthest = 0.0f;
    for (int c = 0; c < 8; ++c) {
        glm::vec3 corner(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
        farthest = std::max(farthest, glm::length(corner - scene.camera.position));
    }
    d.features.far_clip = scene.camera.far_clip < 1.001f * farthest + 1e-6f;
    d.lights.scene_diameter = 2.0f * diameter;  // from any point inside, past the bounds
    return diameter;
}

// The light row of an emitting sphere.
// With a textured radiance (tex >= 0) its emission is the texture's mean over the sphere, for
// the light pick; the row holds the texture and the sphere's texture frame.
uint32_t add_sphere_light(const SceneSphere& s, glm::vec3 le, int32_t tex, const DeviceScene& d,
                          LightRows& lights) {
    Row row = light_row();
    if (tex >= 0) {
        le = texture_mean_sphere(d, static_cast<uint32_t>(tex));
        row[TIDE_LIGHT_TEX] = static_cast<float>(tex);
        const float q[4] = {s.rotation.x, s.rotation.y, s.rotation.z, s.rotation.w};
        for (int k = 0; k < 4; ++k) row[TIDE_LIGHT_UV + k] = q[k];
    }
    put(row, TIDE_LIGHT_EMIT, le);
    double area = 4.0 * kPi * double(s.radius) * s.radius;
    put(row, TIDE_LIGHT_P, s.center);
    row[TIDE_LIGHT_E1] = s.radius;
    row[TIDE_LIGHT_E1 + 1] = s.flip_normals ? -1.0f : 1.0f;
    row[TIDE_LIGHT_INV_AREA] = static_cast<float>(1.0 / area);
    return lights.add(TIDE_LIGHT_SPHERE, row, area * kPowerPi * mean(le));
}

// The light row of an emitting triangle; TIDE_NO_LIGHT for a degenerate one, which is never
// hit (sampling it would divide by zero). With a textured radiance (tex >= 0) its emission is
// the texture's mean over the triangle's uvs `sh.uv`, for the light pick; the row holds the
// texture and the uvs.
uint32_t add_triangle_light(const Triangle& t, glm::vec3 le, int32_t tex, const TriangleShading& sh,
                            const DeviceScene& d, LightRows& lights) {
    glm::vec3 v0(t.v0x, t.v0y, t.v0z), e1 = glm::vec3(t.v1x, t.v1y, t.v1z) - v0,
                                       e2 = glm::vec3(t.v2x, t.v2y, t.v2z) - v0,
                                       n = glm::cross(e1, e2);
    if (!triangle_can_emit(t)) return TIDE_NO_LIGHT;
    double area = 0.5 * glm::length(glm::dvec3(n));
    Row row = light_row();
    if (tex >= 0) {
        le = texture_mean_over(d, static_cast<uint32_t>(tex), sh.uv[0], sh.uv[1], sh.uv[2]);
        row[TIDE_LIGHT_TEX] = static_cast<float>(tex);
        for (int k = 0; k < 3; ++k) {
            row[TIDE_LIGHT_UV + 2 * k] = sh.uv[k].x;
            row[TIDE_LIGHT_UV + 2 * k + 1] = sh.uv[k].y;
        }
    }
    put(row, TIDE_LIGHT_EMIT, le);
    put(row, TIDE_LIGHT_P, v0);
    put(row, TIDE_LIGHT_E1, e1);
    put(row, TIDE_LIGHT_E2, e2);
    put(row, TIDE_LIGHT_N, glm::normalize(n));
    row[TIDE_LIGHT_INV_AREA] = static_cast<float>(1.0 / area);
    if (d.features.emit_smooth)  // Mitsuba's rule: the interpolated normal emits (lights.h)
        for (int k = 0; k < 3; ++k) put(row, TIDE_LIGHT_VN + 3 * k, sh.n[k]);
    return lights.add(TIDE_LIGHT_TRIANGLE, row, area * kPowerPi * mean(le));
}

// The BRDF types that shade material mi: its own, or a blend's components' (blend.h).
void add_brdf_types(const Scene& scene, uint32_t mi, std::vector<uint32_t>& types) {
    const SceneMaterial& m = scene.materials[mi];
    if (m.blend_index[0] < 0) return types.push_back(m.type);
    for (int32_t c : m.blend_index) add_brdf_types(scene, static_cast<uint32_t>(c), types);
}

// The leaf-order entries of an instance's record (bvh.h): TIDE_PRIM_INSTANCE with its index,
// and zero attributes, which no kernel reads.
void instance_attributes(uint32_t index, DeviceScene& d) {
    if (index > TIDE_PRIM_MATERIAL(~0u))
        throw Error("more than " + std::to_string(TIDE_PRIM_MATERIAL(~0u)) + " instances");
    d.prim_info.push_back(TIDE_PRIM_INSTANCE | index);
    if (d.features.shading_normals) d.tri_normals.insert(d.tri_normals.end(), 9, 0.0f);
    if (d.features.textures) d.tri_uvs.insert(d.tri_uvs.end(), d.features.mesh_attr ? 15 : 6, 0.0f);
    d.prim_light.push_back(TIDE_NO_LIGHT);
    if (d.features.aov) d.aov_ids.insert(d.aov_ids.end(), {0u, 0u});
}

// Per primitive in leaf order: its material and kind, its shading attributes where the
// kernels read them, and its light row where it emits.
void primitive_attributes(const Scene& scene, DeviceScene& d, LightRows& lights) {
    const size_t ntri = scene.triangles.size();
    if (scene.materials.size() > TIDE_PRIM_MATERIAL(~0u))
        throw Error("scene '" + scene.name + "': " + std::to_string(scene.materials.size()) +
                    " materials (at most " + std::to_string(TIDE_PRIM_MATERIAL(~0u)) + ")");
    size_t zero_area_emitters = 0;
    const size_t nprim = ntri + scene.spheres.size();
    for (uint32_t i = 0; i < d.bvh.order.size(); ++i) {
        uint32_t src = d.bvh.order[i];
        if (src >= nprim) {  // an instance's record in the top-level tree: no surface of its own
            instance_attributes(static_cast<uint32_t>(src - nprim), d);
            continue;
        }
        bool sphere = src >= ntri;
        uint32_t mi = sphere ? scene.spheres[src - ntri].material : scene.material_of[src];
        if (mi >= scene.materials.size())
            throw Error("scene '" + scene.name + "': primitive with material index " +
                        std::to_string(mi) + " of " + std::to_string(scene.materials.size()));
        const int32_t back = scene.materials[mi].back;
        if (back >= 0 && static_cast<uint32_t>(back) != mi + 1u)
            throw Error("scene '" + scene.name + "': material " + std::to_string(mi) +
                        "'s back must be the next material, not " + std::to_string(back));
        d.prim_info.push_back(mi | (sphere ? TIDE_PRIM_SPHERE : 0u) |
                              (back >= 0 ? TIDE_PRIM_BACK : 0u));
        add_brdf_types(scene, mi, d.brdf_types);
        if (back >= 0) add_brdf_types(scene, static_cast<uint32_t>(back), d.brdf_types);
        d.features.two_bsdfs = d.features.two_bsdfs || back >= 0;
        if (d.features.shading_normals) {
            const TriangleShading sh = sphere ? TriangleShading{} : scene.shading[src];
            for (const glm::vec3& n : sh.n)
                for (int c = 0; c < 3; ++c) d.tri_normals.push_back(n[c]);
        }
        const TriangleShading sh =
            sphere || scene.shading.empty() ? TriangleShading{} : scene.shading[src];
        if (d.features.textures) {
            for (const glm::vec2& uv : sh.uv) {
                d.tri_uvs.push_back(uv.x);
                d.tri_uvs.push_back(uv.y);
            }
            if (d.features.mesh_attr)  // TIDE_UV_STRIDE, kernels/shared/extend_path.h
                for (const glm::vec3& a : sh.attr)
                    d.tri_uvs.insert(d.tri_uvs.end(), {a.r, a.g, a.b});
        }
        uint32_t light = TIDE_NO_LIGHT;
        const glm::vec3& le = scene.materials[mi].emission;
        const int32_t tex = scene.materials[mi].emission_tex;
        if (positive(le) && sphere)
            light = add_sphere_light(scene.spheres[src - ntri], le, tex, d, lights);
        if (positive(le) && !sphere) {
            light = add_triangle_light(d.bvh.tris[i], le, tex, sh, d, lights);
            zero_area_emitters += light == TIDE_NO_LIGHT;
        }
        d.prim_light.push_back(light);
        if (d.features.aov) {
            const bool has = !sphere && src < scene.shape_of.size();
            d.aov_ids.push_back(sphere ? scene.spheres[src - ntri].shape_index
                                : has  ? scene.shape_of[src]
                                       : 0u);
            d.aov_ids.push_back(has ? scene.prim_of[src] : 0u);
        }
    }
    if (zero_area_emitters > 0)
        std::fprintf(stderr,
                     "tide: warning: %s: %zu emitting triangle(s) of zero area ignored: they "
                     "cannot emit\n",
                     scene.name.c_str(), zero_area_emitters);
}

// The mean texel of a texture (a checkerboard's two colours cover it equally).
glm::vec3 texture_mean(const SceneTexture& t) {
    if (t.kind == SceneTexture::Checkerboard) return 0.5f * (t.color0 + t.color1);
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i + 2 < t.rgb.size(); i += 3)
        sum += glm::dvec3(t.rgb[i], t.rgb[i + 1], t.rgb[i + 2]);
    return glm::vec3(sum / std::max<double>(1.0, t.rgb.size() / 3));
}

// Point and spot lights' rows; a spot's power is that of its cone at full intensity (times
// its texture's mean texel).
void add_point_lights(const Scene& scene, LightRows& lights) {
    for (const PointLight& pl : scene.point_lights) {
        if (!positive(pl.intensity)) continue;
        Row row = light_row();
        put(row, TIDE_LIGHT_P, pl.position);
        put(row, TIDE_LIGHT_EMIT, pl.intensity);
        if (!pl.spot) {
            lights.add(TIDE_LIGHT_POINT, row, 4.0 * kPowerPi * mean(pl.intensity));
            continue;
        }
        const double cutoff = glm::radians(double(pl.cutoff_degrees)),
                     beam = glm::radians(double(pl.beam_degrees));
        put(row, TIDE_LIGHT_N, glm::normalize(pl.axis));
        put(row, TIDE_LIGHT_E1, glm::vec3(std::cos(cutoff), std::cos(beam), cutoff));
        row[TIDE_LIGHT_E2] = cutoff > beam ? static_cast<float>(1.0 / (cutoff - beam)) : 0.0f;
        double image_mean = 1.0;
        if (pl.texture >= 0) {  // its image spans the cone: axes over -2 tan(cutoff)
            const float k = static_cast<float>(-0.5 / std::tan(cutoff));
            put(row, TIDE_LIGHT_UV, pl.x_axis * k);
            put(row, TIDE_LIGHT_UV + 3, pl.y_axis * k);
            row[TIDE_LIGHT_TEX] = static_cast<float>(pl.texture);
            image_mean = mean(texture_mean(scene.textures[pl.texture]));
        }
        lights.add(TIDE_LIGHT_SPOT, row,
                   2.0 * kPowerPi * (1.0 - std::cos(cutoff)) * mean(pl.intensity) * image_mean);
    }
}

// Projectors' rows (scene_types.h, TIDE_LIGHT_PROJECTOR); the power is pi scale times the
// irradiance integrated over the image plane one unit in front of the pinhole.
void add_projectors(const Scene& scene, LightRows& lights) {
    for (const ProjectorLight& pl : scene.projectors) {
        glm::vec3 e = pl.irradiance * pl.scale * glm::pi<float>();
        double image_mean = 1.0;
        if (pl.texture >= 0) image_mean = mean(texture_mean(scene.textures[pl.texture]));
        if (!positive(e) || !(image_mean > 0.0)) continue;
        Row row = light_row();
        put(row, TIDE_LIGHT_P, pl.position);
        put(row, TIDE_LIGHT_E1, pl.frame[0] * (0.5f / pl.tan_x));
        put(row, TIDE_LIGHT_E2, pl.frame[1] * (0.5f / pl.tan_y));
        put(row, TIDE_LIGHT_N, pl.frame[2]);
        put(row, TIDE_LIGHT_EMIT, e);
        row[TIDE_LIGHT_INV_AREA] = static_cast<float>(pl.texture);
        lights.add(TIDE_LIGHT_PROJECTOR, row, mean(e) * image_mean * 4.0 * pl.tan_x * pl.tan_y);
    }
}

// Directional lights' rows, bounded by the scene's box (lo, hi) for the light BVH; the power
// is what crosses the scene's bounding sphere, pi R^2 E.
void add_directional_lights(const Scene& scene, glm::vec3 lo, glm::vec3 hi, LightRows& lights) {
    for (const DirectionalLight& dl : scene.directional_lights) {
        if (!positive(dl.irradiance)) continue;
        Row row = light_row();
        put(row, TIDE_LIGHT_P, 0.5f * (lo + hi));
        put(row, TIDE_LIGHT_E1, 0.5f * (hi - lo));
        put(row, TIDE_LIGHT_N, glm::normalize(dl.direction));
        put(row, TIDE_LIGHT_EMIT, dl.irradiance);
        double r = 0.5 * glm::length(hi - lo);
        lights.add(TIDE_LIGHT_DIRECTIONAL, row, kPowerPi * r * r * mean(dl.irradiance));
    }
}

// The light table with each light's picking probability (by power, or uniform with
// `uniform_pick`), their cumulative distribution and the light BVH.
void light_tables(LightRows& lights, bool uniform_pick, DeviceScene& d) {
    uint32_t count = static_cast<uint32_t>(lights.rows.size());
    if (uniform_pick) lights.power.assign(count, 1.0);
    double total = 0.0;
    for (double p : lights.power) total += p;
    double cum = 0.0;
    const uint32_t fields = d.features.emit_smooth ? TIDE_LIGHT_FIELDS_SMOOTH : TIDE_LIGHT_FIELDS;
    d.light_table.assign(fields * count, 0.0f);
    for (uint32_t i = 0; i < count; ++i) {
        lights.rows[i][TIDE_LIGHT_PICK] = static_cast<float>(lights.power[i] / total);
        cum += lights.power[i];
        d.light_cdf.push_back(static_cast<float>(cum / total));
        for (uint32_t f = 0; f < fields; ++f)
            TIDE_SOA(d.light_table, count, f, i) = lights.rows[i][f];
    }
    if (!d.light_cdf.empty()) d.light_cdf.back() = 1.0f;
    d.lights.count = count;
    d.light_bvh = build_light_bvh(lights.bounds, count);
    d.lights.lbvh_count = d.light_bvh.node_count;
    for (uint32_t k = 0; k < TIDE_LIGHT_KIND_COUNT; ++k) {
        d.lights_of_kind[k] = lights.of_kind[k];
        if (lights.of_kind[k]) d.features.light_kinds |= 1u << k;
    }
}
}  // namespace

DeviceScene prepare_scene(const Scene& scene, bool uniform_pick) {
    check_scene(scene);
    DeviceScene d;
    d.features.gaussian_filter = scene.camera.filter_stddev > 0.0f;
    d.features.hide_emitters = scene.hide_emitters;
    d.features.orthographic = scene.camera.ortho_half_width > 0.0f;
    d.features.thin_lens = scene.camera.lens_radius > 0.0f;
    d.features.spheres = !scene.spheres.empty();
    d.features.instances = !scene.instances.empty();
    d.features.tide_normals = scene.normal_rule == NormalRule::Tide;
    pack_materials(scene, d);
    // Mitsuba's path integrator counts every sample where an environment is seen (even a black
    // one), else only those whose path scattered (kernels/shared/mask.h); its direct one all.
    d.features.mask_seen = d.features.mask && !scene.direct_integrator &&
                           !(scene.environment.present && !scene.hide_emitters);
    for (const SceneMaterial& m : scene.materials)
        if (m.flags & TIDE_BRDF_F_ONE_SIDED) d.features.one_sided = true;
    if (scene.environment.present && scene.environment.texture >= 0) d.features.textures = true;
    d.features.aov = scene.aov.present();
    // The hit's uv, computed where there are textures; dp/du and dp/dv come from the uvs too.
    for (const AovLayer& l : scene.aov.layers)
        if (l.type == "uv" || l.type == "dp_du" || l.type == "dp_dv") d.features.textures = true;
    if (aov_packed(scene.aov.layers)) {
        d.features.aov_packed = " -DTIDE_AOV_PACKED";
        int used = 0;
        for (const char* t : {"depth", "position", "geo_normal", "sh_normal", "uv", "albedo",
                              "dp_du", "dp_dv", "duv_dx", "duv_dy"}) {
            const int k = aov_first_channel(scene.aov.layers, t);
            if (k < 0) continue;
            const std::string type = t;
            const bool two = type == "uv" || type == "duv_dx" || type == "duv_dy";
            used = std::max(used, k + (type == "depth" ? 1 : two ? 2 : 3));
            std::string name = t;
            for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            d.features.aov_packed += " -DTIDE_AOV_AT_" + name + "=" + std::to_string(k) + "u";
        }
        d.features.aov_packed += " -DTIDE_AOV_USED=" + std::to_string(used) + "u";
        d.features.aov_uv_partials = aov_uv_partials(scene.aov.layers);
    }
    for (const SceneSphere& s : scene.spheres)
        if (d.features.textures && s.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))
            d.features.sphere_frames = true;
    for (const TriangleShading& sh : scene.shading)
        for (const glm::vec3& n : sh.n)
            if (n != glm::vec3(0.0f)) d.features.shading_normals = true;
    // An emitting triangle with vertex normals under Mitsuba's rule: its shading normal emits.
    if (d.features.shading_normals && scene.normal_rule == NormalRule::Mitsuba)
        for (size_t i = 0; i < scene.shading.size() && i < scene.material_of.size(); ++i) {
            const TriangleShading& sh = scene.shading[i];
            const uint32_t mi = scene.material_of[i];
            if (mi < scene.materials.size() && positive(scene.materials[mi].emission) &&
                (sh.n[0] != glm::vec3(0.0f) || sh.n[1] != glm::vec3(0.0f) ||
                 sh.n[2] != glm::vec3(0.0f)))
                d.features.emit_smooth = true;
        }
    build_primitives(scene, d);
    const PrimBounds box = tree_bounds(d.bvh);  // the scene's: the BVH root's
    const glm::vec3 lo = box.lo, hi = box.hi;
    const float diameter = scene_extent(scene, lo, hi, d);

    pack_textures(scene, d);  // first: textured emitters' powers read them
    for (const PointLight& pl : scene.point_lights) {
        check_texture(scene, pl.texture, "a spot light");
        if (pl.texture >= 0) d.features.spot_tex = true;
    }
    LightRows lights;
    primitive_attributes(scene, d, lights);
    add_point_lights(scene, lights);
    add_projectors(scene, lights);
    add_directional_lights(scene, lo, hi, lights);
    add_environment(scene, d, lights, 0.5f * diameter);
    std::sort(d.brdf_types.begin(), d.brdf_types.end());
    d.brdf_types.erase(std::unique(d.brdf_types.begin(), d.brdf_types.end()), d.brdf_types.end());
    light_tables(lights, uniform_pick, d);
    return d;
}

namespace {
template <typename T>
cl::Buffer make_buffer(const cl::Context& ctx, const std::vector<T>& v) {
    // A zero-sized buffer is invalid in OpenCL; empty tables get one element that is never read.
    std::vector<T> copy = v.empty() ? std::vector<T>(1) : v;
    return cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, copy.size() * sizeof(T),
                      copy.data());
}
}  // namespace

VertexAttributes vertex_attributes(const cl::Context& context, const SceneBuffers& b,
                                   const DeviceScene& s, bool generic) {
    auto zeros_unless = [&](const cl::Buffer& buf, bool present, size_t n) {
        if (present) return buf;
        std::vector<float> z(std::max<size_t>(1, n), 0.0f);
        return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, z.size() * 4, z.data());
    };
    const size_t prims = s.prim_info.size();
    return {zeros_unless(b.tri_normals, !generic || s.features.shading_normals, 9 * prims),
            zeros_unless(b.tri_uvs, !generic || s.features.textures,
                         (s.features.mesh_attr ? 15 : 6) * prims)};
}

SceneBuffers upload_scene(const cl::Context& context, const DeviceScene& s) {
    SceneBuffers b;
    b.nodes = make_buffer(context, s.bvh.nodes);
    b.tris = make_buffer(context, s.bvh.tris);
    b.prim_info = make_buffer(context, s.prim_info);
    b.prim_light = make_buffer(context, s.prim_light);
    b.instances = make_buffer(context, s.bvh.instances);
    b.tri_normals = make_buffer(context, s.tri_normals);
    b.tri_uvs = make_buffer(context, s.tri_uvs);
    b.materials = make_buffer(context, s.materials);
    b.material_type = make_buffer(context, s.material_type);
    b.light_table = make_buffer(context, s.light_table);
    b.light_cdf = make_buffer(context, s.light_cdf);
    b.light_nodes = make_buffer(context, s.light_bvh.nodes);
    b.light_trail = make_buffer(context, s.light_bvh.trail);
    b.tex_info = make_buffer(context, s.tex_info);
    b.tex_params = make_buffer(context, s.tex_params);
    b.texels = make_buffer(context, s.texels);
    b.env_dist = make_buffer(context, s.env_dist);
    if (s.features.aov) b.aov_ids = make_buffer(context, s.aov_ids);
    return b;
}

uint32_t pack_material(const SceneMaterial& m, std::vector<float>& table, uint32_t count,
                       uint32_t i) {
    if (m.type >= TIDE_BRDF_TYPES)
        throw Error("material '" + m.name + "': unknown BRDF type " + std::to_string(m.type));
    auto set = [&](uint32_t field, float v) { TIDE_SOA(table, count, field, i) = v; };
    for (uint32_t c = 0; c < 3; ++c) {
        set(TIDE_MAT_ALBEDO + c, m.albedo[c]);
        set(TIDE_MAT_EMIT + c, m.emission[c]);
        set(TIDE_MAT_SPEC + c, m.specular[c]);
        set(TIDE_MAT_ETA + c, m.eta[c]);
        set(TIDE_MAT_K + c, m.k[c]);
    }
    set(TIDE_MAT_EXPONENT, m.exponent);
    set(TIDE_MAT_ALPHA, m.alpha_x);
    set(TIDE_MAT_ALPHA + 1, m.alpha_y);
    set(TIDE_MAT_IOR, m.ior);
    set(TIDE_MAT_ALBEDO_TEX, static_cast<float>(m.albedo_tex));
    set(TIDE_MAT_SPEC_TEX, static_cast<float>(m.specular_tex));
    set(TIDE_MAT_MAP_TEX, static_cast<float>(m.map_tex));
    set(TIDE_MAT_BUMP_SCALE, m.bump_scale);
    set(TIDE_MAT_COAT, 0.0f);
    set(TIDE_MAT_OPACITY, m.opacity);
    set(TIDE_MAT_MASK_TEX, static_cast<float>(m.opacity_tex));
    set(TIDE_MAT_PRINCIPLED, 0.0f);
    set(TIDE_MAT_ALPHA_TEX, static_cast<float>(m.alpha_x_tex));
    set(TIDE_MAT_ALPHA_TEX + 1, static_cast<float>(m.alpha_y_tex));
    set(TIDE_MAT_BLEND, -1.0f);
    set(TIDE_MAT_EMIT_TEX, static_cast<float>(m.emission_tex));
    // A side table after the rows; its offset in `field`.
    auto append = [&](uint32_t field, const float* v, size_t n) {
        if (table.size() >= (1u << 24))
            throw Error("materials: the table outgrows its float offsets (2^24 values)");
        set(field, static_cast<float>(table.size()));
        table.insert(table.end(), v, v + n);
    };
    if (m.type == TIDE_BRDF_ROUGH_PLASTIC)
        append(TIDE_MAT_COAT, coat_table(m).data(), TIDE_COAT_TABLE_SIZE);
    if (is_principled(m.type))
        append(TIDE_MAT_PRINCIPLED, principled_table(m), TIDE_PRN_TABLE_SIZE);
    if (m.blend_index[0] >= 0) {  // kernels/shared/blend.h
        const float blend[TIDE_BLEND_TABLE_SIZE] = {m.blend_weight, static_cast<float>(m.blend_tex),
                                                    static_cast<float>(m.blend_index[0]),
                                                    static_cast<float>(m.blend_index[1])};
        append(TIDE_MAT_BLEND, blend, TIDE_BLEND_TABLE_SIZE);
    }
    return m.type | (m.flags << 8);
}

bool is_principled(uint32_t type) {
    return type == TIDE_BRDF_PRINCIPLED || type == TIDE_BRDF_PRINCIPLED_TRANS ||
           type == TIDE_BRDF_PRINCIPLED_THIN;
}

const float* principled_table(const SceneMaterial& m) {
    if (m.principled.size() != TIDE_PRN_TABLE_SIZE)
        throw Error("material '" + m.name + "': no principled parameters");
    // Interned: the table outlives the material (brdf_params' pointer).
    static std::mutex lock;
    static std::set<std::vector<float>> tables;
    std::lock_guard<std::mutex> hold(lock);
    return tables.insert(m.principled).first->data();
}

const std::vector<float>& coat_table(const SceneMaterial& m) {
    return rough_coat_table(m.alpha_x, m.ior, (m.flags & TIDE_BRDF_F_BECKMANN) != 0);
}

BrdfParams brdf_params(const SceneMaterial& m) {
    std::vector<float> table(TIDE_MAT_FIELDS, 0.0f);
    const uint32_t word = pack_material(m, table, 1, 0);
    BrdfParams p = material_params(table.data(), 1, word, 0);
    p.coat = m.type == TIDE_BRDF_ROUGH_PLASTIC ? coat_table(m).data() : nullptr;
    if (is_principled(m.type)) p.coat = principled_table(m);
    return p;
}

bool triangle_can_emit(const Triangle& t) {
    glm::vec3 v0(t.v0x, t.v0y, t.v0z), e1 = glm::vec3(t.v1x, t.v1y, t.v1z) - v0,
                                       e2 = glm::vec3(t.v2x, t.v2y, t.v2z) - v0;
    double area = 0.5 * glm::length(glm::dvec3(glm::cross(e1, e2)));
    return area > 0.0 && std::isfinite(static_cast<float>(1.0 / area));
}
}  // namespace tide
