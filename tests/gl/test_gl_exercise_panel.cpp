// The exercise window's panel (app/exercise_panel) in a headless Dear
// ImGui, as tests/gl/test_gl_ui_panels.cpp draws the main window's: a
// report with a warning, a waiting step and a step not applicable, read
// back through ImGui's text log. A waiting or not-applicable step is
// "[--]", never a tick or a cross; the warnings come before the checklist;
// the labels are in the chosen language.
#include "gl_test_support.hpp"

#include "app/exercise_panel.hpp"
#include "exercise/exercise.hpp"
#include "gpu/framebuffer.hpp"
#include "ui/strings.hpp"
#include "ui/ui_font.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <functional>

using namespace lightlab;
using namespace lightlab::test;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t count(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

class GlExercisePanel : public GlTest {
protected:
    void SetUp() override {
        context_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.LogFilename = nullptr;
        io.DisplaySize = ImVec2(1024, 768);
        io.DeltaTime = 1.0f / 60.0f;
        std::string error;
        ASSERT_NE(load_ui_font(16.0f, &error), nullptr) << error;
        ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
        exercise_ = load_exercise_file(std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/exercises/lights.json");
        ASSERT_GE(exercise_.steps.size(), 4u);
        // Planted: one tick, one cross, one waiting, one not applicable, the rest ticks; one warning.
        for (const ExerciseStep& step : exercise_.steps) {
            StepResult s;
            s.id = step.id;
            s.passed = true;
            report_.steps.push_back(s);
        }
        report_.steps[1].passed = false;
        report_.steps[1].diff.x = 40, report_.steps[1].diff.y = 60, report_.steps[1].diff.max = 90;
        report_.steps[2].passed = false;
        report_.steps[2].waiting_for = exercise_.steps[1].id;
        report_.steps[3].passed = false;
        report_.steps[3].not_applicable = "a vec3 light_pos is a point light only";
        report_.warnings.push_back({"lights.frag", 7, "uniform 'light_colour' is never set by LightLab"});
        state_.report = &report_;
    }
    void TearDown() override {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui::DestroyContext(context_);
        GlTest::TearDown();
    }

    // One frame of the panel; the text it showed.
    std::string frame(Language language) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        // The panel's End() finishes a log begun before it (ImGui ends logging
        // with a window): logged "to the clipboard", which is ours here.
        std::string text;
        ImGuiIO& io = ImGui::GetIO();
        io.ClipboardUserData = &text;
        io.SetClipboardTextFn = [](void* to, const char* logged) { static_cast<std::string*>(to)->append(logged); };
        ImGui::LogToClipboard();
        ExerciseScene shown = exercise_.scenes[0];
        draw_exercise_panel(exercise_, language, state_, shown, nullptr, 380.0f, 768.0f);
        ImGui::LogFinish();  // nothing more: the panel's End() finished it
        ImGui::Render();
        Framebuffer target(1024, 768, 0);  // surfaceless EGL: no default framebuffer
        target.bind();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return text;
    }

    ImGuiContext* context_ = nullptr;
    Exercise exercise_;
    CheckReport report_;
    ExercisePanelState state_;
};

}  // namespace

TEST_F(GlExercisePanel, WaitingAndNotApplicableAreNeitherTickNorCross) {
    const std::string text = frame(Language::English);
    EXPECT_EQ(count(text, "[XX]"), 1u) << text;
    EXPECT_EQ(count(text, "[--]"), 2u) << text;
    EXPECT_EQ(count(text, "[ok]"), exercise_.steps.size() - 3) << text;
    // Each mark on its step's row, in the checklist's order.
    const std::size_t cross = text.find("[XX]"), waiting = text.find("[--]");
    EXPECT_TRUE(contains(text.substr(cross), exercise_.steps[1].title.en)) << text;
    EXPECT_LT(cross, waiting);
    EXPECT_TRUE(contains(text.substr(waiting), exercise_.steps[2].title.en)) << text;
    // Not selected: no message under the rows.
    EXPECT_FALSE(contains(text, "not judged yet")) << text;
}

TEST_F(GlExercisePanel, ASelectedWaitingStepSaysWhatItWaitsFor) {
    state_.selected_step = exercise_.steps[2].id;
    std::string text = frame(Language::English);
    EXPECT_TRUE(contains(text, step_message(exercise_, report_.steps[2], Language::English))) << text;
    state_.selected_step = exercise_.steps[3].id;
    text = frame(Language::Hungarian);
    EXPECT_TRUE(contains(text, step_message(exercise_, report_.steps[3], Language::Hungarian))) << text;
    EXPECT_TRUE(contains(text, "nem értékelhető")) << text;
}

TEST_F(GlExercisePanel, WarningsComeAboveTheChecklist) {
    const std::string text = frame(Language::English);
    const std::size_t warning = text.find("lights.frag:7: uniform 'light_colour' is never set by LightLab");
    ASSERT_NE(warning, std::string::npos) << text;
    EXPECT_TRUE(contains(text, "Warnings")) << text;
    EXPECT_LT(warning, text.find("[ok]")) << text;
    report_.warnings.clear();
    EXPECT_FALSE(contains(frame(Language::English), "Warnings"));
}

TEST_F(GlExercisePanel, LabelsInTheChosenLanguage) {
    state_.status = ExerciseStatus{StringId::ExerciseReloaded, ""};
    const std::string en = frame(Language::English);
    for (const char* label : {"shaders reloaded", "light position", "reset camera and light", "Warnings", "scene"})
        EXPECT_TRUE(contains(en, label)) << label << "\n" << en;
    const std::string hu = frame(Language::Hungarian);
    for (const char* label : {"a shaderek újratöltve", "fényforrás helye", "kamera és fényforrás visszaállítása",
                              "Figyelmeztetések", "jelenet", exercise_.steps[1].title.hu.c_str()})
        EXPECT_TRUE(contains(hu, label)) << label << "\n" << hu;
    for (const char* english : {"shaders reloaded", "light position", "reset camera", "Warnings", "drag the views"})
        EXPECT_FALSE(contains(hu, english)) << english << "\n" << hu;
}
