// The surface at a Phong fragment, shared by phong.frag and
// phong_clustered.frag: the interpolated normal (re-normalized, bent by
// the normal map) and the material varied by the lighting maps. Keep in
// sync with the lighting-maps step of rasterize() in
// src/reference/rasterizer.cpp.

in vec3 vs_out_pos;
in vec3 vs_out_norm;
in vec2 vs_out_tex;
in vec4 vs_out_tangent;

uniform vec3 eye_world;
uniform sampler2D texImage;
// Lighting maps (white, white, black when absent; their texture units are
// set by src/gpu/program_cache.cpp).
uniform sampler2D diffuse_map;
uniform sampler2D specular_map;
uniform sampler2D emission_map;
uniform sampler2D normal_map;
// has_normal_map, has_diffuse_map, ...: switches.glsl (this part has the
// map, and for normal maps the view uses them); pitfall_no_renormalize:
// interpolated normals are shorter than 1.

// Sets surface_diffuse, surface_specular and surface_emission
// (lighting.glsl) and returns the normal to shade with.
vec3 phong_surface() {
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
    return n;
}
