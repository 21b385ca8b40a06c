// Label text with stb_truetype.
#include "app/label_text.hpp"

#include <stb_truetype.h>

#include <cmath>
#include <fstream>
#include <iterator>

namespace lightlab {

struct LabelFont::Impl {
    std::vector<unsigned char> ttf;
    stbtt_fontinfo info{};
};

std::string LabelFont::default_font_path() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

LabelFont::LabelFont(const std::string& ttf_path) : impl_(std::make_unique<Impl>()) {
    std::ifstream in(ttf_path, std::ios::binary);
    if (!in) throw ImageError(ttf_path + ": cannot open font (install fonts-dejavu-core)");
    impl_->ttf.assign(std::istreambuf_iterator<char>(in), {});
    if (!stbtt_InitFont(&impl_->info, impl_->ttf.data(), stbtt_GetFontOffsetForIndex(impl_->ttf.data(), 0)))
        throw ImageError(ttf_path + ": not a TrueType font");
}

LabelFont::~LabelFont() = default;

std::vector<char32_t> decode_utf8(const std::string& s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        unsigned char c = s[i];
        int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (len == 0 || i + len > s.size()) {
            out.push_back(0xFFFD);
            ++i;
            continue;
        }
        char32_t cp = len == 1 ? c : c & (0x7F >> len);
        for (int k = 1; k < len; ++k) cp = (cp << 6) | (s[i + k] & 0x3F);
        out.push_back(cp);
        i += len;
    }
    return out;
}

float LabelFont::measure(const std::string& text, float px) const {
    float scale = stbtt_ScaleForPixelHeight(&impl_->info, px);
    float w = 0;
    auto cps = decode_utf8(text);
    for (std::size_t i = 0; i < cps.size(); ++i) {
        int adv = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&impl_->info, int(cps[i]), &adv, &lsb);
        w += adv * scale;
        if (i + 1 < cps.size()) w += scale * stbtt_GetCodepointKernAdvance(&impl_->info, int(cps[i]), int(cps[i + 1]));
    }
    return w;
}

void LabelFont::draw(Image& image, float x, float y, const std::string& text, float px, glm::vec3 color) const {
    float scale = stbtt_ScaleForPixelHeight(&impl_->info, px);
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&impl_->info, &ascent, &descent, &gap);
    float baseline = y + ascent * scale;
    float pen = x;
    auto cps = decode_utf8(text);
    for (std::size_t i = 0; i < cps.size(); ++i) {
        int w = 0, h = 0, xoff = 0, yoff = 0;
        unsigned char* bmp = stbtt_GetCodepointBitmapSubpixel(&impl_->info, scale, scale, pen - std::floor(pen), 0,
                                                               int(cps[i]), &w, &h, &xoff, &yoff);
        int ox = int(std::floor(pen)) + xoff, oy = int(std::lround(baseline)) + yoff;
        for (int by = 0; by < h; ++by)
            for (int bx = 0; bx < w; ++bx) {
                int ix = ox + bx, iy = oy + by;
                if (ix < 0 || iy < 0 || ix >= image.width || iy >= image.height) continue;
                float a = bmp[by * w + bx] / 255.0f;
                std::uint8_t* p = image.at(ix, iy);
                for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(std::lround(p[c] * (1 - a) + color[c] * 255 * a));
            }
        stbtt_FreeBitmap(bmp, nullptr);
        int adv = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&impl_->info, int(cps[i]), &adv, &lsb);
        pen += adv * scale;
        if (i + 1 < cps.size()) pen += scale * stbtt_GetCodepointKernAdvance(&impl_->info, int(cps[i]), int(cps[i + 1]));
    }
}

}  // namespace lightlab
