#pragma once
// glint-host's render targets, one set shared by both frames in flight (frames run in
// order on one queue; barriers order them): what its forward pass writes and glint then
// reads, and the 8-bit output glint's composite writes and the host copies out.
#include "host_pipelines.h"
#include "host_resources.h"

namespace glint::host {

struct HostTargets {
    HostImage color;      // R16G16B16A16_SFLOAT, linear HDR
    HostImage specular;   // R16G16B16A16_SFLOAT: environment specular weight, roughness
    HostImage normalMask; // R16G16B16A16_SFLOAT: world normal, SSR smoothness (0: not traced)
    HostImage depth;      // D32_SFLOAT or D24_UNORM_S8_UINT
    HostImage output;     // R8G8B8A8_SRGB, tonemapped by glint's composite
    bool reversedZ;       // the depth convention the host renders with

    HostTargets(VkPhysicalDevice physicalDevice, VkDevice device, uint32_t width, uint32_t height,
                VkFormat depthFormat, bool reversedZ);
    ~HostTargets();
    HostTargets(const HostTargets&) = delete;
    HostTargets& operator=(const HostTargets&) = delete;

    TargetFormats formats() const;
    // The layout the host renders depth in (and hands it to glint in).
    VkImageLayout depthLayout() const;

private:
    VkDevice device_;
};

} // namespace glint::host
