#include "scripted_run.h"

namespace glint::view {

void applyCycleStep(PanelState& state, const PanelState& start, uint32_t step, bool firstFrameOfStep) {
    using passes::PipelineKind;
    using passes::SsrTracer;
    using passes::SsrView;
    state.pipeline = start.pipeline;
    state.ssrOn = start.ssrOn;
    state.ssr = start.ssr;
    state.aliasing = start.aliasing;
    switch (step % 8) {
    case 0:
        break;
    case 1:
        state.pipeline = PipelineKind::Forward;
        break;
    case 2:
        state.ssrOn = true;
        state.ssr.tracer = SsrTracer::HiZ;
        break;
    case 3:
        state.pipeline = PipelineKind::Forward;
        state.ssrOn = true;
        state.ssr.tracer = SsrTracer::HiZ;
        state.ssr.view = SsrView::HitMask;
        break;
    case 4:
        state.ssrOn = true;
        state.ssr.tracer = SsrTracer::LinearV0;
        state.ssr.view = SsrView::Steps;
        break;
    case 5:
        state.ssrOn = true;
        state.ssr.view = SsrView::Reflection;
        state.ssr.edgeFade = 0.1f;
        state.savePng = firstFrameOfStep; // the button's path: a copy before the ImGui pass
        break;
    case 6:
        state.ssrOn = false;
        break;
    case 7:
        state.aliasing = !start.aliasing;
        break;
    }
}

} // namespace glint::view
