#include "scene/mitsuba_xml.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

#include "scene/mitsuba_ignored.h"
#include "scene/mitsuba_plugins.h"
#include "scene/spectrum.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

int line_at(const std::string& text, ptrdiff_t offset) {
    int line = 1;
    for (ptrdiff_t i = 0; i < offset && i < static_cast<ptrdiff_t>(text.size()); ++i)
        line += text[i] == '\n';
    return line;
}

std::string describe(pugi::xml_node n) {
    std::string type = n.attribute("type").value();
    return "<" + std::string(n.name()) + (type.empty() ? "" : " type=\"" + type + "\"") + ">";
}

bool is(pugi::xml_node n, const char* tag) {
    return std::string(n.name()) == tag;
}
}  // namespace

XmlReader::XmlReader(const std::string& path, const std::map<std::string, std::string>& defines)
    : path_(path), defines_(defines), params_(defines) {}

pugi::xml_node XmlReader::load(const std::string& file, pugi::xml_node from) {
    std::ifstream f(file, std::ios::binary);
    if (!f) {
        std::string why = "cannot read " + file;
        throw from ? fail(from, why) : Error(why);
    }
    std::stringstream ss;
    ss << f.rdbuf();
    Source& s = sources_.emplace_back();
    s.path = file;
    s.text = ss.str();
    pugi::xml_parse_result ok = s.doc.load_buffer(s.text.data(), s.text.size());
    if (!ok)
        throw Error(file + ":" + std::to_string(line_at(s.text, ok.offset)) +
                    ": XML error: " + ok.description());
    by_document_[s.doc.internal_object()] = &s;
    pugi::xml_node root = s.doc.document_element();
    if (!root) throw Error(file + ": no root element");
    // The reader recurses into nested elements (upgrade, twosided bsdfs): a file nesting them
    // thousands deep would overflow the stack. pugixml walks the tree without recursion.
    struct DepthCheck : pugi::xml_tree_walker {
        pugi::xml_node deepest;
        bool for_each(pugi::xml_node& n) override {
            if (depth() < 64) return true;
            deepest = n;
            return false;
        }
    } walker;
    s.doc.traverse(walker);
    if (walker.deepest) throw fail(walker.deepest, "elements nested more than 64 deep");
    const Source* includer = from ? source_of(from) : nullptr;
    if (is(root, "scene") && root.attribute("version"))
        s.old = std::atoi(root.attribute("version").value()) < 2;
    else
        s.old = includer && includer->old;
    if (s.old) upgrade(s.doc);
    if (is(root, "scene"))
        for (pugi::xml_node d : root.children("default")) {
            if (!d.attribute("name") || !d.attribute("value"))
                throw fail(d, "a default needs name and value attributes");
            params_.emplace(d.attribute("name").value(), d.attribute("value").value());
        }
    return root;
}

// Scenes older than Mitsuba 2 name parameters in camelCase (maxDepth, toWorld, intIOR): renamed
// to snake_case as Mitsuba 3's upgrade does (a lower-case letter or digit followed by an
// upper-case one gets an underscore, then everything is lower-cased). <default> names are the
// scene's own $parameters, kept as written.
void XmlReader::upgrade(pugi::xml_node n) {
    for (pugi::xml_node c : n.children()) {
        if (c.type() != pugi::node_element) continue;
        pugi::xml_attribute a = c.attribute("name");
        if (a && !is(c, "default")) {
            std::string v = a.value(), out;
            for (size_t i = 0; i < v.size(); ++i) {
                bool boundary = i > 0 && std::isupper(static_cast<unsigned char>(v[i])) &&
                                (std::islower(static_cast<unsigned char>(v[i - 1])) ||
                                 std::isdigit(static_cast<unsigned char>(v[i - 1])));
                if (boundary) out += '_';
                out += static_cast<char>(std::tolower(static_cast<unsigned char>(v[i])));
            }
            a.set_value(out.c_str());
        }
        upgrade(c);
    }
}

const XmlReader::Source* XmlReader::source_of(pugi::xml_node n) const {
    auto it = by_document_.find(n.root().internal_object());
    return it == by_document_.end() ? nullptr : it->second;
}

std::string XmlReader::where(pugi::xml_node n) const {
    const Source* s = source_of(n);
    if (!s) return path_;
    return s->path + ":" + std::to_string(line_at(s->text, n.offset_debug()));
}

Error XmlReader::fail(pugi::xml_node n, const std::string& what) const {
    return fail_in(n, n, what);
}

Error XmlReader::fail_in(pugi::xml_node at, pugi::xml_node element, const std::string& what) const {
    return Error(where(at) + ": " + describe(element) + ": " + what);
}

void XmlReader::warn(pugi::xml_node at, pugi::xml_node element, const std::string& what) const {
    std::fprintf(stderr, "tide: warning: %s: %s: %s\n", where(at).c_str(),
                 describe(element).c_str(), what.c_str());
}

std::string XmlReader::attr(pugi::xml_node n, const char* name) const {
    std::string v = n.attribute(name).value(), out;
    for (size_t i = 0; i < v.size(); ++i) {
        if (v[i] != '$') {
            out += v[i];
            continue;
        }
        size_t j = i + 1;
        while (j < v.size() && (std::isalnum(static_cast<unsigned char>(v[j])) || v[j] == '_')) ++j;
        std::string key = v.substr(i + 1, j - i - 1);
        auto it = params_.find(key);
        if (it == params_.end()) throw fail(n, "$" + key + " has no <default> and no -D value");
        out += it->second;
        i = j - 1;
    }
    return out;
}

namespace {
std::vector<fs::path> search_dirs(const std::vector<std::string>& paths, const std::string& doc,
                                  const std::string& scene) {
    std::vector<fs::path> dirs(paths.begin(), paths.end());
    for (const std::string& f : {doc, scene}) {
        fs::path d = fs::path(f).parent_path();
        if (std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(d);
    }
    return dirs;
}
}  // namespace

std::string XmlReader::searched(pugi::xml_node n) const {
    const Source* s = source_of(n);
    std::string out;
    for (const fs::path& d : search_dirs(search_, s ? s->path : path_, path_))
        out += (out.empty() ? "" : ", ") + (d.empty() ? std::string(".") : d.string());
    return out;
}

std::string XmlReader::resolve(pugi::xml_node n, const std::string& file) const {
    const Source* s = source_of(n);
    std::error_code ec;
    if (fs::path(file).is_absolute()) return fs::exists(file, ec) ? file : "";
    for (const fs::path& d : search_dirs(search_, s ? s->path : path_, path_)) {
        fs::path p = d / file;
        if (fs::exists(p, ec)) return p.string();
    }
    return "";
}

void XmlReader::add_search_path(pugi::xml_node n) {
    for (pugi::xml_attribute a : n.attributes())
        if (std::string(a.name()) != "value")
            throw fail(n, std::string("unknown attribute '") + a.name() + "'");
    std::string value = attr(n, "value");
    if (value.empty()) throw fail(n, "the value attribute is missing");
    const Source* s = source_of(n);
    fs::path dir = fs::path(value).is_absolute()
                       ? fs::path(value)
                       : fs::path(s ? s->path : path_).parent_path() / value;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw fail(n, "no such directory " + dir.string());
    search_.insert(search_.begin(), dir.string());
}

float XmlReader::get_ior(pugi::xml_node n, const char* name, float def) const {
    // Mitsuba 3's table (its dielectric plugins' named indices), checked against
    // mi.traverse of a dielectric with each name.
    static const std::vector<std::pair<const char*, float>> kNamed = {
        {"vacuum", 1.0f},      {"helium", 1.000036f},        {"hydrogen", 1.000132f},
        {"air", 1.000277f},    {"carbon dioxide", 1.00045f}, {"water", 1.333f},
        {"acetone", 1.36f},    {"ethanol", 1.361f},          {"carbon tetrachloride", 1.461f},
        {"glycerol", 1.4729f}, {"benzene", 1.501f},          {"silicone oil", 1.52045f},
        {"bromine", 1.661f},   {"water ice", 1.31f},         {"fused quartz", 1.458f},
        {"pyrex", 1.47f},      {"acrylic glass", 1.49f},     {"polypropylene", 1.49f},
        {"bk7", 1.5046f},      {"sodium chloride", 1.544f},  {"amber", 1.55f},
        {"pet", 1.575f},       {"diamond", 2.419f}};
    pugi::xml_node p = prop(n, name);
    if (!p) return def;
    if (!is(p, "string")) return get_float(n, name, def);
    std::string v = attr(p, "value"), all;
    for (const auto& [key, ior] : kNamed) {
        if (v == key) return ior;
        all += std::string(all.empty() ? "" : ", ") + key;
    }
    throw fail(p, "unknown index of refraction '" + v + "' (a number, or one of: " + all + ")");
}

pugi::xml_node XmlReader::prop(pugi::xml_node n, const char* name) const {
    check_listed(n, name);
    pugi::xml_node c = child_named(n, name);
    if (c) mark_read(c);
    return c;
}

pugi::xml_node XmlReader::child_named(pugi::xml_node n, const char* name) {
    for (pugi::xml_node c : n.children())
        if (c.type() == pugi::node_element && std::string(c.attribute("name").value()) == name)
            return c;
    return pugi::xml_node();
}

// The loader reads only what the plugin table lists (mitsuba_plugins.h): reading anything else
// is a bug in Tide, not in the scene.
void XmlReader::check_listed(pugi::xml_node n, const char* name) const {
    if (!is_plugin_element(n.name())) return;
    std::string type = attr(n, "type");
    const Plugin* p = find_plugin(n.name(), type);
    bool listed = false;
    if (p)
        for (const PluginParam& q : p->params) listed = listed || std::string(q.name) == name;
    if (!listed)
        throw fail(n, std::string("internal error: the loader reads '") + name +
                          "', which the plugin table (host/scene/mitsuba_plugins.cpp) does not "
                          "list for <" +
                          n.name() + " type=\"" + type + "\">");
}

bool XmlReader::given(pugi::xml_node n, const char* name) const {
    return child_named(n, name);
}

void XmlReader::mark_read(pugi::xml_node child) const {
    read_.insert(child.internal_object());
}

void XmlReader::check_read(pugi::xml_node n) const {
    for (pugi::xml_node c : n.children()) {
        if (c.type() != pugi::node_element || read_.count(c.internal_object())) continue;
        std::string name = c.attribute("name").value();
        if (name.empty()) throw fail_in(c, n, "unsupported <" + std::string(c.name()) + "> here");
        for (pugi::xml_node d : n.children())
            if (d != c && read_.count(d.internal_object()) && name == d.attribute("name").value())
                throw fail_in(c, n, "property '" + name + "' is given twice");
        std::string what = "property '" + name + "' (<" + c.name() + ">)";
        if (const IgnoredProperty* p = ignored_property(n.name(), name.c_str())) {
            warn(c, n, what + " ignored: " + p->reason);
            continue;
        }
        throw fail_in(c, n, "unsupported " + what);
    }
    // Ids only name objects for <ref>; Mitsuba's exporters give one to every object, so they
    // are accepted everywhere, with a warning where the ignore list has one.
    if (n.attribute("id"))
        if (const IgnoredProperty* p = ignored_property(n.name(), "id"))
            warn(n, n, std::string("id ignored: ") + p->reason);
}

std::vector<float> XmlReader::numbers(pugi::xml_node n, const std::string& text) const {
    std::vector<float> out;
    std::string t = text;
    for (char& c : t)
        if (c == ',') c = ' ';
    std::istringstream in(t);
    std::string tok;
    while (in >> tok) {
        char* end = nullptr;
        float v = std::strtof(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0' || !std::isfinite(v))
            throw fail(n, "'" + tok + "' is not a finite number");
        out.push_back(v);
    }
    return out;
}

float XmlReader::one_number(pugi::xml_node n, const std::string& text, const char* what) const {
    std::vector<float> v = numbers(n, text);
    if (v.size() != 1) throw fail(n, std::string(what) + ": one number expected");
    return v[0];
}

// Tide reads textures in the colour slots of BSDFs and in emitters' radiance, irradiance and
// texture only (see the loader); anywhere else one is an error that names the slot.
void XmlReader::no_texture(pugi::xml_node p, const char* name) const {
    if (is(p, "texture") || is(p, "ref"))
        throw fail(p, std::string("a texture for '") + name +
                          "' is not supported (Tide's textures: reflectance, "
                          "diffuse_reflectance, specular_reflectance, base_color; an area "
                          "emitter's radiance, a projector's irradiance, a spot's texture)");
}

float XmlReader::get_float(pugi::xml_node n, const char* name, float def) const {
    pugi::xml_node p = prop(n, name);
    if (!p) return def;
    no_texture(p, name);
    if (!is(p, "float") && !is(p, "integer")) throw fail(p, std::string(name) + " must be a float");
    return one_number(p, attr(p, "value"), name);
}

int XmlReader::get_int(pugi::xml_node n, const char* name, int def) const {
    pugi::xml_node p = prop(n, name);
    if (!p) return def;
    if (!is(p, "integer")) throw fail(p, std::string(name) + " must be an integer");
    std::string v = attr(p, "value");
    char* end = nullptr;
    errno = 0;
    long long x = std::strtoll(v.c_str(), &end, 10);
    if (end == v.c_str() || *end) throw fail(p, "'" + v + "' is not an integer");
    if (errno == ERANGE || x < INT_MIN || x > INT_MAX)
        throw fail(p, "'" + v + "' is out of the integer range");
    return static_cast<int>(x);
}

std::string XmlReader::get_string(pugi::xml_node n, const char* name,
                                  const std::string& def) const {
    pugi::xml_node p = prop(n, name);
    if (!p) return def;
    if (!is(p, "string")) throw fail(p, std::string(name) + " must be a string");
    return attr(p, "value");
}

bool XmlReader::get_bool(pugi::xml_node n, const char* name, bool def) const {
    pugi::xml_node p = prop(n, name);
    if (!p) return def;
    std::string v = attr(p, "value");
    if (!is(p, "boolean") || (v != "true" && v != "false"))
        throw fail(p, std::string(name) + " must be a boolean true or false");
    return v == "true";
}

glm::vec3 XmlReader::get_rgb(pugi::xml_node n, const char* name, glm::vec3 def,
                             ColorUse use) const {
    pugi::xml_node p = prop(n, name);
    if (!p) return def;
    no_texture(p, name);
    if (!is(p, "rgb") && !is(p, "spectrum") && !is(p, "float"))
        throw fail(p, std::string(name) + " must be rgb, spectrum or float");
    std::string value = attr(p, "value");
    glm::vec3 c;
    if (is(p, "spectrum") && p.attribute("type"))
        throw fail(p, attr(p, "type") == "blackbody"
                          ? "a blackbody spectrum: Mitsuba renders it in its spectral variants "
                            "only (its RGB variants refuse it), and Tide renders RGB"
                          : "unsupported spectrum type '" + attr(p, "type") + "'");
    if (is(p, "spectrum") && p.attribute("filename")) {
        if (p.attribute("value")) throw fail(p, "give a value or a filename, not both");
        c = spectrum_file(p, use);
    } else if (is(p, "spectrum")) {
        c = spectrum(p, value, use);
    } else {
        std::vector<float> v = numbers(p, value);
        if (v.size() == 1)
            c = glm::vec3(v[0]);
        else if (v.size() == 3 && is(p, "rgb"))
            c = glm::vec3(v[0], v[1], v[2]);
        else
            throw fail(p, std::string(name) + ": " +
                              (is(p, "rgb") ? "1 or 3 numbers" : "a number") + " expected");
    }
    float lo = glm::min(c.r, glm::min(c.g, c.b)), hi = glm::max(c.r, glm::max(c.g, c.b));
    if (use == ColorUse::Reflectance && (lo < 0.0f || hi > 1.0f))
        throw fail(p, std::string(name) + " must lie in [0, 1] (a reflectance above 1 " +
                          "creates energy)");
    if (use == ColorUse::Emission && lo < 0.0f)
        throw fail(p, std::string(name) + ": negative radiance");
    if (use == ColorUse::Unbounded && lo < 0.0f) throw fail(p, std::string(name) + " must be >= 0");
    return c;
}

// A constant spectrum is that value in every channel for what is not emitted (a reflectance, a
// conductor's eta and k); for an emitter, Mitsuba
// 3's RGB variants take it as an equal-energy light, which is xyz_to_srgb(1, 1, 1) (slightly
// pink) times the value. Pairs are integrated (spectrum.h); clamping them warns, as in Mitsuba.
glm::vec3 XmlReader::spectrum(pugi::xml_node p, const std::string& value, ColorUse use) const {
    bool emission = use == ColorUse::Emission;
    if (value.find(':') == std::string::npos) {
        float v = one_number(p, value, "spectrum");
        return emission ? v * glm::vec3(xyz_to_linear_srgb(glm::dvec3(1.0))) : glm::vec3(v);
    }
    std::vector<double> nm, val;
    std::string t = value;
    for (char& c : t)
        if (c == ',') c = ' ';
    std::istringstream in(t);
    std::string tok;
    while (in >> tok) {
        size_t colon = tok.find(':');
        if (colon == std::string::npos || tok.find(':', colon + 1) != std::string::npos)
            throw fail(p, "'" + tok + "' is not a wavelength:value pair");
        nm.push_back(one_number(p, tok.substr(0, colon), "wavelength"));
        val.push_back(one_number(p, tok.substr(colon + 1), "spectrum value"));
    }
    return spectrum_pairs(p, nm, val, use);
}

// <spectrum filename="...">: Mitsuba's spectrum file, found by the resolver, a "wavelength value"
// pair per line ('#' starts a comment), converted as the same pairs given inline.
glm::vec3 XmlReader::spectrum_file(pugi::xml_node p, ColorUse use) const {
    std::string name = attr(p, "filename"), file = resolve(p, name);
    if (file.empty())
        throw fail(p, "spectrum file " + name + " not found (looked in " + searched(p) + ")");
    std::ifstream in(file);
    if (!in) throw fail(p, "cannot read spectrum file " + file);
    std::vector<double> nm, val;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string a, b, extra;
        if (!(words >> a)) continue;
        char* end_a = nullptr;
        char* end_b = nullptr;
        double w = std::strtod(a.c_str(), &end_a);
        double v = (words >> b) ? std::strtod(b.c_str(), &end_b) : NAN;
        if (*end_a != '\0' || !end_b || *end_b != '\0' || (words >> extra) || !std::isfinite(w) ||
            !std::isfinite(v))
            throw fail(p, file + ":" + std::to_string(number) +
                              ": expected a wavelength and a value, got '" + line + "'");
        nm.push_back(w);
        val.push_back(v);
    }
    return spectrum_pairs(p, nm, val, use);
}

glm::vec3 XmlReader::spectrum_pairs(pugi::xml_node p, const std::vector<double>& nm,
                                    const std::vector<double>& val, ColorUse use) const {
    try {
        SpectrumRgb s =
            spectrum_to_rgb(nm, val, use != ColorUse::Emission, use == ColorUse::Reflectance);
        if (s.clamped)
            warn(p, p, "the spectrum's colour is outside the sRGB gamut; clamped, as Mitsuba does");
        return s.rgb;
    } catch (const Error& e) {
        throw fail(p, e.what());
    }
}

glm::vec3 XmlReader::get_point(pugi::xml_node n, const char* name, glm::vec3 def) const {
    pugi::xml_node p = prop(n, name);
    if (!p) return def;
    if (!is(p, "point") && !is(p, "vector"))
        throw fail(p, std::string(name) + " must be a point or vector");
    bool any_xyz = p.attribute("x") || p.attribute("y") || p.attribute("z");
    if (p.attribute("value")) {
        if (any_xyz) throw fail(p, "give either value or x, y, z");
        return vec_attr(p, "value");
    }
    return xyz(p, 0.0f);
}

glm::vec3 XmlReader::xyz(pugi::xml_node n, float def) const {
    if (n.attribute("value")) {
        std::vector<float> v = numbers(n, attr(n, "value"));
        if (v.size() == 1) return glm::vec3(v[0]);
        if (v.size() == 3) return glm::vec3(v[0], v[1], v[2]);
        throw fail(n, "1 or 3 numbers expected");
    }
    glm::vec3 out(def);
    const char* names[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
        if (n.attribute(names[k])) out[k] = one_number(n, attr(n, names[k]), names[k]);
    return out;
}

glm::vec3 XmlReader::vec_attr(pugi::xml_node n, const char* name) const {
    std::vector<float> v = numbers(n, attr(n, name));
    if (v.size() != 3) throw fail(n, std::string(name) + ": 3 numbers expected");
    return glm::vec3(v[0], v[1], v[2]);
}

glm::mat4 XmlReader::transform(pugi::xml_node n, const char* name) const {
    pugi::xml_node t = prop(n, name);
    glm::mat4 m(1.0f);
    if (!t) return m;
    if (!is(t, "transform")) throw fail(t, std::string(name) + " must be a <transform>");
    for (pugi::xml_node op : t.children()) {
        if (op.type() != pugi::node_element) continue;
        std::string o = op.name();
        glm::mat4 a(1.0f);
        if (o == "translate") {
            a = glm::translate(glm::mat4(1.0f), xyz(op, 0.0f));
        } else if (o == "scale") {
            glm::vec3 s = xyz(op, 1.0f);
            if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f)
                throw fail(op, "a scale of 0 collapses the shape");
            a = glm::scale(glm::mat4(1.0f), s);
        } else if (o == "rotate") {
            glm::vec3 axis = xyz(op, 0.0f);
            float angle = one_number(op, attr(op, "angle"), "angle");
            if (glm::length(axis) == 0.0f) throw fail(op, "rotation axis is zero");
            a = glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::normalize(axis));
        } else if (o == "matrix") {
            std::vector<float> v = numbers(op, attr(op, "value"));
            if (v.size() != 16) throw fail(op, "16 numbers expected");
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) a[c][r] = v[4 * r + c];  // row-major in the file
        } else if (o == "lookat") {
            glm::vec3 origin = vec_attr(op, "origin"), target = vec_attr(op, "target");
            glm::vec3 up = op.attribute("up") ? vec_attr(op, "up") : glm::vec3(0, 1, 0);
            if (glm::length(target - origin) == 0.0f) throw fail(op, "origin equals target");
            glm::vec3 dir = glm::normalize(target - origin);
            glm::vec3 left = glm::cross(up, dir);
            if (glm::length(left) == 0.0f) throw fail(op, "up is parallel to the view direction");
            left = glm::normalize(left);
            glm::vec3 new_up = glm::cross(dir, left);
            a = glm::mat4(glm::vec4(left, 0), glm::vec4(new_up, 0), glm::vec4(dir, 0),
                          glm::vec4(origin, 1));
        } else {
            throw fail(op, "unsupported transform <" + o + ">");
        }
        m = a * m;  // document order: later operations apply after earlier ones
    }
    return m;
}

glm::mat3 XmlReader::uv_transform(pugi::xml_node n, const char* name) const {
    pugi::xml_node t = prop(n, name);
    glm::mat3 m(1.0f);
    if (!t) return m;
    if (!is(t, "transform")) throw fail(t, std::string(name) + " must be a <transform>");
    for (pugi::xml_node op : t.children()) {
        if (op.type() != pugi::node_element) continue;
        std::string o = op.name();
        glm::mat3 a(1.0f);
        if (o == "translate") {  // z has no meaning for (u, v): dropped, as in Mitsuba
            glm::vec3 d = xyz(op, 0.0f);
            a[2] = glm::vec3(d.x, d.y, 1.0f);
        } else if (o == "scale") {
            glm::vec3 s = xyz(op, 1.0f);
            if (s.x == 0.0f || s.y == 0.0f) throw fail(op, "a scale of 0 collapses the texture");
            a[0][0] = s.x;
            a[1][1] = s.y;
        } else if (o == "rotate") {
            glm::vec3 axis = xyz(op, 0.0f);
            if (axis.x != 0.0f || axis.y != 0.0f || axis.z == 0.0f)
                throw fail(op, "texture coordinates rotate about z only");
            float r = glm::radians(one_number(op, attr(op, "angle"), "angle"));
            if (axis.z < 0.0f) r = -r;
            a[0] = glm::vec3(std::cos(r), std::sin(r), 0.0f);
            a[1] = glm::vec3(-std::sin(r), std::cos(r), 0.0f);
        } else if (o == "matrix") {  // row-major; a 4x4 loses its z row and column
            std::vector<float> v = numbers(op, attr(op, "value"));
            if (v.size() != 9 && v.size() != 16) throw fail(op, "9 or 16 numbers expected");
            const int keep[3] = {0, 1, 3};
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    a[c][r] = v.size() == 9 ? v[3 * r + c] : v[4 * keep[r] + keep[c]];
        } else {
            throw fail(op, "unsupported transform <" + o + "> of texture coordinates");
        }
        m = a * m;
    }
    return m;
}
}  // namespace tide
