// Phong shading, fragment stage, for many lights: phong.frag with the loop
// over this fragment's cluster's lights only (light_clusters.glsl). A program
// of its own, not a branch in phong.frag: llvmpipe runs both sides of a
// branch, so one shader with both loops would pay for both. Keep the rest
// in sync with phong.frag. (The false-colour views use phong.frag.)
#version 330 core
#include "lighting.glsl"
#include "light_clusters.glsl"
#include "output.glsl"

in vec3 vs_out_pos;
in vec3 vs_out_norm;
in vec2 vs_out_tex;
in vec4 vs_out_tangent;

uniform vec3 eye_world;
uniform sampler2D texImage;
// Lighting maps (white, white, black when absent; texture units 2 to 5).
uniform sampler2D diffuse_map;
uniform sampler2D specular_map;
uniform sampler2D emission_map;
uniform sampler2D normal_map;
// has_normal_map, has_diffuse_map, ...: switches.glsl (this part has the
// map, and for normal maps the view uses them); pitfall_no_renormalize:
// interpolated normals are shorter than 1.

out vec4 fs_out_col;

void main() {
    vec3 n = pitfall_no_renormalize ? vs_out_norm : normalize(vs_out_norm);
    if (has_normal_map) {
        // Tangent space (t, b, n) from the interpolated frame, t made perpendicular to n.
        vec3 t = normalize(vs_out_tangent.xyz - n * dot(n, vs_out_tangent.xyz));
        vec3 b = cross(n, t) * vs_out_tangent.w;
        vec3 m = texture(normal_map, vs_out_tex).xyz * 2.0 - 1.0;
        n = normalize(t * m.x + b * m.y + n * m.z);
    }
    // An absent map is white (emission: black), so skipping it changes nothing.
    surface_from_material();
    if (has_diffuse_map) surface_diffuse *= texture(diffuse_map, vs_out_tex).rgb;
    if (has_specular_map) surface_specular *= texture(specular_map, vs_out_tex).rgb;
    if (has_emission_map) surface_emission += texture(emission_map, vs_out_tex).rgb;
    vec3 color = shade_clustered(vs_out_pos, n, eye_world);
    vec3 texel = has_texture ? texture(texImage, vs_out_tex).rgb : vec3(1.0);
    fs_out_col = output_color(color * texel);
}
