#pragma once
// What both consumers share: a validated glint context and a failure report.
#include <glint/gpu/context.h>
#include <memory>
#include <string>

std::unique_ptr<glint::gpu::Context> makeValidatedContext();
// 0 when `wrong` is 0 and validation stayed silent, else prints why and returns 1.
int report(const char* program, glint::gpu::Context& context, std::size_t wrong, const std::string& what);
