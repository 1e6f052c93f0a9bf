// SSR tile classification (issue #12): one workgroup per tile, the trace's workgroup
// footprint. A tile holding a pixel that traces (ssrTraces) is appended to the tile list
// and counted in the indirect dispatch arguments, and the trace writes all of its pixels;
// every other tile is written here with the trace's output for pixels it does not trace
// (reflection 0; in the instrumented variant status "not reflective"), so the final image
// is the same as a full-screen trace's. SSR_INSTRUMENTED chooses the variant.
#include "ssr_tiles.glsl"

layout(local_size_x_id = 0, local_size_y_id = 1) in;
// Constant 2 (SsrSettings::halfResolution): the traced image is half size, each of its
// texels one 2x2 quad of the screen, which traces if any of its pixels does.
layout(constant_id = 2) const bool kHalfResolution = false;

layout(set = 0, binding = 0) uniform sampler2D normalMaskTexture;
// VkDispatchIndirectCommand: x counts listed tiles (zero on entry), y = z = 1.
layout(set = 0, binding = 1, std430) buffer DispatchArguments {
    uint groupCountX;
    uint groupCountY;
    uint groupCountZ;
} arguments;
layout(set = 0, binding = 2, std430) writeonly buffer TileList {
    uint tiles[]; // x | y << 16, in tiles
} tileList;
layout(set = 0, binding = 3, rgba16f) uniform writeonly image2D reflectionImage;
#if SSR_INSTRUMENTED
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D hitImage;
#endif

layout(push_constant) uniform ClassifyParams {
    ivec2 size;   // the traced image's size in texels
    ivec2 screen; // the normal mask's size in pixels
    float maxRoughness;
} params;

shared uint tileTraces;

void main() {
    if (gl_LocalInvocationIndex == 0u)
        tileTraces = 0u;
    barrier();
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    bool inside = all(lessThan(pixel, params.size));
    if (inside) {
        ivec2 traced =
            kHalfResolution ? quadRepresentative(normalMaskTexture, pixel, params.screen, params.maxRoughness) : pixel;
        if (ssrTraces(texelFetch(normalMaskTexture, traced, 0), params.maxRoughness))
            atomicOr(tileTraces, 1u);
    }
    barrier();
    if (tileTraces != 0u) {
        if (gl_LocalInvocationIndex == 0u)
            tileList.tiles[atomicAdd(arguments.groupCountX, 1u)] =
                gl_WorkGroupID.x | (gl_WorkGroupID.y << 16);
        return;
    }
    if (!inside)
        return;
    imageStore(reflectionImage, pixel, vec4(0.0));
#if SSR_INSTRUMENTED
    imageStore(hitImage, pixel, vec4(0.0)); // hit uv 0, status 0 (not reflective), 0 samples
#endif
}
