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

Image ReferenceImage::to_image() const {
    Image img(width, height, 3);
    for (std::size_t i = 0; i < color.size(); ++i)
        for (int c = 0; c < 3; ++c)
            img.pixels[i * 3 + c] = std::uint8_t(std::lround(std::clamp(color[i][c], 0.0f, 1.0f) * 255.0f));
    return img;
}

glm::vec3 normal_to_world(const glm::mat4& world, const glm::mat4& world_it, const glm::vec3& n,
                          const Pitfalls& pitfalls) {
    if (pitfalls.normal_in_model_space) return n;  // the exercise's mistake: vs_out_norm = vs_in_norm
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
    in.kept = view.kept_terms;
    in.shadow_light = shadow_light_index(scene, view);
    return in;
}

namespace {

// The window-space triangle of one fan piece of a clipped triangle: the
// edge functions, their lengths and the pixels its box covers in the region.
struct ScreenTriangle {
    std::array<const RasterVertex*, 3> vertex;
    std::array<glm::vec3, 3> s;  // window x, y (GL: y up), z in [0, 1]
    float sign = 1.0f;           // no culling: both windings drawn
    std::array<float, 3> edge_len{};
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;

    // Twice the signed area of (a, b, p).
    float edge(int a, int b, float px, float py) const {
        return (s[b].x - s[a].x) * (py - s[a].y) - (s[b].y - s[a].y) * (px - s[a].x);
    }
};

// What one part's triangles share: its material, maps (read on the first
// fragment that needs them: a probe's pixel may need none) and the
// triangle's flat-shading inputs.
struct PartDraw {
    const Part* part = nullptr;
    const DrawItem* item = nullptr;
    int triangle_base = 0;
    bool normal_mapped = false;
    bool has_maps = false;
    bool maps_loaded = false;
    const Image* tex = nullptr;
    const Image *diffuse_map = nullptr, *specular_map = nullptr, *emission_map = nullptr, *normal_map = nullptr;
    // The triangle being drawn.
    std::size_t t = 0;
    std::array<RasterVertex, 3> corners;
    glm::vec3 flat_color{0.0f}, face_normal{0.0f}, face_centre{0.0f};
};

// One call of rasterize(): the state every stage reads, one function per
// stage of the GPU's pipeline.
class Rasterizer {
public:
    Rasterizer(const Scene& scene, const std::vector<ObjectGeometry>& geometry, const ViewSettings& view,
               const ReferenceOptions& options, const PixelRegion& region,
               const std::function<void(const Fragment&)>& on_fragment, std::vector<std::uint8_t>* ambiguous)
        : scene_(scene), geometry_(geometry), view_(view), options_(options), on_fragment_(on_fragment),
          ambiguous_(ambiguous), W(options.width), H(options.height), rx0(std::max(0, region.x0)),
          ry0(std::max(0, region.y0)), rx1(std::min(W - 1, region.x1 < 0 ? W - 1 : region.x1)),
          ry1(std::min(H - 1, region.y1 < 0 ? H - 1 : region.y1)), RW(rx1 - rx0 + 1),
          in_(lighting_inputs(scene, view)), dv_(view.debug_view), eye_(scene.camera.eye),
          view_proj_(scene.camera.projection(float(W) / float(H)) * scene.camera.view()),
          textures_(options.textures ? *options.textures : own_textures_), srgb_(view.gamma == Gamma::Srgb) {}

    void run() {
        if (rx0 > rx1 || ry0 > ry1) return;
        depth_.assign(std::size_t(RW) * (ry1 - ry0 + 1), 1.0f);  // glClearDepth(1), GL_LESS
        // Shadows: exact rays where the GPU reads its shadow map.
        if (in_.shadow_light >= 0) shadow_rays_.emplace(scene_, geometry_);
        std::vector<std::vector<int>> first_triangle;
        for (const DrawItem& item : draw_items(first_triangle)) draw_part(item, first_triangle[item.object][item.part]);
    }

private:
    void set_shadow(const glm::vec3& p) {
        if (shadow_rays_) in_.shadow_visibility = shadow_rays_->visibility(scene_.lights[in_.shadow_light], p);
    }

    // --- The GPU's draw order: opaque, then translucent back to front ---
    std::vector<DrawItem> draw_items(std::vector<std::vector<int>>& first_triangle) const {
        const std::size_t object_count = std::min(scene_.objects.size(), geometry_.size());
        std::vector<std::vector<glm::vec3>> centres(object_count);
        std::vector<std::vector<float>> opacity(object_count);
        first_triangle.assign(object_count, {});  // global triangle index of each part
        int triangles = 0;
        for (std::size_t o = 0; o < object_count; ++o)
            for (const Part& part : geometry_[o].parts) {
                centres[o].push_back(bounding_box_centre(part.mesh));
                opacity[o].push_back(part.material.opacity);
                first_triangle[o].push_back(triangles);
                triangles += int(part.mesh.indices.size() / 3);
            }
        std::vector<DrawItem> order;
        draw_order(scene_, centres, opacity, order);
        return order;
    }

    void draw_part(const DrawItem& item, int triangle_base) {
        const glm::mat4 world = scene_.objects[item.object].transform.world();
        PartDraw d;
        d.part = &geometry_[item.object].parts[item.part];
        d.item = &item;
        d.triangle_base = triangle_base;
        d.normal_mapped = !d.part->maps.normal.empty() && view_.normal_maps;
        d.has_maps = d.part->maps.any();
        const std::vector<RasterVertex> verts = vertex_stage(*d.part, world);
        const std::vector<std::uint32_t>& indices = d.part->mesh.indices;
        for (d.t = 0; d.t + 2 < indices.size(); d.t += 3) {
            d.corners = {verts[indices[d.t]], verts[indices[d.t + 1]], verts[indices[d.t + 2]]};
            for (int i = 0; i < 3; ++i) d.corners[i].corner = glm::vec3(i == 0, i == 1, i == 2);
            draw_triangle(d);
        }
    }

    // --- Vertex stage ---
    std::vector<RasterVertex> vertex_stage(const Part& part, const glm::mat4& world) {
        glm::mat4 world_it = normal_matrix(world);
        world_it[3] += glm::vec4(options_.normal_matrix_column3, 0.0f);  // the exercise's normal_w1 check
        const glm::mat4 mvp = view_proj_ * world;
        std::vector<RasterVertex> verts(part.mesh.vertices.size());
        for (std::size_t v = 0; v < verts.size(); ++v) {
            const Vertex& src = part.mesh.vertices[v];
            RasterVertex& cv = verts[v];
            cv.clip = mvp * glm::vec4(src.position, 1.0f);
            // w = 0: the exercise's mistake, world's translation lost (gl_Position is still right).
            cv.position_world = glm::vec3(world * glm::vec4(src.position, view_.pitfalls.position_w0 ? 0.0f : 1.0f));
            cv.normal = normal_to_world(world, world_it, src.normal, view_.pitfalls);
            cv.uv = src.uv;
            cv.tangent = glm::vec4(glm::mat3(world) * glm::vec3(src.tangent), src.tangent.w);  // phong.vert
            if (view_.shading == ShadingMode::Gouraud) {
                glm::vec3 n = view_.pitfalls.no_renormalize ? cv.normal : glm::normalize(cv.normal);
                set_shadow(cv.position_world);
                cv.gouraud = shade_view(in_, dv_, part.material, cv.position_world, n, eye_);
            }
        }
        return verts;
    }

    void draw_triangle(PartDraw& d) {
        const RasterVertex &v0 = d.corners[0], &v1 = d.corners[1], &v2 = d.corners[2];

        // --- Outside the region, needing no clipping: nothing to do ---
        if (outside_region(v0.clip, v1.clip, v2.clip, W, H, rx0, ry0, rx1, ry1)) return;

        // --- Flat: the geometry stage's one colour per triangle ---
        d.flat_color = d.face_normal = d.face_centre = glm::vec3(0.0f);
        if (view_.shading == ShadingMode::Flat) {
            d.face_normal =
                glm::normalize(glm::cross(v1.position_world - v0.position_world, v2.position_world - v0.position_world));
            d.face_centre = (v0.position_world + v1.position_world + v2.position_world) / 3.0f;
            set_shadow(d.face_centre);
            d.flat_color = shade_view(in_, dv_, d.part->material, d.face_centre, d.face_normal, eye_);
        }

        // --- Clipping against near and far (z = -w, z = w) ---
        std::vector<RasterVertex> poly{v0, v1, v2};
        poly = clip_polygon(poly, {0, 0, 1, 1});
        if (poly.size() >= 3) poly = clip_polygon(poly, {0, 0, -1, 1});
        if (poly.size() < 3) return;

        // --- Rasterization: fan of the clipped polygon ---
        for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
            ScreenTriangle tri;
            if (to_screen({&poly[0], &poly[k], &poly[k + 1]}, tri)) raster_triangle(d, tri);
        }
    }

    // Window coordinates and the pixel box; false for a degenerate triangle.
    bool to_screen(const std::array<const RasterVertex*, 3>& vertex, ScreenTriangle& tri) const {
        tri.vertex = vertex;
        std::array<glm::vec3, 3>& s = tri.s;
        for (int i = 0; i < 3; ++i) {
            glm::vec3 ndc = glm::vec3(vertex[i]->clip) / vertex[i]->clip.w;
            s[i] = {(ndc.x * 0.5f + 0.5f) * W, (ndc.y * 0.5f + 0.5f) * H, ndc.z * 0.5f + 0.5f};
        }
        float area = tri.edge(0, 1, s[2].x, s[2].y);
        if (area == 0.0f || !std::isfinite(area)) return false;
        tri.sign = area > 0 ? 1.0f : -1.0f;
        tri.edge_len = {glm::length(glm::vec2(s[2] - s[1])), glm::length(glm::vec2(s[0] - s[2])),
                        glm::length(glm::vec2(s[1] - s[0]))};
        tri.x0 = std::max(rx0, int(std::floor(std::min({s[0].x, s[1].x, s[2].x}) - 1)));
        tri.x1 = std::min(rx1, int(std::ceil(std::max({s[0].x, s[1].x, s[2].x}) + 1)));
        tri.y0 = std::max(ry0, int(std::floor(std::min({s[0].y, s[1].y, s[2].y}) - 1)));
        tri.y1 = std::min(ry1, int(std::ceil(std::max({s[0].y, s[1].y, s[2].y}) + 1)));
        return true;
    }

    void raster_triangle(PartDraw& d, const ScreenTriangle& tri) {
        for (int y = tri.y0; y <= tri.y1; ++y)
            for (int x = tri.x0; x <= tri.x1; ++x) {
                float px = x + 0.5f, py = y + 0.5f;  // pixel centre
                // Barycentric weights (edge opposite each vertex), positive inside.
                float e0 = tri.edge(1, 2, px, py) * tri.sign;
                float e1 = tri.edge(2, 0, px, py) * tri.sign;
                float e2 = tri.edge(0, 1, px, py) * tri.sign;
                float d0 = e0 / tri.edge_len[0], d1 = e1 / tri.edge_len[1], d2 = e2 / tri.edge_len[2];
                float dmin = std::min({d0, d1, d2});
                if (ambiguous_ && dmin > -options_.edge_margin && dmin < options_.edge_margin)
                    (*ambiguous_)[std::size_t(H - 1 - y) * W + x] = 1;  // top row first
                if (e0 < 0 || e1 < 0 || e2 < 0) continue;
                if (e0 == 0 && e1 == 0 && e2 == 0) continue;
                float sum = e0 + e1 + e2;
                float b0 = e0 / sum, b1 = e1 / sum, b2 = e2 / sum;
                float z = b0 * tri.s[0].z + b1 * tri.s[1].z + b2 * tri.s[2].z;  // depth is screen-linear
                float& stored = depth_[std::size_t(y - ry0) * RW + (x - rx0)];
                if (!(z < stored)) continue;
                interpolate(tri, b0, b1, b2, f_.interpolated);
                fragment_stage(d, f_.interpolated);
                if (!d.item->translucent) stored = z;  // translucent: depth tested, not written
                emit(d, x, y, z);
            }
    }

    // --- Perspective-correct interpolation ---
    static void interpolate(const ScreenTriangle& tri, float b0, float b1, float b2, RasterVertex& at) {
        float q0 = b0 / tri.vertex[0]->clip.w, q1 = b1 / tri.vertex[1]->clip.w, q2 = b2 / tri.vertex[2]->clip.w;
        float qs = q0 + q1 + q2;
        q0 /= qs;
        q1 /= qs;
        q2 /= qs;
        auto interp = [&](auto RasterVertex::*field) {
            return tri.vertex[0]->*field * q0 + tri.vertex[1]->*field * q1 + tri.vertex[2]->*field * q2;
        };
        at.clip = interp(&RasterVertex::clip);
        at.position_world = interp(&RasterVertex::position_world);
        at.normal = interp(&RasterVertex::normal);
        at.uv = interp(&RasterVertex::uv);
        at.gouraud = interp(&RasterVertex::gouraud);
        at.corner = interp(&RasterVertex::corner);
        at.tangent = interp(&RasterVertex::tangent);
    }

    // --- Fragment stage: f_.lit, f_.texel and f_.color ---
    void fragment_stage(PartDraw& d, const RasterVertex& at) {
        if (view_.shading == ShadingMode::Flat) {
            f_.lit = d.flat_color;
        } else if (view_.shading == ShadingMode::Gouraud) {
            f_.lit = at.gouraud;
        } else {
            glm::vec3 n = at.normal;
            if (!view_.pitfalls.no_renormalize) n = glm::normalize(n);
            Material surface = d.part->material;
            if (d.has_maps) apply_maps(d, at, n, surface);
            set_shadow(at.position_world);
            f_.lit = shade_view(in_, dv_, surface, at.position_world, n, eye_);
        }
        // The false-colour views show the factor alone, untextured.
        f_.texel = glm::vec3(1.0f);
        if (dv_ == DebugView::Shaded) {
            if (!d.tex) d.tex = &textures_.get(d.part->texture);
            f_.texel = glm::vec3(sample_bilinear_repeat(*d.tex, at.uv, srgb_));
        }
        if (view_.pitfalls.no_texture) f_.texel = glm::vec3(1.0f);  // the exercise's mistakes
        f_.color = view_.pitfalls.texture_added ? f_.lit + f_.texel : f_.lit * f_.texel;
        // A NaN (the specular_without_clamp mistake's pow) is stored as 0 by
        // the GPU's 8-bit framebuffer; glm::clamp would keep it.
        for (int c = 0; c < 3; ++c)
            if (std::isnan(f_.color[c])) f_.color[c] = 0.0f;
        f_.color = glm::clamp(f_.color, 0.0f, 1.0f);  // shaders/output.glsl
        if (srgb_) f_.color = linear_to_srgb(f_.color);
    }

    // Lighting maps, as phong.frag applies them: the normal map bends `n`,
    // the others scale or add to the material.
    void apply_maps(PartDraw& d, const RasterVertex& at, glm::vec3& n, Material& surface) {
        const MaterialMaps& maps = d.part->maps;
        if (!d.maps_loaded) {
            d.maps_loaded = true;
            d.diffuse_map = &textures_.get(maps.diffuse);
            d.specular_map = &textures_.get(maps.specular);
            if (!maps.emission.empty()) d.emission_map = &textures_.get(maps.emission);
            if (d.normal_mapped) d.normal_map = &textures_.get(maps.normal);
        }
        if (d.normal_mapped) {
            glm::vec3 tw = glm::vec3(at.tangent);
            glm::vec3 t = glm::normalize(tw - n * glm::dot(n, tw));
            glm::vec3 b = glm::cross(n, t) * at.tangent.w;
            glm::vec3 m = glm::vec3(sample_bilinear_repeat(*d.normal_map, at.uv)) * 2.0f - 1.0f;
            n = glm::normalize(t * m.x + b * m.y + n * m.z);
        }
        surface.diffuse *= glm::vec3(sample_bilinear_repeat(*d.diffuse_map, at.uv, srgb_));
        surface.specular *= glm::vec3(sample_bilinear_repeat(*d.specular_map, at.uv));
        if (d.emission_map) surface.emission += glm::vec3(sample_bilinear_repeat(*d.emission_map, at.uv, srgb_));
    }

    void emit(const PartDraw& d, int x, int y, float z) {
        f_.translucent = d.item->translucent;
        f_.opacity = d.part->material.opacity;
        f_.x = x;
        f_.y = y;
        f_.depth = z;
        f_.object = d.item->object;
        f_.part = d.item->part;
        f_.triangle = int(d.t / 3);
        f_.triangle_global = d.triangle_base + int(d.t / 3);
        f_.corners = d.corners;
        f_.weights = f_.interpolated.corner;
        f_.face_normal = d.face_normal;
        f_.face_centre = d.face_centre;
        on_fragment_(f_);
    }

    const Scene& scene_;
    const std::vector<ObjectGeometry>& geometry_;
    const ViewSettings& view_;
    const ReferenceOptions& options_;
    const std::function<void(const Fragment&)>& on_fragment_;
    std::vector<std::uint8_t>* ambiguous_;
    const int W, H;                // the target
    const int rx0, ry0, rx1, ry1;  // the region, inclusive
    const int RW;                  // the region's width: the depth buffer's row
    std::vector<float> depth_;
    LightingInputs in_;
    std::optional<ShadowRays> shadow_rays_;
    const DebugView dv_;
    const glm::vec3 eye_;
    const glm::mat4 view_proj_;
    TextureCache own_textures_;
    TextureCache& textures_;
    const bool srgb_;
    Fragment f_;  // reused: filled field by field for each fragment
};

}  // namespace

void rasterize(const Scene& scene, const std::vector<ObjectGeometry>& geometry, const ViewSettings& view,
               const ReferenceOptions& options, const PixelRegion& region,
               const std::function<void(const Fragment&)>& on_fragment, std::vector<std::uint8_t>* ambiguous) {
    Rasterizer(scene, geometry, view, options, region, on_fragment, ambiguous).run();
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
