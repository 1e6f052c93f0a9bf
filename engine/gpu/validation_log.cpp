#include "gpu/validation_log.h"

#include <utility>

namespace glint::gpu {

void ValidationLog::record(MessageSeverity severity, std::string id, std::string text) {
    std::lock_guard lock(mutex_);
    ++counts_[static_cast<std::size_t>(severity)];
    if (severity == MessageSeverity::Warning || severity == MessageSeverity::Error)
        problems_.push_back({severity, std::move(id), std::move(text)});
}

std::size_t ValidationLog::count(MessageSeverity severity) const {
    std::lock_guard lock(mutex_);
    return counts_[static_cast<std::size_t>(severity)];
}

std::vector<ValidationMessage> ValidationLog::takeProblems() {
    std::lock_guard lock(mutex_);
    return std::exchange(problems_, {});
}

void ValidationLog::clear() {
    std::lock_guard lock(mutex_);
    problems_.clear();
}

std::string formatMessages(const std::vector<ValidationMessage>& messages) {
    std::string out;
    for (const auto& m : messages) {
        out += m.severity == MessageSeverity::Error ? "[error] " : "[warning] ";
        out += m.id;
        out += ": ";
        out += m.text;
        out += '\n';
    }
    return out;
}

} // namespace glint::gpu
