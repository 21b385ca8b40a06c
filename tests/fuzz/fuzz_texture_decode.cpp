// libFuzzer target: texture decoding (scene/image: PNG, JPEG, TGA, BMP and
// whatever else stb_image reads, with our size limits checked from the
// header first), then the downscale a texture over the GPU's limit takes.
// Any input must give an image within the limits or an ImageError naming
// the file. Images whose header claims more than 4 Mpx are passed over:
// decoding tens of megapixels of a truncated file is correct but takes
// seconds, which libFuzzer would report as a timeout, and their refusal
// over our limits is tested in tests/cpu. Seeds: tests/fuzz/corpus/texture_decode/ (tests/data/textures
// and the broken images).
#include "scene/image.hpp"

#include <stb_image.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    int w = 0, h = 0, n = 0;
    if (size <= 1u << 30 && stbi_info_from_memory(data, int(size), &w, &h, &n) && (long long)w * h > (4ll << 20))
        return 0;
    try {
        lightlab::Image img = lightlab::decode_image("input", std::span(data, size));
        if (img.width > lightlab::kMaxImageSide || img.height > lightlab::kMaxImageSide ||
            img.pixels.size() != std::size_t(img.width) * std::size_t(img.height) * 4)
            std::abort();
        lightlab::Image small = lightlab::resize_to_fit(img, 64);
        if (small.width > 64 || small.height > 64) std::abort();
    } catch (const lightlab::ImageError&) {
    }
    return 0;
}
