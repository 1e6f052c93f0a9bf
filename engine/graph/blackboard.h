#pragma once
// Where the passes of one frame find each other's outputs. A pass publishes what it made
// under a typed key ("sceneColor" is a TextureHandle), a later pass asks for it by the
// same key, so a composition needs no hand-plumbed handles: SSR runs after whichever
// pass published scene colour, depth and normal + roughness.
//
//   constexpr BlackboardKey<TextureHandle> kSceneColor{"sceneColor"};
//   blackboard.put(kSceneColor, out.color, "lighting");
//   const TextureHandle color = blackboard.get(kSceneColor, "ssr");
//
// A key asked for but never published is a glint::Error naming the key and the pass that
// asked (and what was published); publishing a name again replaces the entry (a pass that
// transforms the picture republishes the frame's colour).
#include <any>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

namespace glint::graph {

template <class T> struct BlackboardKey { std::string_view name; };

class Blackboard {
public:
    template <class T> void put(BlackboardKey<T> key, T value, std::string_view publisher) {
        put(key.name, std::any(std::move(value)), publisher);
    }
    // Throws glint::Error when the entry is missing or holds another type.
    template <class T> const T& get(BlackboardKey<T> key, std::string_view askingPass) const {
        const Entry& e = entry(key.name, askingPass);
        if (const T* value = std::any_cast<T>(&e.value))
            return *value;
        wrongType(e, typeid(T), askingPass);
    }
    // nullptr when nothing was published under the key (optional inputs).
    template <class T> const T* find(BlackboardKey<T> key) const {
        const Entry* e = lookup(key.name);
        return e ? std::any_cast<T>(&e->value) : nullptr;
    }
    bool has(std::string_view name) const { return lookup(name) != nullptr; }
    // The pass that published the entry, empty when there is none.
    std::string publisher(std::string_view name) const;
    // "sceneColor (lighting), depth (gbuffer), ..." for messages.
    std::string describe() const;

private:
    struct Entry {
        std::string name;
        std::any value;
        std::string publisher;
    };
    void put(std::string_view name, std::any value, std::string_view publisher);
    const Entry* lookup(std::string_view name) const;
    const Entry& entry(std::string_view name, std::string_view askingPass) const;
    [[noreturn]] void wrongType(const Entry& e, const std::type_info& asked,
                                std::string_view askingPass) const;
    std::vector<Entry> entries_; // a frame has a handful: a vector beats a map
};

} // namespace glint::graph
