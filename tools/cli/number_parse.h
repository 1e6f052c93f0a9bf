#pragma once
// The one parser for numbers and sizes on glint's command lines (samples and tools).
// Whole-string, overflow-safe, locale-free (std::from_chars): "12abc", "1e12" as an
// integer, "-1" as an unsigned, "99999999999999999999", NaN and infinity are errors,
// never a silently different value. Every error names the option it came from.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace glint::cli {

// A command-line usage error (exit code 2); what() starts with the option's name.
class UsageError : public std::runtime_error {
public:
    UsageError(std::string_view option, const std::string& problem);
};

uint64_t parseUnsigned(std::string_view option, std::string_view text, uint64_t min, uint64_t max);
int64_t parseInteger(std::string_view option, std::string_view text, int64_t min, int64_t max);

// Finite values in [min, max]; with `minExclusive` the value must be greater than min.
struct RealRange {
    double min = 0.0;
    double max = 0.0;
    bool minExclusive = false;
};
double parseReal(std::string_view option, std::string_view text, RealRange range);

struct Size2 {
    uint32_t width = 0;
    uint32_t height = 0;
    bool operator==(const Size2&) const = default;
};
// "WxH" with each side in [min, max].
Size2 parseSize(std::string_view option, std::string_view text, uint32_t min, uint32_t max);

// Comma-separated items; an empty item ("a,,b", a trailing comma) or an empty list is an error.
std::vector<std::string> splitList(std::string_view option, std::string_view text);

} // namespace glint::cli
