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

ReferenceImage render_exercise_outputs(const ExerciseScene& es, const std::vector<ObjectGeometry>& geometry,
                                       PictureKind kind, const Pitfalls& pitfalls, int width, int height,
                                       TextureCache& textures) {
    ViewSettings view = ViewSettings::from_scene(es.scene);
    view.pitfalls = pitfalls;
    ReferenceOptions options;
    options.width = width;
    options.height = height;
    options.normal_matrix_column3 = es.normal_matrix_column3;
    options.textures = &textures;
    const Box box = output_box(es.scene, geometry);
    ReferenceImage out;
    out.width = width;
    out.height = height;
    out.color.assign(std::size_t(width) * height, glm::vec3(0.0f));
    out.covered.assign(out.color.size(), 0);
    out.ambiguous.assign(out.color.size(), 0);
    out.triangle.assign(out.color.size(), -1);
    // The vertex stage's outputs as the rasterizer interpolates them for
    // the fragment stage: the same values the student's fragment shader
    // (here the checker's) receives. A later fragment passed the depth test.
    rasterize(es.scene, geometry, view, options, {}, [&](const Fragment& f) {
        const std::size_t idx = std::size_t(height - 1 - f.y) * width + f.x;  // top row first
        out.covered[idx] = 1;
        out.triangle[idx] = f.triangle_global;
        const glm::vec3 value = kind == PictureKind::Normal ? f.interpolated.normal : f.interpolated.position_world;
        // Quantized as output_picture() does the GPU's floats: to_image()
        // then gives exactly that picture.
        out.color[idx] = glm::round(encode_output(kind, value, box) * 255.0f) / 255.0f;
    }, &out.ambiguous);
    return out;
}

ReferenceImage ReferenceRenders::render(const PictureKey& picture, const ReferenceVariant& variant) {
    const std::size_t scene = picture.second;
    const ExerciseScene& es = exercise_.scenes[scene];
    if (geometry_[scene].empty())
        for (const Object& o : es.scene.objects) geometry_[scene].push_back(build_geometry(es.scene, o));
    if (picture.first == PictureKind::Position || picture.first == PictureKind::Normal)
        return render_exercise_outputs(es, geometry_[scene], picture.first, variant.pitfalls, exercise_.width,
                                       exercise_.height, textures_);  // the vertex stage's pitfalls only
    return render_exercise_reference(es, geometry_[scene], variant, exercise_.width, exercise_.height, textures_);
}

namespace {
// Fragment and Together pictures have one reference: the sheet's colour.
PictureKey reference_key(const PictureKey& p) {
    return {p.first == PictureKind::Together ? PictureKind::Fragment : p.first, p.second};
}
}  // namespace

const ReferenceImage& ReferenceRenders::correct(const PictureKey& picture) {
    auto key = std::make_pair(reference_key(picture), std::ptrdiff_t(-1));
    auto it = images_.find(key);
    if (it == images_.end()) it = images_.emplace(key, render(key.first, {})).first;
    return it->second;
}

const ReferenceImage& ReferenceRenders::with(const PictureKey& picture, std::size_t mistake, bool alternative) {
    // Keys: -1 the right picture, 2m a mistake's, 2m + 1 its alternative.
    auto key = std::make_pair(reference_key(picture), std::ptrdiff_t(2 * mistake + (alternative ? 1 : 0)));
    auto it = images_.find(key);
    if (it == images_.end()) {
        const ExerciseMistake& m = exercise_.mistakes[mistake];
        it = images_.emplace(key, render(key.first, alternative ? m.alternative.value() : m.reference)).first;
    }
    return it->second;
}

// --- Judging ---

Pictures colour_pictures(const Exercise& exercise, const std::vector<Image>& images) {
    Pictures out;
    for (const PictureKey& key : pictures_needed(exercise))
        if (key.first == PictureKind::Fragment || key.first == PictureKind::Together)
            if (key.second < images.size()) out.images[key] = images[key.second];
    return out;
}

namespace {

// One step on its pictures (every prerequisite passed).
// `unshown`: the mistakes whose reference matches the student's pictures
// in every scene of the step but shows nowhere there (a flat picture).
StepResult judge_step(const Exercise& exercise, const ExerciseStep& step, const Pictures& student, ReferenceRenders& refs,
                      const Pictures& solution, std::vector<std::size_t>& unshown) {
    StepResult r;
    r.id = step.id;
    const PictureKind kind = picture_kind(step);
    if (auto why = student.missing.find(kind); why != student.missing.end()) {
        r.failure = why->second;
        return r;
    }
    if (kind == PictureKind::Fragment || kind == PictureKind::Together)
        for (std::size_t s : step.scenes)
            if (auto why = student.inexpressible.find(s); why != student.inexpressible.end()) {
                r.not_applicable = why->second;  // a reason code: report.hpp
                r.scene = s;
                return r;
            }
    r.passed = true;
    bool first = true;
    for (std::size_t s : step.scenes) {
        const Image* picture = student.find(kind, s);
        if (!picture) {
            r.passed = false;
            r.failure = std::string("no ") + picture_kind_name(kind) + " picture of scene \"" + exercise.scenes[s].name + "\"";
            return r;
        }
        const ReferenceImage& ref = refs.correct({kind, s});
        const std::vector<std::uint8_t> mask = judged_pixels(ref);
        ImageDifference d = compare_images(*picture, ref.to_image(), mask);
        if (!within(d, exercise.tolerance))
            if (const Image* same_gpu_picture = solution.find(kind, s)) {
                const ImageDifference same_gpu = compare_images(*picture, *same_gpu_picture, mask);
                if (within(same_gpu, exercise.tolerance)) d = same_gpu;
            }
        r.passed = r.passed && within(d, exercise.tolerance);
        if (first || d.max > r.diff.max || (d.max == r.diff.max && d.mean > r.diff.mean)) {
            r.diff = d;
            r.scene = s;
        }
        first = false;
    }
    if (r.passed) return r;
    // A mistake names the picture when its reference matches the student's
    // in every scene of the step, and some scene shows it: differs from the
    // right reference, and is not one flat colour (a flat picture, such as a
    // texture added to a white surface, is what many unfinished shaders
    // give: it tells nothing). A term left out is the exception: the
    // ambient colour alone on a surface drawn without specular is what a
    // shader that has no diffuse term yet gives, and that is what it is
    // named for; the other mistakes that give that flat picture too are
    // named with it (a light used the wrong way leaves the ambient alone as
    // well). Flat matches otherwise go to `unshown` (judge_exercise).
    std::vector<std::size_t> flat_matches;
    bool term_left_out = false;
    for (std::size_t m : step.mistakes) {
        const ExerciseMistake& mistake = exercise.mistakes[m];
        for (const bool alternative : {false, true}) {  // its picture, then its "or" picture
            if (alternative && !mistake.alternative) break;
            bool differs = false, varied = false, matches = true;
            for (std::size_t s : step.scenes) {
                const ReferenceImage& ref = refs.correct({kind, s});
                const std::vector<std::uint8_t> mask = judged_pixels(ref);
                const Image wrong = refs.with({kind, s}, m, alternative).to_image();
                if (!within(compare_images(wrong, ref.to_image(), mask), exercise.tolerance)) {
                    differs = true;
                    varied = varied || !flat(wrong, mask, exercise.tolerance);
                }
                matches = matches && within(compare_images(*student.find(kind, s), wrong, mask), exercise.tolerance);
                if (!matches) break;
            }
            if (!differs || !matches) continue;
            if (varied) {
                r.mistakes.push_back(m);
            } else {
                flat_matches.push_back(m);
                const ReferenceVariant& v = alternative ? *mistake.alternative : mistake.reference;
                term_left_out = term_left_out || !(v.terms == TermMask{});
            }
            break;  // one picture of the mistake is enough
        }
    }
    if (term_left_out) r.mistakes.insert(r.mistakes.end(), flat_matches.begin(), flat_matches.end());
    else unshown = flat_matches;
    std::sort(r.mistakes.begin(), r.mistakes.end());  // the file's order, whatever the step's
    return r;
}

}  // namespace

CheckReport judge_exercise(const Exercise& exercise, const Pictures& student, ReferenceRenders& refs,
                           const Pictures& solution) {
    const std::size_t n = exercise.steps.size();
    // Every step on its pictures first, waiting or not: a later step's
    // pictures may tell what an earlier one's cannot (below).
    std::vector<StepResult> judged;
    std::vector<std::vector<std::size_t>> unshown(n);
    for (std::size_t i = 0; i < n; ++i)
        judged.push_back(judge_step(exercise, exercise.steps[i], student, refs, solution, unshown[i]));
    // needed_by[i][k]: step k needs step i, directly or through others.
    std::vector<std::vector<bool>> needed_by(n, std::vector<bool>(n, false));
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t i : exercise.steps[k].needs) {
            needed_by[i][k] = true;
            for (std::size_t j = 0; j < i; ++j)
                if (needed_by[j][i]) needed_by[j][k] = true;
        }
    CheckReport report;
    for (std::size_t i = 0; i < n; ++i) {
        const ExerciseStep& step = exercise.steps[i];
        // A step whose prerequisite does not pass is not judged: its part may
        // not be written yet, and a tick there would be false (the specular
        // gate "passes" where there is no specular at all).
        std::string waits;
        // A prerequisite these shaders cannot express (its light) does not
        // hold a step back: nothing is known against it.
        for (std::size_t k : step.needs)
            if (report.steps[k].state() != StepResult::State::Passed &&
                report.steps[k].state() != StepResult::State::NotApplicable) {
                waits = exercise.steps[k].id;
                break;
            }
        if (!waits.empty()) {
            StepResult r;
            r.id = step.id;
            r.waiting_for = waits;
            report.steps.push_back(std::move(r));
            continue;
        }
        StepResult r = std::move(judged[i]);
        // A mistake that matches this step's pictures but cannot show in
        // them (the texture added to a white surface saturates to white, as
        // flat as many an unfinished shader) is named all the same when a
        // step that needs this one, judged on its own pictures, shows it:
        // the later steps wait for this one, so only here can it be said.
        if (r.state() == StepResult::State::Failed && r.failure.empty() && r.mistakes.empty()) {
            for (std::size_t m : unshown[i])
                for (std::size_t k = i + 1; k < n; ++k)
                    if (needed_by[i][k] &&
                        std::find(judged[k].mistakes.begin(), judged[k].mistakes.end(), m) != judged[k].mistakes.end()) {
                        r.mistakes.push_back(m);
                        break;
                    }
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
