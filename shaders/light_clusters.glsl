// Clustered light culling, the lookup side: which lights can reach this
// fragment. The CPU (src/lighting/light_culling.cpp) cuts the view into screen
// tiles x depth slices and lists, per cluster, the lights whose range touches
// it, in scene order; here a fragment finds its cluster and loops over that
// list only. Lights beyond their range contribute exactly 0 (range_window in
// lighting.glsl), so the result equals shade()'s loop over every light.
// Include after lighting.glsl. Keep in sync with LightClusters::cluster_of().
// CLUSTER_TILES_X, CLUSTER_TILES_Y, CLUSTER_SLICES: LightClusters' grid, from
// the program builder (shader_constant_defines(), src/gpu/program_variants.cpp).

// Texture buffers, or under ES 2D textures (gpu/texture_buffer.hpp): the
// lists a depth slice a row, the indices in rows of BUFFER_ROW texels.
#ifdef TEXTURE_BUFFERS
uniform usamplerBuffer cluster_lists;   // per cluster: offset, count into cluster_lights
uniform usamplerBuffer cluster_lights;  // light indices
uvec2 cluster_texel(ivec2 tile, int slice) {
    return texelFetch(cluster_lists, (slice * CLUSTER_TILES_Y + tile.y) * CLUSTER_TILES_X + tile.x).rg;
}
uint light_index_texel(int i) { return texelFetch(cluster_lights, i).r; }
#else
uniform usampler2D cluster_lists;
uniform usampler2D cluster_lights;
uvec2 cluster_texel(ivec2 tile, int slice) {
    return texelFetch(cluster_lists, ivec2(tile.y * CLUSTER_TILES_X + tile.x, slice), 0).rg;
}
uint light_index_texel(int i) {
    return texelFetch(cluster_lights, ivec2(i & (BUFFER_ROW - 1), i >> BUFFER_ROW_SHIFT), 0).r;  // i >= 0
}
#endif
uniform vec2 cluster_viewport_origin;   // pixels: gl_FragCoord of the viewport's corner
uniform vec2 cluster_tile_size;         // pixels per tile
uniform vec4 cluster_view_z;            // row 2 of the view matrix: z_view = dot(row, vec4(p, 1))
uniform vec2 cluster_depth;             // near, CLUSTER_SLICES / log(far / near)

// (offset, count) of this fragment's list; slices are exponential in depth.
ivec2 cluster_list(vec3 position_world) {
    ivec2 tile = ivec2(floor((gl_FragCoord.xy - cluster_viewport_origin) / cluster_tile_size));
    tile = clamp(tile, ivec2(0), ivec2(CLUSTER_TILES_X - 1, CLUSTER_TILES_Y - 1));
    float depth = -dot(cluster_view_z, vec4(position_world, 1.0));
    int slice = int(floor(log(max(depth, cluster_depth.x) / cluster_depth.x) * cluster_depth.y));
    slice = clamp(slice, 0, CLUSTER_SLICES - 1);
    return ivec2(cluster_texel(tile, slice));
}

// shade() of lighting.glsl with the point lights' loop over this cluster's
// list only. The lists hold point lights (the only kind with a range the
// CPU culls by), as indices from light_ends.x; spot and directional lights
// and the shadow light are looped over as in shade().
vec3 shade_clustered(vec3 position_world, vec3 n, vec3 eye_world) {
    if (material_unlit) return surface_emission;
    vec3 to_eye = normalize(eye_world - position_world);  // e: surface -> camera
    vec3 color = ambient_term() + surface_emission;
    if (terms == TERMS_A) return color;
    color += shadowed_contribution(position_world, n, to_eye);
    ivec2 list = cluster_list(position_world);
    if (has_point_lights)
        for (int k = 0; k < list.y; ++k) {
            int i = light_ends.x + int(light_index_texel(list.x + k));
            color += light_contribution(light_at(i), LIGHT_POINT, position_world, n, to_eye);
        }
    add_spot_and_directional(color, position_world, n, to_eye);
    return color;
}
