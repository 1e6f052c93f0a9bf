#pragma once
// FLIP (LDR), the perceptual image difference of Andersson, Nilsson, Akenine-Möller,
// Oskarsson, Åström and Fairchild, "FLIP: A Difference Evaluator for Alternating Images"
// (HPG 2020), implemented from the paper: a colour pipeline (YCxCz opponent space,
// contrast sensitivity filters per channel, perceptually uniform L*a*b with the Hunt
// adjustment, HyAB distance, re-mapped to [0, 1]) and a feature pipeline (edge and point
// detectors on the achromatic channel) that raises the colour error where edges or
// points differ. 0 = the images look identical, 1 = as different as green and blue.
#include "io/float_image.h"

#include <cstdint>
#include <vector>

namespace glint::io {

// Pixels per degree of visual angle for a viewer `distance` metres from a monitor
// `widthMeters` wide showing `horizontalPixels` pixels. The paper's default (0.7 m from a
// 0.7 m wide 4K monitor) is about 67.
double flipPixelsPerDegree(double distance, double widthMeters, double horizontalPixels);
inline const double kFlipDefaultPixelsPerDegree = flipPixelsPerDegree(0.7, 0.7, 3840.0);

struct FlipMap {
    uint32_t width = 0, height = 0;
    std::vector<float> error; // per pixel, in [0, 1]
    float at(uint32_t x, uint32_t y) const { return error[std::size_t(y) * width + x]; }
    double mean() const;
};

// `reference` and `test`: the same size, sRGB-encoded display values in [0, 1] (values
// outside are clamped: LDR FLIP). Throws glint::Error when the sizes differ.
FlipMap computeFlip(const FloatImage& reference, const FloatImage& test,
                    double pixelsPerDegree = kFlipDefaultPixelsPerDegree);

} // namespace glint::io
