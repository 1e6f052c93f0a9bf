#pragma once
// Internal to the plan checker (plan_checker.h): the state it simulates per subresource
// and the checker itself. plan_checker.cpp holds the barrier and access rules,
// plan_checker_frame.cpp the walk through one compiled frame.
#include "plan_checker.h"
#include "plan_checker_model.h"

#include <string>
#include <vector>

namespace glint::testing::checker {

using namespace glint::graph;
using model::accessCovered;
using model::expandStages;

inline constexpr PassId kInitial = kInvalidId - 1; // content the resource arrived with
inline constexpr PassId kNothing = kInvalidId;     // never written
inline constexpr PassId kGarbage = kInvalidId - 2; // discarded (UNDEFINED layout, DONT_CARE)

struct Visibility {
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 access;
};

struct TrackedOp {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    bool write = false;
    VkPipelineStageFlags2 chain = 0; // later ops in these stages are ordered after it
    bool available = false;
    std::vector<Visibility> visible;
    std::string what;
};

struct Sub {
    PassId content = kNothing;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    std::vector<TrackedOp> ops; // writes and reads not yet superseded
};

std::string stageText(PassId p, const GraphDesc& d);

class Checker {
public:
    Checker(const GraphDesc& d, const CompiledGraph& c) : d_(d), c_(c) {}
    std::vector<std::string> run();

private:
    uint32_t mips(ResourceId r) const;
    bool initialContent(ResourceId r) const;
    PassId reference(ResourceId r, uint32_t version, uint32_t mip) const;
    void applyBatch(const BarrierBatch& batch, const std::string& where);
    void touch(ResourceId r, const std::string& where);
    void checkOp(Sub& s, const TrackedOp& op, const std::string& what);
    void problem(std::string text) { problems_.push_back(std::move(text)); }

    const GraphDesc& d_;
    const CompiledGraph& c_;
    std::vector<std::vector<Sub>> subs_;
    std::vector<bool> touched_, dead_;
    std::vector<std::string> problems_;
};

} // namespace glint::testing::checker
