// The window's UI through its cached layer (src/app/ui_layer.hpp): a frame
// whose draw data repeats the last one is composited from the layer, and
// must look like the UI drawn straight into the frame; a changed frame is
// drawn straight in. A headless Dear ImGui, as in test_gl_ui_panels.cpp.
#include "gl_test_support.hpp"

#include "app/ui_layer.hpp"
#include "gpu/framebuffer.hpp"
#include "ui/ui_font.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdlib>
#include <string>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlUiLayer : public GlTest {
protected:
    void SetUp() override {
        context_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.LogFilename = nullptr;
        io.DisplaySize = ImVec2(kW, kH);
        io.DeltaTime = 1.0f / 60.0f;
        std::string error;
        ASSERT_NE(load_ui_font(16.0f, &error), nullptr) << error;
        ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
    }
    void TearDown() override {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui::DestroyContext(context_);
        GlTest::TearDown();
    }

    // A panel at the left and a small window over the "view" at the right,
    // as the LightLab window has, semi-transparent widgets included.
    void build(const std::string& label) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(120, kH));
        ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoBackground);
        ImGui::Text("%s", label.c_str());
        ImGui::Button("a button");
        float v = 0.3f;
        ImGui::SliderFloat("s", &v, 0.0f, 1.0f);
        ImGui::End();
        ImGui::SetNextWindowPos(ImVec2(180, 10));
        ImGui::SetNextWindowSize(ImVec2(100, 40));
        ImGui::SetNextWindowBgAlpha(0.5f);
        ImGui::Begin("over the view");
        ImGui::Text("probe");
        ImGui::End();
        ImGui::Render();
    }
    // New windows take a few frames to settle (appearing, sizing): after
    // these the same code gives the same draw data.
    void settle(const std::string& label) {
        for (int i = 0; i < 4; ++i) build(label);
    }
    // What the frame looks like with the UI drawn by `draw` over a
    // background of two colours (panel strip, view).
    template <class Draw>
    Image frame(Draw draw) {
        Framebuffer target(kW, kH, 0);
        target.bind();
        glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_SCISSOR_TEST);
        glScissor(120, 0, kW - 120, kH);
        glClearColor(0.2f, 0.4f, 0.8f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        draw();
        Image img = target.read_rgb();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return img;
    }

    static constexpr int kW = 300, kH = 200;
    ImGuiContext* context_ = nullptr;
};

}  // namespace

TEST_F(GlUiLayer, ARepeatedFrameIsCompositedAndLooksDrawnStraightIn) {
    UiLayer layer(shader_dir());
    settle("first");
    Image direct = frame([] { ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData()); });
    Image one = frame([&] { layer.draw(ImGui::GetDrawData(), kW, kH); });
    EXPECT_EQ(layer.stats().direct, 1);
    EXPECT_EQ(diff_images(direct, one, {}).max, 0) << "a new frame is drawn straight in";

    build("first");
    Image two = frame([&] { layer.draw(ImGui::GetDrawData(), kW, kH); });
    EXPECT_EQ(layer.stats().redrawn, 1) << "the repeat is drawn into the layer";
    build("first");
    Image three = frame([&] { layer.draw(ImGui::GetDrawData(), kW, kH); });
    EXPECT_EQ(layer.stats().reused, 1) << "and then only composited";
    // Premultiplied alpha rounds once more than drawing straight in: at
    // most one level apart, anywhere (the semi-transparent window too).
    for (const Image* img : {&two, &three}) {
        DiffStats d = diff_images(direct, *img, {});
        EXPECT_LE(d.max, 1);
        EXPECT_LT(d.mean, 0.1);
        if (d.max > 1) write_failure_images(test_name(), *img, direct, {});
    }
    // Two windows, two rectangles: the view between them is not copied.
    ASSERT_EQ(layer.rects().size(), 2u);
    EXPECT_LE(layer.rects()[0].width + layer.rects()[1].width, 240);

    settle("second");  // a change: straight in again, and it shows
    Image changed = frame([&] { layer.draw(ImGui::GetDrawData(), kW, kH); });
    EXPECT_EQ(layer.stats().direct, 2);
    EXPECT_GT(diff_images(direct, changed, {}).max, 50);
    layer.invalidate();
    build("second");
    frame([&] { layer.draw(ImGui::GetDrawData(), kW, kH); });
    EXPECT_EQ(layer.stats().direct, 3) << "invalidate(): the next frame is new whatever its data";
}

TEST_F(GlUiLayer, DrawOutsideCompositesOnlyWhatLiesOverTheViews) {
    UiLayer layer(shader_dir());
    settle("same");
    layer.prepare(ImGui::GetDrawData(), kW, kH);
    build("same");
    ASSERT_TRUE(layer.prepare(ImGui::GetDrawData(), kW, kH));
    Image direct = frame([] { ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData()); });
    Image kept = frame([&] { layer.draw_outside({0, 0, 120, kH}); });
    EXPECT_EQ(layer.stats().kept, 1);
    // The panel strip is left as it was (the background only)...
    std::vector<std::uint8_t> panel(std::size_t(kW) * kH), view(panel.size());
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) (x < 120 ? panel : view)[std::size_t(y) * kW + x] = 1;
    const int panel_changed = diff_images(direct, kept, panel).over(1);  // one level: premultiplied alpha's rounding
    const int view_changed = diff_images(direct, kept, view).over(1);
    EXPECT_GT(panel_changed, 200) << "the panel's widgets are not drawn";
    EXPECT_EQ(view_changed, 0) << "the window over the view is";
}

TEST(UiLayerRects, OverlappingAndTouchingRectanglesMerge) {
    std::vector<PixelRect> r{{0, 0, 10, 10}, {50, 50, 5, 5}, {8, 8, 10, 10}, {18, 0, 2, 2}};
    merge_overlapping(r);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].x, 0);
    EXPECT_EQ(r[0].y, 0);
    EXPECT_EQ(r[0].width, 20);
    EXPECT_EQ(r[0].height, 18);
    EXPECT_EQ(r[1].x, 50);
}
