#pragma once
// Collects what the Khronos validation layer says. The debug messenger forwards every
// message to spdlog and records it here; tests read the record to fail on any warning
// or error, with the message text in the failure, and the samples and tools exit with
// code 3 when an error was recorded.
//
// Bounded: a long run that repeats a message every frame must not grow memory, so the
// log keeps the text of the first `keptMessages` warnings/errors (since the last take)
// and, for the whole run, only counts: per severity and per message id.
#include <array>
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace glint::gpu {

enum class MessageSeverity { Verbose, Info, Warning, Error };
constexpr std::size_t kMessageSeverityCount = 4;

struct ValidationMessage {
    MessageSeverity severity;
    std::string id; // e.g. "SYNC-HAZARD-READ-AFTER-WRITE" or a VUID
    std::string text;
};

// How often one message id (warnings and errors) was reported.
struct MessageIdCount {
    std::string id;
    MessageSeverity severity; // the most severe it was reported with
    std::size_t count = 0;
};

class ValidationLog {
public:
    static constexpr std::size_t kDefaultKeptMessages = 100;
    // Distinct ids counted one by one; more fall into one "(other ids)" entry.
    static constexpr std::size_t kMaxCountedIds = 1024;

    explicit ValidationLog(std::size_t keptMessages = kDefaultKeptMessages);

    // Thread-safe: the layer may call back from any thread the driver uses.
    void record(MessageSeverity severity, std::string id, std::string text);

    // Messages of this severity since the log was made (clear() and take do not reset it).
    std::size_t count(MessageSeverity severity) const;
    // Warnings and errors recorded since the last take() or clear(), at most
    // keptMessages of them (the first ones); clears them.
    std::vector<ValidationMessage> takeProblems();
    // Warnings and errors since the last take() or clear() whose text was not kept.
    std::size_t droppedProblems() const;
    // Warnings and errors per id since the log was made, most frequent first.
    std::vector<MessageIdCount> problemCounts() const;
    void clear();

private:
    const std::size_t keptMessages_;
    mutable std::mutex mutex_;
    std::array<std::size_t, kMessageSeverityCount> counts_{};
    std::vector<ValidationMessage> problems_;
    std::size_t dropped_ = 0;
    std::map<std::string, MessageIdCount> countsById_;
};

std::string formatMessages(const std::vector<ValidationMessage>& messages);
// One line per message id with its count (warnings and errors since the log was made).
std::string formatSummary(const ValidationLog& log);

} // namespace glint::gpu
