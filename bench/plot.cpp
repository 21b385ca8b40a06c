// Draws docs/performance.png from `make bench`'s measurements: frame time
// against light count and against triangle count, log-log, one line per
// series. Input lines: "CHART SERIES X Y" (CHART is "lights" or
// "triangles", Y in ms per frame).
//   bench_plot DATA.txt OUT.png
#include "app/label_text.hpp"
#include "scene/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace lightlab;

namespace {

struct Series {
    std::vector<std::pair<double, double>> points;  // sorted by x
};

const glm::vec3 kColours[] = {{0.85f, 0.3f, 0.2f}, {0.2f, 0.45f, 0.85f}, {0.2f, 0.65f, 0.3f}, {0.6f, 0.3f, 0.7f}};

void put(Image& img, int x, int y, glm::vec3 c) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    for (int k = 0; k < 3; ++k) img.at(x, y)[k] = std::uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255));
}

void line(Image& img, float x0, float y0, float x1, float y1, glm::vec3 c, int thick) {
    int n = int(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
        float t = float(i) / float(n);
        int x = int(std::lround(x0 + (x1 - x0) * t)), y = int(std::lround(y0 + (y1 - y0) * t));
        for (int dy = -thick / 2; dy <= thick / 2; ++dy)
            for (int dx = -thick / 2; dx <= thick / 2; ++dx) put(img, x + dx, y + dy, c);
    }
}

std::string tick_text(double v) {
    char b[32];
    if (v >= 1e6) std::snprintf(b, sizeof b, "%gM", v / 1e6);
    else if (v >= 1e3) std::snprintf(b, sizeof b, "%gk", v / 1e3);
    else std::snprintf(b, sizeof b, "%g", v);
    return b;
}

// One log-log chart in the box (ox, oy, w, h) of the image.
void chart(Image& img, const LabelFont& font, int ox, int oy, int w, int h, const std::string& title,
           const std::string& x_label, const std::map<std::string, Series>& series) {
    const int left = ox + 70, right = ox + w - 20, top = oy + 40, bottom = oy + h - 60;
    double xmin = 1e30, xmax = -1e30, ymin = 1e30, ymax = -1e30;
    for (const auto& [name, s] : series)
        for (auto [x, y] : s.points) {
            xmin = std::min(xmin, x), xmax = std::max(xmax, x);
            ymin = std::min(ymin, y), ymax = std::max(ymax, y);
        }
    if (xmin > xmax) return;
    const double lx0 = std::floor(std::log10(xmin)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(xmax)));
    const double ly0 = std::floor(std::log10(ymin)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(ymax)));
    auto X = [&](double x) { return float(left + (std::log10(x) - lx0) / (lx1 - lx0) * (right - left)); };
    auto Y = [&](double y) { return float(bottom - (std::log10(y) - ly0) / (ly1 - ly0) * (bottom - top)); };
    const glm::vec3 ink(0.1f), grid(0.85f);
    for (double e = lx0; e <= lx1; ++e) {
        line(img, X(std::pow(10, e)), float(top), X(std::pow(10, e)), float(bottom), grid, 1);
        std::string t = tick_text(std::pow(10, e));
        font.draw(img, X(std::pow(10, e)) - font.measure(t, 14) / 2, float(bottom + 6), t, 14, ink);
    }
    for (double e = ly0; e <= ly1; ++e) {
        line(img, float(left), Y(std::pow(10, e)), float(right), Y(std::pow(10, e)), grid, 1);
        std::string t = tick_text(std::pow(10, e));
        font.draw(img, float(left - 8) - font.measure(t, 14), Y(std::pow(10, e)) - 8, t, 14, ink);
    }
    line(img, float(left), float(bottom), float(right), float(bottom), ink, 1);
    line(img, float(left), float(top), float(left), float(bottom), ink, 1);
    font.draw(img, float(left), float(oy + 8), title, 18, ink);
    font.draw(img, float((left + right) / 2) - font.measure(x_label, 15) / 2, float(bottom + 28), x_label, 15, ink);
    font.draw(img, float(ox + 4), float(top - 22), "ms / frame", 14, ink);
    int k = 0;
    for (const auto& [name, s] : series) {
        glm::vec3 c = kColours[k % 4];
        for (std::size_t i = 0; i + 1 < s.points.size(); ++i)
            line(img, X(s.points[i].first), Y(s.points[i].second), X(s.points[i + 1].first),
                 Y(s.points[i + 1].second), c, 3);
        for (auto [x, y] : s.points)
            for (int dy = -4; dy <= 4; ++dy)
                for (int dx = -4; dx <= 4; ++dx) put(img, int(X(x)) + dx, int(Y(y)) + dy, c);
        font.draw(img, float(right - 160), float(top + 8 + 20 * k), name, 15, c);
        ++k;
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: bench_plot DATA.txt OUT.png\n");
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in) {
        std::fprintf(stderr, "bench_plot: %s: cannot open\n", argv[1]);
        return 2;
    }
    std::map<std::string, std::map<std::string, Series>> charts;
    std::string l;
    while (std::getline(in, l)) {
        std::istringstream s(l);
        std::string c, name;
        double x, y;
        if (s >> c >> name >> x >> y && x > 0 && y > 0) charts[c][name].points.push_back({x, y});
    }
    for (auto& [c, ss] : charts)
        for (auto& [n, s] : ss) std::sort(s.points.begin(), s.points.end());
    Image img(1280, 480, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), std::uint8_t(255));
    LabelFont font;
    chart(img, font, 0, 0, 640, 480, "Frame time against light count (1280x720)", "point lights",
          charts["lights"]);
    chart(img, font, 640, 0, 640, 480, "Frame time against triangle count (1280x720, 1 light)", "triangles",
          charts["triangles"]);
    write_png(img, argv[2]);
    return 0;
}
