#pragma once
// Image comparison in the style of Filament's renderdiff: a pixel fails when any channel
// differs by more than a tolerance; images match when few enough pixels fail.
#include "io/png.h"

#include <cstddef>
#include <string>

namespace glint::io {

struct CompareSettings {
    int channelTolerance = 5;          // out of 255
    double maxFailingFraction = 0.001; // 0.1 % of pixels
};

struct CompareResult {
    bool sizesMatch = false;
    uint32_t actualWidth = 0, actualHeight = 0; // what was compared, for the size-mismatch message
    uint32_t expectedWidth = 0, expectedHeight = 0;
    std::size_t failingPixels = 0;
    double failingFraction = 1.0;
    int maxChannelDifference = 255;
    Rgba8Image difference; // |a-b| scaled x4, failing pixels in magenta
    bool matches(const CompareSettings& s) const {
        return sizesMatch && failingFraction <= s.maxFailingFraction;
    }
    std::string summary() const;
};

CompareResult compareImages(const Rgba8Image& actual, const Rgba8Image& expected,
                            const CompareSettings& settings);

} // namespace glint::io
