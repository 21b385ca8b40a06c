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
    BilingualText explanation;
};

struct ExerciseStep {
    std::string id;  // "world_position"
    BilingualText title, hint;
    std::vector<std::size_t> scenes;    // into Exercise::scenes
    std::vector<std::size_t> mistakes;  // into Exercise::mistakes, tried in this order
};

struct Exercise {
    std::string path;  // the file, for messages
    std::string name;  // "lights"
    BilingualText title;
    std::string vertex_file = "lights.vert", fragment_file = "lights.frag";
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

}  // namespace lightlab
