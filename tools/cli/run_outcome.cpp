#include "run_outcome.h"

#include "exit_codes.h"

#include <cstdio>

namespace glint::cli {

int exitCodeAfterRun(const std::string& program, const gpu::ValidationLog& log) {
    const std::size_t errors = log.count(gpu::MessageSeverity::Error);
    if (errors == 0)
        return kExitOk;
    std::fprintf(stderr, "%s: the Vulkan validation layer reported %zu error(s):\n%s", program.c_str(),
                 errors, gpu::formatSummary(log).c_str());
    return kExitValidation;
}

} // namespace glint::cli
