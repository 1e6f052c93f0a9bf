#pragma once
// Runs a CLI11 parse the way every glint program does: --help prints (with the exit
// codes) and exits 0; any parse or validation error prints a message naming the
// option and exits 2, before the program creates a device or renders anything.
#include "exit_codes.h"

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>

namespace glint::cli {

// Parses argv into `app`, then runs `validate` (which converts values with the shared
// parser and checks paths, throwing UsageError). Returns the exit code to leave with,
// or nullopt to go on.
std::optional<int> parseCommandLine(CLI::App& app, const std::string& program, int argc, char** argv,
                                    const std::function<void()>& validate);

// `path` ("" = not requested) can be created or overwritten: its folder exists and is
// writable and the path is not a folder. Creates nothing.
void requireWritableOutput(const std::string& option, const std::string& path);
// `path` is an existing, readable regular file.
void requireInputFile(const std::string& option, const std::string& path);

} // namespace glint::cli
