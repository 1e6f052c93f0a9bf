// libFuzzer target: the Radiance .hdr (RGBE) decoder behind --environment. Any exception
// that is not a glint::Error, any sanitizer report, or a decoded image whose size does not
// match its pixels aborts.
#include "core/error.h"
#include "io/hdr_image.h"

#include <cstdlib>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    try {
        const glint::io::HdrImage image = glint::io::decodeHdr(std::span(data, size), "fuzz.hdr");
        if (image.rgb.size() != std::size_t(image.width) * image.height * 3 ||
            uint64_t(image.width) * image.height > glint::io::kMaxHdrPixels)
            std::abort();
    } catch (const glint::Error&) {
    }
    return 0;
}
