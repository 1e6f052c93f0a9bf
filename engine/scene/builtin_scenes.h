#pragma once
#include "scene/scene.h"

namespace glint::scene {

// The default scene everywhere, after the article's figure: a temple (stepped base, a ring
// of columns, a roof) and a sphere on a large reflective floor, one directional light
// and the environment, and a camera looking slightly down so the floor reflects both.
// Materials: polished stone floor (F0 0.04, roughness varied per slab), weathered
// stone temple, terracotta roof, gold sphere. Deterministic.
Scene makeTempleScene();

} // namespace glint::scene
