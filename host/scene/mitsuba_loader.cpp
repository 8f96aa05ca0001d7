#include "scene/mitsuba_loader.h"

#include <pugixml.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

#include "error.h"
#include "scene/materials.h"
#include "scene/mesh.h"
#include "scene/obj_loader.h"
#include "scene/ply_loader.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

class Parser {
  public:
    Parser(const std::string& path, const std::map<std::string, std::string>& defines)
        : path_(path), defines_(defines) {}

    Scene parse() {
        std::ifstream f(path_);
        std::stringstream ss;
        ss << f.rdbuf();
        text_ = ss.str();
        pugi::xml_parse_result ok = doc_.load_buffer(text_.data(), text_.size());
        if (!ok) throw Error(where(ok.offset) + ": XML error: " + ok.description());
        pugi::xml_node root = doc_.child("scene");
        if (!root) throw Error(path_ + ": no <scene> element");
        check_depth();
        if (!root.attribute("version")) throw fail(root, "the version attribute is missing");
        if (std::atoi(root.attribute("version").value()) < 2) upgrade(root);
        for (pugi::xml_node n : root.children("default"))
            if (!defines_.count(n.attribute("name").value()))
                params_[n.attribute("name").value()] = n.attribute("value").value();
        for (const auto& [k, v] : defines_) params_[k] = v;
        for (pugi::xml_node n : root.children()) {
            if (n.type() != pugi::node_element) continue;
            std::string tag = n.name();
            if (tag == "default") continue;
            if (tag == "integrator")
                integrator(n);
            else if (tag == "sensor")
                sensor(n);
            else if (tag == "shape")
                shape(n);
            else if (tag == "bsdf")
                bsdf(n);  // with an id, for later references
            else
                throw fail(n, "unsupported element <" + tag + ">");
        }
        if (scene_.triangles.empty()) throw Error(path_ + ": the scene has no shapes");
        scene_.name = fs::path(path_).filename().string();
        return scene_;
    }

  private:
    // The parser recurses into nested elements (upgrade, twosided bsdfs): a file nesting them
    // thousands deep would overflow the stack. pugixml walks the tree without recursion.
    void check_depth() {
        struct Walker : pugi::xml_tree_walker {
            pugi::xml_node deepest;
            bool for_each(pugi::xml_node& n) override {
                if (depth() < 64) return true;
                deepest = n;
                return false;
            }
        } w;
        doc_.traverse(w);
        if (w.deepest) throw fail(w.deepest, "elements nested more than 64 deep");
    }

    // Scenes older than Mitsuba 2 name parameters in camelCase (maxDepth, toWorld, intIOR):
    // renamed to snake_case as Mitsuba 3's upgrade does (a lower-case letter or digit followed
    // by an upper-case one gets an underscore, then everything is lower-cased).
    static void upgrade(pugi::xml_node n) {
        for (pugi::xml_node c : n.children()) {
            if (c.type() != pugi::node_element) continue;
            if (pugi::xml_attribute a = c.attribute("name")) {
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

    std::string where(ptrdiff_t offset) const {
        int line = 1;
        for (ptrdiff_t i = 0; i < offset && i < static_cast<ptrdiff_t>(text_.size()); ++i)
            line += text_[i] == '\n';
        return path_ + ":" + std::to_string(line);
    }
    Error fail(pugi::xml_node n, const std::string& what) const {
        std::string type = n.attribute("type").value();
        return Error(where(n.offset_debug()) + ": <" + n.name() +
                     (type.empty() ? "" : " type=\"" + type + "\"") + ">: " + what);
    }
    // An attribute's value with $name substituted.
    std::string attr(pugi::xml_node n, const char* name) const {
        std::string v = n.attribute(name).value(), out;
        for (size_t i = 0; i < v.size(); ++i) {
            if (v[i] != '$') {
                out += v[i];
                continue;
            }
            size_t j = i + 1;
            while (j < v.size() && (std::isalnum(static_cast<unsigned char>(v[j])) || v[j] == '_'))
                ++j;
            std::string key = v.substr(i + 1, j - i - 1);
            auto it = params_.find(key);
            if (it == params_.end()) throw fail(n, "$" + key + " has no <default> and no -D value");
            out += it->second;
            i = j - 1;
        }
        return out;
    }
    std::vector<float> numbers(pugi::xml_node n, const std::string& text) const {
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
    float one_number(pugi::xml_node n, const std::string& text, const char* what) const {
        std::vector<float> v = numbers(n, text);
        if (v.size() != 1) throw fail(n, std::string(what) + ": one number expected");
        return v[0];
    }
    // Child property <type name="..." value="..."/> of n, or nullptr.
    pugi::xml_node prop(pugi::xml_node n, const char* name) const {
        for (pugi::xml_node c : n.children())
            if (c.type() == pugi::node_element && std::string(c.attribute("name").value()) == name)
                return c;
        return pugi::xml_node();
    }
    float get_float(pugi::xml_node n, const char* name, float def) const {
        pugi::xml_node p = prop(n, name);
        if (!p) return def;
        std::string t = p.name();
        if (t != "float" && t != "integer") throw fail(p, std::string(name) + " must be a float");
        return one_number(p, attr(p, "value"), name);
    }
    int get_int(pugi::xml_node n, const char* name, int def) const {
        pugi::xml_node p = prop(n, name);
        if (!p) return def;
        if (std::string(p.name()) != "integer")
            throw fail(p, std::string(name) + " must be an integer");
        std::string v = attr(p, "value");
        char* end = nullptr;
        long x = std::strtol(v.c_str(), &end, 10);
        if (end == v.c_str() || *end) throw fail(p, "'" + v + "' is not an integer");
        return static_cast<int>(x);
    }
    std::string get_string(pugi::xml_node n, const char* name, const std::string& def) const {
        pugi::xml_node p = prop(n, name);
        if (!p) return def;
        if (std::string(p.name()) != "string")
            throw fail(p, std::string(name) + " must be a string");
        return attr(p, "value");
    }
    bool get_bool(pugi::xml_node n, const char* name, bool def) const {
        pugi::xml_node p = prop(n, name);
        if (!p) return def;
        std::string v = attr(p, "value");
        if (std::string(p.name()) != "boolean" || (v != "true" && v != "false"))
            throw fail(p, std::string(name) + " must be a boolean true or false");
        return v == "true";
    }
    glm::vec3 get_rgb(pugi::xml_node n, const char* name, glm::vec3 def) const {
        pugi::xml_node p = prop(n, name);
        if (!p) return def;
        std::string t = p.name();
        if (t != "rgb" && t != "spectrum" && t != "float")
            throw fail(p, std::string(name) + " must be rgb, spectrum or float");
        std::string value = attr(p, "value");
        if (t == "spectrum" && value.find(':') != std::string::npos)
            throw fail(p,
                       "wavelength:value spectra are not supported yet (give a constant or rgb)");
        std::vector<float> v = numbers(p, value);
        if (v.size() == 1) return glm::vec3(v[0]);
        if (v.size() == 3 && t == "rgb") return glm::vec3(v[0], v[1], v[2]);
        throw fail(p, std::string(name) + ": 1 or 3 numbers expected");
    }
    glm::vec3 xyz(pugi::xml_node n, float def) const {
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
    glm::mat4 transform(pugi::xml_node n) const {
        pugi::xml_node t = prop(n, "to_world");
        glm::mat4 m(1.0f);
        if (!t) return m;
        if (std::string(t.name()) != "transform") throw fail(t, "to_world must be a <transform>");
        for (pugi::xml_node op : t.children()) {
            if (op.type() != pugi::node_element) continue;
            std::string o = op.name();
            glm::mat4 a(1.0f);
            if (o == "translate") {
                a = glm::translate(glm::mat4(1.0f), xyz(op, 0.0f));
            } else if (o == "scale") {
                a = glm::scale(glm::mat4(1.0f), xyz(op, 1.0f));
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
                glm::vec3 dir = glm::normalize(target - origin);
                glm::vec3 left = glm::cross(up, dir);
                if (glm::length(left) == 0.0f)
                    throw fail(op, "up is parallel to the view direction");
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
    glm::vec3 vec_attr(pugi::xml_node n, const char* name) const {
        std::vector<float> v = numbers(n, attr(n, name));
        if (v.size() != 3) throw fail(n, std::string(name) + ": 3 numbers expected");
        return glm::vec3(v[0], v[1], v[2]);
    }

    void integrator(pugi::xml_node n) {
        std::string type = attr(n, "type");
        if (type != "path") throw fail(n, "unsupported integrator (Tide's is the path tracer)");
        int md = get_int(n, "max_depth", 0), rr = get_int(n, "rr_depth", 0);
        if (md < -1 || rr < 0) throw fail(n, "max_depth must be >= -1 and rr_depth >= 0");
        scene_.max_depth = md == -1 ? UINT32_MAX : static_cast<uint32_t>(md);
        scene_.rr_depth = static_cast<uint32_t>(rr);
    }

    void sensor(pugi::xml_node n) {
        if (attr(n, "type") != "perspective")
            throw fail(n, "unsupported sensor (perspective only)");
        for (pugi::xml_node c : n.children()) {
            std::string tag = c.name();
            if (tag == "film") {
                if (attr(c, "type") != "hdrfilm") throw fail(c, "unsupported film (hdrfilm only)");
                scene_.width = get_int(c, "width", 768);
                scene_.height = get_int(c, "height", 576);
                for (pugi::xml_node f : c.children("rfilter")) {
                    std::string ft = attr(f, "type");
                    if (ft == "gaussian") {
                        float sd = get_float(f, "stddev", 0.5f);
                        if (!(sd > 0.0f && sd <= 16.0f)) throw fail(f, "stddev must be in (0, 16]");
                        scene_.camera.filter_stddev = sd;
                    } else if (ft != "box") {
                        throw fail(f, "unsupported rfilter (box, gaussian)");
                    }
                }
                if (scene_.width <= 0 || scene_.height <= 0 || scene_.width > 65536 ||
                    scene_.height > 65536)
                    throw fail(c, "width and height must be 1 .. 65536");
            } else if (tag == "sampler") {
                int spp = get_int(c, "sample_count", 4);
                if (spp <= 0) throw fail(c, "sample_count must be positive");
                scene_.spp = static_cast<uint32_t>(spp);
                if (prop(c, "seed")) scene_.seed = get_int(c, "seed", 0);
            }
        }
        float fov = get_float(n, "fov", 39.3077f);
        std::string axis = get_string(n, "fov_axis", "x");
        if (!(fov > 0.0f && fov < 180.0f)) throw fail(n, "fov must be in (0, 180) degrees");
        if (axis != "x" && axis != "y") throw fail(prop(n, "fov_axis"), "fov_axis must be x or y");
        float aspect = float(scene_.width) / float(scene_.height);
        scene_.camera.vfov_deg =
            axis == "y"
                ? fov
                : glm::degrees(2.0f * std::atan(std::tan(glm::radians(fov) * 0.5f) / aspect));
        glm::mat4 m = transform(n);
        glm::vec3 pos(m * glm::vec4(0, 0, 0, 1)), dir(m * glm::vec4(0, 0, 1, 0)),
            up(m * glm::vec4(0, 1, 0, 0));
        scene_.camera.position = pos;
        scene_.camera.target = pos + glm::normalize(dir);
        scene_.camera.up = glm::normalize(up);
    }

    SceneMaterial bsdf(pugi::xml_node n) {
        std::string type = attr(n, "type");
        SceneMaterial m;
        std::string name = n.attribute("id") ? attr(n, "id") : type;
        if (type == "twosided") {
            pugi::xml_node inner = n.child("bsdf");
            if (!inner) throw fail(n, "twosided needs a nested <bsdf>");
            m = bsdf(inner);
        } else if (type == "diffuse") {
            m = lambert(name, get_rgb(n, "reflectance", glm::vec3(0.5f)));
        } else if (type == "conductor") {
            if (prop(n, "material")) {  // a mirror tinted by the metal's normal reflectance
                m = mirror(name, metal_named(n).f0);
            } else {
                m = mirror(name, get_rgb(n, "specular_reflectance", glm::vec3(1.0f)));
            }
        } else if (type == "roughconductor") {
            std::string dist = get_string(n, "distribution", "beckmann");
            if (dist != "beckmann" && dist != "ggx")
                throw fail(n, "distribution must be beckmann or ggx");
            float a = get_float(n, "alpha", 0.1f);
            float au = get_float(n, "alpha_u", a), av = get_float(n, "alpha_v", a);
            if (!(au > 0.0f) || !(av > 0.0f)) throw fail(n, "alpha must be positive");
            m = rough_conductor(name, metal_named(n), au, av, dist == "beckmann");
        } else if (type == "dielectric") {
            float ii = get_float(n, "int_ior", 1.5046f), ei = get_float(n, "ext_ior", 1.000277f);
            if (!(ii > 0.0f && ei > 0.0f)) throw fail(n, "indices of refraction must be positive");
            m = dielectric(name, ii / ei);
        } else if (type == "plastic" || type == "roughplastic") {
            glm::vec3 kd = get_rgb(n, "diffuse_reflectance", glm::vec3(0.5f));
            float ior = get_float(n, "int_ior", 1.49f) / get_float(n, "ext_ior", 1.000277f);
            m = type == "plastic" ? plastic(name, kd, ior)
                                  : rough_plastic(name, kd, ior, get_float(n, "alpha", 0.1f));
        } else if (type == "phong") {
            glm::vec3 kd = get_rgb(n, "diffuse_reflectance", glm::vec3(0.5f));
            glm::vec3 ks = get_rgb(n, "specular_reflectance", glm::vec3(0.2f));
            glm::vec3 sum = kd + ks;
            if (glm::max(sum.r, glm::max(sum.g, sum.b)) > 1.0f + 1e-6f)
                throw fail(n, "diffuse_reflectance + specular_reflectance above 1 creates energy");
            m = phong(name, kd, ks, get_float(n, "exponent", 30.0f));
        } else if (type == "blinnphong") {
            m = blinn_phong(name, metal_named(n), get_float(n, "exponent", 50.0f));
        } else {
            throw fail(n, "unsupported bsdf");
        }
        if (glm::max(m.albedo.r, glm::max(m.albedo.g, m.albedo.b)) > 1.0f)
            throw fail(n, "reflectance above 1 creates energy");
        if (n.attribute("id")) bsdfs_[attr(n, "id")] = m;
        return m;
    }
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

    void shape(pugi::xml_node n) {
        std::string type = attr(n, "type");
        MeshData mesh;
        auto tri = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec2 ta, glm::vec2 tb,
                       glm::vec2 tc) {
            mesh.triangles.push_back({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z});
            TriangleShading sh;
            sh.uv[0] = ta, sh.uv[1] = tb, sh.uv[2] = tc;
            mesh.shading.push_back(sh);
        };
        if (type == "obj" || type == "ply") {
            std::string file = get_string(n, "filename", "");
            if (file.empty()) throw fail(n, "filename is missing");
            fs::path p = fs::path(path_).parent_path() / file;
            if (!fs::exists(p)) throw fail(n, "mesh file " + p.string() + " not found");
            mesh = type == "obj" ? load_obj_mesh(p.string(), get_bool(n, "flip_tex_coords", true))
                                 : load_ply(p.string());
        } else if (type == "rectangle") {  // uv = (x, y) / 2 + 1/2, as Mitsuba's
            glm::vec3 a(-1, -1, 0), b(1, -1, 0), c(1, 1, 0), d(-1, 1, 0);
            tri(a, b, c, {0, 0}, {1, 0}, {1, 1});
            tri(a, c, d, {0, 0}, {1, 1}, {0, 1});
        } else if (type == "disk") {  // unit disk in z = 0 facing +z, as a 64-triangle fan
            // Mitsuba's uv = (r, phi / 2 pi); the centre takes the middle phi of its triangle.
            const int k = 64;
            for (int i = 0; i < k; ++i) {
                float a0 = 2.0f * 3.14159265f * i / k, a1 = 2.0f * 3.14159265f * (i + 1) / k;
                tri({0, 0, 0}, {std::cos(a0), std::sin(a0), 0}, {std::cos(a1), std::sin(a1), 0},
                    {0, (i + 0.5f) / k}, {1, float(i) / k}, {1, float(i + 1) / k});
            }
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
            throw fail(n, "unsupported shape");
        }
        glm::mat4 m = transform(n);
        bool flip = get_bool(n, "flip_normals", false);
        SceneMaterial mat = lambert("default", glm::vec3(0.5f));
        for (pugi::xml_node c : n.children()) {
            std::string tag = c.name();
            if (tag == "bsdf") {
                mat = bsdf(c);
            } else if (tag == "ref") {
                auto it = bsdfs_.find(attr(c, "id"));
                if (it == bsdfs_.end()) throw fail(c, "no bsdf with id '" + attr(c, "id") + "'");
                mat = it->second;
            }
        }
        for (pugi::xml_node c : n.children("emitter")) {
            if (attr(c, "type") != "area")
                throw fail(c, "unsupported emitter on a shape (area only)");
            mat.emission = get_rgb(c, "radiance", glm::vec3(1.0f));
            if (glm::min(mat.emission.r, glm::min(mat.emission.g, mat.emission.b)) < 0.0f)
                throw fail(c, "negative radiance");
        }
        uint32_t mi = scene_.add_material(mat);
        bool mirror_m = glm::determinant(m) < 0.0f;  // a mirroring transform flips the winding
        // Vertex normals go through the inverse transpose (a singular to_world leaves none);
        // face_normals drops them, as in Mitsuba.
        bool normals = !get_bool(n, "face_normals", false) && glm::determinant(glm::mat3(m)) != 0;
        glm::mat3 normal_m = normals ? glm::inverseTranspose(glm::mat3(m)) : glm::mat3(0.0f);
        if (flip) normal_m = -normal_m;
        for (size_t i = 0; i < mesh.triangles.size(); ++i) {
            const Triangle& t = mesh.triangles[i];
            TriangleShading sh = mesh.shading[i];
            glm::vec3 a = glm::vec3(m * glm::vec4(t.v0x, t.v0y, t.v0z, 1));
            glm::vec3 b = glm::vec3(m * glm::vec4(t.v1x, t.v1y, t.v1z, 1));
            glm::vec3 c = glm::vec3(m * glm::vec4(t.v2x, t.v2y, t.v2z, 1));
            for (glm::vec3& v : sh.n) v = normal_m * v;
            clean_normals(sh);
            if (flip != mirror_m) {  // the same corners, the other way round
                std::swap(b, c);
                std::swap(sh.n[1], sh.n[2]);
                std::swap(sh.uv[1], sh.uv[2]);
            }
            scene_.add_triangle(a, b, c, mi, sh);
        }
    }

    std::string path_, text_;
    std::map<std::string, std::string> defines_, params_;
    std::map<std::string, SceneMaterial> bsdfs_;
    pugi::xml_document doc_;
    Scene scene_;
};
}  // namespace

Scene load_mitsuba(const std::string& path, const std::map<std::string, std::string>& defines) {
    return Parser(path, defines).parse();
}
}  // namespace tide
