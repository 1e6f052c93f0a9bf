#pragma once
// The one way the glTF loader reports a bad file: glint::Error naming the file first.
#include "core/error.h"

#include <string>

namespace glint::scene::gltf {

[[noreturn]] inline void fail(const std::string& path, const std::string& what) {
    throw Error("glTF '" + path + "': " + what);
}

} // namespace glint::scene::gltf
