#pragma once
#include "io/image_compare.h"

#include <string>

namespace glint::testing {

// Compares with tests/golden/<name>.png (tolerance 5/255 per channel, at most 0.1 % of
// pixels failing). On failure writes <name>.actual.png and <name>.diff.png under the
// test output folder and names them. GLINT_UPDATE_GOLDENS=1 rewrites the golden instead.
void expectImageMatchesGolden(const std::string& name, const io::Rgba8Image& image,
                              const io::CompareSettings& settings = {});

// Same comparison between two rendered images (e.g. deferred vs forward).
void expectImagesAgree(const std::string& name, const io::Rgba8Image& a, const io::Rgba8Image& b,
                       const io::CompareSettings& settings = {});

} // namespace glint::testing
