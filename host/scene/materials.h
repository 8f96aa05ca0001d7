// Material constructors and named presets, for built-in scenes and scene loaders.
#pragma once
#include <string>

#include "scene/scene.h"

namespace tide {
SceneMaterial lambert(const std::string& name, glm::vec3 albedo,
                      glm::vec3 emission = glm::vec3(0.0f));
SceneMaterial mirror(const std::string& name, glm::vec3 tint = glm::vec3(1.0f));
SceneMaterial dielectric(const std::string& name, float ior);
// Mitsuba's thindielectric: a thin slab of relative index ior (brdf_thin.h).
SceneMaterial thin_dielectric(const std::string& name, float ior);
// Modified Phong; kd + ks <= 1 per channel for energy conservation.
SceneMaterial phong(const std::string& name, glm::vec3 kd, glm::vec3 ks, float exponent);

// A metal's Fresnel data: the Schlick F0 of the lecture (Bikker, "BRDFs", docs/brdfs.md) and
// an RGB complex index (eta, k).
struct Metal {
    glm::vec3 f0, eta, k;
};
// "iron", "copper", "gold", "aluminium", "silver"; throws tide::Error for other names.
Metal metal(const std::string& name);
// The normal-incidence reflectance of a conductor of index eta + i k, per channel.
glm::vec3 conductor_f0(glm::vec3 eta, glm::vec3 k);
// A smooth conductor (Mitsuba's conductor): a mirror whose reflectance is the exact conductor
// Fresnel term of `metal` at the angle, times `tint` (specular_reflectance).
SceneMaterial conductor_mirror(const std::string& name, const Metal& metal, glm::vec3 tint);

// Blinn-Phong microfacet with Cook-Torrance G; Schlick F with the metal's F0, or the exact
// conductor Fresnel when `exact_fresnel`.
SceneMaterial blinn_phong(const std::string& name, const Metal& m, float exponent,
                          bool exact_fresnel = false);
// GGX (or Beckmann) conductor with exact Fresnel, roughness (ax, ay).
SceneMaterial rough_conductor(const std::string& name, const Metal& m, float ax, float ay,
                              bool beckmann = false);
// Mitsuba's roughdielectric: GGX (or Beckmann) reflection and refraction of relative index ior
// (inside over outside), roughness (ax, ay), reflection tinted by `reflectance` and refraction
// by `transmittance` (brdf_rough_dielectric.h).
SceneMaterial rough_dielectric(const std::string& name, float ior, float ax, float ay,
                               bool beckmann = false, glm::vec3 reflectance = glm::vec3(1.0f),
                               glm::vec3 transmittance = glm::vec3(1.0f));
SceneMaterial plastic(const std::string& name, glm::vec3 kd, float ior);
// Mitsuba's roughplastic: isotropic GGX (or Beckmann) coat, its transmittance tabulated.
SceneMaterial rough_plastic(const std::string& name, glm::vec3 kd, float ior, float alpha,
                            bool beckmann = false);

// Mitsuba's principled, its parameters and their defaults (eta 1.5 is specular 0.5).
struct Principled {
    glm::vec3 base_color{0.5f};
    float roughness = 0.5f, anisotropic = 0.0f, metallic = 0.0f, spec_trans = 0.0f;
    float eta = 1.5f, spec_tint = 0.0f, sheen = 0.0f, sheen_tint = 0.0f, flatness = 0.0f;
    float clearcoat = 0.0f, clearcoat_gloss = 0.0f;
    float rate_specular = 1.0f, rate_clearcoat = 1.0f, rate_diffuse = 1.0f;  // lobe sampling
    // principledthin's own: diffuse transmission (0 to 2) and its lobes' sampling rates (its
    // specular reflection's is rate_specular, its diffuse reflection's rate_diffuse).
    float diff_trans = 0.0f, rate_transmit = 1.0f, rate_diff_trans = 1.0f;
};
// Mitsuba's index of a principled `specular`: 2 / (1 - sqrt(0.08 specular)) - 1.
float principled_eta(float specular);
// The material (brdf_principled.h): transmissive (TIDE_BRDF_PRINCIPLED_TRANS) where
// (1 - metallic) spec_trans > 0, the GGX roughness from roughness and anisotropic as Mitsuba
// maps them.
SceneMaterial principled(const std::string& name, const Principled& p);
// Mitsuba's principledthin (metallic and the clearcoat are not its parameters): a transmissive
// sheet, its transmission's roughness scaled by 0.65 eta - 0.35.
SceneMaterial principled_thin(const std::string& name, const Principled& p);
}  // namespace tide
