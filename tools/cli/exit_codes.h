#pragma once
// Exit codes of every glint sample and tool, and the --help text that lists them.
#include <string>

namespace glint::cli {

enum ExitCode : int {
    kExitOk = 0,         // success (glint-imgdiff: the images match)
    kExitFailure = 1,    // runtime or scene error (glint-imgdiff: the images differ)
    kExitUsage = 2,      // bad command line; reported before any work starts
    kExitValidation = 3, // the Vulkan validation layer reported an error during the run
};

// The "Exit codes:" block for --help; `failureMeaning` describes code 1 for this program.
std::string exitCodesHelp(const std::string& failureMeaning = "runtime or scene error");

} // namespace glint::cli
