#include "fuzz_gltf_common.h"

#include "core/error.h"
#include "core/log.h"
#include "scene/gltf_loader.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace glint::fuzz {
namespace {

// The scratch folder: buffer.bin (one triangle), image.png (2x2), and traps the loader must refuse
// without blocking or leaving the folder: a FIFO, a directory, a symlink out of the folder.
std::string makeFolder() {
    char templ[] = "/tmp/glint-fuzz-XXXXXX";
    const char* dir = mkdtemp(templ);
    if (!dir)
        std::abort();
    const std::string d = dir;
    const float triangle[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::ofstream(d + "/buffer.bin", std::ios::binary).write(reinterpret_cast<const char*>(triangle), 36);
    static const unsigned char png[] = {
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
        0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00, 0x00, 0xfd,
        0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00, 0x11, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8,
        0xcf, 0xc0, 0xc0, 0xf0, 0x1f, 0x8c, 0x80, 0x18, 0x00, 0x1d, 0xf0, 0x03, 0xfd, 0xd3, 0xd0,
        0x7d, 0x26, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
    std::ofstream(d + "/image.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
    mkfifo((d + "/fifo.bin").c_str(), 0600);
    std::filesystem::create_directory(d + "/dir.bin");
    std::error_code ec;
    std::filesystem::create_symlink("/etc/passwd", d + "/escape.bin", ec);
    return d;
}

const std::string& folder() {
    static const std::string f = [] {
        glint::logger()->set_level(
            spdlog::level::off); // tinygltf warnings on every input would drown the run
        return makeFolder();
    }();
    return f;
}

} // namespace

void loadScene(const uint8_t* data, std::size_t size, const char* name) {
    const std::vector<uint8_t> bytes(data, data + size);
    try {
        (void)scene::loadGltfFromMemory(bytes, folder() + "/" + name, folder());
    } catch (const glint::Error&) {
        // A clear error is the right answer to a bad file.
    }
}

} // namespace glint::fuzz
