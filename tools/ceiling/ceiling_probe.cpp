#include "ceiling_probe.h"

#include "gpu/context.h"
#include "gpu/pipeline.h"
#include "graph/executor.h"
#include "graph/pass_context.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

namespace glint::ceiling {

using namespace graph;

namespace {

struct FetchParams {
    int32_t width, height, steps;
};

constexpr uint32_t kStreamGroup = 256;
constexpr uint32_t kMaxGroupsX = 65535;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string fetchPassName(bool divergent, std::pair<uint32_t, uint32_t> g) {
    return std::string(divergent ? "divergent-" : "coherent-") + std::to_string(g.first) + "x" +
           std::to_string(g.second);
}

// The pipelines of one measurement; the graph of a frame refers to them.
struct Probe {
    const CeilingOptions& options;
    std::vector<std::unique_ptr<gpu::ComputePipeline>> fetch; // per (divergent, workgroup)
    gpu::ComputePipeline stream;

    Probe(gpu::Context& c, const CeilingOptions& o) : options(o), stream(c, "ceiling_stream.comp") {
        for (bool divergent : {false, true})
            for (auto g : options.workgroups)
                fetch.push_back(std::make_unique<gpu::ComputePipeline>(
                    c, "ceiling_fetch.comp",
                    std::vector<gpu::SpecializationConstant>{{0, g.first}, {1, g.second}, {2, divergent}}));
    }

    void addTo(RenderGraph& graph) const {
        const uint32_t w = options.width, h = options.height;
        TextureHandle field = graph.createTexture("field", {VK_FORMAT_R32_SFLOAT});
        graph.addPass(
            "field-fill", PassKind::Transfer, [&](PassBuilder& b) { field = b.copyDestination(field); },
            [field](PassContext& ctx) {
                const VkClearColorValue value{{0.5f, 0.0f, 0.0f, 0.0f}};
                const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                vkCmdClearColorImage(ctx.cmd(), ctx.image(field).handle(),
                                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &range);
            });
        std::size_t index = 0;
        for (bool divergent : {false, true})
            for (auto g : options.workgroups) {
                const gpu::ComputePipeline& pipeline = *fetch[index++];
                TextureHandle result =
                    graph.createTexture("result-" + fetchPassName(divergent, g), {VK_FORMAT_R32_SFLOAT});
                graph.addPass(
                    fetchPassName(divergent, g), PassKind::Compute,
                    [&](PassBuilder& b) {
                        b.sample(field);
                        result = b.writeStorage(result);
                        b.sideEffect(); // measured, never read
                    },
                    [&pipeline, field, result, g, w, h, steps = options.steps](PassContext& ctx) {
                        const FetchParams params{int32_t(w), int32_t(h), int32_t(steps)};
                        ctx.bindPipeline(pipeline)
                            .bind("field", field)
                            .bind("result", result)
                            .pushConstants(params)
                            .commit();
                        vkCmdDispatch(ctx.cmd(), (w + g.first - 1) / g.first, (h + g.second - 1) / g.second,
                                      1);
                    });
            }
        const uint32_t count = w * h;
        const VkDeviceSize bytes = VkDeviceSize(count) * 16;
        BufferHandle source = graph.createBuffer("stream-source", {bytes});
        BufferHandle destination = graph.createBuffer("stream-destination", {bytes});
        graph.addPass(
            "stream-fill", PassKind::Transfer,
            [&](PassBuilder& b) { source = b.write(source, Access::TransferDst); },
            [source, bytes](PassContext& ctx) {
                vkCmdFillBuffer(ctx.cmd(), ctx.buffer(source), 0, bytes, 0);
            });
        graph.addPass(
            "stream", PassKind::Compute,
            [&](PassBuilder& b) {
                b.read(source, Access::StorageRead);
                destination = b.write(destination, Access::StorageWrite);
                b.sideEffect();
            },
            [this, source, destination, count](PassContext& ctx) {
                ctx.bindPipeline(stream)
                    .bind("Source", source)
                    .bind("Destination", destination)
                    .pushConstants(count)
                    .commit();
                const uint32_t groups = (count + kStreamGroup - 1) / kStreamGroup;
                const uint32_t groupsX = std::min(groups, kMaxGroupsX);
                vkCmdDispatch(ctx.cmd(), groupsX, (groups + groupsX - 1) / groupsX, 1);
            });
    }
};

} // namespace

CeilingResult measureCeiling(gpu::Context& context, const CeilingOptions& options) {
    Probe probe(context, options);
    GraphExecutor executor(context);
    std::map<std::string, std::vector<double>> times;
    constexpr uint32_t kWarmup = 2;
    for (uint32_t f = 0; f < kWarmup + options.frames; ++f) {
        RenderGraph graph({options.width, options.height});
        probe.addTo(graph);
        executor.execute(graph);
        if (f >= kWarmup)
            for (const PassTiming& t : executor.timings())
                times[t.name].push_back(t.milliseconds);
    }
    CeilingResult result;
    result.device = context.deviceName();
    result.driver = context.driverDescription();
    result.options = options;
    const double fetches = double(options.width) * options.height * options.steps;
    for (bool divergent : {false, true})
        for (auto g : options.workgroups) {
            FetchRate r{divergent, g, median(times[fetchPassName(divergent, g)]), 0.0};
            r.fetchesPerSecond = r.milliseconds > 0 ? fetches / (r.milliseconds * 1e-3) : 0.0;
            double& peak =
                divergent ? result.peakDivergentFetchesPerSecond : result.peakCoherentFetchesPerSecond;
            peak = std::max(peak, r.fetchesPerSecond);
            result.rates.push_back(r);
        }
    result.streamMilliseconds = median(times["stream"]);
    result.streamBytes = 2.0 * 16.0 * double(options.width) * options.height;
    result.bandwidthBytesPerSecond =
        result.streamMilliseconds > 0 ? result.streamBytes / (result.streamMilliseconds * 1e-3) : 0.0;
    return result;
}

std::string ceilingJson(const CeilingResult& r) {
    nlohmann::json root{{"device", r.device},
                        {"driver", r.driver},
                        {"width", r.options.width},
                        {"height", r.options.height},
                        {"steps_per_ray", r.options.steps},
                        {"measured_frames", r.options.frames},
                        {"peak_coherent_fetches_per_second", r.peakCoherentFetchesPerSecond},
                        {"peak_divergent_fetches_per_second", r.peakDivergentFetchesPerSecond},
                        {"stream_ms", r.streamMilliseconds},
                        {"stream_bytes", r.streamBytes},
                        {"bandwidth_bytes_per_second", r.bandwidthBytesPerSecond},
                        {"fetch", nlohmann::json::array()}};
    for (const FetchRate& f : r.rates)
        root["fetch"].push_back(
            {{"directions", f.divergent ? "divergent" : "coherent"},
             {"workgroup", std::to_string(f.workgroup.first) + "x" + std::to_string(f.workgroup.second)},
             {"median_ms", f.milliseconds},
             {"fetches_per_second", f.fetchesPerSecond}});
    return root.dump(2) + "\n";
}

std::string ceilingMarkdown(const CeilingResult& r) {
    char line[256];
    std::string out = "Device: " + r.device + " (driver " + r.driver + "); " +
                      std::to_string(r.options.width) + "x" + std::to_string(r.options.height) + ", " +
                      std::to_string(r.options.steps) +
                      " point-sampled R32F fetches per pixel's ray; median of " +
                      std::to_string(r.options.frames) + " frames.\n\n";
    out += "| directions | workgroup | ms | fetches/s |\n|---|---|---|---|\n";
    for (const FetchRate& f : r.rates) {
        std::snprintf(line, sizeof(line), "| %s | %ux%u | %.3f | %.3g |\n",
                      f.divergent ? "divergent" : "coherent", f.workgroup.first, f.workgroup.second,
                      f.milliseconds, f.fetchesPerSecond);
        out += line;
    }
    std::snprintf(line, sizeof(line),
                  "\nPeak fetch rate: %.3g /s coherent, %.3g /s divergent. Bandwidth (16 B read + 16 B "
                  "write per pixel, %.0f MB): %.3f ms, %.3g B/s.\n\n",
                  r.peakCoherentFetchesPerSecond, r.peakDivergentFetchesPerSecond, r.streamBytes / 1e6,
                  r.streamMilliseconds, r.bandwidthBytesPerSecond);
    out += line;
    return out;
}

} // namespace glint::ceiling
