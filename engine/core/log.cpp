#include "core/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace glint {

std::shared_ptr<spdlog::logger> logger() {
    static std::shared_ptr<spdlog::logger> instance = [] {
        if (auto existing = spdlog::get("glint"))
            return existing;
        auto created = spdlog::stderr_color_mt("glint");
        created->set_pattern("[%n] [%^%l%$] %v");
        return created;
    }();
    return instance;
}

} // namespace glint
