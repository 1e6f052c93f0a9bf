#include "graph_fixtures.h"

#include "graph/graph_export.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#ifndef GLINT_GOLDEN_DIR
#error "GLINT_GOLDEN_DIR must point at tests/golden"
#endif

namespace glint::testing {

std::string readTextFile(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream out;
    out << file.rdbuf();
    return out.str();
}

void expectMatchesGolden(const std::string& name, const std::string& actual) {
    const std::string path = std::string(GLINT_GOLDEN_DIR) + "/" + name;
    const char* update = std::getenv("GLINT_UPDATE_GOLDENS");
    if (update && std::string(update) == "1") {
        graph::writeTextFile(path, actual);
        return;
    }
    const std::string expected = readTextFile(path);
    EXPECT_EQ(expected, actual) << "golden " << path
                                << " differs (GLINT_UPDATE_GOLDENS=1 ctest -R <test> regenerates it)";
}

} // namespace glint::testing
