#pragma once
// The library logs only through this spdlog logger, never to stdout directly, so an
// application can redirect or silence glint like any other spdlog sink.
#include <memory>
#include <spdlog/spdlog.h>

namespace glint {

std::shared_ptr<spdlog::logger> logger();

} // namespace glint
