// The pictures a check judges, one per (stage, scene): each step is judged on
// what one stage of the student's shaders makes (docs/exercise.md, "Stages").
// A vertex step's picture shows the interpolated output itself, encoded as a
// colour by the same function on both sides (the GPU's floats and the CPU
// reference's): the world position inside the scene's bounding box, or the
// unit normal as n * 0.5 + 0.5. So the judge's comparison, tolerance,
// difference picture and --out files are the same for every stage. No GL.
#pragma once

#include "exercise/exercise.hpp"
#include "scene/geometry.hpp"
#include "scene/image.hpp"
#include "scene/mesh.hpp"

#include <glm/glm.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace lightlab {

enum class PictureKind {
    Position,  // the student's vertex shader, its vs_out_pos drawn by the checker's fragment shader
    Normal,    // the same for vs_out_norm
    Fragment,  // the solution's vertex shader and the student's fragment shader
    Together,  // both of the student's shaders
};
PictureKind picture_kind(const ExerciseStep& step);
const char* picture_kind_name(PictureKind kind);  // "position", "normal", "fragment", "together"
bool picture_kind_from_name(const std::string& name, PictureKind& kind);

using PictureKey = std::pair<PictureKind, std::size_t>;  // (kind, into Exercise::scenes)

// Every picture some step judges, each once, in the steps' order.
std::vector<PictureKey> pictures_needed(const Exercise& exercise);

// The pictures one program set drew (the student's, or the solution's on
// the same GPU).
struct Pictures {
    std::map<PictureKey, Image> images;
    // Why a kind could not be drawn ("lights.vert has no output vs_out_norm"):
    // its steps fail with this, not with a picture.
    std::map<PictureKind, std::string> missing;
    // The scenes (into Exercise::scenes) whose light these shaders cannot
    // take, with why: the steps drawn on them are not applicable.
    std::map<std::size_t, std::string> inexpressible;
    const Image* find(PictureKind kind, std::size_t scene) const;
};

// The box a position picture spans: the world bounding box of every vertex
// of the scene's objects (a surface point interpolates its triangle's
// vertices, so it is inside), grown by 1 % of its size on every side.
Box output_box(const Scene& scene, const std::vector<ObjectGeometry>& geometry);

// One interpolated output as its picture's colour, in [0, 1]: a position
// mapped into `box`, a normal normalized (as the sheet normalizes it in the
// fragment shader) and mapped from [-1, 1]. A zero or non-finite normal,
// an output never written, is black.
glm::vec3 encode_output(PictureKind kind, const glm::vec3& value, const Box& box);

// A picture of outputs (rows top first) as an 8-bit RGB image: round(c * 255).
Image output_picture(PictureKind kind, const std::vector<glm::vec3>& values, int width, int height, const Box& box);

}  // namespace lightlab
