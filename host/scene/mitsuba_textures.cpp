// Textures: bitmap (an image file) and checkerboard. As reflectances their values must lie in
// [0, 1] (check_reflectance); a normal or bump map's are unbounded.
#include <algorithm>

#include "scene/mitsuba_objects.h"
#include "scene/mitsuba_plugins.h"
#include "scene/texture_io.h"

namespace tide {
namespace {
void read_bitmap(const XmlReader& x, pugi::xml_node n, SceneTexture& t) {
    std::string name = x.get_string(n, "filename", "");
    if (name.empty()) throw x.fail(n, "filename is missing");
    pugi::xml_node at = x.prop(n, "filename");
    std::string file = x.resolve(n, name);
    if (file.empty()) throw x.fail(at, "image file " + name + " not found");
    bool raw = x.get_bool(n, "raw", false);
    std::string filter = x.get_string(n, "filter_type", "bilinear");
    if (filter != "bilinear" && filter != "nearest")
        throw x.fail(x.prop(n, "filter_type"), "filter_type must be bilinear or nearest");
    std::string wrap = x.get_string(n, "wrap_mode", "repeat");
    if (wrap != "repeat" && wrap != "clamp" && wrap != "mirror")
        throw x.fail(x.prop(n, "wrap_mode"), "wrap_mode must be repeat, mirror or clamp");
    LinearImage img;
    try {
        img = read_linear_image(file, raw);
    } catch (const Error& e) {
        throw x.fail(at, e.what());
    }
    t.kind = SceneTexture::Bitmap;
    t.name = name;
    t.width = img.width;
    t.height = img.height;
    t.rgb = std::move(img.rgb);
    t.nearest = filter == "nearest";
    t.clamp = wrap == "clamp";
    t.mirror = wrap == "mirror";
}
}  // namespace

SceneTexture read_texture(const XmlReader& x, pugi::xml_node n) {
    std::string type = x.attr(n, "type");
    SceneTexture t;
    if (type == "bitmap") {
        read_bitmap(x, n, t);
    } else if (type == "mesh_attribute") {
        // The shape's vertex_color or face_color (its placement checks it has one) x scale.
        t.kind = SceneTexture::MeshAttribute;
        t.attribute = x.get_string(n, "name", "");
        t.name = "mesh_attribute " + t.attribute;
        if (t.attribute != "vertex_color" && t.attribute != "face_color")
            throw x.fail(x.prop(n, "name") ? x.prop(n, "name") : n,
                         "mesh_attribute: name must be vertex_color or face_color (the PLY "
                         "colours Tide reads), not '" +
                             t.attribute + "'");
        t.color0 = glm::vec3(x.get_float(n, "scale", 1.0f));
        if (!(t.color0.r >= 0.0f)) throw x.fail(x.prop(n, "scale"), "scale must be >= 0");
        x.check_read(n);
        return t;
    } else if (type == "checkerboard") {
        t.kind = SceneTexture::Checkerboard;
        t.name = n.attribute("id") ? x.attr(n, "id") : "checkerboard";
        t.color0 = x.get_rgb(n, "color0", glm::vec3(0.4f));
        t.color1 = x.get_rgb(n, "color1", glm::vec3(0.2f));
    } else {
        throw x.fail(
            n, "unsupported texture '" + type + "' (Tide reads: " + plugin_types("texture") + ")");
    }
    t.to_uv = x.uv_transform(n);
    x.check_read(n);
    return t;
}

void colour_only(const XmlReader& x, pugi::xml_node at, const SceneTexture& t,
                 const std::string& what) {
    if (t.kind == SceneTexture::MeshAttribute)
        throw x.fail(at, "a mesh_attribute as " + what +
                             " is not supported (Tide reads one as a BSDF colour only)");
}

SceneTexture scalar_texture(const SceneTexture& t) {
    SceneTexture s = t;
    s.name += " (grey)";
    auto mean = [](glm::vec3 c) { return glm::vec3((c.r + c.g + c.b) / 3.0f); };
    // Mitsuba's scalar lookup of a checkerboard takes colour1 where its colour lookup takes
    // colour0 and the other way round (measured: docs/brdfs.md, "Null and mask").
    s.color0 = mean(t.color1);
    s.color1 = mean(t.color0);
    for (size_t i = 0; i + 2 < s.rgb.size(); i += 3) {
        float y = 0.2126f * t.rgb[i] + 0.7152f * t.rgb[i + 1] + 0.0722f * t.rgb[i + 2];
        s.rgb[i] = s.rgb[i + 1] = s.rgb[i + 2] = y;
    }
    return s;
}

void check_reflectance(const XmlReader& x, pugi::xml_node at, const SceneTexture& t) {
    if (t.kind != SceneTexture::Bitmap || t.rgb.empty()) return;  // checkerboard: get_rgb's
    auto [lo, hi] = std::minmax_element(t.rgb.begin(), t.rgb.end());
    if (*lo < 0.0f || *hi > 1.0f)
        throw x.fail(at, t.name + ": texel values from " + std::to_string(*lo) + " to " +
                             std::to_string(*hi) +
                             "; a reflectance must lie in [0, 1] (above 1 creates energy)");
}

void check_radiance(const XmlReader& x, pugi::xml_node at, const SceneTexture& t) {
    colour_only(x, at, t, "an emitter's radiance or image");
    if (t.kind == SceneTexture::Bitmap && !t.rgb.empty() &&
        *std::min_element(t.rgb.begin(), t.rgb.end()) < 0.0f)
        throw x.fail(at, t.name + ": negative radiance in the texture");
}

glm::vec3 texture_max(const SceneTexture& t) {
    if (t.kind == SceneTexture::Checkerboard) return glm::max(t.color0, t.color1);
    if (t.kind == SceneTexture::MeshAttribute) return t.color0;  // placement checks colours <= 1
    glm::vec3 m(0.0f);
    for (size_t i = 0; i + 2 < t.rgb.size(); i += 3)
        m = glm::max(m, glm::vec3(t.rgb[i], t.rgb[i + 1], t.rgb[i + 2]));
    return m;
}
}  // namespace tide
