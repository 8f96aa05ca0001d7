// The render options' table (app/render_args.h): every option declared as changing the image
// is in the render identity, the identity changes (and tide merge's and --resume's check
// refuses) when any of them changes, and the other options leave it as it is (the control).
// Also the enums' name tables (render/enum_names.h) and what the numeric options accept
// (app/option_values.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/option_values.h"
#include "app/partial.h"
#include "app/render_args.h"
#include "error.h"
#include "render/enum_names.h"

namespace tide::app {
namespace {
std::string first_name(const char* flag) {
    std::string f = flag;
    return f.substr(0, f.find(','));
}

// Arguments of tide render: flag -> value ("" for a flag without one), "scene" the positional.
// The size is given, and neither built-in has a depth or filter of its own (the Cornell box has
// Mitsuba's), so that the other built-in scene changes the scene alone.
using Args = std::map<std::string, std::string>;
const Args kBase = {{"scene", "furnace"}, {"--width", "32"}, {"--height", "24"}};

// kBase with `opt` at its example value.
Args with_example(const RenderOption& opt) {
    Args args = kBase;
    args[first_name(opt.flag)] = opt.example;
    return args;
}

// Parses `args` with tide render's options into `a`.
void parse(const Args& args, CLI::App& cli, RenderArgs& a) {
    add_render_options(&cli, a);
    std::vector<std::string> list = {"render", args.at("scene")};
    for (const auto& [flag, v] : args) {
        if (flag == "scene") continue;
        list.push_back(flag);
        if (!v.empty()) list.push_back(v);
    }
    std::vector<const char*> argv;
    for (const std::string& s : list) argv.push_back(s.c_str());
    cli.parse(static_cast<int>(argv.size()), argv.data());
    note_given_options(&cli, a);
}

// The render identity of tide render with these arguments, as render_to_files computes it:
// parsed, the scene loaded, the options resolved for it.
Metadata identity_of(const Args& args) {
    RenderArgs a;
    CLI::App cli("render");
    parse(args, cli, a);
    Scene scene = load_scene(a.scene, parse_defines(a.defines));
    RenderOptions o = make_render_options(a, scene);
    return render_identity(a, o, o.width > 0 ? o.width : scene.width,
                           o.height > 0 ? o.height : scene.height);
}

// The keys whose values differ; a and b hold the same keys in the same order.
std::vector<std::string> differing_keys(const Metadata& a, const Metadata& b) {
    std::vector<std::string> keys;
    EXPECT_EQ(a.size(), b.size());
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        EXPECT_EQ(a[i].first, b[i].first);
        if (a[i].second != b[i].second) keys.push_back(a[i].first);
    }
    return keys;
}

TEST(RenderOptionTable, EveryImageOptionIsInTheIdentityAndNoOtherOption) {
    const std::vector<std::string> keys = render_identity_keys();
    const Metadata identity = identity_of(kBase);
    ASSERT_EQ(identity.size(), keys.size());
    for (size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(identity[i].first, keys[i]);
    std::set<std::string> declared;
    for (const RenderOption& opt : render_option_table()) {
        SCOPED_TRACE(opt.flag);
        ASSERT_NE(opt.add, nullptr);
        if (opt.effect == Effect::Image) {
            ASSERT_NE(opt.attribute, nullptr) << "changes the image but is not in the identity";
            EXPECT_NE(opt.value, nullptr);
            const std::string key = std::string("tide:") + opt.attribute;
            EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end());
            declared.insert(key);
        } else {
            // In the identity, it would refuse merging renders that only differ in how they ran
            // (cli_partial resumes a wavefront render with the megakernel).
            EXPECT_EQ(opt.attribute, nullptr) << "never changes the image but is in the identity";
        }
    }
    EXPECT_EQ(declared, std::set<std::string>(keys.begin(), keys.end()));
    EXPECT_EQ(keys.front(), "tide:scene_hash");
    EXPECT_EQ(metadata_value(identity, "tide:size"), "32x24");
    EXPECT_EQ(metadata_value(identity, "tide:defines"), "none");
}

TEST(RenderOptionTable, FlagsAreUniqueAndEveryExampleIsGiven) {
    std::set<std::string> flags;
    for (const RenderOption& opt : render_option_table()) {
        SCOPED_TRACE(opt.flag);
        EXPECT_TRUE(flags.insert(first_name(opt.flag)).second);
        RenderArgs a;
        CLI::App cli("render");
        ASSERT_NO_THROW(parse(with_example(opt), cli, a));
        EXPECT_EQ(cli.count(first_name(opt.flag)), 1u);
    }
}

TEST(RenderOptionTable, IdentityChangesWithEveryImageOptionAndMergeRefusesIt) {
    const Metadata base = identity_of(kBase);
    int image_options = 0;
    for (const RenderOption& opt : render_option_table()) {
        if (opt.effect != Effect::Image) continue;
        SCOPED_TRACE(opt.flag);
        ++image_options;
        ASSERT_NE(opt.attribute, nullptr);
        const Metadata changed = identity_of(with_example(opt));
        const std::string key = std::string("tide:") + opt.attribute;
        EXPECT_EQ(differing_keys(base, changed), std::vector<std::string>{key});
        try {
            check_same_render(base, "a.exr", changed, "b.exr");
            ADD_FAILURE() << "check_same_render accepted another " << opt.flag;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    }
    EXPECT_GE(image_options, 13);
}

// The control: the options that never change the image (or only which samples are rendered)
// leave the identity as it is, and merge accepts the renders.
TEST(RenderOptionTable, OtherOptionsLeaveTheIdentity) {
    const Metadata base = identity_of(kBase);
    EXPECT_EQ(identity_of(kBase), base);
    int other_options = 0;
    for (const RenderOption& opt : render_option_table()) {
        if (opt.effect == Effect::Image) continue;
        SCOPED_TRACE(opt.flag);
        ++other_options;
        const Metadata same = identity_of(with_example(opt));
        EXPECT_EQ(same, base);
        EXPECT_NO_THROW(check_same_render(base, "a.exr", same, "b.exr"));
    }
    EXPECT_GE(other_options, 10);
}

template <class T, size_t N>
void expect_names_each_value_once(const EnumName<T> (&table)[N]) {
    std::set<std::string> names;
    for (const EnumName<T>& n : table) {
        SCOPED_TRACE(n.name);
        EXPECT_TRUE(names.insert(n.name).second);
        EXPECT_STREQ(name_of(table, n.value), n.name);
        EXPECT_EQ(value_of(table, n.name), n.value);
    }
    EXPECT_FALSE(value_of(table, "no-such-name").has_value());
}

TEST(EnumNames, EveryTableNamesEachValueOnce) {
    expect_names_each_value_once(kEstimatorNames);
    expect_names_each_value_once(kLightPickNames);
    expect_names_each_value_once(kPrecisionNames);
    expect_names_each_value_once(kSamplerNames);
    expect_names_each_value_once(kHemisphereNames);
    expect_names_each_value_once(kTriangleSamplingNames);
    expect_names_each_value_once(kSortModeNames);
    expect_names_each_value_once(kKernelModeNames);
    expect_names_each_value_once(kPipelineNames);
    EXPECT_STREQ(enum_name(Estimator::Nee), "nee");
    EXPECT_STREQ(enum_name(LightPick::Contribution), "contribution");
    EXPECT_STREQ(enum_name(Precision::Double), "double");
    EXPECT_STREQ(enum_name(Sampler::Sobol), "sobol");
    EXPECT_STREQ(enum_name(SortMode::Material), "material");
    EXPECT_STREQ(enum_name(KernelMode::Generic), "generic");
    EXPECT_STREQ(enum_name(Pipeline::Megakernel), "megakernel");
}

// The message of the error that parsing `args` gives ("" when none).
std::string parse_error(const Args& args) {
    RenderArgs a;
    CLI::App cli("render");
    try {
        parse(args, cli, a);
    } catch (const OptionValueError& e) {
        return e.what();
    }
    return "";
}

Args with(const std::string& flag, const std::string& value) {
    Args args = kBase;
    args[flag] = value;
    return args;
}

TEST(NumericOptions, SayWhatTheyAcceptAndWhatTheyGot) {
    EXPECT_EQ(parse_error(with("--width", "0")),
              "--width must be a whole number from 1 to 16384, got 0");
    EXPECT_EQ(parse_error(with("--height", "99999")),
              "--height must be a whole number from 1 to 16384, got 99999");
    EXPECT_EQ(parse_error(with("--spp", "-3")),
              "--spp must be a whole number from 1 to 4294967295, got -3");
    EXPECT_EQ(parse_error(with("--spp", "4294967296")),
              "--spp must be a whole number from 1 to 4294967295, got 4294967296");
    EXPECT_EQ(parse_error(with("--time-limit", "abc")),
              "--time-limit must be a number of seconds >= 0, got abc");
    EXPECT_EQ(parse_error(with("--max-depth", "0")),
              "--max-depth must be a whole number from 1 to 2147483647 or -1 (unlimited), got 0");
    EXPECT_EQ(parse_error(with("--memory", "0")),
              "--memory must be a number of MiB > 0 and <= 1073741824, got 0");
    EXPECT_EQ(parse_error(with("--clamp", "-1")),
              "--clamp must be a number > 0 or inf (no clamp), got -1");
    EXPECT_EQ(parse_error(with("--max-depth", "-1")), "");
    EXPECT_EQ(parse_error(with("--clamp", "inf")), "");
    EXPECT_EQ(parse_error(with("--time-limit", "0")), "");
}

TEST(NumericOptions, WholeNumbersAreDecimalAndNumbersFinite) {
    const Accepted whole = Accepted::whole(0, 100);
    EXPECT_EQ(whole.read("010"), "10");  // CLI11 alone would read octal 8
    EXPECT_EQ(whole.read("+7"), "7");
    EXPECT_EQ(whole.read("-0"), "0");
    for (const char* bad :
         {"0x10", "1e1", "1.0", "", "-", " 5", "5 ", "101", "99999999999999999999"})
        EXPECT_FALSE(whole.read(bad).has_value()) << bad;
    const Accepted number = Accepted::number(0.0, 1.0, nullptr, true);
    EXPECT_EQ(number.read("1e-1"), "1e-1");  // as given: --clamp's identity keeps its text
    for (const char* bad : {"0", "1.5", "nan", "inf", "-inf", "", "0.5x"})
        EXPECT_FALSE(number.read(bad).has_value()) << bad;
    EXPECT_EQ(number.describe(), "a number > 0 and <= 1");
    EXPECT_EQ(Accepted::number(0.0, 100.0).describe(), "a number from 0 to 100");
    EXPECT_EQ(Accepted::at_least(0.5, "seconds").brief(), ">= 0.5");
    EXPECT_EQ(Accepted::whole(1, 8).or_word("-1", "all").brief(), "1..8 or -1");
    EXPECT_EQ(value_error("--samples", "A:B", ""), "--samples must be A:B, got \"\"");
}

}  // namespace
}  // namespace tide::app
