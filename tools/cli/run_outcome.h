#pragma once
// The exit code of a run that completed: validation errors recorded during it turn
// success into kExitValidation, with a summary on stderr.
#include "gpu/validation_log.h"

#include <string>

namespace glint::cli {

int exitCodeAfterRun(const std::string& program, const gpu::ValidationLog& log);

} // namespace glint::cli
