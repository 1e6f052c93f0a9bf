#pragma once
// What the scripted options change while glint-view runs, so CI exercises the interactive
// paths without a person: --cycle walks the panel through pipelines, tracers, debug views
// and aliasing (a new graph shape every few frames), --resize resizes the window halfway
// (swapchain recreation).
#include "panel.h"

#include <cstdint>

namespace glint::view {

constexpr uint32_t kCycleFramesPerStep = 4;

// The panel settings of cycle step `step` (0 = the settings the run started with). Step 5
// also presses "save PNG" (on its first frame only: `firstFrameOfStep`).
void applyCycleStep(PanelState& state, const PanelState& start, uint32_t step, bool firstFrameOfStep = false);

} // namespace glint::view
