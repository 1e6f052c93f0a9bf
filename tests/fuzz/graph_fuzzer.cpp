// libFuzzer target: render-graph declaration + compile from a byte stream (issue 15).
// The bytes are decoded into RenderGraph API calls (see README.md in this folder for the
// format); every misuse must end in a glint::Error, never a crash, UB or a hang. Any other
// exception escaping the API is a finding: the harness aborts on it.
#include "core/error.h"
#include "gpu/format.h"
#include "graph/compiler.h"
#include "graph/detail/executor_checks.h"
#include "graph/graph_export.h"
#include "graph/render_graph.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

using namespace glint::graph;

namespace {

// Reads operands from the front; past the end every read is 0, so any input decodes.
class Reader {
public:
    Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
    bool done() const { return pos_ >= size_; }
    uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
    uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
    uint32_t u32() { return u16() | (static_cast<uint32_t>(u16()) << 16); }

private:
    const uint8_t* data_;
    size_t size_;
    size_t pos_ = 0;
};

constexpr VkFormat kFormats[] = {VK_FORMAT_R8G8B8A8_UNORM,      VK_FORMAT_R16G16B16A16_SFLOAT,
                                 VK_FORMAT_R32_SFLOAT,          VK_FORMAT_D32_SFLOAT,
                                 VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_B8G8R8A8_SRGB,
                                 VK_FORMAT_UNDEFINED,           static_cast<VkFormat>(123456)};
const float kScales[] = {1.0f,
                         0.5f,
                         0.25f,
                         2.0f,
                         0.0f,
                         -1.0f,
                         std::numeric_limits<float>::quiet_NaN(),
                         std::numeric_limits<float>::infinity(),
                         1e9f,
                         1e-9f,
                         3.0f,
                         0.125f};
constexpr VkImageLayout kLayouts[] = {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                      VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL};

template <class T, size_t N> const T& pick(const T (&table)[N], uint8_t byte) {
    return table[byte % N];
}

uint32_t count(uint8_t byte) { // 255 means "all" (kAllMips)
    return byte == 255 ? kAllMips : byte;
}

struct Handle {
    ResourceKind kind;
    ResourceId id;
    uint32_t version;
};

struct SetupThrew {};

// A handle from the ones the API returned, or a forged one (foreign id, any version).
Handle chooseHandle(Reader& in, const std::vector<Handle>& handles) {
    const uint8_t selector = in.u8();
    if (handles.empty() || selector >= 0xF0) {
        const ResourceKind kind = (selector & 1) ? ResourceKind::Buffer : ResourceKind::Texture;
        return {kind, (selector & 2) ? kInvalidId : in.u32(), in.u32()};
    }
    Handle h = handles[selector % handles.size()];
    const uint8_t twist = in.u8();
    if (twist & 0x80) // through the other kind's API
        h.kind = h.kind == ResourceKind::Texture ? ResourceKind::Buffer : ResourceKind::Texture;
    if (twist & 0x40)
        h.version = twist & 0x20 ? 0xFFFFFFFFu : h.version + 1;
    return h;
}

TextureDesc textureDesc(Reader& in) {
    TextureDesc d;
    d.format = pick(kFormats, in.u8());
    const uint8_t mode = in.u8();
    if (mode & 1)
        d.size = TextureSize::absolute(mode & 2 ? in.u16() : in.u8(), mode & 4 ? in.u16() : in.u8());
    else
        d.size = TextureSize::relative(pick(kScales, in.u8()), pick(kScales, in.u8()));
    d.mipLevels = count(in.u8());
    d.layers = in.u8() % 5;
    return d;
}

MemoryRequirements requirements(uint8_t seed, const ResourceDecl& decl, const ResourcePlan& plan) {
    VkDeviceSize bytes = decl.kind == ResourceKind::Buffer ? decl.buffer.size : 0;
    if (decl.kind == ResourceKind::Texture) {
        const VkDeviceSize texel = glint::gpu::formatInfo(decl.texture.format).bytesPerTexel;
        for (uint32_t m = 0; m < plan.mipLevels && m < 32; ++m)
            bytes += VkDeviceSize(std::max(1u, plan.extent.width >> m)) *
                     std::max(1u, plan.extent.height >> m) * texel * plan.layers;
    }
    const VkDeviceSize alignment = VkDeviceSize(1) << (seed % 13);
    if (seed & 0x80)
        bytes = ~VkDeviceSize(0) - seed; // a driver answering nonsense must not wrap the plan
    return {bytes, alignment, (seed & 0x40) ? 0b01u : 0b11u};
}

void declarePass(Reader& in, RenderGraph& g, std::vector<Handle>& handles) {
    const auto kind = static_cast<PassKind>(in.u8() % 3);
    const uint8_t flags = in.u8();
    const uint8_t accesses = in.u8() % 8;
    std::vector<Handle> made;
    auto setup = [&](PassBuilder& b) {
        for (uint8_t i = 0; i < accesses; ++i) {
            const Handle h = chooseHandle(in, handles);
            const auto access = static_cast<Access>(in.u8() % 13);
            const SubresourceRange range{in.u8(), count(in.u8())};
            const uint8_t extra = in.u8();
            std::optional<ClearValue> clear;
            if (extra & 1)
                clear = ClearValue::rgba(0, 0, 0, 1);
            if (h.kind == ResourceKind::Buffer) {
                const BufferHandle bh{h.id, h.version};
                const BufferHandle out = isWrite(access) ? b.write(bh, access) : b.read(bh, access);
                made.push_back({ResourceKind::Buffer, out.id, out.version});
                continue;
            }
            const TextureHandle th{h.id, h.version};
            TextureHandle out;
            switch (access) {
            case Access::SampledRead:
                out = b.sample(th, range);
                break;
            case Access::StorageRead:
                out = b.readStorage(th, range);
                break;
            case Access::StorageWrite:
                out = b.writeStorage(th, range);
                break;
            case Access::StorageReadWrite:
                out = b.readWriteStorage(th, range);
                break;
            case Access::ColorAttachment:
                out = b.colorAttachment(th, clear, range.baseMip);
                break;
            case Access::DepthAttachment:
                out = b.depthAttachment(th, clear);
                break;
            case Access::DepthRead:
                out = b.depthReadOnly(th);
                break;
            case Access::TransferSrc:
                out = b.copySource(th);
                break;
            default:
                out = b.copyDestination(th);
                break;
            }
            made.push_back({ResourceKind::Texture, out.id, out.version});
        }
        if (flags & 1)
            b.sideEffect();
        if (flags & 2)
            throw SetupThrew{}; // the graph must be left exactly as before this pass
    };
    const size_t passesBefore = g.desc().passes.size();
    const size_t resourcesBefore = g.desc().resources.size();
    try {
        g.addPass("pass" + std::to_string(passesBefore), kind, setup, [](PassContext&) {});
    } catch (const SetupThrew&) {
        if (g.desc().passes.size() != passesBefore || g.desc().resources.size() != resourcesBefore)
            std::abort(); // not transactional
        return;
    } catch (const glint::Error&) {
        if (g.desc().passes.size() != passesBefore || g.desc().resources.size() != resourcesBefore)
            std::abort();
        throw;
    }
    handles.insert(handles.end(), made.begin(), made.end());
}

void compileAndExport(RenderGraph& g, uint8_t seed) {
    CompileOptions options;
    options.aliasing = (seed & 1) != 0;
    const CompiledGraph plan =
        compileGraph(g.desc(), options, [seed](ResourceId, const ResourceDecl& d, const ResourcePlan& p) {
            return requirements(static_cast<uint8_t>(seed >> 1), d, p);
        });
    (void)exportDot(g.desc(), plan);
    (void)exportJson(g.desc(), plan);
    (void)planText(g.desc(), plan);
    DeviceLimits limits{16384, 2048, VkDeviceSize(1) << 31, VkDeviceSize(1) << 33};
    try {
        checkRunnable(g, limits); // shape-only imports are expected to be refused here
    } catch (const glint::Error&) {
    }
    checkMemoryPlan(g.desc(), plan, limits);
}

void run(Reader& in) {
    const uint8_t w = in.u8(), h = in.u8();
    RenderGraph g({w, h}); // 0 is allowed: compile must reject it
    std::vector<Handle> handles;
    int ops = 0, compiles = 0;
    while (!in.done() && ops++ < 256) {
        try {
            switch (in.u8() % 8) {
            case 0: {
                const TextureHandle t =
                    g.createTexture("tex" + std::to_string(handles.size()), textureDesc(in));
                handles.push_back({ResourceKind::Texture, t.id, t.version});
                break;
            }
            case 1: {
                const BufferHandle b =
                    g.createBuffer("buf" + std::to_string(handles.size()),
                                   {in.u8() & 1 ? in.u32() : VkDeviceSize(in.u32()) << 24});
                handles.push_back({ResourceKind::Buffer, b.id, b.version});
                break;
            }
            case 2: {
                ImportedState state;
                const uint8_t s = in.u8();
                state.hasContent = s & 1;
                state.finalLayout = pick(kLayouts, static_cast<uint8_t>(s >> 1));
                const VkFormat format = pick(kFormats, in.u8());
                const Extent e{in.u16(), in.u16()};
                const TextureHandle t = g.importTexture("import" + std::to_string(handles.size()), format, e,
                                                        count(in.u8()), state);
                handles.push_back({ResourceKind::Texture, t.id, t.version});
                break;
            }
            case 3: {
                const HistoryTexture t = g.createHistoryTexture("history" + std::to_string(handles.size()),
                                                                textureDesc(in), pick(kLayouts, in.u8()));
                handles.push_back({ResourceKind::Texture, t.current.id, t.current.version});
                handles.push_back({ResourceKind::Texture, t.previous.id, t.previous.version});
                break;
            }
            case 4:
            case 5:
                declarePass(in, g, handles);
                break;
            case 6: {
                const Handle o = chooseHandle(in, handles);
                if (o.kind == ResourceKind::Texture)
                    g.markOutput(TextureHandle{o.id, o.version});
                else
                    g.markOutput(BufferHandle{o.id, o.version});
                break;
            }
            default:
                // A few compiles per input keep every run fast; the final one always happens.
                if (compiles++ < 4)
                    compileAndExport(g, in.u8());
                break;
            }
        } catch (const glint::Error&) {
            // Rejected with a message: what the API must do for bad input.
        }
    }
    try {
        compileAndExport(g, 1);
    } catch (const glint::Error&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Reader in(data, size);
    try {
        run(in);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "non-glint exception escaped the graph API: %s\n", e.what());
        std::abort();
    }
    return 0;
}
