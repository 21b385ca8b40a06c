// Shared by the GL tests: one headless EGL context per test process, a
// renderer, and image comparison against the CPU reference that writes the
// actual, expected and diff PNGs on failure (into build/test-out/).
#pragma once

#include "app/data_dir.hpp"
#include "app/render_job.hpp"
#include "gpu/renderer.hpp"
#include "platform/egl_context.hpp"
#include "reference/rasterizer.hpp"
#include "scene/asset_cache.hpp"
#include "scene/geometry.hpp"
#include "scene/image.hpp"
#include "scene/image_compare.hpp"
#include "scene/scene.hpp"

#include "../cpu/cpu_test_support.hpp"  // TempDir, read_file, expect_near, enum_param_name, ...

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lightlab::test {

// The context and renderer live for the whole test process; every GL error
// reported through KHR_debug fails the test that caused it.
class GlTest : public ::testing::Test {
protected:
    static void SetUpTestSuite();
    void TearDown() override;
    static HeadlessContext& context();
    static Renderer& renderer();
    static AssetCache& assets();  // the files the renderers upload, read once per process
};

// assets().update(scene), then `r` (default: the shared renderer) synced
// from it: the warnings of both. Throws GeometryError as update() does.
std::vector<std::string> sync_scene(Renderer& r, const Scene& scene);
std::vector<std::string> sync_scene(const Scene& scene);

// The one image comparison (scene/image_compare.hpp): per pixel the largest
// |R|,|G|,|B| difference in levels, its mean, p99, max and counts over a
// threshold (over(), over_fraction()), over pixels where `mask` is non-zero
// (mask empty: all pixels). Images of different sizes fail the test.
using DiffStats = ImageDifference;
DiffStats diff_images(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask);

// Write actual/expected/diff images for the current test (the diff is the
// per-pixel difference scaled x16, masked-out pixels dark blue).
void write_failure_images(const std::string& name, const Image& actual, const Image& expected,
                          const std::vector<std::uint8_t>& mask);

// Render a scene on the GPU with exactly one sample per pixel, and with the
// CPU reference; sync()s the renderer.
struct Rendered {
    Image gpu;
    ReferenceImage ref;
};
Rendered render_both(const Scene& scene, const ViewSettings& view, int width, int height);

// The pixels to compare: where the reference covers the pixel centre and no
// triangle edge passes within the reference's edge margin (the GPU may pick
// the neighbouring triangle there), plus uncovered background pixels away
// from edges.
std::vector<std::uint8_t> comparable_mask(const ReferenceImage& ref);

// How close the GPU must be to the CPU reference, in 8-bit levels (the
// largest of R, G, B per pixel), over comparable_mask(). The default: both
// evaluate float32 equations, but the GPU's pow/normalize/interpolation round
// differently now and then (docs/testing.md).
struct Tolerance {
    double mean = 0.1;
    int max = 2;
    double over1 = 0.01;  // share of pixels more than 1 level off
};

// Textured surfaces: llvmpipe computes bilinear weights in 8-bit fixed
// point, so a step of D levels between neighbouring texels is off by up to
// D/256 levels (about 0.7 for steps of 180), and many pixels round the other way.
constexpr Tolerance kTextured{0.6, 2, 0.5};

// Compare the GPU image with the reference; on failure write the images.
void expect_matches_reference(const Rendered& r, const std::string& name, Tolerance tol = {});

// Small scenes for the tests.
Scene sphere_scene(LightType light_type, int slices = 48, int stacks = 24);
Scene plane_scene(int subdivisions);
// sphere_scene(Point, 24, 12) and a dimmer directional light, so the
// false-colour views show the larger factor of the two.
Scene two_light_sphere();

// Write `img` as build/test-out/<name> (a texture a test scene reads); returns the path.
std::string save_test_png(const Image& img, const std::string& name);
std::string test_name();  // "Suite.Name" of the running test, for file names

}  // namespace lightlab::test
