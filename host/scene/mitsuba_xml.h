// Reading Mitsuba 3 XML, below the level of scene objects: the documents of a scene (its file and
// the files it includes) with the file and line of every node for messages, $name parameters,
// typed property values, transforms, and which child properties each element read, so that
// what an element leaves unread is reported (check_read) instead of silently dropped.
#pragma once
#include <pugixml.hpp>

#include <glm/glm.hpp>
#include <list>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "error.h"

namespace tide {
// What a colour property is. A reflectance must lie in [0, 1], an emitted radiance or intensity
// must be >= 0; and wavelength:value spectra convert differently (spectrum.h).
// Unbounded: a quantity neither bounded nor emitted (a conductor's eta and k), which Mitsuba's
// RGB variants convert as a reflectance (D65-weighted) without the bound.
enum class ColorUse { Reflectance, Emission, Unbounded };

class XmlReader {
  public:
    XmlReader(const std::string& path, const std::map<std::string, std::string>& defines);

    // Reads and parses an XML file, the scene or (from an <include> element) one it includes,
    // and returns its root element. Roots with a version below 2, or included ones without a
    // version whose includer was below 2, are upgraded (camelCase names to snake_case). The
    // <default>s of a root <scene> are collected: a -D value or an earlier default wins.
    pugi::xml_node load(const std::string& file, pugi::xml_node from = pugi::xml_node());

    std::string where(pugi::xml_node n) const;  // "file:line" of the node
    // Errors and warnings name the file and line of node `at` and the element they concern:
    // "file:line: <tag type="...">: what". fail(n, what) is fail_in(n, n, what).
    Error fail(pugi::xml_node n, const std::string& what) const;
    Error fail_in(pugi::xml_node at, pugi::xml_node element, const std::string& what) const;
    void warn(pugi::xml_node at, pugi::xml_node element, const std::string& what) const;
    std::string attr(pugi::xml_node n, const char* name) const;  // with $name substituted
    // A file named inside n's document, found as Mitsuba's file resolver finds it: an absolute
    // path as it is; else in the directories of the <path> elements read so far (the latest
    // first), then that document's directory, then the scene file's; "" when in none.
    std::string resolve(pugi::xml_node n, const std::string& file) const;
    // The directories resolve(n, ...) searches, in order, for messages.
    std::string searched(pugi::xml_node n) const;
    // <path value="DIR">: DIR (relative to its document's directory, as in Mitsuba) joins the
    // resolver's directories, searched first. A directory that does not exist is an error.
    void add_search_path(pugi::xml_node n);
    // An index of refraction: a <float>, or a <string> naming one of Mitsuba's materials
    // ("bk7", "water", "air", ...; the list is in the error for another name).
    float get_ior(pugi::xml_node n, const char* name, float def) const;

    // The child property of n named `name` (any tag), or a null node; marks it read.
    pugi::xml_node prop(pugi::xml_node n, const char* name) const;
    void mark_read(pugi::xml_node child) const;
    // Whether n has a child property `name`, without reading it (for refusing one).
    bool given(pugi::xml_node n, const char* name) const;
    // Every child element of n not read is an error naming it (a nested object or property
    // Tide does not support, or one given twice), except properties in the ignore list
    // (mitsuba_ignored.h), which get a warning. Call once an element is fully read.
    void check_read(pugi::xml_node n) const;

    // Typed properties with defaults; a wrong tag, a texture, or a malformed, NaN or infinite
    // value is an error naming the property's line.
    float get_float(pugi::xml_node n, const char* name, float def) const;
    int get_int(pugi::xml_node n, const char* name, int def) const;
    std::string get_string(pugi::xml_node n, const char* name, const std::string& def) const;
    bool get_bool(pugi::xml_node n, const char* name, bool def) const;
    // <rgb>, <spectrum> (a constant, wavelength:value pairs or a file of them) or <float>,
    // checked for `use`.
    glm::vec3 get_rgb(pugi::xml_node n, const char* name, glm::vec3 def,
                      ColorUse use = ColorUse::Reflectance) const;
    // <point> or <vector>: x, y, z attributes (0 where missing) or value="x, y, z".
    glm::vec3 get_point(pugi::xml_node n, const char* name, glm::vec3 def) const;
    // <transform name="..."> composed in document order (translate, scale, rotate, matrix,
    // lookat); the identity when absent. A zero scale is an error.
    glm::mat4 transform(pugi::xml_node n, const char* name = "to_world") const;
    // A transform of texture coordinates (Mitsuba's to_uv) as a 2D affine map u' = M (u, v, 1):
    // translate (x, y), scale (x, y), rotate about z, matrix (3x3, or 4x4 whose z row and
    // column are dropped).
    glm::mat3 uv_transform(pugi::xml_node n, const char* name = "to_uv") const;

    std::vector<float> numbers(pugi::xml_node n, const std::string& text) const;
    float one_number(pugi::xml_node n, const std::string& text, const char* what) const;

  protected:
    std::string path_;  // the scene file
    std::map<std::string, std::string> defines_, params_;
    std::vector<std::string> search_;  // <path> directories, the latest first

  private:
    struct Source {
        std::string path, text;
        pugi::xml_document doc;
        bool old = false;  // upgraded from before Mitsuba 2
    };
    const Source* source_of(pugi::xml_node n) const;
    void check_listed(pugi::xml_node n, const char* name) const;
    static pugi::xml_node child_named(pugi::xml_node n, const char* name);
    glm::vec3 vec_attr(pugi::xml_node n, const char* name) const;
    glm::vec3 xyz(pugi::xml_node n, float def) const;
    glm::vec3 spectrum(pugi::xml_node p, const std::string& value, ColorUse use) const;
    glm::vec3 spectrum_file(pugi::xml_node p, ColorUse use) const;
    glm::vec3 spectrum_pairs(pugi::xml_node p, const std::vector<double>& nm,
                             const std::vector<double>& val, ColorUse use) const;
    void no_texture(pugi::xml_node p, const char* name) const;
    static void upgrade(pugi::xml_node n);

    std::list<Source> sources_;  // a list: Source addresses stay valid
    std::unordered_map<const void*, const Source*> by_document_;
    mutable std::unordered_set<const void*> read_;
};
}  // namespace tide
