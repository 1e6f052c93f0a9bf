#include "golden_image.h"

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>

#ifndef GLINT_GOLDEN_DIR
#error "GLINT_GOLDEN_DIR must point at tests/golden"
#endif
#ifndef GLINT_TEST_OUTPUT_DIR
#error "GLINT_TEST_OUTPUT_DIR must name a writable folder"
#endif

namespace glint::testing {
namespace {

void reportFailure(const std::string& name, const io::Rgba8Image& actual, const io::CompareResult& r,
                   const std::string& against) {
    std::filesystem::create_directories(GLINT_TEST_OUTPUT_DIR);
    const std::string base = std::string(GLINT_TEST_OUTPUT_DIR) + "/" + name;
    io::writePng(base + ".actual.png", actual);
    if (r.sizesMatch)
        io::writePng(base + ".diff.png", r.difference);
    ADD_FAILURE() << name << " differs from " << against << ": " << r.summary() << "\n  actual: " << base
                  << ".actual.png\n  difference: " << base << ".diff.png";
}

} // namespace

void expectImageMatchesGolden(const std::string& name, const io::Rgba8Image& image,
                              const io::CompareSettings& settings) {
    const std::string golden = std::string(GLINT_GOLDEN_DIR) + "/" + name + ".png";
    const char* update = std::getenv("GLINT_UPDATE_GOLDENS");
    if (update && std::string(update) == "1") {
        io::writePng(golden, image);
        return;
    }
    if (!std::filesystem::exists(golden)) {
        ADD_FAILURE() << "golden " << golden << " is missing (GLINT_UPDATE_GOLDENS=1 creates it)";
        return;
    }
    const io::CompareResult r = compareImages(image, io::readPng(golden), settings);
    if (!r.matches(settings))
        reportFailure(name, image, r, golden);
}

void expectImagesAgree(const std::string& name, const io::Rgba8Image& a, const io::Rgba8Image& b,
                       const io::CompareSettings& settings) {
    const io::CompareResult r = compareImages(a, b, settings);
    if (!r.matches(settings))
        reportFailure(name, a, r, "its counterpart");
}

} // namespace glint::testing
