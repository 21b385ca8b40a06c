// Analytic ray tracing of spheres and planes (see analytic_trace.hpp).
#include "analytic_trace.hpp"

#include "lighting/lighting.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightlab::test {

AnalyticTrace analytic_trace(const Scene& scene, int W, int H) {
    Image img(W, H, 3);
    std::vector<int> hit_object(std::size_t(W) * H, -1);
    std::vector<std::uint8_t> facing(std::size_t(W) * H, 0);
    const Camera& cam = scene.camera;
    glm::vec3 f = glm::normalize(cam.target - cam.eye);
    glm::vec3 r = glm::normalize(glm::cross(f, cam.up));
    glm::vec3 u = glm::cross(r, f);
    float t = std::tan(glm::radians(cam.fov_y_degrees) / 2), aspect = float(W) / H;
    LightingInputs in;
    in.ambient_light = scene.ambient;
    in.lights = scene.lights;
    in.terms = scene.terms;
    in.specular_model = scene.specular_model;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            float nx = ((x + 0.5f) / W * 2 - 1) * t * aspect, ny = (1 - (y + 0.5f) / H * 2) * t;
            glm::vec3 dir = glm::normalize(f + nx * r + ny * u);
            float best = std::numeric_limits<float>::infinity();
            glm::vec3 color = scene.background;
            for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
                const Object& o = scene.objects[oi];
                glm::mat4 world = o.transform.world(), inv = glm::inverse(world);
                glm::vec3 ro = glm::vec3(inv * glm::vec4(cam.eye, 1)), rd = glm::vec3(inv * glm::vec4(dir, 0));
                float hit = -1;
                glm::vec3 n_obj;
                if (o.shape == ShapeKind::Sphere) {
                    float R = o.params.radius;
                    float a = glm::dot(rd, rd), b = 2 * glm::dot(ro, rd), c = glm::dot(ro, ro) - R * R;
                    float disc = b * b - 4 * a * c;
                    if (disc < 0) continue;
                    hit = (-b - std::sqrt(disc)) / (2 * a);
                    n_obj = (ro + rd * hit) / R;
                } else if (o.shape == ShapeKind::Plane) {
                    if (rd.y == 0) continue;
                    hit = -ro.y / rd.y;
                    glm::vec3 p = ro + rd * hit;
                    if (std::abs(p.x) > o.params.size / 2 || std::abs(p.z) > o.params.size / 2) continue;
                    n_obj = {0, 1, 0};
                } else {
                    continue;
                }
                if (hit <= 0 || hit >= best) continue;  // t is the same along dir in both spaces
                best = hit;
                glm::vec3 p_world = cam.eye + dir * hit;
                glm::vec3 n = glm::normalize(glm::vec3(normal_matrix(world) * glm::vec4(n_obj, 0)));
                color = shade(in, o.material.lighting, p_world, n, cam.eye);
                hit_object[std::size_t(y) * W + x] = int(oi);
                facing[std::size_t(y) * W + x] = std::abs(glm::dot(n, -dir)) > 0.2f;
            }
            for (int c = 0; c < 3; ++c)
                img.at(x, y)[c] = std::uint8_t(std::lround(std::clamp(color[c], 0.0f, 1.0f) * 255));
        }

    std::vector<std::uint8_t> mask(std::size_t(W) * H, 0);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const int id = hit_object[std::size_t(y) * W + x];
            bool counts = id >= 0 && facing[std::size_t(y) * W + x];
            for (int dy = -2; counts && dy <= 2; ++dy)
                for (int dx = -2; counts && dx <= 2; ++dx) {
                    const int sx = x + dx, sy = y + dy;
                    counts = sx >= 0 && sy >= 0 && sx < W && sy < H && hit_object[std::size_t(sy) * W + sx] == id;
                }
            mask[std::size_t(y) * W + x] = counts;
        }
    return {std::move(img), std::move(mask)};
}

}  // namespace lightlab::test
