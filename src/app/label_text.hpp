// Text into CPU images (UTF-8, DejaVu Sans through stb_truetype), for the
// labels of the comparison table PNG.
#pragma once

#include "scene/image.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace lightlab {

class LabelFont {
public:
    // Throws ImageError if the font file cannot be read.
    explicit LabelFont(const std::string& ttf_path = default_font_path());
    ~LabelFont();

    // Width in pixels of `text` at `pixel_height`.
    float measure(const std::string& text, float pixel_height) const;
    // Draw with the top-left of the text box at (x, y), alpha-blended.
    void draw(Image& image, float x, float y, const std::string& text, float pixel_height,
              glm::vec3 color) const;

    static std::string default_font_path();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

std::vector<char32_t> decode_utf8(const std::string& s);

}  // namespace lightlab
