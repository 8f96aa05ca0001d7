#include "app/option_values.h"

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tide::app {
namespace {
// 16384, 0.5, 1e+20: whole values without a fraction or an exponent.
std::string format_number(double v) {
    char buf[40];
    if (v == std::floor(v) && std::fabs(v) < 1e15)
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else
        std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// Decimal digits with an optional sign; nothing when it is not one or does not fit.
std::optional<long long> read_whole(const std::string& s) {
    size_t i = 0;
    const bool negative = !s.empty() && s[0] == '-';
    if (!s.empty() && (s[0] == '-' || s[0] == '+')) i = 1;
    if (i == s.size()) return std::nullopt;
    unsigned long long v = 0;
    for (; i < s.size(); ++i) {
        if (s[i] < '0' || s[i] > '9') return std::nullopt;
        v = v * 10 + static_cast<unsigned>(s[i] - '0');
        if (v > static_cast<unsigned long long>(LLONG_MAX)) return std::nullopt;
    }
    const long long x = static_cast<long long>(v);
    return negative ? -x : x;
}
}  // namespace

Accepted Accepted::whole(long long lo, long long hi) {
    Accepted a;
    a.whole_ = true;
    a.ilo_ = lo;
    a.ihi_ = hi;
    return a;
}

Accepted Accepted::number(double lo, std::optional<double> hi, const char* unit, bool above) {
    Accepted a;
    a.whole_ = false;
    a.lo_ = lo;
    a.hi_ = hi;
    a.unit_ = unit;
    a.above_ = above;
    return a;
}

Accepted Accepted::or_word(const char* word, const char* meaning) const {
    Accepted a = *this;
    a.word_ = word;
    a.meaning_ = meaning;
    return a;
}

std::string Accepted::describe() const {
    std::string s;
    if (whole_) {
        s = "a whole number from " + std::to_string(ilo_) + " to " + std::to_string(ihi_);
    } else {
        s = std::string("a number") + (unit_ ? std::string(" of ") + unit_ : "");
        const std::string lo = format_number(lo_);
        if (hi_ && !above_)
            s += " from " + lo + " to " + format_number(*hi_);
        else
            s += (above_ ? " > " : " >= ") + lo + (hi_ ? " and <= " + format_number(*hi_) : "");
    }
    if (word_) s += std::string(" or ") + word_ + " (" + meaning_ + ")";
    return s;
}

std::string Accepted::brief() const {
    std::string s;
    if (whole_)
        s = std::to_string(ilo_) + ".." + std::to_string(ihi_);
    else if (hi_ && !above_)
        s = format_number(lo_) + ".." + format_number(*hi_);
    else
        s = (above_ ? "> " : ">= ") + format_number(lo_) +
            (hi_ ? ", <= " + format_number(*hi_) : "");
    if (word_) s += std::string(" or ") + word_;
    return s;
}

std::optional<std::string> Accepted::read(const std::string& text) const {
    if (word_ && text == word_) return text;
    if (whole_) {
        std::optional<long long> v = read_whole(text);
        if (!v || *v < ilo_ || *v > ihi_) return std::nullopt;
        return std::to_string(*v);  // CLI11 reads 010 as octal and 0x10 as hexadecimal
    }
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);  // CLI11 reads it with strtold alike
    if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
    if (above_ ? !(v > lo_) : !(v >= lo_)) return std::nullopt;
    if (hi_ && !(v <= *hi_)) return std::nullopt;
    return text;
}

std::string Accepted::error(const std::string& flag, const std::string& got) const {
    return value_error(flag, describe(), got);
}

std::string value_error(const std::string& flag, const std::string& accepted,
                        const std::string& got) {
    return flag + " must be " + accepted + ", got " + (got.empty() ? "\"\"" : got);
}

CLI::Option* accept(CLI::Option* opt, const Accepted& accepted) {
    const std::string flag = opt->get_name();
    return opt->transform(CLI::Validator(
        [accepted, flag](std::string& value) {
            std::optional<std::string> v = accepted.read(value);
            if (!v) throw OptionValueError(accepted.error(flag, value));
            value = *v;
            return std::string();
        },
        accepted.brief()));
}
}  // namespace tide::app
