#include "scene/materials.h"

#include <algorithm>
#include <cmath>

#include "error.h"

namespace tide {
SceneMaterial lambert(const std::string& name, glm::vec3 albedo, glm::vec3 emission) {
    SceneMaterial m;
    m.name = name;
    m.type = TIDE_BRDF_LAMBERT;
    m.albedo = albedo;
    m.emission = emission;
    return m;
}

SceneMaterial mirror(const std::string& name, glm::vec3 tint) {
    SceneMaterial m;
    m.name = name;
    m.type = TIDE_BRDF_MIRROR;
    m.specular = tint;
    return m;
}

glm::vec3 conductor_f0(glm::vec3 eta, glm::vec3 k) {
    glm::vec3 a = (eta - 1.0f) * (eta - 1.0f) + k * k, b = (eta + 1.0f) * (eta + 1.0f) + k * k;
    return a / b;
}

SceneMaterial conductor_mirror(const std::string& name, const Metal& metal, glm::vec3 tint) {
    SceneMaterial m = mirror(name, tint);
    m.flags = TIDE_BRDF_F_CONDUCTOR;
    m.eta = metal.eta;
    m.k = metal.k;
    return m;
}

SceneMaterial thin_dielectric(const std::string& name, float ior) {
    SceneMaterial m = dielectric(name, ior);
    m.type = TIDE_BRDF_THIN_DIELECTRIC;
    return m;
}

SceneMaterial dielectric(const std::string& name, float ior) {
    SceneMaterial m;
    m.name = name;
    m.type = TIDE_BRDF_DIELECTRIC;
    m.specular = glm::vec3(1.0f);
    m.ior = ior;
    return m;
}

SceneMaterial phong(const std::string& name, glm::vec3 kd, glm::vec3 ks, float exponent) {
    SceneMaterial m;
    m.name = name;
    m.type = TIDE_BRDF_PHONG;
    m.albedo = kd;
    m.specular = ks;
    m.exponent = exponent;
    return m;
}

Metal metal(const std::string& name) {
    // F0: the Schlick reflectances of the lecture (Bikker, "BRDFs", docs/brdfs.md). eta, k:
    // RGB (about 650, 550, 450 nm) complex indices of refraction, the values Mitsuba's named
    // conductors reduce to (Fe from refractiveindex.info tables at the same wavelengths).
    if (name == "iron")
        return {{0.56f, 0.57f, 0.58f}, {2.87f, 2.92f, 2.54f}, {3.09f, 2.93f, 2.74f}};
    if (name == "copper")
        return {{0.95f, 0.64f, 0.54f}, {0.200f, 0.924f, 1.102f}, {3.912f, 2.452f, 2.142f}};
    if (name == "gold")
        return {{1.00f, 0.71f, 0.29f}, {0.143f, 0.374f, 1.442f}, {3.983f, 2.385f, 1.603f}};
    if (name == "aluminium")
        return {{0.91f, 0.92f, 0.92f}, {1.657f, 0.880f, 0.521f}, {9.224f, 6.270f, 4.837f}};
    if (name == "silver")
        return {{0.95f, 0.93f, 0.88f}, {0.155f, 0.117f, 0.138f}, {4.828f, 3.122f, 2.147f}};
    throw Error("unknown metal '" + name + "' (iron, copper, gold, aluminium, silver)");
}

SceneMaterial blinn_phong(const std::string& name, const Metal& metal, float exponent,
                          bool exact_fresnel) {
    SceneMaterial m;
    m.name = name;
    m.type = TIDE_BRDF_BLINN_PHONG;
    m.flags = exact_fresnel ? TIDE_BRDF_F_CONDUCTOR : 0u;
    m.specular = metal.f0;
    m.eta = metal.eta;
    m.k = metal.k;
    m.exponent = exponent;
    return m;
}

SceneMaterial rough_conductor(const std::string& name, const Metal& metal, float ax, float ay,
                              bool beckmann) {
    SceneMaterial m;
    m.name = name;
    m.type = TIDE_BRDF_ROUGH_CONDUCTOR;
    m.flags = TIDE_BRDF_F_CONDUCTOR | (beckmann ? TIDE_BRDF_F_BECKMANN : 0u);
    m.specular = metal.f0;
    m.eta = metal.eta;
    m.k = metal.k;
    m.alpha_x = ax;
    m.alpha_y = ay;
    return m;
}

SceneMaterial rough_dielectric(const std::string& name, float ior, float ax, float ay,
                               bool beckmann, glm::vec3 reflectance, glm::vec3 transmittance) {
    SceneMaterial m;
    m.name = name;
    m.type = TIDE_BRDF_ROUGH_DIELECTRIC;
    m.flags = beckmann ? TIDE_BRDF_F_BECKMANN : 0u;
    m.specular = reflectance;  // ks
    m.albedo = transmittance;  // kd
    m.ior = ior;
    m.alpha_x = ax;
    m.alpha_y = ay;
    return m;
}

SceneMaterial plastic(const std::string& name, glm::vec3 kd, float ior) {
    SceneMaterial m;
    m.name = name;
    m.type = TIDE_BRDF_PLASTIC;
    m.albedo = kd;
    m.ior = ior;
    return m;
}

float principled_eta(float specular) {
    return 2.0f / (1.0f - std::sqrt(0.08f * specular)) - 1.0f;
}

namespace {
// Mitsuba's roughness: alpha = roughness^2, stretched by the aspect sqrt(1 - 0.9 anisotropic)
// along the tangent and shrunk along the bitangent, at least 0.001.
void principled_alpha(float roughness, float anisotropic, float& ax, float& ay) {
    float r2 = roughness * roughness, aspect = std::sqrt(1.0f - 0.9f * anisotropic);
    ax = std::max(0.001f, r2 / aspect);
    ay = std::max(0.001f, r2 * aspect);
}
}  // namespace

SceneMaterial principled(const std::string& name, const Principled& p) {
    SceneMaterial m;
    m.name = name;
    bool transmits = (1.0f - p.metallic) * p.spec_trans > 0.0f;
    m.type = transmits ? TIDE_BRDF_PRINCIPLED_TRANS : TIDE_BRDF_PRINCIPLED;
    m.albedo = p.base_color;
    m.ior = p.eta;
    principled_alpha(p.roughness, p.anisotropic, m.alpha_x, m.alpha_y);
    m.principled.assign(TIDE_PRN_TABLE_SIZE, 0.0f);
    m.principled[TIDE_PRN_ROUGHNESS] = p.roughness;
    m.principled[TIDE_PRN_METALLIC] = p.metallic;
    m.principled[TIDE_PRN_SPEC_TRANS] = p.spec_trans;
    m.principled[TIDE_PRN_SPEC_TINT] = p.spec_tint;
    m.principled[TIDE_PRN_SHEEN] = p.sheen;
    m.principled[TIDE_PRN_SHEEN_TINT] = p.sheen_tint;
    m.principled[TIDE_PRN_FLATNESS] = p.flatness;
    m.principled[TIDE_PRN_CLEARCOAT] = p.clearcoat;
    m.principled[TIDE_PRN_CC_ALPHA] = 0.1f + (0.001f - 0.1f) * p.clearcoat_gloss;
    m.principled[TIDE_PRN_RATE_SPECULAR] = p.rate_specular;
    m.principled[TIDE_PRN_RATE_CLEARCOAT] = p.rate_clearcoat;
    m.principled[TIDE_PRN_RATE_DIFFUSE] = p.rate_diffuse;
    return m;
}

SceneMaterial principled_thin(const std::string& name, const Principled& p) {
    Principled q = p;
    q.metallic = q.clearcoat = 0.0f;
    SceneMaterial m = principled(name, q);
    m.type = TIDE_BRDF_PRINCIPLED_THIN;
    m.principled[TIDE_PRN_DIFF_TRANS] = 0.5f * p.diff_trans;
    principled_alpha((0.65f * p.eta - 0.35f) * p.roughness, p.anisotropic,
                     m.principled[TIDE_PRN_THIN_AX], m.principled[TIDE_PRN_THIN_AY]);
    m.principled[TIDE_PRN_RATE_TRANSMIT] = p.rate_transmit;
    m.principled[TIDE_PRN_RATE_DIFF_TRANS] = p.rate_diff_trans;
    return m;
}

SceneMaterial rough_plastic(const std::string& name, glm::vec3 kd, float ior, float alpha,
                            bool beckmann) {
    SceneMaterial m = plastic(name, kd, ior);
    m.type = TIDE_BRDF_ROUGH_PLASTIC;
    m.flags = beckmann ? TIDE_BRDF_F_BECKMANN : 0u;
    m.alpha_x = m.alpha_y = alpha;
    return m;
}
}  // namespace tide
