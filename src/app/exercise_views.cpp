// The exercise window's three pictures (see exercise_views.hpp).
#include "app/exercise_views.hpp"

#include "exercise/judge.hpp"
#include "gpu/student_program.hpp"
#include "scene/geometry.hpp"

namespace lightlab {

namespace {

// Shown pixel for pixel (nearest): the views' square pixels.
std::unique_ptr<Texture> upload_nearest(const Image& image) {
    auto texture = std::make_unique<Texture>(image);
    texture->filter_nearest();
    return texture;
}

}  // namespace

ExerciseViews::ExerciseViews(const Exercise& exercise)
    : width_(exercise.width), height_(exercise.height), geometry_(exercise.scenes.size()) {}

void ExerciseViews::refresh(const ExerciseScene& shown, std::size_t scene, StudentProgram* program,
                            const std::optional<std::array<int, 2>>& marker) {
    std::vector<ObjectGeometry>& geometry = geometry_[scene];
    if (geometry.empty())
        for (const Object& o : shown.scene.objects) geometry.push_back(build_geometry(shown.scene, o));
    const ReferenceImage reference = render_exercise_reference(shown, geometry, {}, width_, height_, images_);
    reference_ = reference.to_image();
    student_ = program ? program->render(shown, width_, height_) : Image(width_, height_, 3);
    textures_[Student] = upload_nearest(student_);
    textures_[Reference] = upload_nearest(reference_);
    textures_[Difference] = upload_nearest(difference_heat_map(student_, reference_, judged_pixels(reference)));
    probe_.reset();
    if (marker)
        probe_ = probe_pixel(shown.scene, geometry, ViewSettings::from_scene(shown.scene), width_, height_,
                             (*marker)[0], (*marker)[1], &images_);
}

}  // namespace lightlab
