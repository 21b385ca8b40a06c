// The exercise window's three pictures of the scene shown: the student's
// program's, the CPU reference's, and their difference as a heat map (over
// the pixels the checker judges); and the reference's probe numbers at the
// marked pixel. Drawn again only when asked (a camera or light move, a new
// program, another scene); each scene's geometry is built once.
// See also app/exercise_window.cpp (the window), exercise/judge.hpp.
#pragma once

#include "exercise/exercise.hpp"
#include "gpu/texture.hpp"
#include "reference/rasterizer.hpp"
#include "scene/image.hpp"
#include "ui/probe.hpp"

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace lightlab {

class StudentProgram;

class ExerciseViews {
public:
    enum View { Student, Reference, Difference };

    explicit ExerciseViews(const Exercise& exercise);

    // Draws the three again for `shown` (exercise.scenes[scene] as the user
    // has moved it), with `program` (null: nothing built yet, black), and
    // probes the reference at `marker` (when set).
    void refresh(const ExerciseScene& shown, std::size_t scene, StudentProgram* program,
                 const std::optional<std::array<int, 2>>& marker);

    const Texture* texture(View v) const { return textures_[v].get(); }
    const Image& student() const { return student_; }
    const Image& reference() const { return reference_; }
    const std::optional<ProbeResult>& probe() const { return probe_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_;
    std::vector<std::vector<ObjectGeometry>> geometry_;  // per scene, built on first use
    TextureCache images_;
    Image student_, reference_;
    std::array<std::unique_ptr<Texture>, 3> textures_;
    std::optional<ProbeResult> probe_;
};

}  // namespace lightlab
