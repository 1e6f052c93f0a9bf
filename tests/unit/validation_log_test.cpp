// The validation log stays bounded on long runs (a message repeated every frame) while
// still counting everything: tests fail on any message, the samples exit 3 on errors.
#include "gpu/validation_log.h"

#include <gtest/gtest.h>

using namespace glint::gpu;

TEST(ValidationLog, KeepsTheFirstMessagesAndCountsTheRest) {
    ValidationLog log(3);
    for (int i = 0; i < 10000; ++i)
        log.record(MessageSeverity::Error, "SYNC-HAZARD-WRITE-AFTER-READ", "frame " + std::to_string(i));
    log.record(MessageSeverity::Warning, "VUID-x", "a warning");
    log.record(MessageSeverity::Info, "info-id", "not a problem");

    EXPECT_EQ(log.count(MessageSeverity::Error), 10000u);
    EXPECT_EQ(log.count(MessageSeverity::Warning), 1u);
    EXPECT_EQ(log.count(MessageSeverity::Info), 1u);
    EXPECT_EQ(log.droppedProblems(), 9998u);
    const auto counts = log.problemCounts();
    ASSERT_EQ(counts.size(), 2u); // info messages are not problems
    EXPECT_EQ(counts[0].id, "SYNC-HAZARD-WRITE-AFTER-READ");
    EXPECT_EQ(counts[0].count, 10000u);
    EXPECT_EQ(counts[0].severity, MessageSeverity::Error);
    EXPECT_EQ(counts[1].id, "VUID-x");
    EXPECT_EQ(counts[1].severity, MessageSeverity::Warning);

    const auto kept = log.takeProblems();
    ASSERT_EQ(kept.size(), 3u);
    EXPECT_EQ(kept[0].text, "frame 0");
    EXPECT_EQ(kept[2].text, "frame 2");
    EXPECT_EQ(log.droppedProblems(), 0u);
    EXPECT_TRUE(log.takeProblems().empty());
    // Counts are for the whole run: the exit code still sees the errors after a take.
    EXPECT_EQ(log.count(MessageSeverity::Error), 10000u);
}

TEST(ValidationLog, AfterATakeNewMessagesAreKeptAgain) {
    ValidationLog log(1);
    log.record(MessageSeverity::Warning, "a", "first");
    log.record(MessageSeverity::Warning, "a", "second");
    EXPECT_EQ(log.takeProblems().size(), 1u);
    log.record(MessageSeverity::Error, "b", "third");
    const auto kept = log.takeProblems();
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_EQ(kept[0].text, "third");
}

TEST(ValidationLog, ClearDropsKeptMessagesButNotCounts) {
    ValidationLog log;
    log.record(MessageSeverity::Error, "a", "x");
    log.clear();
    EXPECT_TRUE(log.takeProblems().empty());
    EXPECT_EQ(log.count(MessageSeverity::Error), 1u);
}

TEST(ValidationLog, DistinctIdsAreBoundedToo) {
    ValidationLog log(0);
    const std::size_t ids = ValidationLog::kMaxCountedIds + 50;
    for (std::size_t i = 0; i < ids; ++i)
        log.record(MessageSeverity::Error, "id-" + std::to_string(i), "text");
    const auto counts = log.problemCounts();
    ASSERT_EQ(counts.size(), ValidationLog::kMaxCountedIds + 1);
    EXPECT_EQ(counts[0].id, "(other ids)");
    EXPECT_EQ(counts[0].count, 50u);
    EXPECT_EQ(log.droppedProblems(), ids);
}

TEST(ValidationLog, SummaryNamesEveryIdWithItsCount) {
    ValidationLog log;
    log.record(MessageSeverity::Error, "SYNC-HAZARD-READ-AFTER-WRITE", "t");
    log.record(MessageSeverity::Error, "SYNC-HAZARD-READ-AFTER-WRITE", "t");
    log.record(MessageSeverity::Warning, "", "t");
    EXPECT_EQ(formatSummary(log), "  [error] SYNC-HAZARD-READ-AFTER-WRITE x2\n  [warning] (no id) x1\n");
}
