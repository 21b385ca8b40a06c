// The generic checker: the student's images against the CPU reference, step
// by step, naming the known mistake whose reference matches where a step
// fails (`lightlab check`, docs/exercise.md); the checklist it gives: exercise/report.hpp.
// The student's images come from the GPU (gpu/student_program.hpp); the
// references from src/reference/rasterizer.hpp. No GL.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/report.hpp"
#include "exercise/student_files.hpp"
#include "reference/rasterizer.hpp"
#include "scene/geometry.hpp"
#include "scene/image.hpp"
#include "scene/image_compare.hpp"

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
// are in `scene`), drawn as `variant` says (`{}`: right); `geometry` built
// from scene.scene.
ReferenceImage render_exercise_reference(const ExerciseScene& scene, const std::vector<ObjectGeometry>& geometry,
                                         const ReferenceVariant& variant, int width, int height,
                                         TextureCache& textures);

// The CPU reference of an exercise's scenes, right or as a mistake draws
// them; geometry and textures made once.
class ReferenceRenders {
public:
    explicit ReferenceRenders(const Exercise& exercise);
    const ReferenceImage& correct(std::size_t scene);
    const ReferenceImage& with(std::size_t scene, std::size_t mistake);

private:
    ReferenceImage render(std::size_t scene, const ReferenceVariant& variant);
    const Exercise& exercise_;
    std::vector<std::vector<ObjectGeometry>> geometry_;
    TextureCache textures_;
    std::map<std::pair<std::size_t, std::ptrdiff_t>, ReferenceImage> images_;  // (scene, mistake or -1)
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

}  // namespace lightlab
