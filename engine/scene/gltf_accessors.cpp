#include "scene/gltf_accessors.h"

#include "core/error.h"

#include <cstring>

namespace glint::scene::gltf {
namespace {

struct View {
    const uint8_t* data = nullptr;
    std::size_t count = 0;
    std::size_t stride = 0;
    int componentType = 0;
    bool normalized = false;
};

std::size_t componentSize(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

const char* typeName(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
        return "VEC2";
    case TINYGLTF_TYPE_VEC3:
        return "VEC3";
    case TINYGLTF_TYPE_VEC4:
        return "VEC4";
    default:
        return "matrix";
    }
}

View view(const tinygltf::Model& model, int index, int expectedType, const std::string& where) {
    if (index < 0 || index >= static_cast<int>(model.accessors.size()))
        throw Error(where + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model.accessors[index];
    const std::string at = where + " (accessor " + std::to_string(index) + ")";
    if (a.type != expectedType)
        throw Error(at + ": type is " + typeName(a.type) + ", expected " + typeName(expectedType));
    if (a.sparse.isSparse)
        throw Error(at + ": sparse accessors are not supported");
    const std::size_t compSize = componentSize(a.componentType);
    if (compSize == 0)
        throw Error(at + ": unknown component type " + std::to_string(a.componentType));
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size()))
        throw Error(at + ": has no buffer view (buffer view " + std::to_string(a.bufferView) + " missing)");
    const tinygltf::BufferView& bv = model.bufferViews[a.bufferView];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size()))
        throw Error(at + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const tinygltf::Buffer& buffer = model.buffers[bv.buffer];
    const std::size_t components = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(a.type));
    const std::size_t element = compSize * components;
    if (bv.byteStride != 0 && (bv.byteStride < element || bv.byteStride > 252 || bv.byteStride % 4 != 0))
        throw Error(at + ": buffer view " + std::to_string(a.bufferView) + " has byteStride " +
                    std::to_string(bv.byteStride) + "; it must be a multiple of 4 from " +
                    std::to_string(element) + " to 252");
    const std::size_t stride = bv.byteStride ? bv.byteStride : element;
    if (a.count == 0)
        throw Error(at + ": count is 0 (glTF requires at least 1)");
    // Every sum and product checked: crafted offsets near SIZE_MAX must not wrap past the bound check.
    std::size_t viewEnd = 0, start = 0, needed = 0, accessorEnd = 0;
    const bool overflow = __builtin_add_overflow(bv.byteOffset, bv.byteLength, &viewEnd) ||
                          __builtin_mul_overflow(stride, a.count - 1, &needed) ||
                          __builtin_add_overflow(needed, element, &needed) ||
                          __builtin_add_overflow(a.byteOffset, needed, &accessorEnd) ||
                          __builtin_add_overflow(bv.byteOffset, a.byteOffset, &start);
    if (overflow || viewEnd > buffer.data.size() || accessorEnd > bv.byteLength)
        throw Error(at + ": reads past the end of buffer " + std::to_string(bv.buffer) + " (" +
                    std::to_string(buffer.data.size()) + " bytes; is the file truncated or a .bin missing?)");
    return {buffer.data.data() + start, a.count, stride, a.componentType, a.normalized};
}

float component(const View& v, std::size_t i, std::size_t c) {
    const uint8_t* p = v.data + i * v.stride + c * componentSize(v.componentType);
    switch (v.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return v.normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t s;
        std::memcpy(&s, p, 2);
        return v.normalized ? float(s) / 65535.0f : float(s);
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return v.normalized ? std::max(float(int8_t(*p)) / 127.0f, -1.0f) : float(int8_t(*p));
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t s;
        std::memcpy(&s, p, 2);
        return v.normalized ? std::max(float(s) / 32767.0f, -1.0f) : float(s);
    }
    default:
        return 0.0f;
    }
}

} // namespace

std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor, const std::string& where) {
    const View v = view(model, accessor, TINYGLTF_TYPE_VEC3, where);
    std::vector<glm::vec3> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i)
        out[i] = {component(v, i, 0), component(v, i, 1), component(v, i, 2)};
    return out;
}

std::vector<glm::vec2> readVec2(const tinygltf::Model& model, int accessor, const std::string& where) {
    const View v = view(model, accessor, TINYGLTF_TYPE_VEC2, where);
    std::vector<glm::vec2> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i)
        out[i] = {component(v, i, 0), component(v, i, 1)};
    return out;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, const std::string& where) {
    const View v = view(model, accessor, TINYGLTF_TYPE_SCALAR, where);
    std::vector<uint32_t> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
        const uint8_t* p = v.data + i * v.stride;
        switch (v.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            out[i] = *p;
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t s;
            std::memcpy(&s, p, 2);
            out[i] = s;
            break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            std::memcpy(&out[i], p, 4);
            break;
        default:
            throw Error(where + " (accessor " + std::to_string(accessor) +
                        "): indices must be unsigned 8, 16 or 32-bit integers");
        }
    }
    return out;
}

} // namespace glint::scene::gltf
