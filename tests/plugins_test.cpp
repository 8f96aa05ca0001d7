// The plugin table (host/scene/mitsuba_plugins.h) against the loader: every listed plugin and
// parameter loads at its example value, and the loader cannot read an unlisted one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "error.h"
#include "scene/mitsuba_loader.h"
#include "scene/mitsuba_plugins.h"
#include "scene/mitsuba_xml.h"

namespace tide {
namespace {
namespace fs = std::filesystem;

const std::map<std::string, std::string> kDirs = {
    {"scenes", TIDE_SCENE_DIR}, {"assets", TIDE_REFERENCE_DIR "/../mitsuba/scenes/assets"}};

// A scene holding plugin p with body `inner` (its context and one parameter).
std::string scene_with(const Plugin& p, const std::string& inner) {
    std::string e = p.element, t = p.type;
    std::string self = "<" + e + " type=\"" + t + "\">" + inner + "</" + e + ">";
    const std::string sky = "<emitter type=\"constant\"/>", ball = "<shape type=\"sphere\"/>";
    std::string body;
    if (e == "shape") body = self + sky;
    // A shapegroup is seen through an instance of it; an instance refers to a group before it.
    const std::string group = "<shape type=\"shapegroup\" id=\"group\">";
    if (t == "shapegroup")
        body = group + inner + "</shape><shape type=\"instance\"><ref id=\"group\"/></shape>" + sky;
    if (t == "instance") body = group + "<shape type=\"sphere\"/></shape>" + self + sky;
    if (e == "bsdf") body = "<shape type=\"sphere\">" + self + "</shape>" + sky;
    // A mesh_attribute needs a mesh with colours.
    const std::string mesh = t == "mesh_attribute"
                                 ? "<shape type=\"ply\"><string name=\"filename\" "
                                   "value=\"$assets/colour-ico.ply\"/>"
                                 : "<shape type=\"rectangle\">";
    if (e == "texture")
        body = mesh + "<bsdf type=\"diffuse\"><texture type=\"" + t + "\" name=\"reflectance\">" +
               inner + "</texture></bsdf></shape>" + sky;
    if (e == "emitter")
        body = t == "area" ? "<shape type=\"rectangle\">" + self + "</shape>" : ball + self;
    if (e == "sensor") body = self + ball + sky;
    if (e == "film") body = "<sensor type=\"perspective\">" + self + "</sensor>" + ball + sky;
    if (e == "rfilter")
        body = "<sensor type=\"perspective\"><film type=\"hdrfilm\">" + self + "</film></sensor>" +
               ball + sky;
    if (e == "sampler") body = "<sensor type=\"perspective\">" + self + "</sensor>" + ball + sky;
    if (e == "integrator") body = self + ball + sky;
    return "<scene version=\"3.0.0\">" + body + "</scene>";
}

std::string load_error(const std::string& xml) {
    fs::path path = fs::temp_directory_path() / ("tide_plugins_" + std::to_string(::getpid()));
    std::ofstream(path) << xml;
    std::string what;
    try {
        load_mitsuba(path.string(), kDirs);
    } catch (const Error& e) {
        what = e.what();
    }
    fs::remove(path);
    return what;
}

TEST(MitsubaPlugins, EveryListedParameterLoads) {
    int loaded = 0;
    for (const Plugin& p : mitsuba_plugins()) {
        EXPECT_EQ(load_error(scene_with(p, p.context)), "") << p.element << " " << p.type;
        for (const PluginParam& q : p.params) {
            std::string ctx = p.context;
            std::string named = std::string("name=\"") + q.name + "\"";
            std::string inner = ctx.find(named) != std::string::npos ? ctx : ctx + example_xml(q);
            EXPECT_EQ(load_error(scene_with(p, inner)), "")
                << p.element << " " << p.type << " " << q.name << ": " << inner;
            ++loaded;
        }
    }
    EXPECT_GT(loaded, 100);
}

// Controls: a parameter the table does not list is refused in the scene (check_read), and the
// reader refuses to read one (the loader's side of the contract).
TEST(MitsubaPlugins, UnlistedParametersAreRefused) {
    const Plugin* diffuse = find_plugin("bsdf", "diffuse");
    ASSERT_NE(diffuse, nullptr);
    std::string e = load_error(scene_with(*diffuse, "<float name=\"roughness\" value=\"1\"/>"));
    EXPECT_NE(e.find("roughness"), std::string::npos) << e;

    fs::path path = fs::temp_directory_path() / ("tide_plugins_r" + std::to_string(::getpid()));
    std::ofstream(path) << "<scene version=\"3.0.0\"><bsdf type=\"diffuse\"/></scene>";
    XmlReader reader(path.string(), {});
    pugi::xml_node bsdf = reader.load(path.string()).child("bsdf");
    EXPECT_NO_THROW(reader.prop(bsdf, "reflectance"));
    try {
        reader.prop(bsdf, "alpha");
        ADD_FAILURE() << "an unlisted parameter was read";
    } catch (const Error& x) {
        EXPECT_NE(std::string(x.what()).find("plugin table"), std::string::npos) << x.what();
    }
    fs::remove(path);
    EXPECT_EQ(find_plugin("bsdf", "hair"), nullptr);
    EXPECT_NE(load_error(scene_with(Plugin{"bsdf", "hair", "", {}}, ""))
                  .find("Tide reads: diffuse, conductor"),
              std::string::npos);
}
}  // namespace
}  // namespace tide
