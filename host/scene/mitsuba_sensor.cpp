// The sensor: <sensor type="perspective"> and its film, reconstruction filter and sampler.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/mitsuba_objects.h"
#include "scene/mitsuba_plugins.h"

namespace tide {
namespace {
// The one child element with this tag (marked read), or a null node; a second is an error.
pugi::xml_node only_child(const XmlReader& x, pugi::xml_node n, const char* tag) {
    pugi::xml_node first;
    for (pugi::xml_node c : n.children(tag)) {
        if (first) throw x.fail(c, std::string("a second <") + tag + "> (one is used)");
        first = c;
        x.mark_read(c);
    }
    return first;
}

void read_rfilter(const XmlReader& x, pugi::xml_node f, Scene& s) {
    std::string type = x.attr(f, "type");
    s.camera.filter_stddev = 0.0f;
    if (type == "gaussian") {
        float sd = x.get_float(f, "stddev", 0.5f);
        if (!(sd > 0.0f && sd <= 16.0f)) throw x.fail(f, "stddev must be in (0, 16]");
        s.camera.filter_stddev = sd;
    } else if (type != "box") {
        throw x.fail(
            f, "unsupported rfilter '" + type + "' (Tide reads: " + plugin_types("rfilter") + ")");
    }
    x.check_read(f);
}

// hdrfilm: the resolution (Mitsuba's default 768 x 576) and the crop window, which must lie
// inside the film (Mitsuba: the output image is the window; rays are those of the full film).
void read_film(const XmlReader& x, pugi::xml_node f, Scene& s) {
    if (x.attr(f, "type") != "hdrfilm") throw x.fail(f, "unsupported film (hdrfilm only)");
    int w = x.get_int(f, "width", 768), h = x.get_int(f, "height", 576);
    if (w <= 0 || h <= 0 || w > 65536 || h > 65536)
        throw x.fail(f, "width and height must be 1 .. 65536");
    if (static_cast<int64_t>(w) * h > (int64_t(1) << 28))
        throw x.fail(f, std::to_string(w) + " x " + std::to_string(h) + " pixels: more than 2^28");
    s.width = w;
    s.height = h;
    int cx = x.get_int(f, "crop_offset_x", 0), cy = x.get_int(f, "crop_offset_y", 0);
    int cw = x.get_int(f, "crop_width", w), ch = x.get_int(f, "crop_height", h);
    if (cx < 0 || cy < 0 || cw <= 0 || ch <= 0 || cw > w - cx || ch > h - cy)
        throw x.fail(f, "the crop window " + std::to_string(cw) + " x " + std::to_string(ch) +
                            " at (" + std::to_string(cx) + ", " + std::to_string(cy) +
                            ") does not lie inside the " + std::to_string(w) + " x " +
                            std::to_string(h) + " film");
    if (cw != w || ch != h) {
        s.camera.crop_x = cx;
        s.camera.crop_y = cy;
        s.camera.crop_width = cw;
        s.camera.crop_height = ch;
    }
    if (pugi::xml_node rf = only_child(x, f, "rfilter")) read_rfilter(x, rf, s);
    x.check_read(f);
}

// Tide draws its own independent samples whatever the sampler: another sampler changes the
// noise, never the expected image, so the known ones are accepted with a warning.
void read_sampler(const XmlReader& x, pugi::xml_node c, Scene& s) {
    std::string type = x.attr(c, "type");
    if (type != "independent") {
        if (!find_plugin("sampler", type))
            throw x.fail(c, "unsupported sampler '" + type +
                                "' (Tide reads: " + plugin_types("sampler") + ")");
        x.warn(c, c, "Tide draws independent samples (the noise differs, not the image)");
    }
    int spp = x.get_int(c, "sample_count", 4);
    if (spp <= 0 || spp > (1 << 24)) throw x.fail(c, "sample_count must be 1 .. 2^24");
    s.spp = static_cast<uint32_t>(spp);
    if (x.prop(c, "seed")) {
        int seed = x.get_int(c, "seed", 0);
        if (seed < 0) throw x.fail(x.prop(c, "seed"), "seed must be >= 0");
        s.seed = seed;
    }
    x.check_read(c);
}

}  // namespace

float vfov_degrees(const XmlReader& x, pugi::xml_node n, float aspect) {
    if (x.prop(n, "fov") && x.prop(n, "focal_length"))
        throw x.fail(n, "give fov or focal_length, not both");
    float fov;
    std::string axis;
    if (x.prop(n, "fov")) {
        fov = x.get_float(n, "fov", 0.0f);
        axis = x.get_string(n, "fov_axis", "x");
        if (!(fov > 0.0f && fov < 180.0f)) throw x.fail(n, "fov must be in (0, 180) degrees");
    } else {
        pugi::xml_node p = x.prop(n, "focal_length");
        std::string text = x.get_string(n, "focal_length", "50mm");
        if (text.size() > 2 && text.compare(text.size() - 2, 2, "mm") == 0)
            text.resize(text.size() - 2);
        char* end = nullptr;
        double mm = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !(mm > 0.0 && std::isfinite(mm)))
            throw x.fail(p, "focal_length must be a positive length in mm (as \"50mm\")");
        fov =
            static_cast<float>(glm::degrees(2.0 * std::atan(std::hypot(36.0, 24.0) / (2.0 * mm))));
        axis = "diagonal";
    }
    if (axis == "smaller") axis = aspect > 1.0f ? "y" : "x";
    if (axis == "larger") axis = aspect < 1.0f ? "y" : "x";
    if (axis == "y") return fov;
    if (axis == "x")
        return glm::degrees(2.0f * std::atan(std::tan(glm::radians(fov) * 0.5f) / aspect));
    if (axis != "diagonal")
        throw x.fail(x.prop(n, "fov_axis"), "fov_axis must be x, y, diagonal, smaller or larger");
    double t = std::tan(glm::radians(static_cast<double>(fov)) * 0.5) /
               std::sqrt(1.0 + static_cast<double>(aspect) * aspect);
    return static_cast<float>(glm::degrees(2.0 * std::atan(t)));
}

void read_sensor(const XmlReader& x, pugi::xml_node n, Scene& s) {
    std::string type = x.attr(n, "type");
    if (!find_plugin("sensor", type))
        throw x.fail(
            n, "unsupported sensor '" + type + "' (Tide renders: " + plugin_types("sensor") + ")");
    s.width = 768;  // Mitsuba's film without a <film>
    s.height = 576;
    s.camera.filter_stddev = kMitsubaFilterStddev;  // without an <rfilter>
    if (pugi::xml_node film = only_child(x, n, "film")) read_film(x, film, s);
    if (pugi::xml_node sampler = only_child(x, n, "sampler")) read_sampler(x, sampler, s);
    float aspect = float(s.width) / float(s.height);  // of the full film, not the crop
    glm::mat4 m = x.transform(n);
    if (type == "perspective") {
        s.camera.vfov_deg = vfov_degrees(x, n, aspect);
        s.camera.ppo_x = x.get_float(n, "principal_point_offset_x", 0.0f);
        s.camera.ppo_y = x.get_float(n, "principal_point_offset_y", 0.0f);
    } else if (type == "thinlens") {
        // Mitsuba's thinlens: a perspective's field of view, aperture_radius required (0 is
        // Mitsuba's epsilon: a pinhole), focus_distance by default the far clip; no scale.
        s.camera.vfov_deg = vfov_degrees(x, n, aspect);
        if (!x.prop(n, "aperture_radius")) throw x.fail(n, "thinlens needs aperture_radius");
        float radius = x.get_float(n, "aperture_radius", 0.0f);
        if (!(radius >= 0.0f)) throw x.fail(n, "aperture_radius must be >= 0");
        s.camera.lens_radius = std::max(radius, 1.1920929e-7f);
        s.camera.focus_distance =
            x.get_float(n, "focus_distance", x.get_float(n, "far_clip", 1e4f));
        if (!(s.camera.focus_distance > 0.0f)) throw x.fail(n, "focus_distance must be positive");
        for (int c = 0; c < 3; ++c)
            if (std::fabs(glm::length(glm::vec3(m[c])) - 1.0f) > 1e-4f)
                throw x.fail(x.prop(n, "to_world"),
                             "scale factors in a thinlens's to_world are not allowed (as Mitsuba)");
    } else {
        // Mitsuba's orthographic: the image plane spans [-1, 1] along the camera's x (and
        // [-1 / aspect, 1 / aspect] along y) before to_world, whose scale sizes it.
        s.camera.ortho_half_width = glm::length(glm::vec3(m * glm::vec4(1, 0, 0, 0)));
    }
    float near = x.get_float(n, "near_clip", 1e-2f), far = x.get_float(n, "far_clip", 1e4f);
    if (!(near > 0.0f && far > near))
        throw x.fail(n, "near_clip must be positive and smaller than far_clip");
    s.camera.near_clip = near;
    s.camera.far_clip = far;
    glm::vec3 pos(m * glm::vec4(0, 0, 0, 1)), dir(m * glm::vec4(0, 0, 1, 0)),
        up(m * glm::vec4(0, 1, 0, 0));
    if (glm::length(dir) == 0.0f || glm::length(glm::cross(dir, up)) == 0.0f)
        throw x.fail(x.prop(n, "to_world"), "to_world collapses the view direction");
    s.camera.position = pos;
    s.camera.target = pos + glm::normalize(dir);
    s.camera.up = glm::normalize(up);
    x.check_read(n);
}
}  // namespace tide
