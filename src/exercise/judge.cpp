// The checker (see judge.hpp).
#include "exercise/judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lightlab {

namespace {

// Every judged pixel within the tolerance's max of the first one.
bool flat(const Image& image, const std::vector<std::uint8_t>& mask, const ImageTolerance& tolerance) {
    const std::uint8_t* first = nullptr;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        const std::uint8_t* p = &image.pixels[i * std::size_t(image.channels)];
        if (!first) first = p;
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(p[c]) - int(first[c])) > tolerance.max) return false;
    }
    return true;
}

}  // namespace

bool within(const ImageDifference& d, const ImageTolerance& t) { return d.mean < t.mean && d.max <= t.max; }

std::vector<std::uint8_t> judged_pixels(const ReferenceImage& ref) {
    std::vector<std::uint8_t> mask(ref.covered.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = ref.covered[i] && !ref.ambiguous[i];
    return mask;
}

Image difference_heat_map(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
    Image out(a.width, a.height, 3);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const std::size_t i = std::size_t(y) * a.width + x;
            std::uint8_t* o = out.at(x, y);
            if ((!mask.empty() && !mask[i]) || b.width != a.width || b.height != a.height) {
                o[0] = 16, o[1] = 16, o[2] = 48;  // not judged
                continue;
            }
            const int worst = pixel_difference(a.at(x, y), b.at(x, y));
            const float t = std::min(1.0f, worst / 64.0f);  // 64 levels and more: white
            o[0] = std::uint8_t(std::lround(255 * std::min(1.0f, t * 3.0f)));
            o[1] = std::uint8_t(std::lround(255 * std::clamp(t * 3.0f - 1.0f, 0.0f, 1.0f)));
            o[2] = std::uint8_t(std::lround(255 * std::clamp(t * 3.0f - 2.0f, 0.0f, 1.0f)));
        }
    return out;
}

// --- References ---

ReferenceRenders::ReferenceRenders(const Exercise& exercise) : exercise_(exercise), geometry_(exercise.scenes.size()) {}

ReferenceImage render_exercise_reference(const ExerciseScene& es, const std::vector<ObjectGeometry>& geometry,
                                         const ReferenceVariant& variant, int width, int height,
                                         TextureCache& textures) {
    ViewSettings view = ViewSettings::from_scene(es.scene);
    view.pitfalls = variant.pitfalls;
    view.kept_terms = variant.terms;
    if (variant.specular_model) view.specular_model = *variant.specular_model;
    if (variant.shading) view.shading = *variant.shading;
    ReferenceOptions options;
    options.width = width;
    options.height = height;
    options.textures = &textures;
    options.normal_matrix_column3 = es.normal_matrix_column3;
    return render_reference(es.scene, geometry, view, options);
}

ReferenceImage ReferenceRenders::render(std::size_t scene, const ReferenceVariant& variant) {
    const ExerciseScene& es = exercise_.scenes[scene];
    if (geometry_[scene].empty())
        for (const Object& o : es.scene.objects) geometry_[scene].push_back(build_geometry(es.scene, o));
    return render_exercise_reference(es, geometry_[scene], variant, exercise_.width, exercise_.height, textures_);
}

const ReferenceImage& ReferenceRenders::correct(std::size_t scene) {
    auto key = std::make_pair(scene, std::ptrdiff_t(-1));
    auto it = images_.find(key);
    if (it == images_.end()) it = images_.emplace(key, render(scene, {})).first;
    return it->second;
}

const ReferenceImage& ReferenceRenders::with(std::size_t scene, std::size_t mistake) {
    auto key = std::make_pair(scene, std::ptrdiff_t(mistake));
    auto it = images_.find(key);
    if (it == images_.end()) it = images_.emplace(key, render(scene, exercise_.mistakes[mistake].reference)).first;
    return it->second;
}

// --- Judging ---

CheckReport judge_exercise(const Exercise& exercise, const std::vector<Image>& student, ReferenceRenders& refs,
                           const std::vector<Image>& solution) {
    CheckReport report;
    for (const ExerciseStep& step : exercise.steps) {
        StepResult r;
        r.id = step.id;
        r.passed = true;
        bool first = true;
        for (std::size_t s : step.scenes) {
            const ReferenceImage& ref = refs.correct(s);
            const std::vector<std::uint8_t> mask = judged_pixels(ref);
            ImageDifference d = compare_images(student.at(s), ref.to_image(), mask);
            if (!within(d, exercise.tolerance) && s < solution.size()) {
                const ImageDifference same_gpu = compare_images(student.at(s), solution[s], mask);
                if (within(same_gpu, exercise.tolerance)) d = same_gpu;
            }
            r.passed = r.passed && within(d, exercise.tolerance);
            if (first || d.max > r.diff.max || (d.max == r.diff.max && d.mean > r.diff.mean)) {
                r.diff = d;
                r.scene = s;
            }
            first = false;
        }
        if (!r.passed) {
            // A mistake names the picture when its reference matches the
            // student's in every scene of the step, and some scene shows it:
            // differs from the right reference, and is not one flat colour
            // (a flat picture, such as a texture added to a white surface,
            // is what many unfinished shaders give: it tells nothing). A
            // term left out is the exception: the ambient colour alone on
            // a surface drawn without specular is what a shader that has no
            // diffuse term yet gives, and that is what it is named for; the
            // other mistakes that give that flat picture too are named with
            // it (a light used the wrong way leaves the ambient alone as well).
            std::vector<std::size_t> flat_matches;
            bool term_left_out = false;
            for (std::size_t m : step.mistakes) {
                bool differs = false, varied = false, matches = true;
                for (std::size_t s : step.scenes) {
                    const ReferenceImage& ref = refs.correct(s);
                    const std::vector<std::uint8_t> mask = judged_pixels(ref);
                    const Image wrong = refs.with(s, m).to_image();
                    if (!within(compare_images(wrong, ref.to_image(), mask), exercise.tolerance)) {
                        differs = true;
                        varied = varied || !flat(wrong, mask, exercise.tolerance);
                    }
                    matches = matches && within(compare_images(student.at(s), wrong, mask), exercise.tolerance);
                    if (!matches) break;
                }
                if (!differs || !matches) continue;
                if (varied) {
                    r.mistakes.push_back(m);
                } else {
                    flat_matches.push_back(m);
                    term_left_out = term_left_out || !(exercise.mistakes[m].reference.terms == TermMask{});
                }
            }
            if (term_left_out) r.mistakes.insert(r.mistakes.end(), flat_matches.begin(), flat_matches.end());
            std::sort(r.mistakes.begin(), r.mistakes.end());  // the file's order, whatever the step's
        }
        report.steps.push_back(std::move(r));
    }
    return report;
}

CheckReport compile_failure_report(const Exercise& exercise, std::vector<ShaderMessage> log) {
    CheckReport report;
    report.compiled = false;
    report.log = std::move(log);
    for (const ExerciseStep& step : exercise.steps) {
        StepResult r;
        r.id = step.id;
        r.failure = "the shaders did not build";
        report.steps.push_back(std::move(r));
    }
    return report;
}

CheckReport unfinished_report(const Exercise& exercise, const std::string& reason) {
    CheckReport report;
    report.finished = false;
    for (const ExerciseStep& step : exercise.steps) {
        StepResult r;
        r.id = step.id;
        r.failure = reason;
        report.steps.push_back(std::move(r));
    }
    return report;
}

}  // namespace lightlab
