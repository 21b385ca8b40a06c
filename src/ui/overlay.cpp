// The overlays' line and triangle lists (see overlay.hpp).
#include "ui/overlay.hpp"

#include "reference/rasterizer.hpp"
#include "scene/shapes.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

namespace {

void add_line(OverlayGeometry& out, const glm::vec3& a, const glm::vec3& b, const glm::vec3& colour) {
    out.lines.push_back({a, colour});
    out.lines.push_back({b, colour});
}

// A unit vector perpendicular to `d` (unit).
glm::vec3 perpendicular(const glm::vec3& d) {
    glm::vec3 other = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return glm::normalize(glm::cross(d, other));
}

}  // namespace

void add_arrow(OverlayGeometry& out, const glm::vec3& from, const glm::vec3& to, const glm::vec3& colour) {
    glm::vec3 v = to - from;
    float length = glm::length(v);
    if (!(length > 0.0f) || !std::isfinite(length)) return;
    glm::vec3 d = v / length;
    float head = 0.2f * length;
    glm::vec3 base = to - d * head;
    add_line(out, from, base, colour);
    glm::vec3 u = perpendicular(d), w = glm::cross(d, u);
    const int kSides = 8;
    const float radius = 0.35f * head;
    for (int i = 0; i < kSides; ++i) {
        float a0 = 6.2831853f * i / kSides, a1 = 6.2831853f * (i + 1) / kSides;
        glm::vec3 p0 = base + radius * (std::cos(a0) * u + std::sin(a0) * w);
        glm::vec3 p1 = base + radius * (std::cos(a1) * u + std::sin(a1) * w);
        out.triangles.push_back({p0, colour});
        out.triangles.push_back({p1, colour});
        out.triangles.push_back({to, colour});
    }
}

OverlayGeometry build_overlay(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                              const ViewSettings& view, const OverlaySettings& settings,
                              const std::optional<ProbeResult>& probe) {
    OverlayGeometry out;

    // --- Per object: normals and wireframe, in world space as the vertex stage puts them ---
    if (settings.vertex_normals || settings.face_normals || settings.wireframe) {
        for (std::size_t oi = 0; oi < scene.objects.size() && oi < geometry.size(); ++oi) {
            const glm::mat4 world = scene.objects[oi].transform.world();
            const glm::mat4 world_it = normal_matrix(world);
            for (const Part& part : geometry[oi].parts) {
                std::vector<glm::vec3> p(part.mesh.vertices.size());
                for (std::size_t v = 0; v < p.size(); ++v)
                    p[v] = glm::vec3(world * glm::vec4(part.mesh.vertices[v].position, 1.0f));
                if (settings.vertex_normals)
                    for (std::size_t v = 0; v < p.size(); ++v) {
                        glm::vec3 n = normal_to_world(world, world_it, part.mesh.vertices[v].normal, view.pitfalls);
                        if (glm::dot(n, n) > 0.0f)
                            add_line(out, p[v], p[v] + glm::normalize(n) * settings.normal_length,
                                     settings.vertex_normal_colour);
                    }
                const auto& idx = part.mesh.indices;
                for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
                    const glm::vec3 &a = p[idx[t]], &b = p[idx[t + 1]], &c = p[idx[t + 2]];
                    if (settings.face_normals) {
                        glm::vec3 n = glm::cross(b - a, c - a);  // as flat.geom: counter-clockwise front
                        if (glm::dot(n, n) > 0.0f) {
                            glm::vec3 centre = (a + b + c) / 3.0f;
                            add_line(out, centre, centre + glm::normalize(n) * settings.normal_length,
                                     settings.face_normal_colour);
                        }
                    }
                    if (settings.wireframe) {
                        add_line(out, a, b, settings.wireframe_colour);
                        add_line(out, b, c, settings.wireframe_colour);
                        add_line(out, c, a, settings.wireframe_colour);
                    }
                }
            }
        }
    }

    // --- Lights ---
    if (settings.lights) {
        const Mesh ball = make_sphere(1.0f, 12, 6);
        for (const Light& light : scene.lights) {
            glm::vec3 colour = glm::clamp(light.diffuse, 0.0f, 1.0f);
            if (!light.enabled) colour *= 0.3f;  // switched off: dimmed, still findable
            if (light.type != LightType::Directional) {
                for (std::uint32_t i : ball.indices)
                    out.triangles.push_back(
                        {light.position + ball.vertices[i].position * settings.light_radius, colour});
            }
            if (light.type == LightType::Spot && glm::dot(light.direction, light.direction) > 0.0f) {
                // The outer cone: 16 lines from the light to a circle one arrow length along it.
                glm::vec3 d = glm::normalize(light.direction);
                glm::vec3 side = glm::normalize(glm::cross(d, std::abs(d.y) < 0.99f ? glm::vec3(0, 1, 0)
                                                                                   : glm::vec3(1, 0, 0)));
                glm::vec3 up = glm::cross(side, d);
                float h = settings.light_arrow_length;
                float r = h * std::tan(glm::radians(std::min(light.outer_cone_degrees, 85.0f)));
                glm::vec3 centre = light.position + d * h, previous{0.0f};
                for (int k = 0; k <= 16; ++k) {
                    float a = 6.2831853f * float(k) / 16.0f;
                    glm::vec3 rim = centre + (side * std::cos(a) + up * std::sin(a)) * r;
                    if (k < 16) add_line(out, light.position, rim, colour);
                    if (k > 0) add_line(out, previous, rim, colour);
                    previous = rim;
                }
            } else if (light.type == LightType::Directional && glm::dot(light.direction, light.direction) > 0.0f) {
                glm::vec3 d = glm::normalize(light.direction);
                glm::vec3 end = scene.camera.target - d * settings.light_arrow_length;
                add_arrow(out, end - d * settings.light_arrow_length, end, colour);
            }
        }
    }

    // --- The probe's vectors at the point its equation was evaluated ---
    if (settings.probe_arrows && probe) {
        const ProbeEvaluation& e = probe->at_point;
        const glm::vec3 o = e.position_world;
        const float L = settings.arrow_length;
        add_arrow(out, o, o + e.normal * L, kArrowNormal);
        add_arrow(out, o, o + e.to_eye * L, kArrowToEye);
        for (const ProbeLight& l : e.lights) {
            add_arrow(out, o, o + l.terms.to_light * L, kArrowToLight);
            if (glm::dot(l.terms.mirror, l.terms.mirror) > 0.0f)  // computed only where specular is
                add_arrow(out, o, o + l.terms.mirror * L, kArrowMirror);
        }
    }
    return out;
}

}  // namespace lightlab
