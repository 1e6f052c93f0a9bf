#pragma once
// Collects what the Khronos validation layer says. The debug messenger forwards every
// message to spdlog and records it here; tests read the record to fail on any warning
// or error, with the message text in the failure.
#include <array>
#include <cstddef>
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

class ValidationLog {
public:
    void record(MessageSeverity severity, std::string id, std::string text);

    std::size_t count(MessageSeverity severity) const;
    // Warnings and errors recorded since the last take(); clears them.
    std::vector<ValidationMessage> takeProblems();
    void clear();

private:
    mutable std::mutex mutex_;
    std::array<std::size_t, kMessageSeverityCount> counts_{};
    std::vector<ValidationMessage> problems_;
};

std::string formatMessages(const std::vector<ValidationMessage>& messages);

} // namespace glint::gpu
