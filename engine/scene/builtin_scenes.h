#pragma once
#include "scene/scene.h"

namespace glint::scene {

// The default scene everywhere, after the seed's figure: a temple (stepped base, a ring
// of columns, a roof) and a sphere on a large reflective floor, one directional light
// plus ambient, and a camera looking slightly down so the floor reflects both. Floor
// and sphere have reflection mask 1, the temple 0. Deterministic.
Scene makeTempleScene();

} // namespace glint::scene
