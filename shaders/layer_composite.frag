#version 330 core
// A cached layer over the frame, pixel for pixel. Its colours are
// premultiplied by alpha (what drawing over transparent black with
// SRC_ALPHA, ONE_MINUS_SRC_ALPHA for colour and ONE, ONE_MINUS_SRC_ALPHA
// for alpha leaves), so blending with ONE, ONE_MINUS_SRC_ALPHA gives what
// drawing it straight into the frame would have. See src/gpu/layer_cache.hpp.
uniform sampler2D layer;
out vec4 colour;

void main() {
    colour = texelFetch(layer, ivec2(gl_FragCoord.xy), 0);
}
