#include "gpu/validation_log.h"

#include <algorithm>
#include <utility>

namespace glint::gpu {
namespace {

const char* severityTag(MessageSeverity s) {
    return s == MessageSeverity::Error ? "[error] " : "[warning] ";
}

} // namespace

ValidationLog::ValidationLog(std::size_t keptMessages) : keptMessages_(keptMessages) {}

void ValidationLog::record(MessageSeverity severity, std::string id, std::string text) {
    std::lock_guard lock(mutex_);
    ++counts_[static_cast<std::size_t>(severity)];
    if (severity != MessageSeverity::Warning && severity != MessageSeverity::Error)
        return;
    const bool counted = countsById_.count(id) != 0 || countsById_.size() < kMaxCountedIds;
    MessageIdCount& perId = countsById_[counted ? id : std::string("(other ids)")];
    if (perId.count == 0) {
        perId.id = counted ? id : "(other ids)";
        perId.severity = severity;
    }
    ++perId.count;
    perId.severity = std::max(perId.severity, severity);
    if (problems_.size() < keptMessages_)
        problems_.push_back({severity, std::move(id), std::move(text)});
    else
        ++dropped_;
}

std::size_t ValidationLog::count(MessageSeverity severity) const {
    std::lock_guard lock(mutex_);
    return counts_[static_cast<std::size_t>(severity)];
}

std::vector<ValidationMessage> ValidationLog::takeProblems() {
    std::lock_guard lock(mutex_);
    dropped_ = 0;
    return std::exchange(problems_, {});
}

std::size_t ValidationLog::droppedProblems() const {
    std::lock_guard lock(mutex_);
    return dropped_;
}

std::vector<MessageIdCount> ValidationLog::problemCounts() const {
    std::lock_guard lock(mutex_);
    std::vector<MessageIdCount> out;
    out.reserve(countsById_.size());
    for (const auto& [id, c] : countsById_)
        out.push_back(c);
    std::stable_sort(out.begin(), out.end(),
                     [](const MessageIdCount& a, const MessageIdCount& b) { return a.count > b.count; });
    return out;
}

void ValidationLog::clear() {
    std::lock_guard lock(mutex_);
    problems_.clear();
    dropped_ = 0;
}

std::string formatMessages(const std::vector<ValidationMessage>& messages) {
    std::string out;
    for (const auto& m : messages) {
        out += severityTag(m.severity);
        out += m.id;
        out += ": ";
        out += m.text;
        out += '\n';
    }
    return out;
}

std::string formatSummary(const ValidationLog& log) {
    std::string out;
    for (const MessageIdCount& c : log.problemCounts()) {
        out += "  ";
        out += severityTag(c.severity);
        out += c.id.empty() ? "(no id)" : c.id;
        out += " x" + std::to_string(c.count) + '\n';
    }
    return out;
}

} // namespace glint::gpu
