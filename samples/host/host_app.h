#pragma once
// glint-host's run: its Vulkan, scene and targets, glint on top, the frame loop with
// frames in flight, and the PNG of the last frame.
#include "host_options.h"

namespace glint::host {

constexpr uint32_t kFramesInFlight = 2;

// Returns the exit code: 0, or 3 (cli::kExitValidation) when the validation layer
// reported any warning or error. Throws glint::Error on runtime failures.
int runHost(const HostOptions& options);

} // namespace glint::host
