// CPU reference rasterizer (see rasterizer.hpp).
#include "reference/rasterizer.hpp"

#include "lighting/lighting.hpp"
#include "reference/shadow_rays.hpp"
#include "scene/draw_order.hpp"
#include "scene/shadows.hpp"

#include <optional>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace lightlab {

namespace {

RasterVertex lerp(const RasterVertex& a, const RasterVertex& b, float t) {
    return {glm::mix(a.clip, b.clip, t),       glm::mix(a.position_world, b.position_world, t),
            glm::mix(a.normal, b.normal, t),   glm::mix(a.uv, b.uv, t),
            glm::mix(a.gouraud, b.gouraud, t), glm::mix(a.corner, b.corner, t),
            glm::mix(a.tangent, b.tangent, t)};
}

// Sutherland-Hodgman against one clip plane dot(plane, clip) >= 0.
std::vector<RasterVertex> clip_polygon(const std::vector<RasterVertex>& in, const glm::vec4& plane) {
    std::vector<RasterVertex> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const RasterVertex& a = in[i];
        const RasterVertex& b = in[(i + 1) % in.size()];
        float da = glm::dot(plane, a.clip), db = glm::dot(plane, b.clip);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(lerp(a, b, da / (da - db)));
    }
    return out;
}


// True when the triangle lies between near and far (so clipping would not
// change it) and its window bounding box, with the rasterizer's one-pixel
// margin, misses the region: a probe of one pixel skips almost every triangle.
bool outside_region(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, int W, int H, int rx0, int ry0,
                    int rx1, int ry1) {
    float min_x = 1e30f, max_x = -1e30f, min_y = 1e30f, max_y = -1e30f;
    for (const glm::vec4* v : {&a, &b, &c}) {
        if (!(v->w > 0.0f) || v->z < -v->w || v->z > v->w) return false;  // clipped: let the full path decide
        float x = (v->x / v->w * 0.5f + 0.5f) * W, y = (v->y / v->w * 0.5f + 0.5f) * H;
        min_x = std::min(min_x, x), max_x = std::max(max_x, x);
        min_y = std::min(min_y, y), max_y = std::max(max_y, y);
    }
    return max_x + 2 < rx0 || min_x - 2 > rx1 + 1 || max_y + 2 < ry0 || min_y - 2 > ry1 + 1;
}

}  // namespace

const Image& TextureCache::get(const std::string& path) {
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

Image ReferenceImage::to_image() const {
    Image img(width, height, 3);
    for (std::size_t i = 0; i < color.size(); ++i)
        for (int c = 0; c < 3; ++c)
            img.pixels[i * 3 + c] = std::uint8_t(std::lround(std::clamp(color[i][c], 0.0f, 1.0f) * 255.0f));
    return img;
}

glm::vec3 normal_to_world(const glm::mat4& world, const glm::mat4& world_it, const glm::vec3& n,
                          const Pitfalls& pitfalls) {
    const glm::mat4& m = pitfalls.normal_with_world ? world : world_it;
    return glm::vec3(m * glm::vec4(n, pitfalls.normal_w1 ? 1.0f : 0.0f));
}

LightingInputs lighting_inputs(const Scene& scene, const ViewSettings& view) {
    LightingInputs in;
    in.ambient_light = scene.ambient;
    in.lights = scene.lights;
    in.terms = view.terms;
    in.specular_model = view.specular_model;
    in.pitfalls = view.pitfalls;
    in.shadow_light = shadow_light_index(scene, view);
    return in;
}

void rasterize(const Scene& scene, const std::vector<ObjectGeometry>& geometry, const ViewSettings& view,
               const ReferenceOptions& options, const PixelRegion& region,
               const std::function<void(const Fragment&)>& on_fragment, std::vector<std::uint8_t>* ambiguous) {
    const int W = options.width, H = options.height;
    const int rx0 = std::max(0, region.x0), ry0 = std::max(0, region.y0);
    const int rx1 = std::min(W - 1, region.x1 < 0 ? W - 1 : region.x1);
    const int ry1 = std::min(H - 1, region.y1 < 0 ? H - 1 : region.y1);
    if (rx0 > rx1 || ry0 > ry1) return;
    const int RW = rx1 - rx0 + 1;
    std::vector<float> depth(std::size_t(RW) * (ry1 - ry0 + 1), 1.0f);  // glClearDepth(1), GL_LESS

    LightingInputs in = lighting_inputs(scene, view);
    // Shadows: exact rays where the GPU reads its shadow map.
    std::optional<ShadowRays> shadow_rays;
    if (in.shadow_light >= 0) shadow_rays.emplace(scene, geometry);
    auto set_shadow = [&](const glm::vec3& p) {
        if (shadow_rays) in.shadow_visibility = shadow_rays->visibility(scene.lights[in.shadow_light], p);
    };
    const DebugView dv = view.debug_view;
    const glm::vec3 eye = scene.camera.eye;
    const glm::mat4 view_proj = scene.camera.projection(float(W) / float(H)) * scene.camera.view();
    TextureCache own_textures;
    TextureCache& textures = options.textures ? *options.textures : own_textures;
    Fragment f;  // reused: filled field by field for each fragment

    const bool srgb = view.gamma == Gamma::Srgb;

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
        const std::size_t oi = item.object, pi = item.part;
        const glm::mat4 world = scene.objects[oi].transform.world();
        glm::mat4 world_it = normal_matrix(world);
        world_it[3] += glm::vec4(options.normal_matrix_column3, 0.0f);
        const glm::mat4 mvp = view_proj * world;
        {
            const Part& part = geometry[oi].parts[pi];
            const int triangle_base = first_triangle[oi][pi];
            const Image* tex = nullptr;  // read on the first fragment: a probe's pixel may need none
            const Material& mat = part.material;
            const bool normal_mapped = !part.maps.normal.empty() && view.normal_maps;
            const bool has_maps = part.maps.any();
            bool maps_loaded = false;
            const Image *diffuse_map = nullptr, *specular_map = nullptr, *emission_map = nullptr,
                        *normal_map = nullptr;

            // --- Vertex stage ---
            std::vector<RasterVertex> verts(part.mesh.vertices.size());
            for (std::size_t v = 0; v < verts.size(); ++v) {
                const Vertex& src = part.mesh.vertices[v];
                RasterVertex& cv = verts[v];
                cv.clip = mvp * glm::vec4(src.position, 1.0f);
                cv.position_world = glm::vec3(world * glm::vec4(src.position, 1.0f));
                cv.normal = normal_to_world(world, world_it, src.normal, view.pitfalls);
                cv.uv = src.uv;
                cv.tangent = glm::vec4(glm::mat3(world) * glm::vec3(src.tangent), src.tangent.w);  // phong.vert
                if (view.shading == ShadingMode::Gouraud) {
                    glm::vec3 n = view.pitfalls.no_renormalize ? cv.normal : glm::normalize(cv.normal);
                    set_shadow(cv.position_world);
                    cv.gouraud = shade_view(in, dv, mat, cv.position_world, n, eye);
                }
            }

            for (std::size_t t = 0; t + 2 < part.mesh.indices.size(); t += 3) {
                std::array<RasterVertex, 3> corners{verts[part.mesh.indices[t]], verts[part.mesh.indices[t + 1]],
                                                    verts[part.mesh.indices[t + 2]]};
                for (int i = 0; i < 3; ++i) corners[i].corner = glm::vec3(i == 0, i == 1, i == 2);
                const RasterVertex &v0 = corners[0], &v1 = corners[1], &v2 = corners[2];

                // --- Outside the region, needing no clipping: nothing to do ---
                if (outside_region(v0.clip, v1.clip, v2.clip, W, H, rx0, ry0, rx1, ry1)) continue;

                // --- Flat: the geometry stage's one colour per triangle ---
                glm::vec3 flat_color(0.0f), face_normal(0.0f), face_centre(0.0f);
                if (view.shading == ShadingMode::Flat) {
                    face_normal = glm::normalize(
                        glm::cross(v1.position_world - v0.position_world, v2.position_world - v0.position_world));
                    face_centre = (v0.position_world + v1.position_world + v2.position_world) / 3.0f;
                    set_shadow(face_centre);
                    flat_color = shade_view(in, dv, mat, face_centre, face_normal, eye);
                }

                // --- Clipping against near and far (z = -w, z = w) ---
                std::vector<RasterVertex> poly{v0, v1, v2};
                poly = clip_polygon(poly, {0, 0, 1, 1});
                if (poly.size() >= 3) poly = clip_polygon(poly, {0, 0, -1, 1});
                if (poly.size() < 3) continue;

                // --- Rasterization: fan of the clipped polygon ---
                for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
                    std::array<const RasterVertex*, 3> tri{&poly[0], &poly[k], &poly[k + 1]};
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
                    int x0 = std::max(rx0, int(std::floor(std::min({s[0].x, s[1].x, s[2].x}) - 1)));
                    int x1 = std::min(rx1, int(std::ceil(std::max({s[0].x, s[1].x, s[2].x}) + 1)));
                    int y0 = std::max(ry0, int(std::floor(std::min({s[0].y, s[1].y, s[2].y}) - 1)));
                    int y1 = std::min(ry1, int(std::ceil(std::max({s[0].y, s[1].y, s[2].y}) + 1)));
                    for (int y = y0; y <= y1; ++y)
                        for (int x = x0; x <= x1; ++x) {
                            float px = x + 0.5f, py = y + 0.5f;  // pixel centre
                            // Barycentric weights (edge opposite each vertex), positive inside.
                            float e0 = edge(1, 2, px, py) * sign;
                            float e1 = edge(2, 0, px, py) * sign;
                            float e2 = edge(0, 1, px, py) * sign;
                            float d0 = e0 / edge_len[0], d1 = e1 / edge_len[1], d2 = e2 / edge_len[2];
                            float dmin = std::min({d0, d1, d2});
                            if (ambiguous && dmin > -options.edge_margin && dmin < options.edge_margin)
                                (*ambiguous)[std::size_t(H - 1 - y) * W + x] = 1;  // top row first
                            if (e0 < 0 || e1 < 0 || e2 < 0) continue;
                            if (e0 == 0 && e1 == 0 && e2 == 0) continue;
                            float sum = e0 + e1 + e2;
                            float b0 = e0 / sum, b1 = e1 / sum, b2 = e2 / sum;
                            float z = b0 * s[0].z + b1 * s[1].z + b2 * s[2].z;  // depth is screen-linear
                            float& stored = depth[std::size_t(y - ry0) * RW + (x - rx0)];
                            if (!(z < stored)) continue;

                            // --- Perspective-correct interpolation ---
                            float q0 = b0 / tri[0]->clip.w, q1 = b1 / tri[1]->clip.w, q2 = b2 / tri[2]->clip.w;
                            float qs = q0 + q1 + q2;
                            q0 /= qs;
                            q1 /= qs;
                            q2 /= qs;
                            auto interp = [&](auto RasterVertex::*field) {
                                return tri[0]->*field * q0 + tri[1]->*field * q1 + tri[2]->*field * q2;
                            };
                            RasterVertex& at = f.interpolated;
                            at.clip = interp(&RasterVertex::clip);
                            at.position_world = interp(&RasterVertex::position_world);
                            at.normal = interp(&RasterVertex::normal);
                            at.uv = interp(&RasterVertex::uv);
                            at.gouraud = interp(&RasterVertex::gouraud);
                            at.corner = interp(&RasterVertex::corner);
                            at.tangent = interp(&RasterVertex::tangent);

                            // --- Fragment stage ---
                            if (view.shading == ShadingMode::Flat) {
                                f.lit = flat_color;
                            } else if (view.shading == ShadingMode::Gouraud) {
                                f.lit = at.gouraud;
                            } else {
                                glm::vec3 n = at.normal;
                                if (!view.pitfalls.no_renormalize) n = glm::normalize(n);
                                // Lighting maps, as phong.frag applies them.
                                Material surface = mat;
                                if (has_maps) {
                                    if (!maps_loaded) {
                                        maps_loaded = true;
                                        diffuse_map = &textures.get(part.maps.diffuse);
                                        specular_map = &textures.get(part.maps.specular);
                                        if (!part.maps.emission.empty()) emission_map = &textures.get(part.maps.emission);
                                        if (normal_mapped) normal_map = &textures.get(part.maps.normal);
                                    }
                                    if (normal_mapped) {
                                        glm::vec3 tw = glm::vec3(at.tangent);
                                        glm::vec3 t = glm::normalize(tw - n * glm::dot(n, tw));
                                        glm::vec3 b = glm::cross(n, t) * at.tangent.w;
                                        glm::vec3 m = glm::vec3(sample_bilinear_repeat(*normal_map, at.uv)) * 2.0f - 1.0f;
                                        n = glm::normalize(t * m.x + b * m.y + n * m.z);
                                    }
                                    surface.diffuse *= glm::vec3(sample_bilinear_repeat(*diffuse_map, at.uv, srgb));
                                    surface.specular *= glm::vec3(sample_bilinear_repeat(*specular_map, at.uv));
                                    if (emission_map)
                                        surface.emission += glm::vec3(sample_bilinear_repeat(*emission_map, at.uv, srgb));
                                }
                                set_shadow(at.position_world);
                                f.lit = shade_view(in, dv, surface, at.position_world, n, eye);
                            }
                            // The false-colour views show the factor alone, untextured.
                            f.texel = glm::vec3(1.0f);
                            if (dv == DebugView::Shaded) {
                                if (!tex) tex = &textures.get(part.texture);
                                f.texel = glm::vec3(sample_bilinear_repeat(*tex, at.uv, srgb));
                            }
                            if (view.pitfalls.no_texture) f.texel = glm::vec3(1.0f);
                            f.color = glm::clamp(view.pitfalls.texture_added ? f.lit + f.texel : f.lit * f.texel,
                                                 0.0f, 1.0f);  // shaders/output.glsl
                            if (srgb) f.color = linear_to_srgb(f.color);
                            f.translucent = item.translucent;
                            f.opacity = mat.opacity;
                            if (!item.translucent) stored = z;  // translucent: depth tested, not written
                            f.x = x;
                            f.y = y;
                            f.depth = z;
                            f.object = oi;
                            f.part = pi;
                            f.triangle = int(t / 3);
                            f.triangle_global = triangle_base + int(t / 3);
                            f.corners = corners;
                            f.weights = at.corner;
                            f.face_normal = face_normal;
                            f.face_centre = face_centre;
                            on_fragment(f);
                        }
                }
            }
        }
    }
}

ReferenceImage render_reference(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                                const ViewSettings& view, const ReferenceOptions& options) {
    const int W = options.width, H = options.height;
    ReferenceImage out;
    out.width = W;
    out.height = H;
    // Mirrors Renderer::draw: the clear colour is encoded in the sRGB pipeline.
    out.color.assign(std::size_t(W) * H, view.gamma == Gamma::Srgb
                                             ? linear_to_srgb(glm::clamp(scene.background, 0.0f, 1.0f))
                                             : scene.background);
    out.covered.assign(std::size_t(W) * H, 0);
    out.ambiguous.assign(std::size_t(W) * H, 0);
    out.triangle.assign(std::size_t(W) * H, -1);
    rasterize(scene, geometry, view, options, {}, [&](const Fragment& f) {
        std::size_t idx = std::size_t(H - 1 - f.y) * W + f.x;  // top row first
        out.covered[idx] = 1;
        out.triangle[idx] = f.triangle_global;
        if (!f.translucent) {
            out.color[idx] = f.color;  // a later fragment passed the depth test: it wins
            return;
        }
        // GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA in the framebuffer's fixed
        // point: source, alpha and destination are 8-bit values.
        auto q = [](auto v) { return glm::round(v * 255.0f) / 255.0f; };
        glm::vec3 dst = q(glm::clamp(out.color[idx], 0.0f, 1.0f));
        float alpha = q(f.opacity);
        out.color[idx] = q(f.color) * alpha + dst * (1.0f - alpha);
    }, &out.ambiguous);
    return out;
}

}  // namespace lightlab
