#pragma once
// The one exception type glint throws. Messages always name the thing that is wrong
// (file, pass, resource, device) so a user can act on them without a debugger.
#include <stdexcept>
#include <string>

namespace glint {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace glint
