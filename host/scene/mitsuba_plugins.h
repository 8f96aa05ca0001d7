// The Mitsuba 3 plugins Tide reads, one table: each plugin (element tag and type) with the
// parameters the loader reads. The table is the loader's contract, held from both sides:
//   - XmlReader::prop refuses to read a parameter of a plugin element that the table does not
//     list (an internal error naming this file), so the loader cannot read what is not listed;
//   - the test MitsubaPlugins.EveryListedParameterLoads loads a scene per listed parameter, each
//     set to its example value, and the loader's check_read refuses any it does not read;
//   - `tide plugins --markdown` prints the README's plugin list from it, and the test
//     readme_plugins checks that the README holds exactly that list.
#pragma once
#include <string>
#include <vector>

namespace tide {
struct PluginParam {
    const char* name;
    // The kind and an example value, "kind:value": float, integer, boolean, string, rgb,
    // spectrum, point, vector (value as Mitsuba's value attribute), transform (the inner XML),
    // texture (a texture type, nested), xml (the XML itself, for a parameter that needs another).
    // $assets and $scenes name the test's data directories.
    const char* example;
};

struct Plugin {
    const char* element;  // the XML tag: bsdf, shape, emitter, ...
    const char* type;     // the type attribute
    const char* note;     // for the README: what Tide does that a user should know
    std::vector<PluginParam> params;
    const char* context = "";  // XML every example of it needs inside the element
};

// The table, in the README's order.
const std::vector<Plugin>& mitsuba_plugins();
// The entry for <element type="type">, or nullptr.
const Plugin* find_plugin(const std::string& element, const std::string& type);
// Whether plugin elements of this tag are described by the table (bsdf, shape, ...).
bool is_plugin_element(const std::string& element);
// "a, b, c": the types the table lists for an element tag, for error messages.
std::string plugin_types(const std::string& element);
// The README's list (a Markdown table per element kind).
std::string plugins_markdown();
// The XML of property `p` at its example value.
std::string example_xml(const PluginParam& p);
}  // namespace tide
