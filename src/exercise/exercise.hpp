// An exercise described as data (exercises/lights.json, docs/exercise.md):
// the steps in the lab sheet's order, the scenes that judge each step, the
// tolerance, the known mistakes to try and the texts in English and
// Hungarian. The checker (exercise/judge.hpp) is generic: the course's next
// lab is a new file. No GL here.
#pragma once

#include "lighting/lighting.hpp"
#include "scene/scene.hpp"
#include "scene/language.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab {

// Thrown for a bad exercise file; what() is one line, "file: json.path: problem".
struct ExerciseError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct BilingualText {
    std::string en, hu;
    const std::string& in(Language l) const { return l == Language::Hungarian ? hu : en; }
};

// How close the student's image must be to the reference, in 8-bit levels of
// the largest of R, G, B per pixel, over the covered pixels away from
// triangle edges: both sides evaluate the same float equations, so what is
// left is rounding (llvmpipe's pow, normalize and 8-bit bilinear weights).
struct ImageTolerance {
    double mean = 0.5;  // mean < this
    int max = 2;        // max <= this
};

// One scene a step is judged on: a scene in the scene-file format with one
// point or directional light, and the uniform settings that are not in it.
struct ExerciseScene {
    std::string name;
    Scene scene;
    // Added to the xyz of worldIT's fourth column (the uniform the student
    // gets, and the reference's): a correct shader (w = 0) ignores it, a
    // normal with w = 1 does not (docs/exercise.md, normal_w1).
    glm::vec3 normal_matrix_column3{0.0f};
};

// What the CPU reference draws differently to show a mistake; all at their
// defaults: the right picture.
struct ReferenceVariant {
    Pitfalls pitfalls;                            // "pitfalls": ["reflect_sign"]
    TermMask terms;                               // "terms": "DS", the terms the sum keeps
    std::optional<SpecularModel> specular_model;  // "specular_model": "blinn"; none: the scene's
    std::optional<ShadingMode> shading;           // "shading": "gouraud"; none: the scene's
};

struct ExerciseMistake {
    std::string id;              // "normal_with_world"
    ReferenceVariant reference;  // what the reference does wrong to show it
    // "or": another picture of the same mistake (no_ambient: the sum without
    // the ambient term, or nothing of the sum yet, the texture alone).
    std::optional<ReferenceVariant> alternative;
    BilingualText explanation;
};

// Which of the student's shaders a step judges (docs/exercise.md, "Stages").
enum class StepStage {
    // The student's vertex shader alone: the checker's own fragment shader
    // writes the interpolated output (`output`) itself, compared with the
    // CPU reference's world position or unit normal.
    Vertex,
    // The student's fragment shader, fed by the solution's vertex shader:
    // a vertex mistake cannot fail it.
    Fragment,
    // Both of the student's shaders, as the course's program draws them.
    Together,
};
enum class StageOutput { Colour, Position, Normal };

struct ExerciseStep {
    std::string id;  // "world_position"
    BilingualText title, hint;
    StepStage stage = StepStage::Fragment;
    StageOutput output = StageOutput::Colour;  // Position or Normal for a vertex step, else Colour
    std::vector<std::size_t> scenes;    // into Exercise::scenes
    std::vector<std::size_t> mistakes;  // into Exercise::mistakes, tried in this order
    // Earlier steps (into Exercise::steps) whose part this one needs: while
    // one of them does not pass, this step waits (not judged, never a tick).
    std::vector<std::size_t> needs;
    // What the step is worth when it passes (`lightlab grade`, the
    // autograder outputs: docs/grading.md); a waiting or failed step scores 0.
    double points = 1.0;
};

// One variable of the interface between LightLab and the student's shaders.
struct InterfaceVariable {
    std::vector<std::string> names;  // the names accepted, the sheet's first
    std::vector<std::string> types;  // the GLSL types accepted, the sheet's first
    int location = -1;               // a vertex input: the mesh attribute it is bound to (by name, before linking)
};

// The interface the exercise file declares (its "interface"): the vertex
// inputs LightLab feeds, the varyings the checker's own stages read or
// write, the uniforms it sets. The defaults are the sheet's with the
// course's own spellings (docs/exercise.md, "The interface").
struct ExerciseInterface {
    std::vector<InterfaceVariable> inputs{
        {{"vs_in_pos"}, {"vec3"}, 0}, {{"vs_in_norm", "vs_in_normal"}, {"vec3"}, 1}, {{"vs_in_tex", "vs_in_tex0"}, {"vec2"}, 2}};
    std::vector<InterfaceVariable> varyings{
        {{"vs_out_pos"}, {"vec3"}, -1}, {{"vs_out_norm", "vs_out_normal"}, {"vec3"}, -1}, {{"vs_out_tex", "vs_out_tex0"}, {"vec2"}, -1}};
    // light_pos: vec4, w = 1 a point light at xyz, w = 0 a directional
    // light towards xyz; or vec3, a point light. light_dir: vec3, a
    // directional light's direction (light_dir_towards_light says which way).
    std::vector<InterfaceVariable> uniforms{
        {{"MVP"}, {"mat4"}, -1},     {{"world"}, {"mat4"}, -1},          {{"worldIT"}, {"mat4"}, -1},
        {{"eye_pos"}, {"vec3"}, -1}, {{"light_pos"}, {"vec4", "vec3"}, -1}, {{"light_dir"}, {"vec3"}, -1},
        {{"La"}, {"vec4"}, -1},      {{"Ld"}, {"vec4"}, -1},             {{"Ls"}, {"vec4"}, -1},
        {{"Ka"}, {"vec4"}, -1},      {{"Kd"}, {"vec4"}, -1},             {{"Ks"}, {"vec4"}, -1},
        {{"specular_power"}, {"float"}, -1}, {{"texImage"}, {"sampler2D"}, -1}};
    std::string output = "fs_out_col";
    bool light_dir_towards_light = true;  // false: light_dir is the way the light travels
    // The variable one of whose names is `name`; null when none.
    const InterfaceVariable* find(const std::vector<InterfaceVariable>& list, const std::string& name) const;
};

struct Exercise {
    std::string path;  // the file, for messages
    std::string name;  // "lights"
    BilingualText title;
    std::string vertex_file = "lights.vert", fragment_file = "lights.frag";
    ExerciseInterface interface;
    // The exercise's own solution: a folder (the file's "solution", beside
    // it) holding the same two files. The checker draws it on the student's
    // GPU as a second reference (exercise/judge.hpp); empty when none.
    std::string solution_dir;
    int width = 128, height = 128;
    ImageTolerance tolerance;
    std::vector<ExerciseScene> scenes;
    std::vector<ExerciseMistake> mistakes;
    std::vector<ExerciseStep> steps;
};

// Parse an exercise; `name` is used in messages, `base_dir` resolves the
// scenes' texture and mesh paths. Throws ExerciseError.
Exercise parse_exercise(const std::string& json_text, const std::string& name, const std::string& base_dir);
Exercise load_exercise_file(const std::string& path);

// Sets the Pitfalls field an exercise file's "pitfalls" entry names (the
// names: scene/enum_names.hpp's pitfall_names(); a new kind of mistake
// needs a new field, its code in the CPU reference, and a line there:
// docs/exercise.md). False for an unknown name.
bool set_pitfall(Pitfalls& pitfalls, const std::string& name);

// The most a step may be worth ("points"): a teacher's scale, not a typo's.
inline constexpr double kMaxStepPoints = 1000.0;
// The sum of every step's points: a student's best score.
double max_score(const Exercise& exercise);

}  // namespace lightlab
