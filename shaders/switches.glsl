// The switches a view or a material sets: constants in the renderer's
// specialised programs, uniforms in the generic ones.
//
// Why constants: llvmpipe (and many GPUs) run both sides of a branch on a
// uniform, so a switch that is off still costs what it switches on (the
// shadow taps, the false-colour loop, the lighting maps, the sRGB curve).
// The renderer (program_defines() in src/gpu/program_variants.cpp;
// gpu/program_cache.cpp compiles them) builds one program per combination
// in use, on first use, with FIXED_SWITCHES and the FIXED_* values defined
// before this file; the generic programs (no FIXED_* defines) draw everything through uniforms and are the fallback if a
// specialised one fails to compile. The light count is never a constant:
// lights change without recompiling (lighting.glsl's loops run to
// light_ends).
// Included by lighting.glsl, transform.glsl and output.glsl; guarded.
#ifndef SWITCHES_GLSL
#define SWITCHES_GLSL

#ifdef FIXED_SWITCHES
#define terms FIXED_TERMS                                  // TERMS_*
#define specular_model FIXED_SPECULAR_MODEL                // SPECULAR_*
#define debug_view FIXED_DEBUG_VIEW                        // DEBUG_*
#define srgb_output FIXED_SRGB_OUTPUT
#define shadow_type FIXED_SHADOW_TYPE                      // LIGHT_* of the shadow light; -1 none
#define pitfall_specular_without_gate FIXED_PITFALL_GATE
#define pitfall_normal_with_world FIXED_PITFALL_WORLD
#define pitfall_normal_w1 FIXED_PITFALL_W1
#define pitfall_no_renormalize FIXED_PITFALL_RENORMALIZE
#define material_unlit FIXED_UNLIT
#define has_texture FIXED_HAS_TEXTURE                      // else the texture is white
#define has_diffuse_map FIXED_HAS_DIFFUSE_MAP              // else white
#define has_specular_map FIXED_HAS_SPECULAR_MAP            // else white
#define has_emission_map FIXED_HAS_EMISSION_MAP            // else black
#define has_normal_map FIXED_HAS_NORMAL_MAP                // and the view uses normal maps
#else
uniform int terms;
uniform int specular_model;
uniform int debug_view;
uniform bool srgb_output;
uniform int shadow_type;
uniform bool pitfall_specular_without_gate;
uniform bool pitfall_normal_with_world;
uniform bool pitfall_normal_w1;
uniform bool pitfall_no_renormalize;
uniform bool material_unlit;
// The generic programs always sample: an absent texture or map is bound as
// white (emission: black), which changes nothing.
#define has_texture true
#define has_diffuse_map true
#define has_specular_map true
#define has_emission_map true
uniform bool has_normal_map;
#endif

#endif
