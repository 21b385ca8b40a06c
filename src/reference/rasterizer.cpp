// CPU reference rasterizer (see rasterizer.hpp).
#include "reference/rasterizer.hpp"

#include "lighting/lighting.hpp"
#include "scene/draw_order.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace lightlab {

namespace {

// A vertex after the vertex stage: clip position plus everything interpolated.
struct ClipVertex {
    glm::vec4 clip;
    glm::vec3 position_world;
    glm::vec3 normal;   // world, as the vertex shader outputs it (not unit)
    glm::vec2 uv;
    glm::vec3 gouraud;  // lit colour (Gouraud only)
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
    return {glm::mix(a.clip, b.clip, t), glm::mix(a.position_world, b.position_world, t),
            glm::mix(a.normal, b.normal, t), glm::mix(a.uv, b.uv, t), glm::mix(a.gouraud, b.gouraud, t)};
}

// Sutherland-Hodgman against one clip plane dot(plane, clip) >= 0.
std::vector<ClipVertex> clip_polygon(const std::vector<ClipVertex>& in, const glm::vec4& plane) {
    std::vector<ClipVertex> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const ClipVertex& a = in[i];
        const ClipVertex& b = in[(i + 1) % in.size()];
        float da = glm::dot(plane, a.clip), db = glm::dot(plane, b.clip);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(lerp(a, b, da / (da - db)));
    }
    return out;
}

// Mirrors normal_to_world() in shaders/transform.glsl.
glm::vec3 normal_to_world(const glm::mat4& world, const glm::mat4& world_it, const glm::vec3& n,
                          const Pitfalls& pitfalls) {
    const glm::mat4& m = pitfalls.normal_with_world ? world : world_it;
    return glm::vec3(m * glm::vec4(n, pitfalls.normal_w1 ? 1.0f : 0.0f));
}

class TextureCache {
public:
    const Image& get(const std::string& path) {
        auto it = images_.find(path);
        if (it != images_.end()) return it->second;
        Image img;
        if (path.empty()) {
            img = Image(1, 1, 4);
            std::fill(img.pixels.begin(), img.pixels.end(), 255);
        } else {
            try {
                img = load_image(path);
            } catch (const ImageError&) {
                img = checker_image();  // as the GPU renderer does
            }
        }
        return images_.emplace(path, std::move(img)).first->second;
    }

private:
    std::map<std::string, Image> images_;
};

}  // namespace

Image ReferenceImage::to_image() const {
    Image img(width, height, 3);
    for (std::size_t i = 0; i < color.size(); ++i)
        for (int c = 0; c < 3; ++c)
            img.pixels[i * 3 + c] = std::uint8_t(std::lround(std::clamp(color[i][c], 0.0f, 1.0f) * 255.0f));
    return img;
}

ReferenceImage render_reference(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                                const ViewSettings& view, const ReferenceOptions& options) {
    const int W = options.width, H = options.height;
    ReferenceImage out;
    out.width = W;
    out.height = H;
    const bool srgb = view.gamma == Gamma::Srgb;
    // Mirrors Renderer::draw: the clear colour is encoded in the sRGB pipeline.
    out.color.assign(std::size_t(W) * H, srgb ? linear_to_srgb(glm::clamp(scene.background, 0.0f, 1.0f))
                                              : scene.background);
    out.covered.assign(std::size_t(W) * H, 0);
    out.ambiguous.assign(std::size_t(W) * H, 0);
    out.triangle.assign(std::size_t(W) * H, -1);
    std::vector<float> depth(std::size_t(W) * H, 1.0f);  // glClearDepth(1), GL_LESS

    LightingInputs in;
    in.ambient_light = scene.ambient;
    in.lights = scene.lights;
    in.terms = view.terms;
    in.specular_model = view.specular_model;
    in.pitfalls = view.pitfalls;
    const glm::vec3 eye = scene.camera.eye;
    const glm::mat4 view_proj = scene.camera.projection(float(W) / float(H)) * scene.camera.view();
    TextureCache textures;

    // --- The GPU's draw order: opaque, then translucent back to front ---
    const std::size_t object_count = std::min(scene.objects.size(), geometry.size());
    std::vector<std::vector<glm::vec3>> centres(object_count);
    std::vector<std::vector<float>> opacity(object_count);
    std::vector<std::vector<int>> first_triangle(object_count);  // global triangle index of each part
    int triangles = 0;
    for (std::size_t o = 0; o < object_count; ++o)
        for (const Part& part : geometry[o].parts) {
            centres[o].push_back(bounding_box_centre(part.mesh));
            opacity[o].push_back(part.material.opacity);
            first_triangle[o].push_back(triangles);
            triangles += int(part.mesh.indices.size() / 3);
        }
    std::vector<DrawItem> order;
    draw_order(scene, centres, opacity, order);

    for (const DrawItem& item : order) {
        const std::size_t oi = item.object;
        const glm::mat4 world = scene.objects[oi].transform.world();
        const glm::mat4 world_it = normal_matrix(world);
        const glm::mat4 mvp = view_proj * world;
        {
            const Part& part = geometry[oi].parts[item.part];
            const int triangle_base = first_triangle[oi][item.part];
            const Image& tex = textures.get(part.texture);
            const Material& mat = part.material;

            // --- Vertex stage ---
            std::vector<ClipVertex> verts(part.mesh.vertices.size());
            for (std::size_t v = 0; v < verts.size(); ++v) {
                const Vertex& src = part.mesh.vertices[v];
                ClipVertex& cv = verts[v];
                cv.clip = mvp * glm::vec4(src.position, 1.0f);
                cv.position_world = glm::vec3(world * glm::vec4(src.position, 1.0f));
                cv.normal = normal_to_world(world, world_it, src.normal, view.pitfalls);
                cv.uv = src.uv;
                if (view.shading == ShadingMode::Gouraud) {
                    glm::vec3 n = view.pitfalls.no_renormalize ? cv.normal : glm::normalize(cv.normal);
                    cv.gouraud = shade(in, mat, cv.position_world, n, eye);
                }
            }

            for (std::size_t t = 0; t + 2 < part.mesh.indices.size(); t += 3) {
                const ClipVertex& v0 = verts[part.mesh.indices[t]];
                const ClipVertex& v1 = verts[part.mesh.indices[t + 1]];
                const ClipVertex& v2 = verts[part.mesh.indices[t + 2]];

                // --- Flat: the geometry stage's one colour per triangle ---
                glm::vec3 flat_color(0.0f);
                if (view.shading == ShadingMode::Flat) {
                    glm::vec3 face_normal = glm::normalize(glm::cross(v1.position_world - v0.position_world,
                                                                      v2.position_world - v0.position_world));
                    glm::vec3 centroid = (v0.position_world + v1.position_world + v2.position_world) / 3.0f;
                    flat_color = shade(in, mat, centroid, face_normal, eye);
                }

                // --- Clipping against near and far (z = -w, z = w) ---
                std::vector<ClipVertex> poly{v0, v1, v2};
                poly = clip_polygon(poly, {0, 0, 1, 1});
                if (poly.size() >= 3) poly = clip_polygon(poly, {0, 0, -1, 1});
                if (poly.size() < 3) continue;

                // --- Rasterization: fan of the clipped polygon ---
                for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
                    std::array<const ClipVertex*, 3> tri{&poly[0], &poly[k], &poly[k + 1]};
                    std::array<glm::vec3, 3> s;  // window x, y (GL: y up), z in [0, 1]
                    for (int i = 0; i < 3; ++i) {
                        glm::vec3 ndc = glm::vec3(tri[i]->clip) / tri[i]->clip.w;
                        s[i] = {(ndc.x * 0.5f + 0.5f) * W, (ndc.y * 0.5f + 0.5f) * H, ndc.z * 0.5f + 0.5f};
                    }
                    auto edge = [&](int a, int b, float px, float py) {
                        return (s[b].x - s[a].x) * (py - s[a].y) - (s[b].y - s[a].y) * (px - s[a].x);
                    };
                    float area = edge(0, 1, s[2].x, s[2].y);
                    if (area == 0.0f || !std::isfinite(area)) continue;
                    float sign = area > 0 ? 1.0f : -1.0f;  // no culling: both windings drawn
                    std::array<float, 3> edge_len{glm::length(glm::vec2(s[2] - s[1])),
                                                  glm::length(glm::vec2(s[0] - s[2])),
                                                  glm::length(glm::vec2(s[1] - s[0]))};
                    int x0 = std::max(0, int(std::floor(std::min({s[0].x, s[1].x, s[2].x}) - 1)));
                    int x1 = std::min(W - 1, int(std::ceil(std::max({s[0].x, s[1].x, s[2].x}) + 1)));
                    int y0 = std::max(0, int(std::floor(std::min({s[0].y, s[1].y, s[2].y}) - 1)));
                    int y1 = std::min(H - 1, int(std::ceil(std::max({s[0].y, s[1].y, s[2].y}) + 1)));
                    for (int y = y0; y <= y1; ++y)
                        for (int x = x0; x <= x1; ++x) {
                            float px = x + 0.5f, py = y + 0.5f;  // pixel centre
                            // Barycentric weights (edge opposite each vertex), positive inside.
                            float e0 = edge(1, 2, px, py) * sign;
                            float e1 = edge(2, 0, px, py) * sign;
                            float e2 = edge(0, 1, px, py) * sign;
                            float d0 = e0 / edge_len[0], d1 = e1 / edge_len[1], d2 = e2 / edge_len[2];
                            float dmin = std::min({d0, d1, d2});
                            std::size_t idx = std::size_t(H - 1 - y) * W + x;  // top row first
                            if (dmin > -options.edge_margin && dmin < options.edge_margin) out.ambiguous[idx] = 1;
                            if (e0 < 0 || e1 < 0 || e2 < 0) continue;
                            if (e0 == 0 && e1 == 0 && e2 == 0) continue;
                            float sum = e0 + e1 + e2;
                            float b0 = e0 / sum, b1 = e1 / sum, b2 = e2 / sum;
                            float z = b0 * s[0].z + b1 * s[1].z + b2 * s[2].z;  // depth is screen-linear
                            if (!(z < depth[idx])) continue;

                            // --- Perspective-correct interpolation ---
                            float q0 = b0 / tri[0]->clip.w, q1 = b1 / tri[1]->clip.w, q2 = b2 / tri[2]->clip.w;
                            float qs = q0 + q1 + q2;
                            q0 /= qs;
                            q1 /= qs;
                            q2 /= qs;
                            auto interp = [&](auto ClipVertex::*field) {
                                return tri[0]->*field * q0 + tri[1]->*field * q1 + tri[2]->*field * q2;
                            };
                            glm::vec2 uv = interp(&ClipVertex::uv);

                            // --- Fragment stage ---
                            glm::vec3 lit;
                            if (view.shading == ShadingMode::Flat) {
                                lit = flat_color;
                            } else if (view.shading == ShadingMode::Gouraud) {
                                lit = interp(&ClipVertex::gouraud);
                            } else {
                                glm::vec3 n = interp(&ClipVertex::normal);
                                if (!view.pitfalls.no_renormalize) n = glm::normalize(n);
                                lit = shade(in, mat, interp(&ClipVertex::position_world), n, eye);
                            }
                            glm::vec3 texel = glm::vec3(sample_bilinear_repeat(tex, uv, srgb));
                            glm::vec3 c = glm::clamp(lit * texel, 0.0f, 1.0f);  // shaders/output.glsl
                            if (srgb) c = linear_to_srgb(c);
                            out.covered[idx] = 1;
                            out.triangle[idx] = triangle_base + int(t / 3);
                            if (!item.translucent) {
                                depth[idx] = z;
                                out.color[idx] = c;
                            } else {
                                // GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA over the 8-bit framebuffer,
                                // depth tested but not written.
                                // GL blends in the framebuffer's fixed point: source, alpha and
                                // destination are 8-bit values.
                                auto q = [](auto v) { return glm::round(v * 255.0f) / 255.0f; };
                                glm::vec3 dst = q(glm::clamp(out.color[idx], 0.0f, 1.0f));
                                float alpha = q(mat.opacity);
                                out.color[idx] = q(c) * alpha + dst * (1.0f - alpha);
                            }
                        }
                }
            }
        }
    }
    return out;
}

}  // namespace lightlab
