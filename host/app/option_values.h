// What a numeric option accepts, checked while CLI11 parses and said the same way in every
// error (tide render's table, tide batch's jobs, compare, bench):
//   --width must be a whole number from 1 to 16384, got 0
//   --time-limit must be a number of seconds >= 0, got abc
//   --max-depth must be a whole number from 1 to 2147483647 or -1 (unlimited), got 0
// main prints it as "tide: error: ..." and exits 2, as for any other command-line error.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace tide::app {
class Accepted {
  public:
    // A whole number from lo to hi: decimal digits with an optional sign (no 0x, no 1e3).
    static Accepted whole(long long lo, long long hi);
    // A finite number as strtod reads it (1.5, 1e3), >= lo (> lo when `above`), <= hi when
    // given; `unit` names what it counts ("seconds": "a number of seconds >= 0").
    static Accepted number(double lo, std::optional<double> hi = std::nullopt,
                           const char* unit = nullptr, bool above = false);
    static Accepted at_least(double lo, const char* unit = nullptr) {
        return number(lo, std::nullopt, unit);
    }
    static Accepted above(double lo, const char* unit = nullptr) {
        return number(lo, std::nullopt, unit, true);
    }
    // Also the word itself, which means `meaning`: or_word("-1", "unlimited").
    Accepted or_word(const char* word, const char* meaning) const;

    // "a whole number from 1 to 16384", "a number of MiB > 0 and <= 1024 or inf (none)".
    std::string describe() const;
    // For --help, after the type: "1..16384", ">= 0", "0..100", "> 0 or inf".
    std::string brief() const;
    // `text` as CLI11 should read it (a whole number in decimal, a real number or the word as
    // given), or nothing when it is not accepted.
    std::optional<std::string> read(const std::string& text) const;
    // "--width must be a whole number from 1 to 16384, got 0".
    std::string error(const std::string& flag, const std::string& got) const;

  private:
    bool whole_ = true;
    long long ilo_ = 0, ihi_ = 0;
    double lo_ = 0.0;
    std::optional<double> hi_;
    bool above_ = false;
    const char* unit_ = nullptr;
    const char* word_ = nullptr;
    const char* meaning_ = nullptr;
};

// "FLAG must be ACCEPTED, got GOT": the one form of these messages, also for values checked
// after parsing (--samples A:B, a Mitsuba scene's own settings).
std::string value_error(const std::string& flag, const std::string& accepted,
                        const std::string& got);

// A value refused by its Accepted while parsing. A CLI::ParseError (main and tide batch report
// those) whose message is the whole line: CLI11's own validator errors gain a "--width: ".
class OptionValueError : public CLI::ParseError {
  public:
    explicit OptionValueError(std::string msg)
        : CLI::ParseError("OptionValueError", std::move(msg), CLI::ExitCodes::ValidationError) {}
};

// Checks each value of `opt` against `accepted` while parsing (throwing OptionValueError) and
// shows accepted.brief() after its type in --help (--width INT:1..16384). Returns `opt`.
CLI::Option* accept(CLI::Option* opt, const Accepted& accepted);
}  // namespace tide::app
