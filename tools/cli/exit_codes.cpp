#include "exit_codes.h"

namespace glint::cli {

std::string exitCodesHelp(const std::string& failureMeaning) {
    return "Exit codes:\n"
           "  0  ok\n"
           "  1  " +
           failureMeaning +
           "\n"
           "  2  usage error (bad option or value, missing input, unwritable output; nothing was run)\n"
           "  3  the Vulkan validation layer reported an error (with validation on, e.g. "
           "GLINT_VALIDATION=1)\n";
}

} // namespace glint::cli
