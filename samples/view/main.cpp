// glint-view: the deferred and forward pipelines with SSR, live in a window, with a
// Dear ImGui panel. Every frame is one render graph that draws into the swapchain image.
#include "exit_codes.h"
#include "view_app.h"
#include "view_options.h"
#include "window.h"

#include <cstdio>

using namespace glint;

int main(int argc, char** argv) {
    view::ViewOptions options;
    if (auto exitCode = view::parseViewOptions(argc, argv, options))
        return *exitCode; // usage errors: before any window or device
    try {
        view::ViewApp app(options);
        return app.run();
    } catch (const view::NoDisplayError& e) {
        std::fprintf(stderr,
                     "glint-view: %s.\nglint-view needs a window system; to render without one use "
                     "glint-deferred or glint-forward (they write PNGs).\n",
                     e.what());
        return cli::kExitFailure;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint-view: error: %s\n", e.what());
        return cli::kExitFailure;
    }
}
