// glint-imgdiff: compares two PNGs the way the image tests do (per-channel tolerance,
// maximum fraction of failing pixels) and optionally writes the difference image.
// Exit code 0: images match, 1: they differ or a file is not a readable PNG, 2: usage
// error (bad option or value, missing input, unwritable --diff; checked before reading).
#include "command_line.h"
#include "io/image_compare.h"
#include "number_parse.h"

#include <CLI/CLI.hpp>
#include <cstdio>

using namespace glint;

int main(int argc, char** argv) {
    CLI::App app{"glint-imgdiff: compare two PNG images"};
    app.footer(cli::exitCodesHelp("the images differ, or a file is not a readable PNG"));
    std::string actual, expected, diff;
    io::CompareSettings settings;
    std::string tolerance = std::to_string(settings.channelTolerance);
    std::string maxFailing = std::to_string(settings.maxFailingFraction);
    app.add_option("actual", actual, "image to check")->required();
    app.add_option("expected", expected, "reference image")->required();
    app.add_option("--tolerance", tolerance, "per-channel tolerance (0..255)")->capture_default_str();
    app.add_option("--max-failing", maxFailing, "largest fraction of failing pixels (0..1)")
        ->capture_default_str();
    app.add_option("--diff", diff, "write the difference image here");
    if (auto exitCode = cli::parseCommandLine(app, "glint-imgdiff", argc, argv, [&] {
            settings.channelTolerance = static_cast<int>(cli::parseInteger("--tolerance", tolerance, 0, 255));
            settings.maxFailingFraction = cli::parseReal("--max-failing", maxFailing, {0.0, 1.0});
            cli::requireInputFile("actual", actual);
            cli::requireInputFile("expected", expected);
            cli::requireWritableOutput("--diff", diff);
        }))
        return *exitCode;
    try {
        const auto r = io::compareImages(io::readPng(actual), io::readPng(expected), settings);
        std::printf("%s\n", r.summary().c_str());
        if (!diff.empty() && r.sizesMatch)
            io::writePng(diff, r.difference);
        return r.matches(settings) ? cli::kExitOk : cli::kExitFailure;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint-imgdiff: error: %s\n", e.what());
        return cli::kExitFailure;
    }
}
