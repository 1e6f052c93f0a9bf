// Radiance .hdr reading and writing (engine/io/hdr_image), and the hostile inputs the
// reader must turn into errors naming the file (docs/SECURITY.md): no GPU involved.
#include "core/error.h"
#include "io/hdr_image.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace glint {
namespace {

std::vector<uint8_t> bytesOf(const std::string& text) {
    return {text.begin(), text.end()};
}

std::vector<uint8_t> withHeader(const std::string& resolution, const std::vector<uint8_t>& pixels) {
    std::vector<uint8_t> out = bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" + resolution + "\n");
    out.insert(out.end(), pixels.begin(), pixels.end());
    return out;
}

// The message of the error decoding `bytes` throws ("" if it does not throw).
std::string decodeError(const std::vector<uint8_t>& bytes) {
    try {
        io::decodeHdr(bytes, "hostile.hdr");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

io::HdrImage gradient(uint32_t width, uint32_t height) {
    io::HdrImage image{width, height, std::vector<float>(std::size_t(width) * height * 3)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            float* p = image.at(x, y);
            // Flat stretches (runs) and changing texels (literals), over several decades.
            p[0] = x < width / 2 ? 0.5f : float(x) * 0.25f;
            p[1] = float(y) * 8.0f;
            p[2] = 1000.0f / float(1 + x + y);
        }
    return image;
}

TEST(HdrImage, DecodesKnownRgbeBytes) {
    // RGBE (128, 64, 32, e = 129) is (1, 0.5, 0.25): mantissa / 256 * 2^(e - 128); e = 0 is black.
    const auto image =
        io::decodeHdr(withHeader("-Y 1 +X 2", {128, 64, 32, 129, 200, 100, 50, 0}), "known.hdr");
    ASSERT_EQ(image.width, 2u);
    ASSERT_EQ(image.height, 1u);
    EXPECT_EQ(image.at(0, 0)[0], 1.0f);
    EXPECT_EQ(image.at(0, 0)[1], 0.5f);
    EXPECT_EQ(image.at(0, 0)[2], 0.25f);
    EXPECT_EQ(image.at(1, 0)[0], 0.0f);
}

TEST(HdrImage, RoundTripsRunLengthAndFlatScanlines) {
    for (uint32_t width : {5u, 8u, 300u}) { // below 8 the format has no run-length encoding
        const io::HdrImage image = gradient(width, 7);
        const std::vector<uint8_t> bytes = io::encodeHdr(image);
        const io::HdrImage back = io::decodeHdr(bytes, "roundtrip.hdr");
        ASSERT_EQ(back.width, width);
        ASSERT_EQ(back.height, 7u);
        for (std::size_t i = 0; i < image.rgb.size(); ++i) {
            const float maximum =
                std::max({image.rgb[i / 3 * 3], image.rgb[i / 3 * 3 + 1], image.rgb[i / 3 * 3 + 2]});
            // RGBE keeps 8 bits of mantissa relative to the brightest channel.
            EXPECT_NEAR(back.rgb[i], image.rgb[i], maximum / 128.0f) << "width " << width << " value " << i;
        }
        if (width == 300) { // the constant half of each row is stored as runs
            EXPECT_LT(bytes.size(), std::size_t(300) * 7 * 4);
        }
    }
}

TEST(HdrImage, ReadsAndWritesFiles) {
    const auto path = (std::filesystem::temp_directory_path() / "glint_hdr_image_test.hdr").string();
    io::writeHdr(path, gradient(64, 32));
    const io::HdrImage back = io::readHdr(path);
    EXPECT_EQ(back.width, 64u);
    EXPECT_EQ(back.height, 32u);
    std::filesystem::remove(path);
}

TEST(HdrHostile, FilesThatAreNotHdrAreRejectedByName) {
    EXPECT_NE(decodeError(bytesOf("")).find("hostile.hdr"), std::string::npos);
    EXPECT_NE(decodeError(bytesOf("\x89PNG\r\n")).find("is not a Radiance .hdr file"), std::string::npos);
    EXPECT_NE(decodeError(bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n")).find("XYZE"),
              std::string::npos);
    EXPECT_NE(decodeError(bytesOf("#?RADIANCE\nFORMAT=jpeg\n\n-Y 1 +X 1\n")).find("unknown FORMAT 'jpeg'"),
              std::string::npos);
    EXPECT_NE(decodeError(bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n")).find("ends before the resolution"),
              std::string::npos);
    // A header without its blank line stops at the header limit, whatever follows.
    std::string endless = "#?RADIANCE\n";
    while (endless.size() <= io::kMaxHdrHeaderBytes)
        endless += "COMMENT=aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n";
    EXPECT_NE(decodeError(bytesOf(endless)).find("header is longer than"), std::string::npos);
    try {
        io::readHdr(std::filesystem::temp_directory_path().string());
        ADD_FAILURE() << "a directory was read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
    }
    try {
        io::readHdr("/nonexistent/sky.hdr");
        ADD_FAILURE() << "a missing file was read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/sky.hdr"), std::string::npos) << e.what();
    }
}

TEST(HdrHostile, BadResolutionLinesAreRejected) {
    EXPECT_NE(decodeError(withHeader("-Y 2", {})).find("no resolution line"), std::string::npos);
    EXPECT_NE(decodeError(withHeader("+Y 1 +X 1", {1, 1, 1, 128})).find("pixel order '+Y +X'"),
              std::string::npos);
    EXPECT_NE(decodeError(withHeader("-Y 0 +X 4", {})).find("each side must be 1..16384"), std::string::npos);
    EXPECT_NE(decodeError(withHeader("-Y -3 +X 4", {})).find("each side must be"), std::string::npos);
    EXPECT_NE(decodeError(withHeader("-Y 99999999999999999999 +X 4", {})).find("each side must be"),
              std::string::npos);
    EXPECT_NE(decodeError(withHeader("-Y 16384 +X 16384", {})).find("Mi pixel limit"), std::string::npos);
}

TEST(HdrHostile, TruncatedPixelsAreRejectedBeforeAllocating) {
    // 8192x4096 asks for 384 MiB of floats: a short file is refused from its size alone.
    EXPECT_NE(decodeError(withHeader("-Y 4096 +X 8192", {2, 2, 32, 0})).find("is truncated"),
              std::string::npos);
    // Flat pixels cut short.
    EXPECT_NE(decodeError(withHeader("-Y 2 +X 4", std::vector<uint8_t>(20, 7))).find("is truncated"),
              std::string::npos);
    // A valid run-length file cut anywhere in its pixels.
    const std::vector<uint8_t> good = io::encodeHdr(gradient(300, 4));
    for (std::size_t cut : {good.size() - 1, good.size() - 200, good.size() / 2 + 13}) {
        const std::vector<uint8_t> shorter(good.begin(), good.begin() + std::ptrdiff_t(cut));
        EXPECT_NE(decodeError(shorter).find("is truncated"), std::string::npos) << "cut at " << cut;
    }
}

TEST(HdrHostile, RunLengthDataThatOverrunsItsScanlineIsRejected) {
    // Width 8: header 2 2 0 8, then per channel runs; a run of 9 overflows the line.
    std::vector<uint8_t> overrun{2, 2, 0, 8, 128 + 9, 1};
    overrun.resize(overrun.size() + 64, 0);
    EXPECT_NE(decodeError(withHeader("-Y 1 +X 8", overrun)).find("run past the end of the line"),
              std::string::npos);
    std::vector<uint8_t> literal{2, 2, 0, 8, 9};
    literal.resize(literal.size() + 64, 0);
    EXPECT_NE(decodeError(withHeader("-Y 1 +X 8", literal)).find("run past the end of the line"),
              std::string::npos);
    std::vector<uint8_t> zero{2, 2, 0, 8, 0};
    zero.resize(zero.size() + 64, 0);
    EXPECT_NE(decodeError(withHeader("-Y 1 +X 8", zero)).find("run of length 0"), std::string::npos);
    std::vector<uint8_t> wrongWidth{2, 2, 0, 9};
    wrongWidth.resize(wrongWidth.size() + 64, 0);
    EXPECT_NE(decodeError(withHeader("-Y 1 +X 8", wrongWidth)).find("says it is 9 pixels wide"),
              std::string::npos);
}

} // namespace
} // namespace glint
