#include "command_line.h"

#include "number_parse.h"

#include <cstdio>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace glint::cli {

std::optional<int> parseCommandLine(CLI::App& app, const std::string& program, int argc, char** argv,
                                    const std::function<void()>& validate) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // CLI11's own codes (104-114) would hide that this is a usage error; its
        // message already names the option.
        std::fprintf(stderr, "%s: usage error: %s\nRun with --help for the options.\n", program.c_str(),
                     e.what());
        return kExitUsage;
    }
    try {
        validate();
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: usage error: %s\nRun with --help for the options.\n", program.c_str(),
                     e.what());
        return kExitUsage;
    }
    return std::nullopt;
}

void requireWritableOutput(const std::string& option, const std::string& path) {
    if (path.empty())
        return;
    namespace fs = std::filesystem;
    const fs::path file(path);
    std::error_code ec;
    if (fs::is_directory(file, ec))
        throw UsageError(option, "'" + path + "' is a directory, not a file");
    const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    if (!fs::is_directory(folder, ec))
        throw UsageError(option,
                         "cannot write '" + path + "': folder '" + folder.string() + "' does not exist");
    // Probe with access() instead of opening the file: a usage error must leave nothing behind.
    const bool exists = fs::exists(file, ec);
    if (exists ? ::access(path.c_str(), W_OK) != 0 : ::access(folder.c_str(), W_OK | X_OK) != 0)
        throw UsageError(option, "cannot write '" + path + "': permission denied");
}

void requireInputFile(const std::string& option, const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status))
        throw UsageError(option, "no such file '" + path + "'");
    if (!fs::is_regular_file(status))
        throw UsageError(option, "'" + path + "' is not a regular file");
    if (::access(path.c_str(), R_OK) != 0)
        throw UsageError(option, "cannot read '" + path + "': permission denied");
}

} // namespace glint::cli
