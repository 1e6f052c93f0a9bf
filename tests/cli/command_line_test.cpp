// Path checks before any work, and the exit-code mapping of parse errors and of a run.
#include "command_line.h"
#include "number_parse.h"
#include "run_outcome.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

std::string usageError(const std::function<void()>& f) {
    try {
        f();
    } catch (const cli::UsageError& e) {
        return e.what();
    }
    return "";
}

fs::path scratchDir() {
    const fs::path dir = fs::temp_directory_path() / ("glint-cli-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

int parse(
    std::vector<std::string> args, const std::function<void()>& validate = [] {}) {
    CLI::App app{"test"};
    std::string value;
    app.add_option("--value", value, "a value");
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    const auto code = cli::parseCommandLine(app, "test", int(argv.size()), argv.data(), validate);
    return code.value_or(-1);
}

} // namespace

TEST(CommandLine, WritableOutputChecksTheFolderAndCreatesNothing) {
    const fs::path dir = scratchDir();
    const fs::path target = dir / "out.png";
    EXPECT_EQ(usageError([&] { cli::requireWritableOutput("--out", target.string()); }), "");
    EXPECT_FALSE(fs::exists(target)); // probing must not leave a file behind
    EXPECT_EQ(usageError([] { cli::requireWritableOutput("--out", ""); }), ""); // not requested
    EXPECT_EQ(usageError([&] { cli::requireWritableOutput("--out", (dir / "missing" / "x.png").string()); }),
              "--out: cannot write '" + (dir / "missing" / "x.png").string() + "': folder '" +
                  (dir / "missing").string() + "' does not exist");
    EXPECT_EQ(usageError([&] { cli::requireWritableOutput("--json", dir.string()); }),
              "--json: '" + dir.string() + "' is a directory, not a file");
    fs::remove_all(dir);
}

TEST(CommandLine, WritableOutputRejectsAReadOnlyFolder) {
    if (::geteuid() == 0)
        GTEST_SKIP() << "root writes into read-only folders";
    const fs::path dir = scratchDir() / "read-only";
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string message =
        usageError([&] { cli::requireWritableOutput("--dot", (dir / "g.dot").string()); });
    fs::permissions(dir, fs::perms::owner_all);
    EXPECT_NE(message.find("--dot: cannot write"), std::string::npos) << message;
    fs::remove_all(dir.parent_path());
}

TEST(CommandLine, InputFileMustBeAnExistingRegularFile) {
    const fs::path dir = scratchDir();
    const fs::path file = dir / "scene.gltf";
    std::ofstream(file) << "{}";
    EXPECT_EQ(usageError([&] { cli::requireInputFile("--scene", file.string()); }), "");
    EXPECT_EQ(usageError([&] { cli::requireInputFile("--scene", (dir / "nope.gltf").string()); }),
              "--scene: no such file '" + (dir / "nope.gltf").string() + "'");
    EXPECT_EQ(usageError([&] { cli::requireInputFile("--scene", dir.string()); }),
              "--scene: '" + dir.string() + "' is not a regular file");
    fs::remove_all(dir);
}

TEST(CommandLine, ParseErrorsAndUsageErrorsExitTwoHelpExitsZero) {
    EXPECT_EQ(parse({"test", "--value", "x"}), -1);           // go on
    EXPECT_EQ(parse({"test", "--unknown"}), cli::kExitUsage); // CLI11 would exit 109
    EXPECT_EQ(parse({"test", "--value"}), cli::kExitUsage);   // missing value
    EXPECT_EQ(parse({"test", "--help"}), cli::kExitOk);
    EXPECT_EQ(parse({"test"}, [] { throw cli::UsageError("--value", "bad"); }), cli::kExitUsage);
}

TEST(CommandLine, HelpListsEveryExitCode) {
    const std::string help = cli::exitCodesHelp();
    for (const char* line :
         {"  0  ok", "  1  runtime or scene error", "  2  usage error", "  3  the Vulkan validation"})
        EXPECT_NE(help.find(line), std::string::npos) << line;
}

TEST(RunOutcome, ValidationErrorsTurnSuccessIntoExitThree) {
    gpu::ValidationLog log;
    EXPECT_EQ(cli::exitCodeAfterRun("test", log), cli::kExitOk);
    log.record(gpu::MessageSeverity::Warning, "VUID-w", "a warning");
    log.record(gpu::MessageSeverity::Info, "i", "info");
    EXPECT_EQ(cli::exitCodeAfterRun("test", log), cli::kExitOk); // only errors change the exit code
    log.record(gpu::MessageSeverity::Error, "VUID-e", "an error");
    (void)log.takeProblems(); // what a test guard does: the run's count stays
    EXPECT_EQ(cli::exitCodeAfterRun("test", log), cli::kExitValidation);
}
