#version 460
#extension GL_GOOGLE_include_directive : require
// Pre-filters an environment map (equirect radiance with its mip chain) into
//   mode 0: one mip of the specular map: GGX at this roughness, in the split-sum
//           approximation (Karis, "Real Shading in Unreal Engine 4", 2013: normal = view =
//           reflection direction, samples weighted by n.l); roughness 0 is the radiance itself;
//   mode 1: the diffuse irradiance map: the cosine-weighted average of radiance over the
//           hemisphere (irradiance / pi, so a constant environment L gives L).
// Both importance-sample the lobe with a Hammersley set and read each sample from the
// radiance mip whose texel matches the sample's solid angle (filtered importance sampling,
// Colbert and Krivanek, GPU Gems 3, ch. 20), which keeps few samples free of fireflies.
#include "equirect.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const int kMode = 0;

layout(set = 0, binding = 0) uniform sampler2D radianceTexture; // linear, repeat in u, all mips
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D destinationImage;

layout(push_constant) uniform Params {
    float roughness;
    uint sampleCount;
} params;

vec2 hammersley(uint i, uint count) {
    return vec2(float(i) / float(count), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

mat3 basisAround(vec3 n) {
    vec3 up = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(up, n));
    return mat3(t, cross(n, t), n);
}

// Solid angle of one texel of radiance mip 0 in direction d (equirect texels shrink with sin(theta)).
float texelSolidAngle(vec3 d) {
    vec2 size = vec2(textureSize(radianceTexture, 0));
    float sinTheta = sqrt(max(1.0 - d.y * d.y, 1e-6));
    return 2.0 * kEquirectPi * kEquirectPi / (size.x * size.y) * sinTheta;
}

vec3 radianceAt(vec3 d, float sampleSolidAngle) {
    float lod = max(0.5 * log2(sampleSolidAngle / texelSolidAngle(d)) + 1.0, 0.0);
    return textureLod(radianceTexture, equirectUv(d), lod).rgb;
}

vec3 specular(vec3 n, float roughness) {
    if (roughness <= 0.0) { // the radiance at this map's resolution
        float lod = log2(float(textureSize(radianceTexture, 0).x) / float(imageSize(destinationImage).x));
        return textureLod(radianceTexture, equirectUv(n), max(lod, 0.0)).rgb;
    }
    float alpha = roughness * roughness;
    float a2 = alpha * alpha;
    mat3 basis = basisAround(n);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < params.sampleCount; ++i) {
        vec2 xi = hammersley(i, params.sampleCount);
        float phi = 2.0 * kEquirectPi * xi.x;
        float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
        float sinTheta = sqrt(1.0 - cosTheta * cosTheta);
        vec3 h = basis * vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
        vec3 l = 2.0 * dot(n, h) * h - n;
        float nDotL = dot(n, l);
        if (nDotL <= 0.0)
            continue;
        // pdf of l = D(h) n.h / (4 v.h) = D(h) / 4 with v = n.
        float d = (cosTheta * cosTheta * (a2 - 1.0) + 1.0);
        float pdf = a2 / (kEquirectPi * d * d) / 4.0;
        sum += radianceAt(l, 1.0 / (float(params.sampleCount) * pdf)) * nDotL;
        weight += nDotL;
    }
    return sum / max(weight, 1e-6);
}

vec3 irradiance(vec3 n) {
    mat3 basis = basisAround(n);
    vec3 sum = vec3(0.0);
    for (uint i = 0u; i < params.sampleCount; ++i) {
        vec2 xi = hammersley(i, params.sampleCount);
        float phi = 2.0 * kEquirectPi * xi.x;
        float cosTheta = sqrt(1.0 - xi.y);
        float sinTheta = sqrt(xi.y);
        vec3 l = basis * vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
        float pdf = max(cosTheta, 1e-4) / kEquirectPi;
        sum += radianceAt(l, 1.0 / (float(params.sampleCount) * pdf));
    }
    return sum / float(params.sampleCount);
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(destinationImage);
    if (any(greaterThanEqual(p, size)))
        return;
    vec3 n = equirectDirection((vec2(p) + 0.5) / vec2(size));
    vec3 color = kMode == 0 ? specular(n, params.roughness) : irradiance(n);
    imageStore(destinationImage, p, vec4(color, 1.0));
}
