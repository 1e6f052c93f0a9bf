#include "consumer_check.h"

#include <cstdio>

std::unique_ptr<glint::gpu::Context> makeValidatedContext() {
    glint::gpu::ContextOptions options;
    options.validation = true;
    options.requireValidationLayer = true;
    return std::make_unique<glint::gpu::Context>(options);
}

int report(const char* program, glint::gpu::Context& context, std::size_t wrong, const std::string& what) {
    const auto problems = context.validationLog().takeProblems();
    for (const auto& p : problems)
        std::fprintf(stderr, "%s: validation: %s\n", program, p.text.c_str());
    if (wrong != 0)
        std::fprintf(stderr, "%s: %zu wrong texels in %s\n", program, wrong, what.c_str());
    if (wrong == 0 && problems.empty()) {
        std::printf("%s: %s correct, validation clean\n", program, what.c_str());
        return 0;
    }
    return 1;
}
