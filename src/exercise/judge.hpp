// The generic checker: the student's images against the CPU reference, step
// by step, naming the known mistake whose reference matches where a step
// fails; the checklist as text and as JSON (`lightlab check`, docs/exercise.md).
// The student's images come from the GPU (gpu/student_program.hpp); the
// references from src/reference/rasterizer.hpp. No GL.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/student_files.hpp"
#include "reference/rasterizer.hpp"
#include "scene/geometry.hpp"
#include "scene/image.hpp"
#include "scene/image_compare.hpp"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

// A student's image against a reference is compared by compare_images()
// (scene/image_compare.hpp) over judged_pixels(): within the tolerance when
// its mean is below the tolerance's mean and its max at most the tolerance's.
bool within(const ImageDifference& d, const ImageTolerance& t);

// The pixels judged: covered by the reference and no triangle edge within
// its edge margin (GPU and CPU may pick the neighbouring triangle there).
std::vector<std::uint8_t> judged_pixels(const ReferenceImage& ref);

// The difference as a heat map (black equal, through red and yellow to
// white at 64 levels and more); pixels outside the mask dark blue.
Image difference_heat_map(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask);

// The CPU reference of one exercise scene (its camera and light as they
// are in `scene`), with `pitfalls`; `geometry` built from scene.scene.
ReferenceImage render_exercise_reference(const ExerciseScene& scene, const std::vector<ObjectGeometry>& geometry,
                                         const Pitfalls& pitfalls, int width, int height, TextureCache& textures);

// The CPU reference of an exercise's scenes, right or with a mistake's
// pitfalls; geometry and textures made once.
class ReferenceRenders {
public:
    explicit ReferenceRenders(const Exercise& exercise);
    const ReferenceImage& correct(std::size_t scene);
    const ReferenceImage& with(std::size_t scene, std::size_t mistake);

private:
    ReferenceImage render(std::size_t scene, const Pitfalls& pitfalls);
    const Exercise& exercise_;
    std::vector<std::vector<ObjectGeometry>> geometry_;
    TextureCache textures_;
    std::map<std::pair<std::size_t, std::ptrdiff_t>, ReferenceImage> images_;  // (scene, mistake or -1)
};

struct StepResult {
    std::string id;
    bool passed = false;
    ImageDifference diff;              // in the worst scene
    std::size_t scene = 0;             // that scene (into Exercise::scenes)
    std::vector<std::size_t> mistakes;  // matching mistakes (into Exercise::mistakes)
    std::string failure;               // set when the step could not be judged (compile, timeout)
};

struct CheckReport {
    bool compiled = true;
    std::vector<ShaderMessage> log;  // the compile log (errors; empty when it built)
    bool finished = true;            // false: the shaders did not finish in time
    std::vector<StepResult> steps;
    bool passed() const;
};

// Judge every step: `student[i]` is the student's image of exercise.scenes[i].
// A scene's picture passes when it is within the tolerance of the CPU
// reference, or of `solution[i]`: the exercise's own solution drawn by the
// same GPU (gpu/student_program.hpp), where there is one. GPUs rasterize
// and round differently (SwiftShader snaps vertices to 1/16 pixel, llvmpipe
// to 1/256; pow and normalize differ by an ulp or more), so a correct
// shader can miss the CPU reference by a few levels on a student's laptop;
// it cannot then also miss the solution that the same GPU drew, while a
// mistake still differs from both by far more (docs/exercise.md).
CheckReport judge_exercise(const Exercise& exercise, const std::vector<Image>& student, ReferenceRenders& refs,
                           const std::vector<Image>& solution = {});
// Every step failed for one reason: the shaders did not build / finish.
CheckReport compile_failure_report(const Exercise& exercise, std::vector<ShaderMessage> log);
CheckReport unfinished_report(const Exercise& exercise, const std::string& reason);

// One step's sentence for the report and the JSON.
std::string step_message(const Exercise& exercise, const StepResult& step, Language language);

// {"passed", "compile": {"ok", "log": [...]}, "steps": [...]}: issue 12's format.
std::string report_json(const Exercise& exercise, const CheckReport& report);
// report_json read back (the exercise window reads its child's check so):
// the steps' scenes and mistakes found by name in `exercise`, so that
// step_message() can say them in the window's language. Throws
// ExerciseError, one line, for text that is not such a report.
CheckReport read_report_json(const Exercise& exercise, const nlohmann::json& report);
// What a new report says against the one before: "world_normal now
// passes", "ambient now fails", by step id, in the steps' order.
std::vector<std::string> report_changes(const CheckReport& before, const CheckReport& after);
// The checklist, one line per step and its message under a failed one.
std::string report_text(const Exercise& exercise, const CheckReport& report, Language language);

}  // namespace lightlab
