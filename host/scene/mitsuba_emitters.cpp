// Scene-level emitters: point lights and the environment (constant or envmap), and the matrix
// helpers that check what a transform may do.
#include <cmath>

#include "scene/mitsuba_objects.h"
#include "scene/mitsuba_plugins.h"
#include "scene/texture_io.h"

namespace tide {
float similarity_scale(const glm::mat3& m) {
    float s2 = (glm::dot(m[0], m[0]) + glm::dot(m[1], m[1]) + glm::dot(m[2], m[2])) / 3.0f;
    if (!(s2 > 0.0f) || !std::isfinite(s2)) return 0.0f;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::fabs(glm::dot(m[i], m[j]) - (i == j ? s2 : 0.0f)) > 1e-5f * s2) return 0.0f;
    float s = std::sqrt(s2);
    return glm::determinant(m) < 0.0f ? -s : s;
}

bool is_identity(const glm::mat3& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::fabs(m[c][r] - (c == r ? 1.0f : 0.0f)) > 1e-5f) return false;
    return true;
}

namespace {
void set_environment(const XmlReader& x, pugi::xml_node n, Scene& s) {
    if (s.environment.present)
        throw x.fail(n, "a second environment emitter (constant or envmap): Tide renders one");
    s.environment.present = true;
}

// envmap: a latitude-longitude image, linear (integer images are sRGB-decoded, as Mitsuba
// does), times scale, turned by the rotation of to_world. Translation and a uniform scale of
// to_world change nothing for light from infinitely far; anything else would distort it.
void read_envmap(const XmlReader& x, pugi::xml_node n, Scene& s) {
    std::string name = x.get_string(n, "filename", "");
    if (name.empty()) throw x.fail(n, "filename is missing");
    std::string file = x.resolve(n, name);
    if (file.empty()) throw x.fail(x.prop(n, "filename"), "image file " + name + " not found");
    LinearImage img;
    try {
        img = read_linear_image(file, false);
    } catch (const Error& e) {
        throw x.fail(x.prop(n, "filename"), e.what());
    }
    for (float v : img.rgb)
        if (v < 0.0f) throw x.fail(x.prop(n, "filename"), file + ": negative radiance in the map");
    float scale = x.get_float(n, "scale", 1.0f);
    if (!(scale >= 0.0f)) throw x.fail(x.prop(n, "scale"), "scale must be >= 0");
    glm::mat3 r(x.transform(n));
    float k = similarity_scale(r);
    if (k <= 0.0f)
        throw x.fail(x.prop(n, "to_world"),
                     "an envmap's to_world must be a rotation (no mirror, shear or "
                     "non-uniform scale)");
    set_environment(x, n, s);
    SceneTexture t;
    t.kind = SceneTexture::Bitmap;
    t.name = name;
    t.width = img.width;
    t.height = img.height;
    t.rgb = std::move(img.rgb);
    s.environment.texture = static_cast<int32_t>(s.textures.size());
    s.textures.push_back(std::move(t));
    s.environment.scale = scale;
    s.environment.to_world = glm::mat4(r / k);
}
}  // namespace

namespace {
// Mitsuba's projector: a pinhole at to_world's origin looking along its +z (rotation,
// translation and a uniform scale, which scales the light as in Mitsuba), its field of view
// as a perspective sensor's on the image's aspect ratio (1 for a constant irradiance).
void read_projector(const XmlReader& x, pugi::xml_node n, Scene& s) {
    ProjectorLight l;
    pugi::xml_node image = x.prop(n, "irradiance");
    float aspect = 1.0f;
    if (image && std::string(image.name()) == "texture") {
        SceneTexture t = read_texture(x, image);
        colour_only(x, image, t, "a projector's irradiance");
        if (t.kind == SceneTexture::Bitmap) aspect = float(t.width) / float(t.height);
        l.texture = static_cast<int32_t>(s.textures.size());
        s.textures.push_back(std::move(t));
    } else {
        l.irradiance = x.get_rgb(n, "irradiance", glm::vec3(1.0f), ColorUse::Emission);
    }
    glm::mat4 m = x.transform(n);
    float k = similarity_scale(glm::mat3(m));
    if (!(k > 0.0f))
        throw x.fail(x.prop(n, "to_world"),
                     "a projector's to_world may rotate, translate and scale uniformly");
    l.position = glm::vec3(m[3]);
    l.frame = glm::mat3(m) / k;
    l.scale = x.get_float(n, "scale", 1.0f) * k;
    if (!(l.scale >= 0.0f)) throw x.fail(x.prop(n, "scale"), "scale must be >= 0");
    l.tan_y = std::tan(glm::radians(vfov_degrees(x, n, aspect)) * 0.5f);
    l.tan_x = l.tan_y * aspect;
    s.projectors.push_back(l);
}

// Mitsuba's spot texture, projected over the cone (kernels/shared/lights.h, spot_texture): a
// nested bitmap or checkerboard.
void read_spot_texture(const XmlReader& x, pugi::xml_node n, PointLight& l, Scene& s) {
    pugi::xml_node p = x.prop(n, "texture");
    if (!p) return;
    if (std::string(p.name()) != "texture")
        throw x.fail(p, "a spot's texture must be a nested <texture> (bitmap or checkerboard)");
    if (!(l.cutoff_degrees < 90.0f))
        throw x.fail(p, "a spot's texture needs a cutoff_angle below 90 degrees");
    SceneTexture t = read_texture(x, p);
    check_radiance(x, p, t);
    l.texture = static_cast<int32_t>(s.textures.size());
    s.textures.push_back(std::move(t));
}
}  // namespace

void read_emitter(const XmlReader& x, pugi::xml_node n, Scene& s) {
    std::string type = x.attr(n, "type");
    if (type == "point") {
        // Mitsuba: the position, or the translation of to_world; not both.
        PointLight l;
        if (x.prop(n, "position") && x.prop(n, "to_world"))
            throw x.fail(n, "give position or to_world, not both");
        l.position = x.prop(n, "position") ? x.get_point(n, "position", glm::vec3(0.0f))
                                           : glm::vec3(x.transform(n)[3]);
        l.intensity = x.get_rgb(n, "intensity", glm::vec3(1.0f), ColorUse::Emission);
        s.point_lights.push_back(l);
    } else if (type == "spot") {
        // Mitsuba: at to_world's origin, shining along its +z (rotation and translation).
        glm::mat4 m = x.transform(n);
        glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
        float k = glm::length(c2);
        if (!(k > 0.0f) || std::fabs(glm::length(c0) - k) > 1e-4f * k ||
            std::fabs(glm::length(c1) - k) > 1e-4f * k ||
            std::fabs(glm::dot(c0, c1)) + std::fabs(glm::dot(c1, c2)) +
                    std::fabs(glm::dot(c0, c2)) >
                1e-4f * k * k)
            throw x.fail(n, "a spot's to_world must rotate, translate and scale uniformly");
        PointLight l;
        l.spot = true;
        l.position = glm::vec3(m[3]);
        l.axis = c2 / k;
        l.intensity = x.get_rgb(n, "intensity", glm::vec3(1.0f), ColorUse::Emission);
        l.cutoff_degrees = x.get_float(n, "cutoff_angle", 20.0f);
        l.beam_degrees = x.get_float(n, "beam_width", 0.75f * l.cutoff_degrees);
        if (!(l.cutoff_degrees > 0.0f && l.cutoff_degrees <= 180.0f))
            throw x.fail(n, "cutoff_angle must lie in (0, 180] degrees");
        if (!(l.beam_degrees >= 0.0f && l.beam_degrees <= l.cutoff_degrees))
            throw x.fail(n, "beam_width must lie in [0, cutoff_angle]");
        l.x_axis = c0 / k;
        l.y_axis = c1 / k;
        read_spot_texture(x, n, l, s);
        s.point_lights.push_back(l);
    } else if (type == "directional") {
        // Mitsuba: `direction`, or to_world's +z; not both.
        if (x.prop(n, "direction") && x.prop(n, "to_world"))
            throw x.fail(n, "give direction or to_world, not both");
        DirectionalLight l;
        glm::vec3 d = x.prop(n, "direction")
                          ? x.get_point(n, "direction", glm::vec3(0.0f, 0.0f, 1.0f))
                          : glm::vec3(x.transform(n)[2]);
        if (!(glm::length(d) > 0.0f)) throw x.fail(n, "the direction must not be zero");
        l.direction = glm::normalize(d);
        l.irradiance = x.get_rgb(n, "irradiance", glm::vec3(1.0f), ColorUse::Emission);
        s.directional_lights.push_back(l);
    } else if (type == "projector") {
        read_projector(x, n, s);
    } else if (type == "constant") {
        glm::vec3 radiance = x.get_rgb(n, "radiance", glm::vec3(1.0f), ColorUse::Emission);
        set_environment(x, n, s);
        s.environment.radiance = radiance;
    } else if (type == "envmap") {
        read_envmap(x, n, s);
    } else {
        throw x.fail(n, "unsupported emitter '" + type +
                            "' (Tide reads: " + plugin_types("emitter") + "; area inside a shape)");
    }
    x.check_read(n);
}
}  // namespace tide
