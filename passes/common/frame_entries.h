#pragma once
// The blackboard entries glint's passes publish and look up (graph/blackboard.h). A pass
// states what it needs by these keys only, never which pass made it: SSR takes scene
// colour, depth and normal + roughness from the deferred or the forward pipeline alike,
// or from a host renderer that published its own.
#include "graph/blackboard.h"
#include "graph/render_graph.h"

namespace glint::scene {
class SceneGpu;
}

namespace glint::passes {

class EnvironmentMap;

// Published by whoever builds the frame, before the first pass.
inline constexpr graph::BlackboardKey<const scene::SceneGpu*> kScene{"scene"};
inline constexpr graph::BlackboardKey<graph::BufferHandle> kFrameUniforms{"frameUniforms"};
// The image the frame ends in (R8G8B8A8_SRGB, typically imported); Composite writes it.
inline constexpr graph::BlackboardKey<graph::TextureHandle> kOutput{"output"};
// The environment lighting, forward and the SSR composite shade with; nullptr or not
// published: the procedural sky. It lives outside the graph (common/environment_map.h).
inline constexpr graph::BlackboardKey<const EnvironmentMap*> kEnvironment{"environment"};
inline const EnvironmentMap* environmentOf(const graph::Blackboard& bb) {
    const EnvironmentMap* const* map = bb.find(kEnvironment);
    return map ? *map : nullptr;
}

// The scene's surfaces.
inline constexpr graph::BlackboardKey<graph::TextureHandle> kAlbedo{"albedo"};
inline constexpr graph::BlackboardKey<graph::TextureHandle> kMaterial{"material"};
inline constexpr graph::BlackboardKey<graph::TextureHandle> kNormalMask{"normalMask"}; // normal, smoothness
inline constexpr graph::BlackboardKey<graph::TextureHandle> kDepth{"depth"};
inline constexpr graph::BlackboardKey<graph::TextureHandle> kHiZ{"hiz"}; // min-depth pyramid

// Lit linear HDR scene colour (what SSR reflects) and the environment specular weight +
// roughness (what SSR's composite replaces).
inline constexpr graph::BlackboardKey<graph::TextureHandle> kSceneColor{"sceneColor"};
inline constexpr graph::BlackboardKey<graph::TextureHandle> kSpecular{"specular"};

// The frame's newest HDR picture. Lighting and Forward publish their scene colour here; a
// pass that changes the picture (SSR, a tonemap) reads it and republishes its result;
// Composite shows it.
inline constexpr graph::BlackboardKey<graph::TextureHandle> kColor{"color"};

} // namespace glint::passes
