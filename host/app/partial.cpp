#include "app/partial.h"

#include <algorithm>
#include <cstdlib>

#include "app/render_args.h"
#include "error.h"

namespace tide::app {
std::string format_ranges(const Ranges& r) {
    std::string s;
    for (const auto& [b, e] : r)
        s += (s.empty() ? "" : ",") + std::to_string(b) + ":" + std::to_string(e);
    return s;
}

Ranges parse_ranges(const std::string& s, const std::string& file) {
    Ranges r;
    const char* p = s.c_str();
    while (*p) {
        char* end = nullptr;
        uint64_t b = std::strtoull(p, &end, 10);
        if (end == p || *end != ':')
            throw Error(file + ": bad tide:sample_ranges \"" + s + "\" (expected b:e,...)");
        p = end + 1;
        uint64_t e = std::strtoull(p, &end, 10);
        if (end == p || e <= b || (*end != ',' && *end != '\0'))
            throw Error(file + ": bad tide:sample_ranges \"" + s + "\" (expected b:e,...)");
        r.emplace_back(b, e);
        p = *end ? end + 1 : end;
    }
    if (r.empty()) throw Error(file + ": no tide:sample_ranges (not a Tide render?)");
    return r;
}

Ranges merge_ranges(const Ranges& a, const std::string& file_a, const Ranges& b,
                    const std::string& file_b) {
    Ranges all = a;
    all.insert(all.end(), b.begin(), b.end());
    std::sort(all.begin(), all.end());
    Ranges out;
    for (const auto& r : all) {
        if (!out.empty() && r.first < out.back().second)
            throw Error("overlapping samples: " + file_a + " holds " + format_ranges(a) + " and " +
                        file_b + " holds " + format_ranges(b) +
                        " (linear sample indices); merge only disjoint sample ranges");
        if (!out.empty() && r.first == out.back().second)
            out.back().second = r.second;
        else
            out.push_back(r);
    }
    return out;
}

void check_same_render(const Metadata& a, const std::string& file_a, const Metadata& b,
                       const std::string& file_b) {
    for (const auto& [key, unused] : render_identity(RenderArgs{}, RenderOptions{}, 0, 0)) {
        auto has = [&](const Metadata& md) {
            return std::any_of(md.begin(), md.end(),
                               [&](const auto& kv) { return kv.first == key; });
        };
        if (!has(a) || !has(b))
            throw Error((has(a) ? file_b : file_a) + ": no " + key +
                        " (not written by this version of tide render?)");
        std::string va = metadata_value(a, key), vb = metadata_value(b, key);
        if (va != vb)
            throw Error("incompatible renders: " + key + " is \"" + va + "\" in " + file_a +
                        " but \"" + vb + "\" in " + file_b);
    }
    // Written only when the preview light was on; absent means none.
    auto preview = [](const Metadata& md) {
        std::string v = metadata_value(md, kPreviewLightKey);
        return v.empty() ? std::string("none") : v;
    };
    if (preview(a) != preview(b))
        throw Error(std::string("incompatible renders: ") + kPreviewLightKey + " is \"" +
                    preview(a) + "\" in " + file_a + " but \"" + preview(b) + "\" in " + file_b +
                    " (--no-preview-light)");
}
}  // namespace tide::app
