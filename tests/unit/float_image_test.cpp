// PFM float images (engine/io/float_image.h): exact round trip, clear errors.
#include "core/error.h"
#include "io/float_image.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using glint::io::FloatImage;

namespace {

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("glint_float_image_test_" + name)).string();
}

std::string errorReading(const std::string& path) {
    try {
        glint::io::readPfm(path);
    } catch (const glint::Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(FloatImage, PfmRoundTripIsExact) {
    FloatImage image(5, 3);
    for (uint32_t y = 0; y < 3; ++y)
        for (uint32_t x = 0; x < 5; ++x)
            image.at(x, y) = {float(x) * 0.1f, float(y) * 1e-7f, 12345.678f + float(x * y)};
    const std::string path = tempPath("roundtrip.pfm");
    glint::io::writePfm(path, image);
    const FloatImage back = glint::io::readPfm(path);
    ASSERT_EQ(back.width, 5u);
    ASSERT_EQ(back.height, 3u);
    EXPECT_EQ(back.pixels, image.pixels); // top row stays on top
    std::filesystem::remove(path);
}

TEST(FloatImage, TruncatedOrForeignFilesAreErrorsNamingTheFile) {
    const std::string truncated = tempPath("truncated.pfm");
    std::ofstream(truncated, std::ios::binary) << "PF\n4 4\n-1.0\n" << std::string(20, '\0');
    EXPECT_NE(errorReading(truncated).find("truncated.pfm' is truncated"), std::string::npos)
        << errorReading(truncated);
    const std::string grey = tempPath("grey.pfm");
    std::ofstream(grey, std::ios::binary) << "Pf\n1 1\n-1.0\n" << std::string(4, '\0');
    EXPECT_NE(errorReading(grey).find("grey.pfm' is not a colour PFM"), std::string::npos)
        << errorReading(grey);
    const std::string huge = tempPath("huge.pfm");
    std::ofstream(huge, std::ios::binary) << "PF\n99999999 2\n-1.0\n";
    EXPECT_NE(errorReading(huge).find("out of range"), std::string::npos) << errorReading(huge);
    EXPECT_NE(errorReading(tempPath("missing.pfm")).find("cannot read"), std::string::npos);
    for (const std::string& p : {truncated, grey, huge})
        std::filesystem::remove(p);
}
