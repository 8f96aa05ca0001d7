#include "scene/mitsuba_loader.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <glm/gtc/matrix_inverse.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

#include "cl/stage.h"  // brdf_transmissive
#include "error.h"
#include "scene/materials.h"
#include "scene/mitsuba_objects.h"
#include "scene/mitsuba_plugins.h"
#include "scene/mitsuba_xml.h"
#include "scene/mesh.h"
#include "scene/obj_loader.h"
#include "scene/ply_loader.h"
#include "scene/serialized_loader.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

// The scene-level structure (includes, ids and references), the BSDFs and the shapes; values,
// documents and property bookkeeping come from XmlReader, the sensor, emitters and textures
// from mitsuba_objects.h.
class Parser : public XmlReader {
  public:
    Parser(const std::string& path, const std::map<std::string, std::string>& defines)
        : XmlReader(path, defines) {}

    Scene parse() {
        pugi::xml_node root = load(path_);
        if (std::string(root.name()) != "scene") throw Error(path_ + ": no <scene> element");
        if (!root.attribute("version")) throw fail(root, "the version attribute is missing");
        std::error_code ec;
        including_.push_back(fs::weakly_canonical(path_, ec).string());
        scene_.max_depth = UINT32_MAX;  // Mitsuba's path integrator, with or without <integrator>
        scene_.normal_rule = NormalRule::Mitsuba;  // shaded as Mitsuba renders it
        for (pugi::xml_node c : root.children()) scene_child(c);
        if (scene_.triangles.empty() && scene_.spheres.empty())
            throw Error(path_ + ": the scene has no shapes");
        finish_aov();
        scene_.name = fs::path(path_).filename().string();
        return scene_;
    }

  private:
    void scene_child(pugi::xml_node n) {
        if (n.type() != pugi::node_element) return;
        std::string tag = n.name();
        if (tag == "default") return;  // collected by load()
        if (tag == "include") {
            include(n);
        } else if (tag == "path") {
            add_search_path(n);
        } else if (tag == "integrator") {
            integrator(n);
        } else if (tag == "sensor") {
            if (sensors_++) throw fail(n, "a second <sensor> (Tide renders one)");
            read_sensor(*this, n, scene_);
        } else if (tag == "shape") {
            shape(n);
            check_read(n);
        } else if (tag == "bsdf") {
            bsdf_sides(n);  // with an id, for later references
        } else if (tag == "texture") {
            if (!n.attribute("id")) throw fail(n, "a texture outside a bsdf needs an id");
            define_texture(n);
        } else if (tag == "emitter") {
            if (attr(n, "type") == "area") throw fail(n, "an area emitter belongs in a <shape>");
            read_emitter(*this, n, scene_);
        } else {
            throw fail(n, "unsupported element <" + tag + ">");
        }
    }

    // <include filename>: the included file's <scene> children (or its root element) take the
    // include's place. The file is found relative to the including file, else to the scene
    // file (Mitsuba's resolver); a file that includes itself, directly or not, is an error.
    void include(pugi::xml_node n) {
        std::string name = attr(n, "filename");
        if (name.empty()) throw fail(n, "the filename attribute is missing");
        for (pugi::xml_attribute a : n.attributes())
            if (std::string(a.name()) != "filename")
                throw fail(n, std::string("unsupported attribute ") + a.name());
        std::string file = resolve(n, name);
        if (file.empty()) throw fail(n, "included file " + name + " not found");
        std::error_code ec;
        std::string canon = fs::weakly_canonical(file, ec).string();
        for (const std::string& f : including_)
            if (f == canon) {
                std::string chain;
                for (const std::string& g : including_) chain += g + " -> ";
                throw fail(n, "include cycle: " + chain + canon);
            }
        pugi::xml_node root = load(file, n);
        including_.push_back(canon);
        if (std::string(root.name()) == "scene") {
            for (pugi::xml_node c : root.children()) scene_child(c);
        } else {
            scene_child(root);
        }
        including_.pop_back();
    }

    // path, and direct: Mitsuba's direct illumination (emitters seen directly, one light
    // sample and one BSDF sample combined by MIS at the first hit) is the expectation of the
    // path integrator stopped at depth 2; its sample counts change the noise, not the image.
    void integrator(pugi::xml_node n) {
        std::string type = attr(n, "type");
        if (!find_plugin("integrator", type))
            throw fail(n, "unsupported integrator '" + type +
                              "' (Tide renders: " + plugin_types("integrator") + ")");
        if (type == "moment") return moment(n);
        if (type == "aov") return aov(n);
        scene_.hide_emitters = get_bool(n, "hide_emitters", false);
        if (type == "direct") {
            int shading = get_int(n, "shading_samples", 1);
            int emitter = get_int(n, "emitter_samples", shading);
            int bsdf = get_int(n, "bsdf_samples", shading);
            if (emitter < 1 || bsdf < 1)
                throw fail(n,
                           "direct: emitter_samples and bsdf_samples of 0 are not supported "
                           "(Tide combines both kinds of sample)");
            scene_.max_depth = 2;
            scene_.direct_integrator = true;
            check_read(n);
            return;
        }
        int md = get_int(n, "max_depth", -1), rr = get_int(n, "rr_depth", 0);
        if (md < -1 || rr < 0) throw fail(n, "max_depth must be >= -1 and rr_depth >= 0");
        scene_.max_depth = md == -1 ? UINT32_MAX : static_cast<uint32_t>(md);
        scene_.rr_depth = static_cast<uint32_t>(rr);
        check_read(n);
    }

    // moment: the nested integrator renders the image, and the EXR gets its first and second
    // moments as layers named as Mitsuba names them (docs/numerics.md, "The moment integrator").
    void moment(pugi::xml_node n) {
        pugi::xml_node inner = one_nested(
            n, "integrator", "moment with a second nested integrator (Tide renders one)");
        if (attr(inner, "type") == "moment") throw fail(inner, "a moment inside a moment");
        if (attr(inner, "type") == "aov")
            throw fail(inner,
                       "an aov inside a moment is not supported (the second moments of "
                       "its layers)");
        integrator(inner);
        // Mitsuba names an unnamed nested object by its position among the arguments.
        scene_.moment = inner.attribute("name") ? attr(inner, "name") : "_arg_0";
        check_read(n);
    }

    // aov: Mitsuba's arbitrary output variables (docs/numerics.md, "The aov integrator"): the
    // layers of the aovs string, and at most one nested integrator, which renders the image
    // and its layer; without one the image is black (traced to the first hit only).
    void aov(pugi::xml_node n) {
        try {
            scene_.aov.layers = parse_aov_spec(get_string(n, "aovs", ""));
        } catch (const std::invalid_argument& e) {
            throw fail(prop(n, "aovs"), std::string("aovs: ") + e.what());
        }
        pugi::xml_node inner = n.child("integrator");
        if (inner) {
            inner = one_nested(n, "integrator",
                               "aov with a second nested integrator (Tide renders one image)");
            const std::string type = attr(inner, "type");
            if (type == "moment" || type == "aov")
                throw fail(inner, "a " + type + " inside an aov is not supported");
            integrator(inner);
            scene_.aov.nested = true;
            // Mitsuba names an unnamed nested object by its position among the arguments.
            scene_.aov.nested_name = inner.attribute("name") ? attr(inner, "name") : "_arg_0";
            aov_path_ = type == "path";
        } else {
            scene_.max_depth = 1;  // emitters only, and hidden: a black image
            scene_.hide_emitters = true;
        }
        scene_.aov.on = true;
        aov_node_ = n;
        if (scene_.aov.layers.empty() && !scene_.aov.nested)
            warn(n, n, "no AOVs and no nested integrator: a black image (as Mitsuba's)");
        check_read(n);
    }

    // After the whole file: the nested path integrator's alpha is 1 where an environment is
    // seen (Mitsuba's), and instances have no shape and primitive indices of their own yet.
    // dp_du and dp_dv are the triangles' (and spheres'): Mitsuba's disk and cylinder are
    // analytic shapes, whose derivatives Tide's triangles only approximate.
    void finish_aov() {
        if (!scene_.aov.present()) return;
        scene_.aov.alpha_one = aov_path_ && scene_.environment.present && !scene_.hide_emitters;
        for (const AovLayer& l : scene_.aov.layers) {
            if (instance_ && (l.type == "shape_index" || l.type == "prim_index"))
                throw fail(instance_,
                           "the aov type " + l.type + " with instances is not supported");
            const bool partials = l.type == "duv_dx" || l.type == "duv_dy";
            if (partials &&
                (scene_.camera.ortho_half_width > 0.0f || scene_.camera.lens_radius > 0.0f))
                throw fail(aov_node_, "the aov type " + l.type +
                                          " is supported with the perspective sensor only (its "
                                          "ray differentials)");
            if (tessellated_ && (partials || l.type == "dp_du" || l.type == "dp_dv"))
                throw fail(tessellated_, "the aov type " + l.type + " on a " +
                                             attr(tessellated_, "type") +
                                             " is not supported (Tide's is triangles, "
                                             "Mitsuba's analytic)");
        }
    }

    // Ids name bsdfs and textures in one namespace, as in Mitsuba.
    void define_id(pugi::xml_node n) {
        std::string id = attr(n, "id");
        if (!ids_.insert(id).second) throw fail(n, "id '" + id + "' is defined twice");
    }

    // A texture read and kept by id; it enters Scene::textures when first used.
    void define_texture(pugi::xml_node n) {
        define_id(n);
        textures_[attr(n, "id")] = {read_texture(*this, n), -1};
    }

    int32_t use_texture(const std::string& id) {
        Texture& t = textures_.at(id);
        if (t.index < 0) {
            t.index = static_cast<int32_t>(scene_.textures.size());
            scene_.textures.push_back(t.tex);
        }
        return t.index;
    }

    // A texture property p (a nested <texture> or a <ref> to one) as an index into
    // Scene::textures; *t gets the texture.
    int32_t texture_of(pugi::xml_node p, const SceneTexture** t) {
        std::string id = attr(p, "id");
        if (std::string(p.name()) == "ref") {
            if (!textures_.count(id)) throw fail(p, "no texture with id '" + id + "'");
            *t = &textures_[id].tex;
            return use_texture(id);
        }
        SceneTexture tex = read_texture(*this, p);
        if (p.attribute("id")) {  // nested, and named for later references too
            define_id(p);
            textures_[id] = {tex, -1};
            *t = &textures_[id].tex;
            return use_texture(id);
        }
        scene_.textures.push_back(tex);
        *t = &scene_.textures.back();
        return static_cast<int32_t>(scene_.textures.size() - 1);
    }

    // A BSDF colour (or with `use` Emission an area emitter's radiance) that may be textured:
    // a nested <texture name=...>, a <ref name=... id=...> to a texture, or a colour. For a
    // texture, `tex` is its index and the colour returned is the texture's maximum per channel
    // (which the energy checks use).
    glm::vec3 texturable(pugi::xml_node n, const char* name, glm::vec3 def, int32_t& tex,
                         ColorUse use = ColorUse::Reflectance) {
        pugi::xml_node p = prop(n, name);
        std::string tag = p ? p.name() : "";
        if (tag != "texture" && tag != "ref") return get_rgb(n, name, def, use);
        const SceneTexture* t = nullptr;
        tex = texture_of(p, &t);
        if (use == ColorUse::Emission)
            check_radiance(*this, p, *t);
        else
            check_reflectance(*this, p, *t);
        return texture_max(*t);
    }

    // A shape's BSDF: one material, or Mitsuba's twosided with two BSDFs, the first on the
    // side of the winding normal and the second behind it (kernels/shared/extend_path.h).
    struct Sides {
        SceneMaterial front;
        std::optional<SceneMaterial> back;
    };
    bool two_bsdfs(pugi::xml_node n) const {
        return attr(n, "type") == "twosided" && n.child("bsdf").next_sibling("bsdf");
    }
    // A <bsdf> that a shape uses or an id names: a twosided with two BSDFs, else bsdf(n).
    Sides bsdf_sides(pugi::xml_node n) {
        if (!two_bsdfs(n)) return {bsdf(n), std::nullopt};
        if (n.attribute("id")) define_id(n);
        pugi::xml_node front = n.child("bsdf"), back = front.next_sibling("bsdf");
        if (back.next_sibling("bsdf"))
            throw fail(back.next_sibling("bsdf"), "twosided takes two bsdfs at most");
        mark_read(front);
        mark_read(back);
        Sides sides{twosided_side(front, bsdf(front)), twosided_side(back, bsdf(back))};
        for (const SceneMaterial& m : {sides.front, *sides.back})
            if (any_leaf(m, perturbs))
                throw fail(
                    n, "twosided with two BSDFs around a normalmap or bumpmap is not supported");
        check_read(n);
        if (n.attribute("id")) bsdfs_[attr(n, "id")] = sides;
        return sides;
    }
    // The BSDF of one side of a twosided (read from `inner`): opaque, no mask, and shading
    // the side it is seen from.
    SceneMaterial twosided_side(pugi::xml_node inner, SceneMaterial m) {
        for (SceneMaterial& c : m.blend) c = twosided_side(inner, c);  // a blend's components
        if (m.is_blend()) return m;
        if (brdf_transmissive(m.type))
            throw fail(inner, "twosided wraps opaque BSDFs only (as in Mitsuba)");
        if (masked(m))
            throw fail(inner,
                       "twosided around a null or mask is not supported (put the "
                       "twosided inside the mask)");
        if (m.flags & TIDE_BRDF_F_TWOSIDED_INSIDE)
            throw fail(inner, "twosided around a map around a twosided is not supported");
        m.flags &= ~TIDE_BRDF_F_ONE_SIDED;
        return m;
    }

    SceneMaterial bsdf(pugi::xml_node n) {
        std::string type = attr(n, "type");
        SceneMaterial m;
        std::string name = n.attribute("id") ? attr(n, "id") : type;
        if (two_bsdfs(n))
            throw fail(
                n, "twosided with two BSDFs is supported on a shape, not nested in another bsdf");
        if (n.attribute("id")) define_id(n);
        if (type == "twosided") {
            // Mitsuba's twosided: the nested opaque BSDF on both sides.
            pugi::xml_node inner;
            m = nested_bsdf(n, inner);
            m = twosided_side(inner, m);
        } else if (type == "null") {
            // Never scatters: every hit is crossed (kernels/shared/mask.h).
            m = lambert(name, glm::vec3(0.0f));
            m.opacity = 0.0f;
        } else if (type == "mask") {
            pugi::xml_node inner;
            m = nested_bsdf(n, inner);
            // Around a normalmap or bumpmap too: a crossing goes straight on whatever the
            // perturbed frame (TIDE_MASK_PERTURB, kernels/shared/shade_path.h).
            if (masked(m)) throw fail(inner, "a null or mask inside a mask is not supported");
            int32_t tex = -1;
            float opacity = scalar(n, "opacity", 0.5f, tex, "an opacity");
            for_leaves(m, [&](SceneMaterial& l) {  // around a blend: each of its components
                l.opacity = opacity;
                l.opacity_tex = tex;
            });
        } else if (type == "blendbsdf") {
            m = blend_bsdf(n, name);
        } else if (type == "normalmap" || type == "bumpmap") {
            m = perturbed(n, type);
            m.name = name;
        } else if (type == "diffuse") {
            int32_t tex = -1;
            m = lambert(name, texturable(n, "reflectance", glm::vec3(0.5f), tex));
            m.albedo_tex = tex;
        } else if (type == "conductor") {
            int32_t tex = -1;
            glm::vec3 ks = texturable(n, "specular_reflectance", glm::vec3(1.0f), tex);
            // "none" (eta 0, k 1) reflects everything at every angle: a plain mirror.
            Metal c = conductor_index(n);
            bool perfect = c.eta == glm::vec3(0.0f) && c.k == glm::vec3(1.0f);
            m = perfect ? mirror(name, ks) : conductor_mirror(name, c, ks);
            m.specular_tex = tex;
        } else if (type == "roughconductor") {
            bool beckmann = is_beckmann(n);
            Roughness au, av;
            roughness(n, au, av);
            m = rough_conductor(name, conductor_index(n), au.value, av.value, beckmann);
            m.alpha_x_tex = au.tex;
            m.alpha_y_tex = av.tex;
        } else if (type == "dielectric" || type == "thindielectric") {
            float ii = get_ior(n, "int_ior", 1.5046f), ei = get_ior(n, "ext_ior", 1.000277f);
            if (!(ii > 0.0f && ei > 0.0f)) throw fail(n, "indices of refraction must be positive");
            m = type == "dielectric" ? dielectric(name, ii / ei) : thin_dielectric(name, ii / ei);
        } else if (type == "roughdielectric") {
            // Mitsuba's defaults: bk7 in air, Beckmann, alpha 0.1; sample_visible changes the
            // noise only (Tide always samples visible normals).
            float ii = get_ior(n, "int_ior", 1.5046f), ei = get_ior(n, "ext_ior", 1.000277f);
            if (!(ii > 0.0f && ei > 0.0f) || ii == ei)
                throw fail(n, "indices of refraction must be positive and differ (as in Mitsuba)");
            bool beckmann = is_beckmann(n);
            get_bool(n, "sample_visible", true);
            Roughness au, av;
            roughness(n, au, av);
            int32_t ks_tex = -1, kt_tex = -1;
            glm::vec3 ks = texturable(n, "specular_reflectance", glm::vec3(1.0f), ks_tex);
            glm::vec3 kt = texturable(n, "specular_transmittance", glm::vec3(1.0f), kt_tex);
            m = rough_dielectric(name, ii / ei, au.value, av.value, beckmann, ks, kt);
            m.alpha_x_tex = au.tex;
            m.alpha_y_tex = av.tex;
            m.specular_tex = ks_tex;
            m.albedo_tex = kt_tex;  // the transmittance is the model's kd
        } else if (type == "plastic" || type == "roughplastic") {
            int32_t tex = -1;
            glm::vec3 kd = texturable(n, "diffuse_reflectance", glm::vec3(0.5f), tex);
            float ii = get_ior(n, "int_ior", 1.49f), ei = get_ior(n, "ext_ior", 1.000277f);
            if (!(ii > 0.0f && ei > 0.0f)) throw fail(n, "indices of refraction must be positive");
            if (type == "plastic") {
                m = plastic(name, kd, ii / ei);
            } else {
                bool beckmann = is_beckmann(n);
                if (given(n, "alpha_u") || given(n, "alpha_v"))
                    throw fail(n, "roughplastic is isotropic (as in Mitsuba): give alpha");
                float alpha = get_float(n, "alpha", 0.1f);
                if (!(alpha > 0.0f)) throw fail(n, "alpha must be positive");
                m = rough_plastic(name, kd, ii / ei, alpha, beckmann);
            }
            if (get_bool(n, "nonlinear", false)) m.flags |= TIDE_BRDF_F_NONLINEAR;
            m.albedo_tex = tex;
        } else if (type == "phong") {
            int32_t kd_tex = -1, ks_tex = -1;
            glm::vec3 kd = texturable(n, "diffuse_reflectance", glm::vec3(0.5f), kd_tex);
            glm::vec3 ks = texturable(n, "specular_reflectance", glm::vec3(0.2f), ks_tex);
            glm::vec3 sum = kd + ks;  // texture maxima: conservative
            if (glm::max(sum.r, glm::max(sum.g, sum.b)) > 1.0f + 1e-6f)
                throw fail(n, "diffuse_reflectance + specular_reflectance above 1 creates energy");
            float e = get_float(n, "exponent", 30.0f);
            if (!(e > 0.0f)) throw fail(n, "exponent must be positive");
            m = phong(name, kd, ks, e);
            m.albedo_tex = kd_tex;
            m.specular_tex = ks_tex;
        } else if (type == "principled" || type == "principledthin") {
            m = principled_bsdf(n, name, type == "principledthin");
        } else if (type == "blinnphong") {
            float e = get_float(n, "exponent", 50.0f);
            if (!(e > 0.0f)) throw fail(n, "exponent must be positive");
            m = blinn_phong(name, metal_named(n), e);
        } else {
            throw fail(
                n, "unsupported bsdf '" + type + "' (Tide reads: " + plugin_types("bsdf") + ")");
        }
        if (glm::max(m.albedo.r, glm::max(m.albedo.g, m.albedo.b)) > 1.0f)
            throw fail(n, "reflectance above 1 creates energy");
        if (one_sided(type)) m.flags |= TIDE_BRDF_F_ONE_SIDED;
        check_read(n);
        if (n.attribute("id")) bsdfs_[attr(n, "id")] = {m, std::nullopt};
        return m;
    }
    // Mitsuba's principled and principledthin (docs/brdfs.md, "Principled", "Principled
    // thin"): constant weights in [0, 1], a base colour that may be textured, as Mitsuba reads
    // them; the parameters both have here, the others in principled_bsdf and thin_bsdf.
    SceneMaterial principled_bsdf(pugi::xml_node n, const std::string& name, bool thin) {
        Principled p;
        int32_t tex = -1;
        p.base_color = texturable(n, "base_color", p.base_color, tex);
        p.roughness = unit_float(n, "roughness", p.roughness);
        p.anisotropic = unit_float(n, "anisotropic", 0.0f);
        p.spec_trans = unit_float(n, "spec_trans", 0.0f);
        p.spec_tint = unit_float(n, "spec_tint", 0.0f);
        p.sheen = unit_float(n, "sheen", 0.0f);
        p.sheen_tint = unit_float(n, "sheen_tint", 0.0f);
        p.flatness = unit_float(n, "flatness", 0.0f);
        p.rate_diffuse = sampling_rate(n, "diffuse_reflectance_sampling_rate");
        SceneMaterial m = thin ? thin_bsdf(n, name, p) : opaque_bsdf(n, name, p);
        m.albedo_tex = tex;
        return m;
    }
    // principled's own: metallic, clearcoat, eta or specular (not both), its sampling rates.
    SceneMaterial opaque_bsdf(pugi::xml_node n, const std::string& name, Principled& p) {
        p.metallic = unit_float(n, "metallic", 0.0f);
        p.clearcoat = unit_float(n, "clearcoat", 0.0f);
        p.clearcoat_gloss = unit_float(n, "clearcoat_gloss", 0.0f);
        // Mitsuba moves an index of 1 (or a specular of 0) off that value when light may pass.
        bool transmits = p.spec_trans > 0.0f;
        if (given(n, "eta") && given(n, "specular"))
            throw fail(n, "principled takes eta or specular, not both (as in Mitsuba)");
        if (given(n, "eta")) {
            p.eta = positive_float(n, "eta", 1.5f);
            if (transmits && p.eta == 1.0f) p.eta = 1.001f;
        } else {
            float s = unit_float(n, "specular", 0.5f);
            p.eta = principled_eta(transmits && s == 0.0f ? 1e-3f : s);
        }
        p.rate_clearcoat = sampling_rate(n, "clearcoat_sampling_rate");
        p.rate_specular = sampling_rate(n, "main_specular_sampling_rate");
        if (!(p.rate_specular > 0.0f))
            throw fail(prop(n, "main_specular_sampling_rate"),
                       "main_specular_sampling_rate must be positive");
        SceneMaterial m = principled(name, p);
        // Opaque without transmission: black from behind, as Mitsuba's principled there.
        if (!brdf_transmissive(m.type)) m.flags |= TIDE_BRDF_F_ONE_SIDED;
        return m;
    }
    // principledthin's own: eta, diff_trans (0 to 2), its sampling rates.
    SceneMaterial thin_bsdf(pugi::xml_node n, const std::string& name, Principled& p) {
        p.eta = positive_float(n, "eta", 1.5f);
        p.diff_trans = unit_float(n, "diff_trans", 0.0f, 2.0f);
        p.rate_specular = sampling_rate(n, "specular_reflectance_sampling_rate");
        p.rate_transmit = sampling_rate(n, "specular_transmittance_sampling_rate");
        p.rate_diff_trans = sampling_rate(n, "diffuse_transmittance_sampling_rate");
        float d = 0.5f * p.diff_trans, t = p.spec_trans;
        if (!(t * (p.rate_specular + p.rate_transmit) +
                  (1.0f - t) * ((1.0f - d) * p.rate_diffuse + d * p.rate_diff_trans) >
              0.0f))
            throw fail(n, "the sampling rates leave no lobe to sample");
        return principled_thin(name, p);
    }
    // A float in [0, hi] (1 or 2), a positive float, a sampling rate (not negative).
    float unit_float(pugi::xml_node n, const char* key, float def, float hi = 1.0f) const {
        float v = get_float(n, key, def);
        if (!(v >= 0.0f && v <= hi))
            throw fail(prop(n, key),
                       std::string(key) + " must be in [0, " + (hi == 1.0f ? "1" : "2") + "]");
        return v;
    }
    float positive_float(pugi::xml_node n, const char* key, float def) const {
        float v = get_float(n, key, def);
        if (!(v > 0.0f)) throw fail(prop(n, key), std::string(key) + " must be positive");
        return v;
    }
    float sampling_rate(pugi::xml_node n, const char* key) const {
        float v = get_float(n, key, 1.0f);
        if (!(v >= 0.0f)) throw fail(prop(n, key), std::string(key) + " must not be negative");
        return v;
    }
    // The one child <tag> of n, marked read: an error at n without one, and at the second
    // one (saying `second`) when there are more.
    pugi::xml_node one_nested(pugi::xml_node n, const char* tag, const std::string& second) {
        pugi::xml_node inner = n.child(tag);
        if (!inner) throw fail(n, attr(n, "type") + " needs a nested <" + tag + ">");
        if (inner.next_sibling(tag)) throw fail(inner.next_sibling(tag), second);
        mark_read(inner);
        return inner;
    }
    // The one nested <bsdf> of a twosided, mask, normalmap or bumpmap (`inner` gets its node).
    SceneMaterial nested_bsdf(pugi::xml_node n, pugi::xml_node& inner) {
        const std::string type = attr(n, "type");
        inner = one_nested(n, "bsdf", type + " takes one nested bsdf");
        return bsdf(inner);
    }
    // A grey copy of texture `tex` for a float parameter (Mitsuba's scalar lookup: a bitmap's
    // luminance, a checkerboard's channel means, exchanged): its index in Scene::textures.
    int32_t grey_copy(int32_t tex, pugi::xml_node at, const std::string& what) {
        colour_only(*this, at, scene_.textures[tex], what);
        scene_.textures.push_back(scalar_texture(scene_.textures[tex]));
        return static_cast<int32_t>(scene_.textures.size() - 1);
    }
    // A microfacet roughness: a positive float, or a texture (`tex` its grey copy, `value` its
    // largest value, for the host's checks; kernels/shared/shade_common.h looks it up).
    struct Roughness {
        float value = 0.1f;
        int32_t tex = -1;
    };
    Roughness roughness_param(pugi::xml_node n, const char* name, Roughness def) {
        pugi::xml_node p = prop(n, name);
        std::string tag = p ? p.name() : "";
        if (tag != "texture" && tag != "ref") {
            def.value = get_float(n, name, def.value);
            if (p) def.tex = -1;
            if (!(def.value > 0.0f)) throw fail(p ? p : n, "alpha must be positive");
            return def;
        }
        const SceneTexture* t = nullptr;
        Roughness r;
        r.tex = grey_copy(texture_of(p, &t), p, "a roughness");
        r.value = texture_max(scene_.textures[r.tex]).r;
        if (!(r.value > 0.0f)) throw fail(p, "alpha must be positive");
        return r;
    }
    // Mitsuba's alpha, alpha_u and alpha_v (each a float or a texture; alpha_u and alpha_v
    // default to alpha, 0.1 by default).
    void roughness(pugi::xml_node n, Roughness& u, Roughness& v) {
        Roughness a = roughness_param(n, "alpha", Roughness{});
        u = roughness_param(n, "alpha_u", a);
        v = roughness_param(n, "alpha_v", a);
    }
    static bool masked(const SceneMaterial& m) {
        return any_leaf(
            m, [](const SceneMaterial& l) { return l.opacity < 1.0f || l.opacity_tex >= 0; });
    }
    static bool perturbs(const SceneMaterial& m) {
        return (m.flags & (TIDE_BRDF_F_NORMAL_MAP | TIDE_BRDF_F_BUMP_MAP)) != 0u;
    }
    // Whether `pred` holds for m, or for a blend for one of its components (at any depth).
    template <typename Pred>
    static bool any_leaf(const SceneMaterial& m, const Pred& pred) {
        if (!m.is_blend()) return pred(m);
        return any_leaf(m.blend[0], pred) || any_leaf(m.blend[1], pred);
    }
    // Applies f to m, or for a blend to each of its components (at any depth).
    template <typename F>
    static void for_leaves(SceneMaterial& m, const F& f) {
        if (!m.is_blend()) return f(m);
        for (SceneMaterial& c : m.blend) for_leaves(c, f);
    }
    // A scalar that may be textured, as Mitsuba reads one: a float (an rgb: its channel mean)
    // in [0, 1], or a texture, whose grey copy (scalar_texture) `tex` gets; a mask's opacity,
    // a blend's weight.
    float scalar(pugi::xml_node n, const char* key, float def, int32_t& tex,
                 const std::string& what) {
        int32_t t = -1;
        glm::vec3 a = texturable(n, key, glm::vec3(def), t);
        if (t >= 0) tex = grey_copy(t, prop(n, key), what);
        return (a.r + a.g + a.b) / 3.0f;
    }
    // Whether Mitsuba's blend of a and b weights a delta sample of a with b's density in that
    // direction (docs/brdfs.md, "blendbsdf"): a has a delta lobe (a mask's crossing straight
    // on: one where b transmits) and b a smooth lobe.
    static bool mitsuba_mixes_delta(const SceneMaterial& a, const SceneMaterial& b) {
        auto delta = [](const SceneMaterial& l) {
            return !brdf_smooth(l.type) || l.type == TIDE_BRDF_PLASTIC;
        };
        auto smooth = [](const SceneMaterial& l) {  // a null has no lobe at all
            return brdf_smooth(l.type) && (l.opacity > 0.0f || l.opacity_tex >= 0);
        };
        auto through = [](const SceneMaterial& l) {
            return brdf_smooth(l.type) && brdf_transmissive(l.type);
        };
        return (any_leaf(a, delta) && any_leaf(b, smooth)) || (masked(a) && any_leaf(b, through));
    }
    // Mitsuba's blendbsdf (docs/brdfs.md, "blendbsdf"): two nested bsdfs of any kind, the
    // second weighted by `weight` (required, as in Mitsuba) and the first by 1 - weight. It
    // takes its first component's type, which the sort keys see (it is never shaded).
    SceneMaterial blend_bsdf(pugi::xml_node n, const std::string& name) {
        SceneMaterial m;
        for (pugi::xml_node c : n.children("bsdf")) {
            if (m.blend.size() == 2) throw fail(c, "blendbsdf takes two nested bsdfs, not more");
            mark_read(c);
            m.blend.push_back(bsdf(c));
        }
        if (m.blend.size() != 2) throw fail(n, "blendbsdf needs two nested bsdfs");
        if (mitsuba_mixes_delta(m.blend[0], m.blend[1]) ||
            mitsuba_mixes_delta(m.blend[1], m.blend[0]))
            throw fail(
                n,
                "blendbsdf of a bsdf with a delta lobe (conductor, dielectric, "
                "thindielectric, plastic, a mask's crossing) and one with a smooth lobe there "
                "is not supported: Mitsuba weights the delta sample with the other's density "
                "(docs/brdfs.md, \"blendbsdf\")");
        if (!prop(n, "weight")) throw fail(n, "blendbsdf needs a weight (as in Mitsuba)");
        m.blend_weight = scalar(n, "weight", 0.5f, m.blend_tex, "a blend's weight");
        m.name = name;
        m.type = m.blend[0].type;
        return m;
    }
    // Mitsuba's normalmap and bumpmap: the one nested opaque BSDF, its frame turned by a normal
    // from a texture (kernels/shared/perturb.h; docs/numerics.md, "Normal and bump maps"): the
    // normalmap's texture `normalmap`, or the bumpmap's one nested texture (of any name, or a
    // <ref> to one) and its scale.
    SceneMaterial perturbed(pugi::xml_node n, const std::string& type) {
        pugi::xml_node inner;
        SceneMaterial m = nested_bsdf(n, inner);
        if (m.is_blend())
            throw fail(inner, type + " around a blendbsdf is not supported (put the " + type +
                                  " inside the blend)");
        if (masked(m)) throw fail(inner, type + " around a null or mask is not supported yet");
        if (m.flags & (TIDE_BRDF_F_NORMAL_MAP | TIDE_BRDF_F_BUMP_MAP))
            throw fail(inner, "a normalmap or bumpmap inside another is not supported");
        if (brdf_transmissive(m.type))
            throw fail(inner, type + " around a transmissive BSDF is not supported");
        if (attr(inner, "type") == "twosided") m.flags |= TIDE_BRDF_F_TWOSIDED_INSIDE;
        pugi::xml_node tex = type == "normalmap" ? prop(n, "normalmap") : bump_texture(n);
        std::string tag = tex ? tex.name() : "";
        if (tag != "texture" && tag != "ref")
            throw fail(tex ? tex : n, type == "normalmap"
                                          ? "normalmap needs the texture 'normalmap'"
                                          : "bumpmap needs a nested texture");
        const SceneTexture* t = nullptr;
        m.map_tex = texture_of(tex, &t);
        colour_only(*this, tex, *t, "a " + type);
        if (type == "bumpmap") {
            if (t->kind != SceneTexture::Bitmap)
                throw fail(tex,
                           "bumpmap needs a bitmap (Mitsuba has no gradient of a " + t->name + ")");
            m.bump_scale = get_float(n, "scale", 1.0f);
        }
        m.flags |= type == "normalmap" ? TIDE_BRDF_F_NORMAL_MAP : TIDE_BRDF_F_BUMP_MAP;
        if (!get_bool(n, "flip_invalid_normals", true)) m.flags |= TIDE_BRDF_F_NO_FLIP;
        if (!get_bool(n, "use_shadowing_function", true)) m.flags |= TIDE_BRDF_F_NO_SHADOWING;
        return m;
    }
    // The bumpmap's texture: its one <texture> child or <ref> to a texture (marked read).
    pugi::xml_node bump_texture(pugi::xml_node n) {
        pugi::xml_node found;
        for (pugi::xml_node c : n.children()) {
            std::string tag = c.name();
            if (tag != "texture" && tag != "ref") continue;
            if (tag == "ref" && !textures_.count(attr(c, "id")))
                throw fail(c, "no texture with id '" + attr(c, "id") +
                                  "' (a nested bsdf must be nested, not referenced)");
            if (found) throw fail(c, "bumpmap takes one texture");
            found = c;
            mark_read(c);
        }
        return found;
    }
    // Mitsuba's opaque BSDFs reflect on the side of the winding normal only, unless wrapped in
    // twosided (Tide's own phong and blinnphong are two-sided, as Tide's other scenes).
    static bool one_sided(const std::string& type) {
        return type == "diffuse" || type == "conductor" || type == "roughconductor" ||
               type == "plastic" || type == "roughplastic";
    }
    // A microfacet distribution as Mitsuba reads it: beckmann (the default) or ggx.
    bool is_beckmann(pugi::xml_node n) const {
        std::string dist = get_string(n, "distribution", "beckmann");
        if (dist != "beckmann" && dist != "ggx")
            throw fail(n, "distribution must be beckmann or ggx");
        return dist == "beckmann";
    }
    // A conductor's complex index of refraction as Mitsuba's conductor and roughconductor read
    // it: eta and k (rgb or float), else the named `material` (default "none": eta 0, k 1,
    // which reflects everything at every angle).
    Metal conductor_index(pugi::xml_node n) const {
        if (prop(n, "eta") || prop(n, "k")) {
            if (prop(n, "material")) throw fail(n, "give material or eta and k, not both");
            Metal m;
            m.eta = get_rgb(n, "eta", glm::vec3(0.0f), ColorUse::Unbounded);
            m.k = get_rgb(n, "k", glm::vec3(1.0f), ColorUse::Unbounded);
            m.f0 = conductor_f0(m.eta, m.k);
            return m;
        }
        if (get_string(n, "material", "none") == "none") {
            Metal m;
            m.eta = glm::vec3(0.0f);
            m.k = glm::vec3(1.0f);
            m.f0 = glm::vec3(1.0f);
            return m;
        }
        return metal_named(n);
    }
    // Tide's own blinnphong defaults to aluminium; the conductors go through conductor_index.
    Metal metal_named(pugi::xml_node n) const {
        std::string name = get_string(n, "material", "Al");
        static const std::map<std::string, std::string> mitsuba = {{"Au", "gold"},
                                                                   {"Ag", "silver"},
                                                                   {"Cu", "copper"},
                                                                   {"Al", "aluminium"},
                                                                   {"Fe", "iron"}};
        auto it = mitsuba.find(name);
        try {
            return metal(it != mitsuba.end() ? it->second : name);
        } catch (const Error& e) {
            throw fail(prop(n, "material"), e.what());
        }
    }

    // The material of a shape: its one nested or referenced bsdf (else Mitsuba's default, a
    // diffuse 0.5, black on an emitter: Mitsuba's area lights reflect nothing unless given a
    // bsdf) with the radiance of its nested area emitter, if any.
    Sides shape_material(pugi::xml_node n) {
        Sides sides{lambert("default", glm::vec3(0.5f)), std::nullopt};
        SceneMaterial& mat = sides.front;
        mat.flags |= TIDE_BRDF_F_ONE_SIDED;  // Mitsuba's default: a one-sided diffuse
        bool have_bsdf = false, have_emitter = false;
        for (pugi::xml_node c : n.children()) {
            std::string tag = c.name();
            if (tag == "bsdf" || tag == "ref") {
                if (have_bsdf) throw fail(c, "a second bsdf for one shape");
                have_bsdf = true;
                mark_read(c);
                if (tag == "bsdf") {
                    sides = bsdf_sides(c);
                } else {
                    auto it = bsdfs_.find(attr(c, "id"));
                    if (textures_.count(attr(c, "id")))
                        throw fail(c, "'" + attr(c, "id") + "' is a texture, not a bsdf");
                    if (it == bsdfs_.end())
                        throw fail(c, "no bsdf with id '" + attr(c, "id") + "'");
                    sides = it->second;
                }
            } else if (tag == "emitter") {
                if (have_emitter) throw fail(c, "a second emitter for one shape");
                have_emitter = true;
                mark_read(c);
                if (attr(c, "type") != "area")
                    throw fail(c, "unsupported emitter on a shape (area only)");
                mat.emission = texturable(c, "radiance", glm::vec3(1.0f), mat.emission_tex,
                                          ColorUse::Emission);
                check_read(c);
            }
        }
        if (have_emitter && !have_bsdf) mat.albedo = glm::vec3(0.0f);
        return sides;
    }

    // <shape type="sphere">: center, radius, then to_world, which may translate, rotate and
    // scale uniformly (as in Mitsuba); its rotation turns the texture frame (Mitsuba's uv about
    // the sphere's own z).
    void sphere(pugi::xml_node n) {
        glm::vec3 center = get_point(n, "center", glm::vec3(0.0f));
        float radius = get_float(n, "radius", 1.0f);
        if (!(radius > 0.0f)) throw fail(prop(n, "radius"), "radius must be positive");
        glm::mat4 m = transform(n);
        glm::mat3 linear(m);
        float s = similarity_scale(linear);
        if (s == 0.0f)
            throw fail(prop(n, "to_world"),
                       "a sphere's to_world may translate, rotate and scale uniformly; "
                       "non-uniform scale and shear are not allowed");
        if (s < 0.0f) throw fail(prop(n, "to_world"), "a sphere's to_world must not mirror");
        bool flip = get_bool(n, "flip_normals", false);
        if (!mesh_attribute_of(n, material_index(n)).name.empty())
            throw fail(n, "a sphere has no mesh attributes (its BSDF reads a mesh_attribute)");
        SceneSphere sp;
        if (!is_identity(linear / s)) sp.rotation = glm::quat_cast(linear / s);
        sp.center = glm::vec3(m * glm::vec4(center, 1.0f));
        sp.radius = radius * s;
        sp.flip_normals = flip;
        sp.material = material_index(n);
        sp.shape_index = ++shapes_;
        scene_.spheres.push_back(sp);
    }

    // <shape type="cylinder">: Mitsuba's open tube from p0 to p1 (default (0, 0, 0) to (0, 0, 1))
    // of the given radius (1), as 256 quads with the analytic (radial) vertex normals and
    // Mitsuba's uv, (phi / 2 pi, distance along the axis / length), phi measured in the frame
    // Mitsuba builds around the axis (its coordinate_system: frame_from_normal's basis, vec.h).
    // Fills `mesh` with the unit tube (radius 1, z in [0, 1]) and returns its placement.
    glm::mat4 cylinder(pugi::xml_node n, MeshData& mesh) {
        glm::vec3 p0 = get_point(n, "p0", glm::vec3(0.0f)), p1 = get_point(n, "p1", {0, 0, 1});
        float r = get_float(n, "radius", 1.0f), len = glm::length(p1 - p0);
        if (!(r > 0.0f)) throw fail(prop(n, "radius"), "radius must be positive");
        if (!(len > 0.0f)) throw fail(n, "p0 and p1 must differ");
        float s = similarity_scale(glm::mat3(transform(n)));
        if (s <= 0.0f)
            throw fail(prop(n, "to_world"),
                       "a cylinder's to_world may translate, rotate and scale uniformly");
        glm::vec3 d = (p1 - p0) / len;
        // Mitsuba's coordinate_system(d) (Duff et al. 2017).
        float sign = std::copysign(1.0f, d.z), a = -1.0f / (sign + d.z), b = d.x * d.y * a;
        glm::vec3 t0(1.0f + sign * d.x * d.x * a, sign * b, -sign * d.x);
        glm::vec3 t1(b, sign + d.y * d.y * a, -d.y);
        const int k = 256;
        const glm::vec2 quad[2][3] = {{{0, 0}, {1, 0}, {1, 1}}, {{0, 0}, {1, 1}, {0, 1}}};
        for (int i = 0; i < k; ++i)
            for (const auto& tri : quad) {  // (step, z) per corner, outward winding
                glm::vec3 c[3];
                TriangleShading sh;
                for (int v = 0; v < 3; ++v) {
                    float u = (i + tri[v].x) / k, phi = 2.0f * glm::pi<float>() * u;
                    sh.n[v] = glm::vec3(std::cos(phi), std::sin(phi), 0.0f);
                    c[v] = sh.n[v] + glm::vec3(0.0f, 0.0f, tri[v].y);
                    sh.uv[v] = glm::vec2(u, tri[v].y);
                }
                mesh.triangles.push_back(
                    {c[0].x, c[0].y, c[0].z, c[1].x, c[1].y, c[1].z, c[2].x, c[2].y, c[2].z});
                mesh.shading.push_back(sh);
            }
        glm::mat4 frame(glm::vec4(t0 * r, 0), glm::vec4(t1 * r, 0), glm::vec4(d * len, 0),
                        glm::vec4(p0, 1));
        return frame;
    }

    // <shape type="shapegroup" id>: shapes kept for instances, not rendered themselves; as in
    // Mitsuba, without emitters and without instancing inside.
    void shapegroup(pugi::xml_node n) {
        if (!n.attribute("id")) throw fail(n, "a shapegroup needs an id");
        define_id(n);
        std::vector<pugi::xml_node> shapes;
        for (pugi::xml_node c : n.children("shape")) {
            std::string t = attr(c, "type");
            if (t == "shapegroup" || t == "instance")
                throw fail(c, "nested instancing is not supported (as in Mitsuba)");
            if (c.child("emitter"))
                throw fail(c.child("emitter"),
                           "an emitter in a shapegroup (Mitsuba instances none)");
            mark_read(c);
            shapes.push_back(c);
        }
        if (shapes.empty()) throw fail(n, "a shapegroup without shapes");
        groups_[attr(n, "id")] = shapes;
    }

    // <shape type="instance">: the referenced shapegroup placed by the instance's to_world. The
    // group's shapes are read once, at its first instance, in the group's own space (so a mesh
    // file's computed normals are the group's, as Mitsuba's), and traced through a tree of their
    // own (docs/architecture.md, "Instances"); its materials are the group's.
    void instance(pugi::xml_node n) {
        pugi::xml_node ref = n.child("ref");
        if (!ref) throw fail(n, "an instance needs a <ref id=\"...\"/> to a shapegroup");
        mark_read(ref);
        auto group = groups_.find(attr(ref, "id"));
        if (group == groups_.end())
            throw fail(ref, "no shapegroup with id '" + attr(ref, "id") + "' before it");
        SceneInstance placed;
        placed.to_world = transform(n);
        if (!(std::fabs(glm::determinant(glm::mat3(placed.to_world))) > 0.0f))
            throw fail(prop(n, "to_world"), "an instance's to_world must be invertible");
        if (!instance_) instance_ = n;
        auto loaded = group_index_.find(group->first);
        if (loaded == group_index_.end()) {
            SceneGroup g;
            g.tri_begin = static_cast<uint32_t>(scene_.triangles.size());
            g.sphere_begin = static_cast<uint32_t>(scene_.spheres.size());
            for (pugi::xml_node c : group->second) {
                shape(c);
                check_read(c);
            }
            g.tri_end = static_cast<uint32_t>(scene_.triangles.size());
            g.sphere_end = static_cast<uint32_t>(scene_.spheres.size());
            if (g.tri_end == g.tri_begin && g.sphere_end == g.sphere_begin)
                throw fail(ref, "the shapegroup '" + group->first + "' has no primitives");
            loaded = group_index_.emplace(group->first, scene_.groups.size()).first;
            scene_.groups.push_back(g);
        }
        placed.group = static_cast<uint32_t>(loaded->second);
        scene_.instances.push_back(placed);
    }

    // A shape's material, added once per shape element (an instanced shape's copies share it).
    uint32_t material_index(pugi::xml_node n) {
        auto it = material_of_node_.find(n.internal_object());
        if (it != material_of_node_.end()) return it->second;
        Sides sides = shape_material(n);
        uint32_t i = scene_.add_material(sides.front);
        if (sides.back) {
            scene_.materials[i].back = static_cast<int32_t>(scene_.add_material(*sides.back));
        }
        scene_.add_blend_components(i);  // after the pair, which must be adjacent
        material_of_node_[n.internal_object()] = i;
        return i;
    }

    void shape(pugi::xml_node n) {
        std::string type = attr(n, "type");
        if (type == "sphere") return sphere(n);  // analytic, not triangles
        if (type == "shapegroup") return shapegroup(n);
        if (type == "instance") return instance(n);
        MeshData mesh;
        auto tri = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec2 ta, glm::vec2 tb,
                       glm::vec2 tc) {
            mesh.triangles.push_back({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z});
            TriangleShading sh;
            sh.uv[0] = ta, sh.uv[1] = tb, sh.uv[2] = tc;
            mesh.shading.push_back(sh);
        };
        const bool mesh_file = type == "obj" || type == "ply" || type == "serialized";
        glm::mat4 object(1.0f);  // the shape's own placement before to_world (cylinder)
        if (mesh_file) {
            std::string file = get_string(n, "filename", "");
            if (file.empty()) throw fail(n, "filename is missing");
            fs::path p = resolve(n, file);
            if (p.empty())
                throw fail_in(prop(n, "filename"), n,
                              "mesh file " + file + " not found (looked in " + searched(n) + ")");
            if (type == "obj")
                mesh = load_obj_mesh(p.string(), get_bool(n, "flip_tex_coords", true));
            else if (type == "ply")
                mesh = load_ply(p.string());
            else
                mesh = load_serialized(p.string(), get_int(n, "shape_index", 0));
        } else if (type == "rectangle") {  // uv = (x, y) / 2 + 1/2, as Mitsuba's
            // Mitsuba's two triangles, in its order (its aov prim_index tells them apart).
            glm::vec3 a(-1, -1, 0), b(1, -1, 0), c(-1, 1, 0), d(1, 1, 0);
            tri(a, b, c, {0, 0}, {1, 0}, {0, 1});
            tri(b, d, c, {1, 0}, {1, 1}, {0, 1});
        } else if (type == "disk") {  // unit disk in z = 0 facing +z, as a 64-triangle fan
            if (!tessellated_) tessellated_ = n;
            // Mitsuba's uv = (r, phi / 2 pi); the centre takes the middle phi of its triangle.
            const int k = 64;
            for (int i = 0; i < k; ++i) {
                float a0 = 2.0f * glm::pi<float>() * i / k,
                      a1 = 2.0f * glm::pi<float>() * (i + 1) / k;
                tri({0, 0, 0}, {std::cos(a0), std::sin(a0), 0}, {std::cos(a1), std::sin(a1), 0},
                    {0, (i + 0.5f) / k}, {1, float(i) / k}, {1, float(i + 1) / k});
            }
        } else if (type == "cylinder") {
            if (!tessellated_) tessellated_ = n;
            object = cylinder(n, mesh);
        } else if (type == "cube") {
            // Mitsuba's cube: per face, corners c0..c3 with uv (0,1), (1,1), (1,0), (0,0) and
            // triangles c0 c1 c2, c3 c0 c2 (outward winding).
            static const float corners[6][4][3] = {
                {{1, -1, -1}, {1, -1, 1}, {-1, -1, 1}, {-1, -1, -1}},   // -y
                {{1, 1, -1}, {-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}},       // +y
                {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},       // +x
                {{1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, {-1, -1, 1}},       // +z
                {{-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}, {-1, -1, -1}},   // -x
                {{1, 1, -1}, {1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}}};  // -z
            const glm::vec2 uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
            for (const auto& f : corners) {
                glm::vec3 c[4];
                for (int i = 0; i < 4; ++i) c[i] = glm::vec3(f[i][0], f[i][1], f[i][2]);
                tri(c[0], c[1], c[2], uv[0], uv[1], uv[2]);
                tri(c[3], c[0], c[2], uv[3], uv[0], uv[2]);
            }
        } else {
            throw fail(
                n, "unsupported shape '" + type + "' (Tide reads: " + plugin_types("shape") + ")");
        }
        glm::mat4 m = transform(n) * object;
        bool flip = get_bool(n, "flip_normals", false);
        uint32_t mi = material_index(n);
        if (scene_.materials[mi].emission_tex >= 0) check_emitter_uvs(n, type, mesh_file, mesh);
        bool mirror_m = glm::determinant(m) < 0.0f;  // a mirroring transform flips the winding
        // Vertex normals go through the inverse transpose (a singular to_world leaves none);
        // face_normals drops them, as in Mitsuba.
        bool face_normals = type != "cylinder" && get_bool(n, "face_normals", false);
        bool normals = !face_normals && glm::determinant(glm::mat3(m)) != 0;
        glm::mat3 normal_m = normals ? glm::inverseTranspose(glm::mat3(m)) : glm::mat3(0.0f);
        if (flip) normal_m = -normal_m;
        // A mesh file without normals gets Mitsuba's, from the placed triangles (as Mitsuba
        // computes them after to_world); the built-in shapes are flat.
        bool smooth = !face_normals && mesh_file && !has_normals(mesh) &&
                      mesh.vertex_ids.size() == 3 * mesh.triangles.size();
        const MeshAttribute attribute = mesh_attribute_of(n, mi);
        const std::vector<glm::vec3>* colours = attribute_colours(n, attribute, mesh);
        MeshData placed;
        for (size_t i = 0; i < mesh.triangles.size(); ++i) {
            const Triangle& t = mesh.triangles[i];
            TriangleShading sh = mesh.shading[i];
            for (int k = 0; colours && k < 3; ++k)
                sh.attr[k] = (*colours)[colours == &mesh.face_color ? i : 3 * i + k];
            glm::vec3 a = glm::vec3(m * glm::vec4(t.v0x, t.v0y, t.v0z, 1));
            glm::vec3 b = glm::vec3(m * glm::vec4(t.v1x, t.v1y, t.v1z, 1));
            glm::vec3 c = glm::vec3(m * glm::vec4(t.v2x, t.v2y, t.v2z, 1));
            for (glm::vec3& v : sh.n) v = normal_m * v;
            clean_normals(sh);
            const bool swap = flip != mirror_m;
            if (swap) {  // the same corners, the other way round
                std::swap(b, c);
                std::swap(sh.n[1], sh.n[2]);
                std::swap(sh.uv[1], sh.uv[2]);
                std::swap(sh.attr[1], sh.attr[2]);
            }
            placed.triangles.push_back({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z});
            placed.shading.push_back(sh);
            if (smooth)
                for (int k : {0, swap ? 2 : 1, swap ? 1 : 2})
                    placed.vertex_ids.push_back(mesh.vertex_ids[3 * i + k]);
        }
        if (smooth) angle_weighted_normals(placed.triangles, placed.vertex_ids, placed.shading);
        // Mitsuba's aov indices: the shape's number, and the triangle's in a mesh (the
        // tessellated disk and cylinder are one analytic primitive in Mitsuba).
        const uint32_t shape_index = ++shapes_;
        const bool analytic = type == "disk" || type == "cylinder";
        scene_.shape_of.resize(scene_.triangles.size(), 0);
        scene_.prim_of.resize(scene_.triangles.size(), 0);
        for (size_t i = 0; i < placed.triangles.size(); ++i) {
            const Triangle& t = placed.triangles[i];
            scene_.add_triangle(glm::vec3(t.v0x, t.v0y, t.v0z), glm::vec3(t.v1x, t.v1y, t.v1z),
                                glm::vec3(t.v2x, t.v2y, t.v2z), mi, placed.shading[i]);
            scene_.shape_of.push_back(shape_index);
            scene_.prim_of.push_back(analytic ? 0u : static_cast<uint32_t>(i));
        }
    }

    // The mesh attribute that the BSDF of material mi (both sides of a pair) reads through
    // mesh_attribute textures, "" for none, and the largest scale it is read with.
    struct MeshAttribute {
        std::string name;
        float scale = 0.0f;
    };
    MeshAttribute mesh_attribute_of(pugi::xml_node n, uint32_t mi) const {
        MeshAttribute a;
        std::function<void(const SceneMaterial&)> take = [&](const SceneMaterial& m) {
            for (int32_t c : m.blend_index)  // a blend's components, at any depth
                if (c >= 0) take(scene_.materials[c]);
            for (int32_t t : {m.albedo_tex, m.specular_tex}) {
                if (t < 0 || scene_.textures[t].kind != SceneTexture::MeshAttribute) continue;
                const SceneTexture& tex = scene_.textures[t];
                if (!a.name.empty() && a.name != tex.attribute)
                    throw fail(n, "the shape's BSDF reads two mesh attributes (" + a.name +
                                      " and " + tex.attribute + "); Tide reads one per shape");
                a.name = tex.attribute;
                a.scale = std::max(a.scale, tex.color0.r);
            }
        };
        take(scene_.materials[mi]);
        if (scene_.materials[mi].back >= 0) take(scene_.materials[mi + 1]);
        return a;
    }
    // The colours of `mesh` that attribute a names (nullptr for none), checked as reflectances.
    const std::vector<glm::vec3>* attribute_colours(pugi::xml_node n, const MeshAttribute& a,
                                                    const MeshData& mesh) const {
        if (a.name.empty()) return nullptr;
        const std::vector<glm::vec3>& c =
            a.name == "face_color" ? mesh.face_color : mesh.vertex_color;
        if (c.empty())
            throw fail(n, "the shape's BSDF reads the mesh attribute " + a.name +
                              ", which this shape does not have (Tide reads PLY colours)");
        for (const glm::vec3& v : c)
            if (!(glm::min(v.r, glm::min(v.g, v.b)) >= 0.0f &&
                  glm::max(v.r, glm::max(v.g, v.b)) * a.scale <= 1.0f))
                throw fail(n, a.name + " (" + std::to_string(v.r) + ", " + std::to_string(v.g) +
                                  ", " + std::to_string(v.b) + ") x scale " +
                                  std::to_string(a.scale) +
                                  ": a reflectance must lie in [0, 1] (above 1 creates energy)");
        return &c;
    }

    static bool has_normals(const MeshData& mesh) {
        for (const TriangleShading& sh : mesh.shading)
            for (const glm::vec3& v : sh.n)
                if (v != glm::vec3(0.0f)) return true;
        return false;
    }
    // Mitsuba samples a textured area emitter in uv space (docs/numerics.md, "Textured
    // emitters"): a mesh without uvs cannot be (an error when Mitsuba renders it), and on a
    // cube, whose six faces share the unit square, it finds one face only. Both are refused.
    void check_emitter_uvs(pugi::xml_node n, const std::string& type, bool mesh_file,
                           const MeshData& mesh) const {
        if (mesh_file && !has_uvs(mesh))
            throw fail(n,
                       "a textured area emitter on a mesh without texture coordinates (Mitsuba "
                       "samples its texture in uv space) is not supported");
        if (type == "cube")
            throw fail(n,
                       "a textured area emitter on a cube is not supported: Mitsuba samples its "
                       "texture in uv space, where the six faces overlap, and reaches one face");
    }
    // Whether a mesh file gave texture coordinates: without, every triangle has the default
    // (its barycentrics, TriangleShading).
    static bool has_uvs(const MeshData& mesh) {
        const TriangleShading none;
        for (const TriangleShading& sh : mesh.shading)
            for (int k = 0; k < 3; ++k)
                if (sh.uv[k] != none.uv[k]) return true;
        return false;
    }

    struct Texture {
        SceneTexture tex;
        int32_t index = -1;  // in Scene::textures, once used
    };
    std::map<std::string, std::vector<pugi::xml_node>> groups_;  // shapegroups by id
    std::map<std::string, size_t> group_index_;  // shapegroups read so far: Scene::groups
    std::map<const void*, uint32_t> material_of_node_;
    std::map<std::string, Sides> bsdfs_;
    std::map<std::string, Texture> textures_;
    std::set<std::string> ids_;
    std::vector<std::string> including_;  // canonical paths of the files being read
    int sensors_ = 0;
    uint32_t shapes_ = 0;      // shape elements read so far (Mitsuba's aov shape_index)
    pugi::xml_node instance_;  // the first instance, if any
    pugi::xml_node aov_node_;  // the aov integrator, if any
    pugi::xml_node
        tessellated_;        // the first disk or cylinder (triangles here, analytic in Mitsuba)
    bool aov_path_ = false;  // the aov's nested integrator is a path integrator
    Scene scene_;
};
}  // namespace

Scene load_mitsuba(const std::string& path, const std::map<std::string, std::string>& defines) {
    return Parser(path, defines).parse();
}
}  // namespace tide
