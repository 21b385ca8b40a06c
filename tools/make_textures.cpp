// Generates the default scene's textures (assets/textures/*.png). They are
// the project's own work, released under CC0 like the rest of assets/.
// Build and run: g++ -std=c++20 -O2 -Isrc tools/make_textures.cpp src/scene/image.cpp -lstb -o /tmp/mt && /tmp/mt assets/textures
#include "scene/image.hpp"

#include <cmath>
#include <cstdio>
#include <string>

using lightlab::Image;

namespace {

// Small deterministic hash noise, so the textures are the same on every run.
float hash(int x, int y) {
    unsigned h = unsigned(x) * 374761393u + unsigned(y) * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return float(h ^ (h >> 16)) / 4294967295.0f;
}

float value_noise(float x, float y) {
    int xi = int(std::floor(x)), yi = int(std::floor(y));
    float fx = x - xi, fy = y - yi;
    fx = fx * fx * (3 - 2 * fx);
    fy = fy * fy * (3 - 2 * fy);
    float a = hash(xi, yi), b = hash(xi + 1, yi), c = hash(xi, yi + 1), d = hash(xi + 1, yi + 1);
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

void put(Image& img, int x, int y, float r, float g, float b) {
    auto q = [](float v) { return std::uint8_t(std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255)); };
    std::uint8_t* p = img.at(x, y);
    p[0] = q(r);
    p[1] = q(g);
    p[2] = q(b);
    p[3] = 255;
}

// Stone tiles with mortar lines: shows the texture repeat and the lighting on the plane.
Image ground(int size) {
    Image img(size, size, 4);
    const int tiles = 4;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float u = float(x) / size * tiles, v = float(y) / size * tiles;
            float fu = u - std::floor(u), fv = v - std::floor(v);
            float mortar = (fu < 0.03f || fu > 0.97f || fv < 0.03f || fv > 0.97f) ? 1.0f : 0.0f;
            float n = 0.6f * value_noise(u * 8, v * 8) + 0.4f * value_noise(u * 32, v * 32);
            float tint = 0.08f * hash(int(std::floor(u)), int(std::floor(v)));
            float base = 0.72f + 0.18f * n + tint;
            if (mortar > 0) put(img, x, y, 0.45f, 0.43f, 0.40f);
            else put(img, x, y, base, base * 0.95f, base * 0.88f);
        }
    return img;
}

// Latitude bands and a meridian grid: shows the sphere's UVs and its rotation.
Image sphere(int w, int h) {
    Image img(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float u = float(x) / w, v = float(y) / h;
            bool line = std::fmod(u * 16, 1.0f) < 0.04f || std::fmod(v * 8, 1.0f) < 0.06f;
            float n = value_noise(u * 24, v * 12);
            float band = 0.85f + 0.15f * std::sin(v * 3.14159f * 8);
            if (line) put(img, x, y, 0.55f, 0.55f, 0.6f);
            else put(img, x, y, band * (0.92f + 0.08f * n), band * (0.9f + 0.08f * n), band * 0.86f);
        }
    return img;
}

}  // namespace

int main(int argc, char** argv) {
    std::string dir = argc > 1 ? argv[1] : "assets/textures";
    lightlab::write_png(ground(512), dir + "/ground.png");
    lightlab::write_png(sphere(512, 256), dir + "/sphere.png");
    std::printf("wrote %s/ground.png, %s/sphere.png\n", dir.c_str(), dir.c_str());
}
