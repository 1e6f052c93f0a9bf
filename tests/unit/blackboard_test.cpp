// The blackboard passes publish their outputs on (graph/blackboard.h): typed entries by
// name, found by later passes; a missing entry or a wrong type is an error naming the
// entry and the pass that asked.
#include "core/error.h"
#include "graph/blackboard.h"
#include "graph/render_graph.h"

#include <gtest/gtest.h>
#include <string>

using namespace glint;
using namespace glint::graph;

namespace {
constexpr BlackboardKey<TextureHandle> kColor{"sceneColor"};
constexpr BlackboardKey<BufferHandle> kColorAsBuffer{"sceneColor"};
constexpr BlackboardKey<TextureHandle> kDepth{"depth"};

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}
} // namespace

TEST(Blackboard, APublishedEntryIsFoundAndReplacedByTheNextPublisher) {
    Blackboard bb;
    bb.put(kColor, TextureHandle{3, 1}, "lighting");
    EXPECT_EQ(bb.get(kColor, "ssr").id, 3u);
    EXPECT_EQ(bb.publisher("sceneColor"), "lighting");
    bb.put(kColor, TextureHandle{7, 0}, "ssr"); // a pass that transforms the picture republishes it
    EXPECT_EQ(bb.get(kColor, "composite").id, 7u);
    EXPECT_EQ(bb.publisher("sceneColor"), "ssr");
    EXPECT_EQ(bb.find(kDepth), nullptr);
    EXPECT_FALSE(bb.has("depth"));
}

TEST(Blackboard, AMissingEntryNamesTheEntryTheAskingPassAndWhatWasPublished) {
    Blackboard bb;
    bb.put(kColor, TextureHandle{3, 1}, "forward");
    const std::string m = errorOf([&] { bb.get(kDepth, "ssr"); });
    EXPECT_NE(m.find("pass 'ssr'"), std::string::npos) << m;
    EXPECT_NE(m.find("entry 'depth'"), std::string::npos) << m;
    EXPECT_NE(m.find("sceneColor (forward)"), std::string::npos) << m;
}

TEST(Blackboard, AskingForAnotherTypeNamesBothTypesAndThePublisher) {
    Blackboard bb;
    bb.put(kColor, TextureHandle{3, 1}, "lighting");
    const std::string m = errorOf([&] { bb.get(kColorAsBuffer, "tonemap"); });
    EXPECT_NE(m.find("pass 'tonemap'"), std::string::npos) << m;
    EXPECT_NE(m.find("'sceneColor'"), std::string::npos) << m;
    EXPECT_NE(m.find("BufferHandle"), std::string::npos) << m;
    EXPECT_NE(m.find("TextureHandle"), std::string::npos) << m;
    EXPECT_NE(m.find("pass 'lighting'"), std::string::npos) << m;
    EXPECT_EQ(bb.find(kColorAsBuffer), nullptr);
}
