#include "graph/blackboard.h"

#include "core/error.h"

#include <cstdlib>
#include <cxxabi.h>
#include <memory>

namespace glint::graph {
namespace {

std::string typeName(const std::type_info& type) {
    int status = 0;
    const std::unique_ptr<char, decltype(&std::free)> name(
        abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), &std::free);
    return status == 0 && name ? name.get() : type.name();
}

} // namespace

void Blackboard::put(std::string_view name, std::any value, std::string_view publisher) {
    for (Entry& e : entries_)
        if (e.name == name) {
            e.value = std::move(value);
            e.publisher = publisher;
            return;
        }
    entries_.push_back({std::string(name), std::move(value), std::string(publisher)});
}

const Blackboard::Entry* Blackboard::lookup(std::string_view name) const {
    for (const Entry& e : entries_)
        if (e.name == name)
            return &e;
    return nullptr;
}

const Blackboard::Entry& Blackboard::entry(std::string_view name, std::string_view askingPass) const {
    if (const Entry* e = lookup(name))
        return *e;
    throw Error("pass '" + std::string(askingPass) + "' needs blackboard entry '" + std::string(name) +
                "', which no earlier pass published (published: " + describe() + ")");
}

void Blackboard::wrongType(const Entry& e, const std::type_info& asked, std::string_view askingPass) const {
    throw Error("pass '" + std::string(askingPass) + "' asks for blackboard entry '" + e.name + "' as " +
                typeName(asked) + ", but pass '" + e.publisher + "' published a " + typeName(e.value.type()));
}

std::string Blackboard::publisher(std::string_view name) const {
    const Entry* e = lookup(name);
    return e ? e->publisher : std::string();
}

std::string Blackboard::describe() const {
    std::string out;
    for (const Entry& e : entries_)
        out += (out.empty() ? "" : ", ") + e.name + " (" + e.publisher + ")";
    return out.empty() ? "nothing" : out;
}

} // namespace glint::graph
