#include "reference_output.h"

#include "shading_model.h"

#include <cmath>

namespace glint::reference {

io::FloatImage displayValues(const io::FloatImage& linear) {
    io::FloatImage out(linear.width, linear.height);
    for (std::size_t i = 0; i < linear.pixels.size(); ++i)
        out.pixels[i] = displayEncoded(linear.pixels[i]);
    return out;
}

io::Rgba8Image displayImage(const io::FloatImage& linear) {
    io::Rgba8Image out{linear.width, linear.height, std::vector<uint8_t>(linear.pixels.size() * 4)};
    for (std::size_t i = 0; i < linear.pixels.size(); ++i) {
        const glm::vec3 d = displayEncoded(linear.pixels[i]);
        for (int c = 0; c < 3; ++c)
            out.pixels[4 * i + c] = uint8_t(std::lround(d[c] * 255.0f));
        out.pixels[4 * i + 3] = 255;
    }
    return out;
}

io::Rgba8Image truthImage(const ReferenceFrame& frame) {
    io::Rgba8Image out{frame.width, frame.height, std::vector<uint8_t>(frame.truth.size() * 4)};
    for (std::size_t i = 0; i < frame.truth.size(); ++i) {
        glm::u8vec3 c(0);
        switch (frame.truth[i]) {
        case ReflectionTruth::Background:
            c = {0, 0, 0};
            break;
        case ReflectionTruth::Visible:
            c = {40, 200, 60};
            break;
        case ReflectionTruth::Sky:
            c = {110, 110, 110};
            break;
        case ReflectionTruth::OffScreen:
            c = {230, 40, 30};
            break;
        case ReflectionTruth::Occluded:
            c = {150, 60, 170};
            break;
        }
        out.pixels[4 * i + 0] = c.r;
        out.pixels[4 * i + 1] = c.g;
        out.pixels[4 * i + 2] = c.b;
        out.pixels[4 * i + 3] = 255;
    }
    return out;
}

scene::Scene withReflectiveRoughness(const scene::Scene& scene, float roughness) {
    scene::Scene s = scene;
    for (scene::Material& m : s.materials)
        if (m.reflectionMask > 0.5f) {
            m.roughness = roughness;
            m.roughnessVariation = 0.0f;
        }
    return s;
}

std::vector<std::string> writeReferenceFiles(const std::string& base, const ReferenceFrame& frame) {
    std::vector<std::string> written;
    auto both = [&](const std::string& name, const io::FloatImage& image) {
        io::writePng(base + "-" + name + ".png", displayImage(image));
        io::writePfm(base + "-" + name + ".pfm", image);
        written.push_back(base + "-" + name + ".png");
        written.push_back(base + "-" + name + ".pfm");
    };
    both("reflection", frame.reflection);
    both("shaded", frame.shaded);
    io::writePng(base + "-truth.png", truthImage(frame));
    written.push_back(base + "-truth.png");
    return written;
}

} // namespace glint::reference
