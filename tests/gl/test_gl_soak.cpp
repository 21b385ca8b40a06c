// Soak test: thousands of small frames while objects, textures and models
// are added, removed and reloaded through Renderer::sync. Resident memory
// must stay flat (bounded growth after a warm-up), and under `make
// test-asan` LeakSanitizer checks that nothing leaks at exit.
#include "gl_test_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>

using namespace lightlab;
using namespace lightlab::test;

namespace {

std::string data(const std::string& rel) { return std::string(LIGHTLAB_TEST_DATA) + "/" + rel; }

// Resident set size in bytes, from /proc/self/statm (second field, pages).
long long resident_bytes() {
    std::ifstream statm("/proc/self/statm");
    long long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * sysconf(_SC_PAGESIZE);
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;  // ASan's quarantine holds freed memory: RSS is not flat by design
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

class GlSoak : public GlTest {};

TEST_F(GlSoak, ThousandsOfFramesWithChangingObjectsKeepMemoryFlat) {
    const char* models[] = {"models/cube.obj", "models/two_parts.obj", "models/tetra_binary.ply",
                            "models/two_triangles.glb", "models/cylinder.obj"};
    const char* textures[] = {"textures/checker.png", "textures/checker.jpg", "textures/grey.png",
                              "textures/npot.png", "textures/nosuch.png"};
    // Fewer under ASan (about 20x slower per frame) to stay within a minute.
    const int kFrames = kAsan ? 1500 : 3000, kWarmUp = 500;
    Scene s = sphere_scene(LightType::Point, 16, 8);
    long long warm = 0, peak = 0;
    std::size_t warnings = 0;
    for (int frame = 0; frame < kFrames; ++frame) {
        // --- Change the scene every few frames ---
        if (frame % 5 == 0) {
            const int step = frame / 5;
            if (s.objects.size() < 6) {  // add: a model or a textured shape
                Object o;
                if (step % 2 == 0) {
                    o.shape = ShapeKind::Mesh;
                    o.params.mesh = data(models[step % 5]);
                    o.params.fit = step % 4 == 0;
                } else {
                    o.shape = step % 3 == 0 ? ShapeKind::Cube : ShapeKind::Torus;
                    o.has_material = true;
                    o.material.texture = data(textures[step % 5]);
                }
                o.transform.translate = {float(step % 3) - 1.0f, 0.0f, 0.0f};
                s.objects.push_back(o);
            } else {  // remove one from the middle (the others shift: reloaded)
                s.objects.erase(s.objects.begin() + 1 + step % 4);
            }
            if (step % 7 == 0 && s.objects.size() > 1 && s.objects[1].shape == ShapeKind::Mesh)
                s.objects[1].params.fit = !s.objects[1].params.fit;  // same file, new key: reloaded
            warnings += sync_scene(s).size();
        }
        // --- Draw one small frame (a fresh framebuffer each time) ---
        Image img = render_view(renderer(), s, ViewSettings::from_scene(s), 24, 24, frame % 2 ? 0 : 4);
        ASSERT_EQ(img.width, 24);
        if (frame == kWarmUp) warm = resident_bytes();
        if (frame > kWarmUp) peak = std::max(peak, resident_bytes());
    }
    EXPECT_GT(warnings, 0u) << "the missing texture was reported";
    const long long growth = peak - warm;
    std::printf("soak: %d frames, RSS after warm-up %.1f MiB, peak %.1f MiB, growth %.2f MiB\n", kFrames,
                warm / 1048576.0, peak / 1048576.0, growth / 1048576.0);
    // Under ASan the quarantine keeps freed memory, so RSS is not flat by
    // design; LeakSanitizer checks this test at exit instead.
    if (!kAsan) {
        EXPECT_LT(growth, 8ll << 20) << "resident memory grew by " << growth / 1048576.0 << " MiB after warm-up";
    }
}

}  // namespace
