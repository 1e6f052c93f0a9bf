#include "io/image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace glint::io {

std::string CompareResult::summary() const {
    char text[160];
    if (!sizesMatch) {
        std::snprintf(text, sizeof(text), "image sizes differ: actual %ux%u, expected %ux%u", actualWidth,
                      actualHeight, expectedWidth, expectedHeight);
        return text;
    }
    std::snprintf(text, sizeof(text), "%zu failing pixels (%.4f %%), max channel difference %d",
                  failingPixels, failingFraction * 100.0, maxChannelDifference);
    return text;
}

CompareResult compareImages(const Rgba8Image& actual, const Rgba8Image& expected,
                            const CompareSettings& settings) {
    CompareResult r;
    r.actualWidth = actual.width;
    r.actualHeight = actual.height;
    r.expectedWidth = expected.width;
    r.expectedHeight = expected.height;
    r.sizesMatch = actual.width == expected.width && actual.height == expected.height && actual.width > 0;
    if (!r.sizesMatch)
        return r;
    r.difference = actual;
    r.maxChannelDifference = 0;
    for (uint32_t y = 0; y < actual.height; ++y)
        for (uint32_t x = 0; x < actual.width; ++x) {
            const uint8_t* a = actual.at(x, y);
            const uint8_t* e = expected.at(x, y);
            uint8_t* d = r.difference.at(x, y);
            int worst = 0;
            for (int c = 0; c < 4; ++c) {
                const int diff = std::abs(int(a[c]) - int(e[c]));
                worst = std::max(worst, diff);
                if (c < 3)
                    d[c] = uint8_t(std::min(255, diff * 4));
            }
            d[3] = 255;
            r.maxChannelDifference = std::max(r.maxChannelDifference, worst);
            if (worst > settings.channelTolerance) {
                ++r.failingPixels;
                d[0] = 255, d[1] = 0, d[2] = 255;
            }
        }
    r.failingFraction = double(r.failingPixels) / (double(actual.width) * actual.height);
    return r;
}

} // namespace glint::io
