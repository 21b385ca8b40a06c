// The generic checker: the student's images against the CPU reference, step
// by step, naming the known mistake whose reference matches where a step
// fails (`lightlab check`, docs/exercise.md); the checklist it gives: exercise/report.hpp.
// The student's images come from the GPU (gpu/student_program.hpp); the
// references from src/reference/rasterizer.hpp. No GL.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/report.hpp"
#include "exercise/stage_pictures.hpp"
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

// The CPU reference of one exercise scene's vertex outputs: the world
// position or the normal the sheet's vertex shader gives (with the vertex
// pitfalls of `pitfalls`), interpolated at each pixel centre, as the
// picture encode_output() makes of them (exercise/stage_pictures.hpp).
ReferenceImage render_exercise_outputs(const ExerciseScene& scene, const std::vector<ObjectGeometry>& geometry,
                                       PictureKind kind, const Pitfalls& pitfalls, int width, int height,
                                       TextureCache& textures);

// The CPU reference of an exercise's pictures, right or as a mistake draws
// them; geometry and textures made once. correct(scene) and
// with(scene, mistake): the colour picture (Fragment and Together alike).
class ReferenceRenders {
public:
    explicit ReferenceRenders(const Exercise& exercise);
    const ReferenceImage& correct(std::size_t scene) { return correct({PictureKind::Fragment, scene}); }
    const ReferenceImage& with(std::size_t scene, std::size_t mistake) { return with({PictureKind::Fragment, scene}, mistake); }
    const ReferenceImage& correct(const PictureKey& picture);
    // `alternative`: the mistake's "or" picture (ExerciseMistake::alternative, which it must have).
    const ReferenceImage& with(const PictureKey& picture, std::size_t mistake, bool alternative = false);

private:
    ReferenceImage render(const PictureKey& picture, const ReferenceVariant& variant);
    const Exercise& exercise_;
    std::vector<std::vector<ObjectGeometry>> geometry_;
    TextureCache textures_;
    // (the picture, a mistake or -1); a Together picture is the Fragment one.
    std::map<std::pair<PictureKey, std::ptrdiff_t>, ReferenceImage> images_;
};

// Judge every step on its stage's picture of each of its scenes
// (exercise/stage_pictures.hpp): `student` as the student's shaders drew
// them. A picture passes when it is within the tolerance of the CPU
// reference, or of `solution`'s: the exercise's own solution drawn by the
// same GPU (gpu/student_program.hpp), where there is one. GPUs rasterize
// and round differently (SwiftShader snaps vertices to 1/16 pixel, llvmpipe
// to 1/256; pow and normalize differ by an ulp or more), so a correct
// shader can miss the CPU reference by a few levels on a student's laptop;
// it cannot then also miss the solution that the same GPU drew, while a
// mistake still differs from both by far more (docs/exercise.md).
// Steps are judged in the file's order; a step one of whose "needs" does not
// pass waits (StepResult::waiting_for), judged no further. A picture that
// `student` lacks fails its step with the reason in Pictures::missing (the
// vertex shader has no such output, say).
CheckReport judge_exercise(const Exercise& exercise, const Pictures& student, ReferenceRenders& refs,
                           const Pictures& solution = {});
// The same with one colour picture per scene, in the exercise's order, for
// every stage (a program set drawn as one: tests and the page's old path).
Pictures colour_pictures(const Exercise& exercise, const std::vector<Image>& images);
// Every step failed for one reason: the shaders did not build / finish.
CheckReport compile_failure_report(const Exercise& exercise, std::vector<ShaderMessage> log);
CheckReport unfinished_report(const Exercise& exercise, const std::string& reason);

}  // namespace lightlab
