#include "number_parse.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace glint::cli {
namespace {

std::string quoted(std::string_view text) {
    return "'" + std::string(text) + "'";
}

// Parses the whole of `text` as T; false on any leftover character or overflow.
template <typename T> bool parseWhole(std::string_view text, T& value, std::errc& error) {
    const char* end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    error = result.ec;
    return result.ec == std::errc{} && result.ptr == end;
}

template <typename T>
T parseIntegral(std::string_view option, std::string_view text, T min, T max, const char* what) {
    const std::string expected =
        std::string(" (expected ") + what + " in " + std::to_string(min) + ".." + std::to_string(max) + ")";
    T value{};
    std::errc error{};
    if (!parseWhole(text, value, error)) {
        if (error == std::errc::result_out_of_range)
            throw UsageError(option, quoted(text) + " is out of range" + expected);
        throw UsageError(option, quoted(text) + " is not " + what + expected);
    }
    if (value < min || value > max)
        throw UsageError(option, quoted(text) + " is out of range" + expected);
    return value;
}

std::string formatReal(double v) {
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
    return std::string(buffer, r.ptr);
}

} // namespace

UsageError::UsageError(std::string_view option, const std::string& problem)
    : std::runtime_error(std::string(option) + ": " + problem) {}

uint64_t parseUnsigned(std::string_view option, std::string_view text, uint64_t min, uint64_t max) {
    return parseIntegral<uint64_t>(option, text, min, max, "an integer");
}

int64_t parseInteger(std::string_view option, std::string_view text, int64_t min, int64_t max) {
    return parseIntegral<int64_t>(option, text, min, max, "an integer");
}

double parseReal(std::string_view option, std::string_view text, RealRange range) {
    const std::string expected = std::string(" (expected a finite number in ") +
                                 (range.minExclusive ? "(" : "[") + formatReal(range.min) + ", " +
                                 formatReal(range.max) + "])";
    double value = 0.0;
    std::errc error{};
    // from_chars takes "nan", "inf" and "infinity": rejected below, as is overflow to infinity.
    if (!parseWhole(text, value, error)) {
        if (error == std::errc::result_out_of_range)
            throw UsageError(option, quoted(text) + " is out of range" + expected);
        throw UsageError(option, quoted(text) + " is not a number" + expected);
    }
    if (!std::isfinite(value))
        throw UsageError(option, quoted(text) + " is not finite" + expected);
    const bool aboveMin = range.minExclusive ? value > range.min : value >= range.min;
    if (!aboveMin || value > range.max)
        throw UsageError(option, quoted(text) + " is out of range" + expected);
    return value;
}

Size2 parseSize(std::string_view option, std::string_view text, uint32_t min, uint32_t max) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos || text.find('x', x + 1) != std::string_view::npos)
        throw UsageError(option, quoted(text) + " is not WxH (e.g. 1280x720)");
    const std::string range = " (each side " + std::to_string(min) + ".." + std::to_string(max) + ")";
    Size2 size;
    for (auto [part, side] :
         {std::pair{text.substr(0, x), &size.width}, std::pair{text.substr(x + 1), &size.height}}) {
        uint64_t value = 0;
        std::errc error{};
        if (!parseWhole(part, value, error)) {
            if (error == std::errc::result_out_of_range)
                throw UsageError(option, quoted(text) + " is out of range" + range);
            throw UsageError(option, quoted(text) + " is not WxH (e.g. 1280x720)");
        }
        if (value < min || value > max)
            throw UsageError(option, quoted(text) + " is out of range" + range);
        *side = static_cast<uint32_t>(value);
    }
    return size;
}

std::vector<std::string> splitList(std::string_view option, std::string_view text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string_view item =
            text.substr(start, comma == std::string_view::npos ? comma : comma - start);
        if (item.empty())
            throw UsageError(option, quoted(text) + " has an empty item (expected a comma-separated list)");
        items.emplace_back(item);
        if (comma == std::string_view::npos)
            return items;
        start = comma + 1;
    }
}

} // namespace glint::cli
