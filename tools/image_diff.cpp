// glint-imgdiff: compares two PNGs the way the image tests do (per-channel tolerance,
// maximum fraction of failing pixels) and optionally writes the difference image.
// Exit code 0: images match, 1: they differ, 2: bad usage or unreadable file.
#include "io/image_compare.h"

#include <CLI/CLI.hpp>
#include <cstdio>

int main(int argc, char** argv) {
    CLI::App app{"glint-imgdiff: compare two PNG images"};
    std::string actual, expected, diff;
    glint::io::CompareSettings settings;
    app.add_option("actual", actual, "image to check")->required();
    app.add_option("expected", expected, "reference image")->required();
    app.add_option("--tolerance", settings.channelTolerance, "per-channel tolerance (0-255)")
        ->capture_default_str();
    app.add_option("--max-failing", settings.maxFailingFraction, "largest fraction of failing pixels")
        ->capture_default_str();
    app.add_option("--diff", diff, "write the difference image here");
    CLI11_PARSE(app, argc, argv);
    try {
        const auto r =
            glint::io::compareImages(glint::io::readPng(actual), glint::io::readPng(expected), settings);
        std::printf("%s\n", r.summary().c_str());
        if (!diff.empty() && r.sizesMatch)
            glint::io::writePng(diff, r.difference);
        return r.matches(settings) ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint-imgdiff: %s\n", e.what());
        return 2;
    }
}
