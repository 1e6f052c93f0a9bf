#pragma once
// What glint-reference writes, and the scene edits it and the comparison share.
#include "io/float_image.h"
#include "io/png.h"
#include "reflection_reference.h"
#include "scene/scene.h"

#include <optional>
#include <string>

namespace glint::reference {

// Display-encoded (composite.frag's transform) 8-bit image of a linear HDR image.
io::Rgba8Image displayImage(const io::FloatImage& linear);
// The same values as floats in [0, 1], what FLIP compares.
io::FloatImage displayValues(const io::FloatImage& linear);

// Per pixel: visible green, sky grey, off-screen red, occluded purple, background black.
io::Rgba8Image truthImage(const ReferenceFrame& frame);

// Every reflective material (reflection mask 1) gets `roughness`, uniform (no per-tile
// variation): the roughness sweep of the comparison.
scene::Scene withReflectiveRoughness(const scene::Scene& scene, float roughness);

// <base>-reflection.{png,pfm}, <base>-shaded.{png,pfm}, <base>-truth.png; returns the paths.
std::vector<std::string> writeReferenceFiles(const std::string& base, const ReferenceFrame& frame);

} // namespace glint::reference
