// libFuzzer target: the glTF loader on .gltf (JSON) input.
#include "fuzz_gltf_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    glint::fuzz::loadScene(data, size, "scene.gltf");
    return 0;
}
