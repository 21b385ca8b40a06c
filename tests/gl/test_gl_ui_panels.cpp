// The probe and overlay panels and the UI font, in a headless Dear ImGui:
// a context with our own display size and time step, the OpenGL3 backend in
// the EGL context, frames drawn into an offscreen framebuffer. What a panel
// shows is read back through ImGui's text log; clicks are fed as mouse state.
#include "gl_test_support.hpp"

#include "gpu/framebuffer.hpp"
#include "ui/overlay_panel.hpp"
#include "ui/probe_panel.hpp"
#include "ui/strings.hpp"
#include "ui/ui_font.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui_internal.h>

#include <functional>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlUiPanels : public GlTest {
protected:
    void SetUp() override {
        set_language(Language::English);
        context_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;  // no imgui.ini from a test
        io.LogFilename = nullptr;
        io.DisplaySize = ImVec2(kW, kH);
        io.DeltaTime = 1.0f / 60.0f;
        std::string error;
        font_ = load_ui_font(16.0f, &error);
        ASSERT_NE(font_, nullptr) << error;
        ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
    }
    void TearDown() override {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui::DestroyContext(context_);
        set_language(Language::English);
        GlTest::TearDown();
    }

    // One frame with `body` inside a window; returns the text it showed.
    std::string frame(const std::function<void()>& body) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(kW, kH));
        ImGui::Begin("panel");
        ImGui::LogToBuffer();
        body();
        std::string text = GImGui->LogBuffer.c_str();
        ImGui::LogFinish();
        ImGui::End();
        ImGui::Render();
        Framebuffer target(kW, kH, 0);
        target.bind();
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        image_ = target.read_rgb();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return text;
    }

    static constexpr int kW = 700, kH = 1000;
    ImGuiContext* context_ = nullptr;
    ImFont* font_ = nullptr;
    Image image_;
};

// The plane whose centre has known numbers (tests/cpu/test_probe.cpp).
std::optional<ProbeResult> plane_probe(ShadingMode mode) {
    Scene scene = plane_scene(3);
    scene.lights[0].position = {0.0f, 1.0f, 0.0f};
    ViewSettings view = ViewSettings::from_scene(scene);
    view.shading = mode;
    std::vector<ObjectGeometry> geometry;
    for (const Object& o : scene.objects) geometry.push_back(build_geometry(scene, o));
    return probe_pixel(scene, geometry, view, 65, 65, 32, 32);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_F(GlUiPanels, FontHasTheHungarianLetters) {
    ImGui::GetIO().Fonts->Build();
    for (ImWchar c : {0x0151, 0x0171, 0x0150, 0x0170, 0x00E1, 0x00E9})  // ő ű Ő Ű á é
        EXPECT_NE(font_->FindGlyphNoFallback(c), nullptr) << "U+" << std::hex << c;
    // ImGui's own font has no ő: the ranges are what make the difference.
    ImFont* builtin = ImGui::GetIO().Fonts->AddFontDefault();
    ImGui::GetIO().Fonts->Build();
    EXPECT_EQ(builtin->FindGlyphNoFallback(0x0151), nullptr);

    std::string error;
    EXPECT_EQ(load_ui_font(16.0f, &error, "/nonexistent/DejaVuSans.ttf"), nullptr);
    EXPECT_TRUE(contains(error, "/nonexistent/DejaVuSans.ttf")) << error;
    EXPECT_TRUE(contains(error, "fonts-dejavu-core")) << error;
}

TEST_F(GlUiPanels, ProbePanelShowsTheNumbersAndTheGpuPixel) {
    auto probe = plane_probe(ShadingMode::Phong);
    ASSERT_TRUE(probe);
    Rgb8 gpu{probe->color8[0], probe->color8[1], std::uint8_t(probe->color8[2] - 1)};
    std::string text = frame([&] { draw_probe_panel(probe, gpu); });
    EXPECT_TRUE(contains(text, "World position")) << text;
    EXPECT_TRUE(contains(text, tr(StringId::EvaluatedPhong))) << text;
    EXPECT_TRUE(contains(text, "(0.0000, 1.0000, 0.0000)")) << "n and toLight: " << text;
    EXPECT_TRUE(contains(text, "0.0000, 0.7071, 0.7071")) << "e: " << text;
    EXPECT_TRUE(contains(text, "r, the mirror direction")) << text;
    char final8[48];
    std::snprintf(final8, sizeof final8, "(%d, %d, %d)", gpu[0], gpu[1], gpu[2]);
    EXPECT_TRUE(contains(text, final8)) << "the GPU pixel: " << text;
    EXPECT_TRUE(contains(text, "Difference (levels)")) << text;

    int lit = 0;  // the backend really drew the panel
    for (std::size_t i = 0; i < image_.pixels.size(); ++i) lit += image_.pixels[i] > 100;
    EXPECT_GT(lit, 2000);
}

TEST_F(GlUiPanels, ProbePanelGouraudShowsVertexValuesAndHungarian) {
    auto probe = plane_probe(ShadingMode::Gouraud);
    ASSERT_TRUE(probe);
    set_language(Language::Hungarian);
    std::string text = frame([&] { draw_probe_panel(probe, std::nullopt); });
    EXPECT_TRUE(contains(text, "Világkoordináták")) << text;
    EXPECT_TRUE(contains(text, "Értékek a csúcsokban")) << text;
    EXPECT_TRUE(contains(text, "Interpolációs súlyok")) << text;
    EXPECT_TRUE(contains(text, "Fényforrás 0: Pont fényforrás")) << text;
    EXPECT_FALSE(contains(text, "GPU-pixel")) << "no GPU pixel given";

    std::string none = frame([&] { draw_probe_panel(std::nullopt, std::nullopt, /*probed_background=*/true); });
    EXPECT_TRUE(contains(none, "Háttér")) << none;
}

TEST_F(GlUiPanels, OverlayPanelTogglesAndSwitchesLanguage) {
    OverlaySettings settings;
    DebugView false_colour = DebugView::Shaded;
    ImVec2 first;  // the first checkbox's top-left: where the panel starts
    std::string text = frame([&] {
        first = ImGui::GetCursorScreenPos();
        EXPECT_FALSE(draw_overlay_panel(settings, false_colour));
    });
    EXPECT_TRUE(contains(text, "Vertex normals")) << text;
    EXPECT_TRUE(contains(text, "Wireframe (F1)")) << text;

    // Click the first checkbox: press in one frame, release in the next.
    ImGuiIO& io = ImGui::GetIO();
    float h = ImGui::GetFrameHeight();
    io.MousePos = ImVec2(first.x + h / 2, first.y + h / 2);
    bool changed = false;
    io.MouseDown[0] = true;
    frame([&] { changed |= draw_overlay_panel(settings, false_colour); });
    io.MouseDown[0] = false;
    frame([&] { changed |= draw_overlay_panel(settings, false_colour); });
    EXPECT_TRUE(changed);
    EXPECT_TRUE(settings.vertex_normals) << "the click toggled vertex normals";
    EXPECT_FALSE(settings.face_normals);

    set_language(Language::Hungarian);
    io.MousePos = ImVec2(-1, -1);
    std::string hu = frame([&] { draw_overlay_panel(settings, false_colour); });
    EXPECT_TRUE(contains(hu, "Csúcsnormálisok")) << hu;
    EXPECT_TRUE(contains(hu, "Drótváz")) << hu;
    EXPECT_TRUE(contains(hu, "Hamisszínes nézet")) << hu;
}
