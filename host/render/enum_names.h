// The names of a render option's values, one table per option: what the command line accepts
// (CLI11's CheckedTransformer or IsMember, app/render_args.cpp), what is printed and what the
// EXR metadata records. A table lists (value, name) pairs; the enums' tables are beside them
// (render/wavefront.h, render/sort_keys.h), found by enum_names(E) for enum_name(v).
#pragma once
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tide {
template <class T>
struct EnumName {
    T value;
    const char* name;
};

// The name of `v` in `table`; "?" where the table lacks it.
template <class T, size_t N>
constexpr const char* name_of(const EnumName<T> (&table)[N], T v) {
    for (const EnumName<T>& n : table)
        if (n.value == v) return n.name;
    return "?";
}

// The value named `name` in `table`; none where the table has no such name.
template <class T, size_t N>
std::optional<T> value_of(const EnumName<T> (&table)[N], const std::string& name) {
    for (const EnumName<T>& n : table)
        if (name == n.name) return n.value;
    return std::nullopt;
}

// The names in table order (for CLI::IsMember) and name -> value (for CLI::CheckedTransformer).
template <class T, size_t N>
std::vector<std::string> names_of(const EnumName<T> (&table)[N]) {
    std::vector<std::string> out;
    for (const EnumName<T>& n : table) out.push_back(n.name);
    return out;
}
template <class T, size_t N>
std::map<std::string, T> name_map(const EnumName<T> (&table)[N]) {
    std::map<std::string, T> out;
    for (const EnumName<T>& n : table) out.emplace(n.name, n.value);
    return out;
}

// The name of an enum value, from the table that enum_names(E) (found by argument-dependent
// lookup, beside the enum) returns.
template <class E>
constexpr const char* enum_name(E v) {
    return name_of(enum_names(v), v);
}
}  // namespace tide
