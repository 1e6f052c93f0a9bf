#version 460
#extension GL_GOOGLE_include_directive : require
// One mip of an environment map's radiance from the one above it: the average of the
// source texels under the destination texel (2x2, or 3 wide/high where a side is odd),
// so the chain stays energy-preserving for the filtered importance sampling that reads it.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba16f) uniform readonly image2D sourceImage;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D destinationImage;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 dstSize = imageSize(destinationImage);
    if (any(greaterThanEqual(p, dstSize)))
        return;
    ivec2 srcSize = imageSize(sourceImage);
    // Source texels [begin, end) cover destination texel p.
    ivec2 begin = (p * srcSize) / dstSize;
    ivec2 end = max(((p + 1) * srcSize + dstSize - 1) / dstSize, begin + 1);
    vec4 sum = vec4(0.0);
    for (int y = begin.y; y < end.y; ++y)
        for (int x = begin.x; x < end.x; ++x)
            sum += imageLoad(sourceImage, ivec2(x, y));
    imageStore(destinationImage, p, sum / float((end.x - begin.x) * (end.y - begin.y)));
}
