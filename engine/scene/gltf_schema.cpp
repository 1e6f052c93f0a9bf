#include "scene/gltf_schema.h"

#include "scene/gltf_error.h"
#include "scene/gltf_files.h"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>

namespace glint::scene::gltf {
namespace {
using json = nlohmann::json;

enum class Kind { Index, Count, Number, String, Bool, Object, Numbers, Indices, TextureInfo, Objects };

struct Prop {
    const char* name;
    Kind kind;
    bool required = false;
    std::size_t length = 0; // Numbers: exact length when non-zero
};

const char* typeOf(const json& j) {
    switch (j.type()) {
    case json::value_t::null:
        return "null";
    case json::value_t::boolean:
        return "a boolean";
    case json::value_t::string:
        return "a string";
    case json::value_t::array:
        return "an array";
    case json::value_t::object:
        return "an object";
    default:
        return "a number";
    }
}

struct Validator {
    const std::string& path;
    const std::string& folder;

    [[noreturn]] void bad(const std::string& where, const std::string& what) const {
        fail(path, where + what);
    }

    bool integral(const json& j, double max) const {
        if (!j.is_number())
            return false;
        const double v = j.get<double>();
        return std::isfinite(v) && v >= 0.0 && v <= max && std::floor(v) == v;
    }

    void value(const json& j, const Prop& p, const std::string& at) const {
        switch (p.kind) {
        case Kind::Index:
            if (!integral(j, 2147483647.0))
                bad(at, " must be a non-negative integer index, not " + std::string(typeOf(j)));
            break;
        case Kind::Count:
            if (!integral(j, 9007199254740992.0))
                bad(at, " must be a non-negative integer, not " + std::string(typeOf(j)));
            break;
        case Kind::Number:
            if (!j.is_number())
                bad(at, " must be a number, not " + std::string(typeOf(j)));
            // glint converts these to float: a larger value would not be representable (undefined behaviour).
            if (!(std::fabs(j.get<double>()) <= double(std::numeric_limits<float>::max())))
                bad(at, " is outside the range of a 32-bit float");
            break;
        case Kind::String:
            if (!j.is_string())
                bad(at, " must be a string, not " + std::string(typeOf(j)));
            break;
        case Kind::Bool:
            if (!j.is_boolean())
                bad(at, " must be a boolean, not " + std::string(typeOf(j)));
            break;
        case Kind::Object:
            if (!j.is_object())
                bad(at, " must be an object, not " + std::string(typeOf(j)));
            break;
        case Kind::Numbers:
            if (!j.is_array() || (p.length && j.size() != p.length))
                bad(at, p.length ? " must be an array of " + std::to_string(p.length) + " numbers"
                                 : " must be an array of numbers");
            for (std::size_t i = 0; i < j.size(); ++i)
                value(j[i], {p.name, Kind::Number}, at + "[" + std::to_string(i) + "]");
            break;
        case Kind::Indices:
            if (!j.is_array())
                bad(at, " must be an array of indices, not " + std::string(typeOf(j)));
            for (std::size_t i = 0; i < j.size(); ++i)
                value(j[i], {p.name, Kind::Index}, at + "[" + std::to_string(i) + "]");
            break;
        case Kind::TextureInfo:
            object(j, at,
                   {{"index", Kind::Index, true},
                    {"texCoord", Kind::Index},
                    {"scale", Kind::Number},
                    {"strength", Kind::Number}});
            break;
        case Kind::Objects:
            if (!j.is_array())
                bad(at, " must be an array, not " + std::string(typeOf(j)));
            for (std::size_t i = 0; i < j.size(); ++i)
                if (!j[i].is_object())
                    bad(at + "[" + std::to_string(i) + "]",
                        " must be an object, not " + std::string(typeOf(j[i])));
            break;
        }
    }

    void object(const json& o, const std::string& at, std::initializer_list<Prop> props) const {
        if (!o.is_object())
            bad(at, " must be an object, not " + std::string(typeOf(o)));
        for (const Prop& p : props) {
            const auto it = o.find(p.name);
            if (it == o.end()) {
                if (p.required)
                    bad(at, ": '" + std::string(p.name) + "' is required");
                continue;
            }
            value(*it, p, at + "." + p.name);
        }
    }

    // Calls `each(element, "name[i]")` for every element of the top-level array `name`.
    template <class F> void each(const json& root, const char* name, F&& check) const {
        const auto it = root.find(name);
        if (it == root.end())
            return;
        if (!it->is_array())
            bad(name, " must be an array, not " + std::string(typeOf(*it)));
        for (std::size_t i = 0; i < it->size(); ++i)
            check((*it)[i], std::string(name) + "[" + std::to_string(i) + "]");
    }

    void uri(const json& o, const std::string& at) const {
        const auto it = o.find("uri");
        if (it == o.end())
            return;
        const std::string u = it->get<std::string>();
        const std::string where = at + ".uri '" + u + "'";
        if (u.rfind("data:", 0) == 0) {
            static const char* const supported[] = {"data:application/octet-stream;base64,",
                                                    "data:application/gltf-buffer;base64,",
                                                    "data:image/png;base64,", "data:image/jpeg;base64,"};
            for (const char* s : supported)
                if (u.rfind(s, 0) == 0)
                    return;
            bad(at + ".uri", ": only base64 data URIs of buffers and PNG/JPEG images are supported");
        }
        const std::size_t colon = u.find(':'), slash = u.find('/');
        if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
            bad(where, ": URI schemes are not supported; use a path relative to the scene file");
        std::string decoded, problem;
        if (!percentDecode(u, decoded))
            bad(where, ": malformed percent-encoding");
        if (resolveInFolder(folder, decoded, problem).empty())
            bad(where, ": " + problem);
    }

    void asset(const json& root) const {
        const auto it = root.find("asset");
        if (it == root.end()) {
            for (const char* name : {"meshes", "nodes", "accessors", "buffers"})
                if (root.contains(name) && root[name].is_object())
                    fail(path, "glTF 1.0 is not supported (top-level '" + std::string(name) +
                                   "' is an object); convert it to glTF 2.0");
            fail(path, "'asset' is required (is this a glTF 2.0 file?)");
        }
        object(*it, "asset", {{"version", Kind::String, true}, {"minVersion", Kind::String}});
        const std::string version = (*it)["version"].get<std::string>();
        if (version.rfind("1.", 0) == 0 || version == "1")
            fail(path,
                 "glTF 1.0 is not supported (asset.version is '" + version + "'); convert it to glTF 2.0");
        if (version.rfind("2.", 0) != 0)
            fail(path, "unsupported glTF version '" + version + "' (glint reads glTF 2.0)");
    }

    void document(const json& root) const {
        if (!root.is_object())
            fail(path, "the JSON document must be an object");
        asset(root);
        if (root.contains("scene"))
            value(root["scene"], {"scene", Kind::Index}, "scene");
        for (const char* name : {"extensionsUsed", "extensionsRequired"})
            if (root.contains(name)) {
                const json& list = root[name];
                if (!list.is_array())
                    bad(name, " must be an array of strings");
                for (std::size_t i = 0; i < list.size(); ++i)
                    value(list[i], {name, Kind::String}, std::string(name) + "[" + std::to_string(i) + "]");
            }
        each(root, "buffers", [&](const json& o, const std::string& at) {
            object(o, at, {{"byteLength", Kind::Count, true}, {"uri", Kind::String}, {"name", Kind::String}});
            uri(o, at);
        });
        each(root, "bufferViews", [&](const json& o, const std::string& at) {
            object(o, at,
                   {{"buffer", Kind::Index, true},
                    {"byteLength", Kind::Count, true},
                    {"byteOffset", Kind::Count},
                    {"byteStride", Kind::Count},
                    {"target", Kind::Index},
                    {"name", Kind::String}});
        });
        each(root, "accessors", [&](const json& o, const std::string& at) {
            object(o, at,
                   {{"componentType", Kind::Index, true},
                    {"count", Kind::Count, true},
                    {"type", Kind::String, true},
                    {"bufferView", Kind::Index},
                    {"byteOffset", Kind::Count},
                    {"normalized", Kind::Bool},
                    {"min", Kind::Numbers},
                    {"max", Kind::Numbers},
                    {"sparse", Kind::Object},
                    {"name", Kind::String}});
        });
        each(root, "images", [&](const json& o, const std::string& at) {
            object(o, at,
                   {{"uri", Kind::String},
                    {"mimeType", Kind::String},
                    {"bufferView", Kind::Index},
                    {"name", Kind::String}});
            if (o.contains("uri") == o.contains("bufferView"))
                bad(at, ": exactly one of 'uri' and 'bufferView' is required");
            uri(o, at);
        });
        each(root, "samplers", [&](const json& o, const std::string& at) {
            object(o, at,
                   {{"magFilter", Kind::Index},
                    {"minFilter", Kind::Index},
                    {"wrapS", Kind::Index},
                    {"wrapT", Kind::Index},
                    {"name", Kind::String}});
        });
        each(root, "textures", [&](const json& o, const std::string& at) {
            object(o, at, {{"sampler", Kind::Index}, {"source", Kind::Index}, {"name", Kind::String}});
        });
        each(root, "materials", [&](const json& o, const std::string& at) {
            object(o, at,
                   {{"name", Kind::String},
                    {"pbrMetallicRoughness", Kind::Object},
                    {"normalTexture", Kind::TextureInfo},
                    {"occlusionTexture", Kind::TextureInfo},
                    {"emissiveTexture", Kind::TextureInfo},
                    {"emissiveFactor", Kind::Numbers, false, 3},
                    {"alphaMode", Kind::String},
                    {"alphaCutoff", Kind::Number},
                    {"doubleSided", Kind::Bool}});
            if (o.contains("pbrMetallicRoughness"))
                object(o["pbrMetallicRoughness"], at + ".pbrMetallicRoughness",
                       {{"baseColorFactor", Kind::Numbers, false, 4},
                        {"baseColorTexture", Kind::TextureInfo},
                        {"metallicFactor", Kind::Number},
                        {"roughnessFactor", Kind::Number},
                        {"metallicRoughnessTexture", Kind::TextureInfo}});
        });
        each(root, "meshes", [&](const json& o, const std::string& at) {
            object(o, at,
                   {{"primitives", Kind::Objects, true}, {"name", Kind::String}, {"weights", Kind::Numbers}});
            const json& prims = o["primitives"];
            for (std::size_t i = 0; i < prims.size(); ++i) {
                const std::string p = at + ".primitives[" + std::to_string(i) + "]";
                object(prims[i], p,
                       {{"attributes", Kind::Object, true},
                        {"indices", Kind::Index},
                        {"material", Kind::Index},
                        {"mode", Kind::Index},
                        {"targets", Kind::Objects}});
                for (const auto& [name, index] : prims[i]["attributes"].items())
                    value(index, {"attribute", Kind::Index}, p + ".attributes." + name);
            }
        });
        each(root, "nodes", [&](const json& o, const std::string& at) {
            object(o, at,
                   {{"name", Kind::String},
                    {"camera", Kind::Index},
                    {"mesh", Kind::Index},
                    {"skin", Kind::Index},
                    {"children", Kind::Indices},
                    {"matrix", Kind::Numbers, false, 16},
                    {"rotation", Kind::Numbers, false, 4},
                    {"scale", Kind::Numbers, false, 3},
                    {"translation", Kind::Numbers, false, 3},
                    {"weights", Kind::Numbers}});
        });
        each(root, "scenes", [&](const json& o, const std::string& at) {
            object(o, at, {{"nodes", Kind::Indices}, {"name", Kind::String}});
        });
        each(root, "cameras", [&](const json& o, const std::string& at) {
            object(o, at,
                   {{"type", Kind::String, true},
                    {"perspective", Kind::Object},
                    {"orthographic", Kind::Object},
                    {"name", Kind::String}});
            if (o.contains("perspective"))
                object(o["perspective"], at + ".perspective",
                       {{"yfov", Kind::Number, true},
                        {"znear", Kind::Number, true},
                        {"zfar", Kind::Number},
                        {"aspectRatio", Kind::Number}});
            if (o.contains("orthographic"))
                object(o["orthographic"], at + ".orthographic",
                       {{"xmag", Kind::Number, true},
                        {"ymag", Kind::Number, true},
                        {"zfar", Kind::Number, true},
                        {"znear", Kind::Number, true}});
        });
    }
};

} // namespace

void validateDocument(std::string_view text, const std::string& path, const std::string& folder) {
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        fail(path, std::string("is not valid JSON: ") + e.what());
    }
    Validator{path, folder}.document(root);
}

} // namespace glint::scene::gltf
