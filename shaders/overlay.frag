// Overlays, fragment stage: the vertex's colour, unlit.
#version 330 core

in vec3 vs_out_col;

out vec4 fs_out_col;

void main() {
    fs_out_col = vec4(vs_out_col, 1.0);
}
