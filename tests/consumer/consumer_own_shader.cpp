// A consumer embedding a shader of its own (glint_add_shader_library): its gradient
// shader fills an HDR texture, glint's Composite pass (glint's own shaders) writes the
// sRGB output, and every texel is checked.
#include "consumer_check.h"
#include "consumer_shaders_shaders.h"

#include <cmath>
#include <cstdlib>
#include <glint/common/formats.h>
#include <glint/composite/composite_pass.h>
#include <glint/gpu/image.h>
#include <glint/gpu/pipeline.h>
#include <glint/gpu/readback.h>
#include <glint/gpu/shader_library.h>
#include <glint/graph/executor.h>
#include <glint/graph/pass_context.h>

using namespace glint;
using namespace glint::graph;

int main() {
    constexpr uint32_t kW = 64, kH = 8;
    auto context = makeValidatedContext();
    gpu::Context& ctx = *context;
    const gpu::ShaderLibrary mine("consumer_shaders", embedded::consumer_shaders());
    gpu::ComputePipeline gradient(ctx, mine.find("gradient.comp"), {}, "gradient.comp");
    const passes::CompositePass composite(ctx); // glint's fullscreen.vert + composite.frag
    gpu::Image output(ctx, {"output", passes::kOutputFormat, kW, kH, 1, 1,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    {
        RenderGraph g({kW, kH});
        auto hdr = g.createTexture("hdr", {passes::kSceneColorFormat});
        g.addPass(
            "gradient", PassKind::Compute, [&](PassBuilder& b) { hdr = b.writeStorage(hdr); },
            [&, hdr](PassContext& pc) {
                pc.bindPipeline(gradient).bind("target", hdr).commit();
                vkCmdDispatch(pc.cmd(), (kW + 7) / 8, (kH + 7) / 8, 1);
            });
        auto out = g.importTexture("output", output, ImportedState::leftForTransferRead());
        composite.addTo(g, {.color = hdr, .target = out});
        GraphExecutor executor(ctx);
        executor.execute(g);
    }
    const auto pixels = gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    // The ramp must come out monotonic from black to white (whatever the tonemap curve).
    std::size_t wrong = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            const uint8_t* t = pixels.texel<uint8_t>(x, y);
            wrong += t[0] != t[1] || t[1] != t[2] || t[3] != 255;
            if (x > 0)
                wrong += t[0] < pixels.texel<uint8_t>(x - 1, y)[0];
        }
    wrong += pixels.texel<uint8_t>(0, 0)[0] != 0;
    wrong += pixels.texel<uint8_t>(kW - 1, 0)[0] < 128;
    return report("glint-consumer-shaders", ctx, wrong, "gradient through glint's composite");
}
