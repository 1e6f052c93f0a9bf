#include "io/hdr_image.h"

#include "core/error.h"
#include "scene/gltf_files.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace glint::io {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
    throw Error("environment '" + name + "': " + problem);
}

// A cursor over the file's bytes; every read is checked against the end.
class Cursor {
public:
    Cursor(std::span<const uint8_t> bytes, const std::string& name) : bytes_(bytes), name_(name) {}
    std::size_t left() const { return bytes_.size() - pos_; }
    std::size_t position() const { return pos_; }

    // One header line without its '\n'. Lines stop at kMaxHdrHeaderBytes in all.
    std::string line() {
        std::string text;
        while (true) {
            if (pos_ >= bytes_.size())
                fail(name_, "the header ends before the resolution line");
            if (pos_ >= kMaxHdrHeaderBytes)
                fail(name_, "the header is longer than " + std::to_string(kMaxHdrHeaderBytes / 1024) +
                                " KiB (is this a Radiance .hdr file?)");
            const char c = static_cast<char>(bytes_[pos_++]);
            if (c == '\n')
                return text;
            text += c;
        }
    }
    const uint8_t* take(std::size_t count, uint32_t scanline) {
        if (left() < count)
            fail(name_, "is truncated in scanline " + std::to_string(scanline));
        const uint8_t* p = bytes_.data() + pos_;
        pos_ += count;
        return p;
    }

private:
    std::span<const uint8_t> bytes_;
    const std::string& name_;
    std::size_t pos_ = 0;
};

// A whole decimal number of at most 9 digits (so it cannot overflow), else -1.
int64_t parseCount(const std::string& text) {
    if (text.empty() || text.size() > 9 ||
        !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return -1;
    return std::stoll(text);
}

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
            ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
            ++j;
        if (j > i)
            out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

std::string printable(const std::string& text) {
    std::string out;
    for (char c : text.substr(0, 60))
        out += (c >= 0x20 && c < 0x7f) ? c : '?';
    return out;
}

void readHeader(Cursor& in, const std::string& name) {
    const std::string magic = in.line();
    if (magic.rfind("#?", 0) != 0)
        fail(name, "is not a Radiance .hdr file (it does not start with '#?RADIANCE')");
    while (true) {
        const std::string line = in.line();
        if (line.empty() || line == "\r")
            return;
        if (line.rfind("FORMAT=", 0) == 0) {
            const std::string format = line.substr(7);
            if (format.rfind("32-bit_rle_xyze", 0) == 0)
                fail(name, "is in XYZE colour (FORMAT=32-bit_rle_xyze); only RGBE is supported");
            if (format.rfind("32-bit_rle_rgbe", 0) != 0)
                fail(name, "has an unknown FORMAT '" + printable(format) + "' (expected 32-bit_rle_rgbe)");
        }
        // Other header lines (EXPOSURE, GAMMA, comments) are ignored, as most readers do.
    }
}

// The bytes the smallest possible encoding of a scanline takes (runs of 127 bytes per channel).
std::size_t minScanlineBytes(uint32_t width) {
    const std::size_t flat = std::size_t(width) * 4;
    if (width < 8 || width > 0x7fff)
        return flat;
    return std::min(flat, std::size_t(4) + 4 * 2 * ((width + 126) / 127));
}

// One scanline into `rgbe` (width * 4 bytes): the run-length format when it starts with
// 2, 2 and the width, else flat pixels.
void readScanline(Cursor& in, const std::string& name, uint32_t width, uint32_t y,
                  std::vector<uint8_t>& rgbe) {
    const bool rleWidth = width >= 8 && width <= 0x7fff;
    if (!rleWidth || in.left() < 4) {
        const uint8_t* p = in.take(std::size_t(width) * 4, y);
        std::copy(p, p + std::size_t(width) * 4, rgbe.begin());
        return;
    }
    const uint8_t* head = in.take(4, y);
    if (head[0] != 2 || head[1] != 2 ||
        (head[2] & 0x80)) { // a flat scanline: the 4 bytes are its first pixel
        std::copy(head, head + 4, rgbe.begin());
        const uint8_t* p = in.take(std::size_t(width - 1) * 4, y);
        std::copy(p, p + std::size_t(width - 1) * 4, rgbe.begin() + 4);
        return;
    }
    const uint32_t encodedWidth = (uint32_t(head[2]) << 8) | head[3];
    if (encodedWidth != width)
        fail(name, "scanline " + std::to_string(y) + " says it is " + std::to_string(encodedWidth) +
                       " pixels wide, the image is " + std::to_string(width));
    for (uint32_t channel = 0; channel < 4; ++channel) {
        uint32_t x = 0;
        while (x < width) {
            const uint8_t count = *in.take(1, y);
            const bool run = count > 128;
            const uint32_t length = run ? count - 128u : count;
            if (length == 0)
                fail(name, "scanline " + std::to_string(y) + " has a run of length 0");
            if (length > width - x)
                fail(name, "scanline " + std::to_string(y) + " has a run past the end of the line");
            const uint8_t* p = in.take(run ? 1 : length, y);
            for (uint32_t i = 0; i < length; ++i, ++x)
                rgbe[std::size_t(x) * 4 + channel] = run ? p[0] : p[i];
        }
    }
}

void rgbeToFloat(const uint8_t* e, float* out) {
    if (e[3] == 0) {
        out[0] = out[1] = out[2] = 0.0f;
        return;
    }
    // No half-step offset: the convention of stb_image and Walter's rgbe.c, exact for powers of two.
    const float scale = std::ldexp(1.0f, int(e[3]) - (128 + 8));
    for (int i = 0; i < 3; ++i)
        out[i] = float(e[i]) * scale;
}

void floatToRgbe(const float* rgb, uint8_t* out) {
    const float v = std::max({rgb[0], rgb[1], rgb[2]});
    if (v < 1e-32f) {
        out[0] = out[1] = out[2] = out[3] = 0;
        return;
    }
    int exponent = 0;
    const float mantissa = std::frexp(v, &exponent) * 256.0f / v;
    for (int i = 0; i < 3; ++i)
        out[i] = static_cast<uint8_t>(std::clamp(rgb[i] * mantissa, 0.0f, 255.0f));
    out[3] = static_cast<uint8_t>(exponent + 128);
}

// One channel of a scanline in the run-length format (runs of 4 or more become runs).
void encodeChannel(const uint8_t* data, uint32_t count, std::vector<uint8_t>& out) {
    constexpr uint32_t kMinRun = 4;
    uint32_t cur = 0;
    while (cur < count) {
        // The next run of at least kMinRun equal bytes at or after cur (begin = count: none).
        uint32_t begin = cur, run = 0;
        while (begin < count) {
            run = 1;
            while (begin + run < count && run < 127 && data[begin] == data[begin + run])
                ++run;
            if (run >= kMinRun)
                break;
            begin += run;
        }
        while (cur < begin) { // literal bytes before it, at most 128 per count
            const uint32_t literal = std::min(128u, begin - cur);
            out.push_back(static_cast<uint8_t>(literal));
            out.insert(out.end(), data + cur, data + cur + literal);
            cur += literal;
        }
        if (begin < count) {
            out.push_back(static_cast<uint8_t>(128 + run));
            out.push_back(data[begin]);
            cur = begin + run;
        }
    }
}

} // namespace

HdrImage decodeHdr(std::span<const uint8_t> bytes, const std::string& name) {
    Cursor in(bytes, name);
    readHeader(in, name);
    const std::string resolution = in.line();
    const std::vector<std::string> w = words(resolution);
    if (w.size() != 4 || (w[0] != "-Y" && w[0] != "+Y" && w[0] != "-X" && w[0] != "+X"))
        fail(name, "has no resolution line (expected '-Y <height> +X <width>', got '" +
                       printable(resolution) + "')");
    if (w[0] != "-Y" || w[2] != "+X")
        fail(name, "has the pixel order '" + w[0] + " " + w[2] +
                       "'; only '-Y +X' (rows top to bottom) is supported");
    const int64_t height = parseCount(w[1]), width = parseCount(w[3]);
    if (width < 1 || height < 1 || width > kMaxHdrSide || height > kMaxHdrSide)
        fail(name, "has the size '" + printable(w[3]) + "x" + printable(w[1]) + "'; each side must be 1.." +
                       std::to_string(kMaxHdrSide));
    if (uint64_t(width) * uint64_t(height) > kMaxHdrPixels)
        fail(name, "is " + std::to_string(width) + "x" + std::to_string(height) + ", more than the " +
                       std::to_string(kMaxHdrPixels >> 20) + " Mi pixel limit");
    HdrImage image;
    image.width = uint32_t(width);
    image.height = uint32_t(height);
    // Checked before allocating, so a short file cannot make a large allocation.
    const std::size_t needed = minScanlineBytes(image.width) * image.height;
    if (in.left() < needed)
        fail(name, "is truncated: " + std::to_string(width) + "x" + std::to_string(height) +
                       " pixels need at least " + std::to_string(needed) + " bytes, the file has " +
                       std::to_string(in.left()) + " after its header");
    image.rgb.resize(std::size_t(image.width) * image.height * 3);
    std::vector<uint8_t> rgbe(std::size_t(image.width) * 4);
    for (uint32_t y = 0; y < image.height; ++y) {
        readScanline(in, name, image.width, y, rgbe);
        for (uint32_t x = 0; x < image.width; ++x)
            rgbeToFloat(&rgbe[std::size_t(x) * 4], image.at(x, y));
    }
    return image;
}

HdrImage readHdr(const std::string& path) {
    std::vector<uint8_t> bytes;
    std::string problem;
    if (!scene::gltf::readRegularFile(path, bytes, problem))
        fail(path, problem);
    return decodeHdr(bytes, path);
}

std::vector<uint8_t> encodeHdr(const HdrImage& image) {
    if (image.width < 1 || image.height < 1 || image.width > kMaxHdrSide || image.height > kMaxHdrSide ||
        image.rgb.size() != std::size_t(image.width) * image.height * 3)
        throw Error("encodeHdr: the image is " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " with " + std::to_string(image.rgb.size()) + " values");
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(image.height) +
                               " +X " + std::to_string(image.width) + "\n";
    std::vector<uint8_t> out(header.begin(), header.end());
    const bool rle = image.width >= 8 && image.width <= 0x7fff;
    std::vector<uint8_t> rgbe(std::size_t(image.width) * 4), channel(image.width);
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            float rgb[3];
            for (int i = 0; i < 3; ++i) {
                const float v = image.at(x, y)[i];
                if (!std::isfinite(v))
                    throw Error("encodeHdr: pixel " + std::to_string(x) + "," + std::to_string(y) +
                                " is not finite");
                rgb[i] = std::clamp(v, 0.0f, 1e30f);
            }
            floatToRgbe(rgb, &rgbe[std::size_t(x) * 4]);
        }
        if (!rle) {
            out.insert(out.end(), rgbe.begin(), rgbe.end());
            continue;
        }
        out.insert(out.end(), {2, 2, uint8_t(image.width >> 8), uint8_t(image.width & 0xff)});
        for (uint32_t c = 0; c < 4; ++c) {
            for (uint32_t x = 0; x < image.width; ++x)
                channel[x] = rgbe[std::size_t(x) * 4 + c];
            encodeChannel(channel.data(), image.width, out);
        }
    }
    return out;
}

void writeHdr(const std::string& path, const HdrImage& image) {
    const std::vector<uint8_t> bytes = encodeHdr(image);
    std::ofstream file(path, std::ios::binary);
    file.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!file)
        throw Error("environment '" + path + "': cannot be written");
}

} // namespace glint::io
