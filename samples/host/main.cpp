// glint-host: a minimal renderer in plain Vulkan (its own instance, device, images,
// forward pipeline and frames in flight) that runs glint's Hi-Z + SSR + composite on its
// own images, recorded into its own command buffers. The README's "Using glint in your
// renderer" example.
#include "exit_codes.h"
#include "host_app.h"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    glint::host::HostOptions options;
    if (auto exitCode = glint::host::parseHostOptions(argc, argv, options))
        return *exitCode;
    try {
        return glint::host::runHost(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint-host: error: %s\n", e.what());
        return glint::cli::kExitFailure;
    }
}
