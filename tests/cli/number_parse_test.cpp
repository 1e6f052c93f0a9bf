// The shared command-line parser: whole-string, overflow-safe, finite, in range, and
// every error names the option.
#include "number_parse.h"

#include <gtest/gtest.h>

using namespace glint::cli;

namespace {

// The message of the UsageError `f` throws ("" if none).
template <typename F> std::string usageError(F&& f) {
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(NumberParse, UnsignedAcceptsOnlyWholeIntegersInRange) {
    EXPECT_EQ(parseUnsigned("--frames", "1", 1, 10), 1u);
    EXPECT_EQ(parseUnsigned("--frames", "10", 1, 10), 10u);
    EXPECT_EQ(parseUnsigned("--n", "18446744073709551615", 0, UINT64_MAX), UINT64_MAX);
    for (const char* bad : {"", "0", "11", "-1", "+1", " 1", "1 ", "1e12", "1.0", "0x5", "abc", "5abc",
                            "99999999999999999999", "18446744073709551616"})
        EXPECT_NE(usageError([&] { parseUnsigned("--frames", bad, 1, 10); }).find("--frames: "),
                  std::string::npos)
            << "'" << bad << "' was accepted";
}

TEST(NumberParse, IntegerErrorsSayWhatWasExpected) {
    EXPECT_EQ(parseInteger("--hiz-start", "-3", -5, 5), -3);
    EXPECT_EQ(usageError([] { parseInteger("--iterations", "1e12", 1, 1000000); }),
              "--iterations: '1e12' is not an integer (expected an integer in 1..1000000)");
    EXPECT_EQ(usageError([] { parseInteger("--iterations", "99999999999999999999", 1, 1000000); }),
              "--iterations: '99999999999999999999' is out of range (expected an integer in 1..1000000)");
}

TEST(NumberParse, RealRejectsNonFiniteOutOfRangeAndGarbage) {
    EXPECT_DOUBLE_EQ(parseReal("--edge-fade", "0.25", {0.0, 0.5}), 0.25);
    EXPECT_DOUBLE_EQ(parseReal("--edge-fade", "0", {0.0, 0.5}), 0.0);
    EXPECT_DOUBLE_EQ(parseReal("--edge-fade", "5e-1", {0.0, 0.5}), 0.5);
    for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e400", "0.6", "-0.1", "0.1x",
                            "", " 0.1", "0x1p-2", ","})
        EXPECT_NE(usageError([&] {
                      parseReal("--edge-fade", bad, {0.0, 0.5});
                  }).find("--edge-fade: "),
                  std::string::npos)
            << "'" << bad << "' was accepted";
    EXPECT_EQ(usageError([] {
                  parseReal("--thickness", "nan", {0.0, 1.0, true});
              }),
              "--thickness: 'nan' is not finite (expected a finite number in (0, 1])");
    EXPECT_FALSE(usageError([] { parseReal("--thickness", "0", {0.0, 1.0, true}); }).empty());
}

TEST(NumberParse, SizeIsWxHWithBothSidesInRange) {
    EXPECT_EQ(parseSize("--size", "1280x720", 1, 16384), (Size2{1280, 720}));
    for (const char* bad : {"99999999999999999999x10", "4294967300x4", "0x10", "10x0", "16385x1", "10", "10x",
                            "x10", "10x10x10", "10X10", "10x10 ", "-1x10", "1e3x10", "10x10abc"})
        EXPECT_NE(usageError([&] { parseSize("--size", bad, 1, 16384); }).find("--size: "), std::string::npos)
            << "'" << bad << "' was accepted";
    EXPECT_EQ(usageError([] { parseSize("--sizes", "4294967300x4", 4, 16384); }),
              "--sizes: '4294967300x4' is out of range (each side 4..16384)");
}

TEST(NumberParse, ListsRejectEmptyItems) {
    EXPECT_EQ(splitList("--sizes", "64x36,128x72"), (std::vector<std::string>{"64x36", "128x72"}));
    EXPECT_EQ(splitList("--sizes", "64x36"), (std::vector<std::string>{"64x36"}));
    for (const char* bad : {"", ",", "a,", ",a", "a,,b"})
        EXPECT_NE(usageError([&] { splitList("--sizes", bad); }).find("--sizes: "), std::string::npos)
            << "'" << bad << "' was accepted";
}
