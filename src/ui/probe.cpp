// The pixel probe (see probe.hpp).
#include "ui/probe.hpp"

#include "reference/rasterizer.hpp"

#include <cmath>

namespace lightlab {

namespace {

// Mirrors shade(): the same loop, keeping every light's numbers.
ProbeEvaluation evaluate(const LightingInputs& in, const Material& material, const glm::vec3& position_world,
                         const glm::vec3& normal, const glm::vec3& eye_world) {
    ProbeEvaluation e;
    e.position_world = position_world;
    e.normal = normal;
    e.to_eye = glm::normalize(eye_world - position_world);
    e.ambient = ambient_term(in.ambient_light, material);
    e.lit = e.ambient;
    for (std::size_t i = 0; i < in.lights.size(); ++i) {
        const Light& light = in.lights[i];
        if (!light.enabled) continue;
        ProbeLight p;
        p.index = i;
        p.type = light.type;
        p.terms = light_contribution(light, material, position_world, normal, e.to_eye, in.terms,
                                     in.specular_model, in.pitfalls);
        if (in.terms != TermSet::A) e.lit += p.terms.diffuse + p.terms.specular;  // shade() adds no light for `a`
        e.lights.push_back(p);
    }
    return e;
}

// Gouraud: what the rasterizer's interpolation does to the colour, done to
// every number behind it.
ProbeEvaluation mix(const std::array<ProbeEvaluation, 3>& v, const glm::vec3& w) {
    auto m = [&](auto get) { return get(v[0]) * w[0] + get(v[1]) * w[1] + get(v[2]) * w[2]; };
    ProbeEvaluation e = v[0];
    e.position_world = m([](const ProbeEvaluation& x) { return x.position_world; });
    e.normal = m([](const ProbeEvaluation& x) { return x.normal; });
    e.to_eye = m([](const ProbeEvaluation& x) { return x.to_eye; });
    e.ambient = m([](const ProbeEvaluation& x) { return x.ambient; });
    e.lit = m([](const ProbeEvaluation& x) { return x.lit; });
    for (std::size_t l = 0; l < e.lights.size(); ++l) {
        auto ml = [&](auto get) {
            return get(v[0].lights[l].terms) * w[0] + get(v[1].lights[l].terms) * w[1] +
                   get(v[2].lights[l].terms) * w[2];
        };
        LightContribution& c = e.lights[l].terms;
        c.to_light = ml([](const LightContribution& x) { return x.to_light; });
        c.distance = ml([](const LightContribution& x) { return x.distance; });
        c.attenuation = ml([](const LightContribution& x) { return x.attenuation; });
        c.di = ml([](const LightContribution& x) { return x.di; });
        c.mirror = ml([](const LightContribution& x) { return x.mirror; });
        c.si = ml([](const LightContribution& x) { return x.si; });
        c.diffuse = ml([](const LightContribution& x) { return x.diffuse; });
        c.specular = ml([](const LightContribution& x) { return x.specular; });
    }
    return e;
}

}  // namespace

std::optional<ProbeResult> probe_pixel(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                                       const ViewSettings& view, int width, int height, int x, int y,
                                       TextureCache* textures) {
    if (width <= 0 || height <= 0 || x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
    ReferenceOptions options;
    options.width = width;
    options.height = height;
    options.textures = textures;
    const int gl_y = height - 1 - y;  // the rasterizer counts rows from the bottom, as GL

    // --- Find the fragment the pixel shows: the last that passed the depth test ---
    std::optional<Fragment> shown;
    std::vector<std::uint8_t> ambiguous(std::size_t(width) * height, 0);
    rasterize(scene, geometry, view, options, {x, gl_y, x, gl_y}, [&](const Fragment& f) { shown = f; },
              &ambiguous);
    if (!shown) return std::nullopt;
    const Fragment& f = *shown;

    ProbeResult r;
    r.x = x;
    r.y = y;
    r.near_edge = ambiguous[std::size_t(y) * width + x] != 0;
    r.object = f.object;
    r.part = f.part;
    r.triangle = f.triangle;
    r.depth = f.depth;
    r.view = view;
    r.position_world = f.interpolated.position_world;
    r.uv = f.interpolated.uv;
    r.weights = f.weights;
    r.lit = f.lit;
    r.texel = f.texel;
    r.color = f.color;
    for (int c = 0; c < 3; ++c) r.color8[c] = std::uint8_t(std::lround(f.color[c] * 255.0f));

    // --- The numbers, from the same inputs the rasterizer used ---
    const LightingInputs in = lighting_inputs(scene, view);
    const Material& material = geometry[f.object].parts[f.part].material;
    const glm::vec3 eye = scene.camera.eye;
    for (int i = 0; i < 3; ++i) {
        glm::vec3 n = f.corners[i].normal;
        if (!view.pitfalls.no_renormalize) n = glm::normalize(n);
        r.vertices[i] = evaluate(in, material, f.corners[i].position_world, n, eye);
    }
    switch (view.shading) {
        case ShadingMode::Flat:
            r.at_point = evaluate(in, material, f.face_centre, f.face_normal, eye);
            break;
        case ShadingMode::Gouraud:
            r.at_point = mix(r.vertices, r.weights);
            break;
        case ShadingMode::Phong: {
            glm::vec3 n = f.interpolated.normal;
            if (!view.pitfalls.no_renormalize) n = glm::normalize(n);
            r.at_point = evaluate(in, material, r.position_world, n, eye);
            break;
        }
    }
    return r;
}

}  // namespace lightlab
