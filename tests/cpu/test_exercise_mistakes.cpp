// The exercise's mistakes beyond pitfalls: a mistake's "terms",
// "specular_model" and "shading" in the exercise file, the CPU reference's
// pitfalls added with them (position_w0, normal_in_model_space, the two
// light_pos.w mistakes, the unclamped pow), and that every mistake a step
// of exercises/lights.json lists is visible in that step's scenes.
#include "exercise/exercise.hpp"
#include "exercise/judge.hpp"
#include "lighting/lighting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

using namespace lightlab;

namespace {

std::string lights_json() { return std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/exercises/lights.json"; }

// One step, one scene and one mistake whose JSON members are `mistake`.
std::string with_mistake(const std::string& mistake) {
    return R"({"exercise": "small", "title": {"en": "Small", "hu": "Kicsi"}, "image_size": [48, 48],
      "scenes": {"ball": {"scene": {"camera": {"eye": [0, 0, 4]}, "lights": [{"type": "point", "position": [0, 0, 4]}],
                                    "objects": [{"shape": "sphere", "slices": 24, "stacks": 12}]}}},
      "steps": [{"id": "together", "title": {"en": "T", "hu": "T"}, "hint": {"en": "h", "hu": "h"},
                 "scenes": ["ball"], "mistakes": ["m"]}],
      "mistakes": [{"id": "m", )" +
           mistake + R"(, "explain": {"en": "e", "hu": "e"}}]})";
}

std::string error_of(const std::string& text) {
    try {
        parse_exercise(text, "x.json", "");
    } catch (const ExerciseError& e) {
        return e.what();
    }
    return "(no error)";
}

const ExerciseMistake& mistake(const Exercise& ex, const std::string& id) {
    for (const ExerciseMistake& m : ex.mistakes)
        if (m.id == id) return m;
    throw std::runtime_error("no mistake " + id);
}

}  // namespace

TEST(ExerciseMistakes, TheFileSaysWhatTheReferenceDrawsDifferently) {
    const Exercise ex = load_exercise_file(lights_json());
    EXPECT_EQ(mistake(ex, "no_ambient").reference.terms, (TermMask{false, true, true}));
    EXPECT_EQ(mistake(ex, "no_diffuse").reference.terms, (TermMask{true, false, true}));
    EXPECT_EQ(mistake(ex, "no_specular").reference.terms, (TermMask{true, true, false}));
    EXPECT_EQ(mistake(ex, "blinn_half_vector").reference.specular_model, SpecularModel::Blinn);
    EXPECT_EQ(mistake(ex, "lit_per_vertex").reference.shading, ShadingMode::Gouraud);
    EXPECT_FALSE(mistake(ex, "reflect_sign").reference.shading.has_value());  // the scene's
    EXPECT_TRUE(mistake(ex, "position_w0").reference.pitfalls.position_w0);
    EXPECT_TRUE(mistake(ex, "specular_without_clamp").reference.pitfalls.specular_without_clamp);

    // A mistake may be listed by any step, "together" included.
    const Exercise small = parse_exercise(with_mistake(R"("terms": "S", "shading": "gouraud")"), "x.json", "");
    EXPECT_EQ(small.steps[0].id, "together");
    EXPECT_EQ(small.mistakes[0].reference.terms, (TermMask{false, false, true}));
    EXPECT_EQ(small.mistakes[0].reference.shading, ShadingMode::Gouraud);
}

TEST(ExerciseMistakes, BadValuesAreOneLineWithFileAndPath) {
    const std::string terms = "expected the terms the sum keeps, some of A, D and S in that order (\"DS\"), got ";
    EXPECT_EQ(error_of(with_mistake(R"("terms": "DX")")), "x.json: mistakes[0].terms: " + terms + "\"DX\"");
    EXPECT_EQ(error_of(with_mistake(R"("terms": "SD")")), "x.json: mistakes[0].terms: " + terms + "\"SD\"");
    EXPECT_EQ(error_of(with_mistake(R"("terms": "AA")")), "x.json: mistakes[0].terms: " + terms + "\"AA\"");
    // "" is none of the terms: a sum not written yet.
    EXPECT_EQ(parse_exercise(with_mistake(R"("terms": "")"), "x.json", "").mistakes[0].reference.terms,
              (TermMask{false, false, false}));
    EXPECT_EQ(error_of(with_mistake(R"("terms": 3)")),
              "x.json: mistakes[0].terms: expected a string of the terms the sum keeps (\"DS\"; \"\" for none), got 3");
    // "or": another picture of the same mistake, read as the mistake is.
    EXPECT_EQ(parse_exercise(with_mistake(R"("terms": "DS", "or": {"terms": "", "pitfalls": ["texture_added"]})"), "x.json", "")
                  .mistakes[0]
                  .alternative->terms,
              (TermMask{false, false, false}));
    EXPECT_EQ(error_of(with_mistake(R"("terms": "DS", "or": {"explain": 1})")), "x.json: mistakes[0].or.explain: unknown key");
    EXPECT_EQ(error_of(with_mistake(R"("specular_model": "blin")")),
              "x.json: mistakes[0].specular_model: expected phong, blinn or blinn_normalized, got \"blin\"");
    EXPECT_EQ(error_of(with_mistake(R"("shading": "goraud")")),
              "x.json: mistakes[0].shading: expected flat, gouraud or phong, got \"goraud\"");
    // Nothing that changes the picture: the right reference under another name.
    const std::string nothing = "x.json: mistakes[0]: expected \"pitfalls\", \"terms\" other than \"ADS\", or a "
                                "\"specular_model\" or \"shading\" other than the scene's: what the reference "
                                "draws differently";
    EXPECT_EQ(error_of(with_mistake(R"("terms": "ADS")")), nothing);
    EXPECT_EQ(error_of(with_mistake(R"("shading": "phong")")), nothing);
    EXPECT_EQ(error_of(with_mistake(R"("pitfalls": [])")), "x.json: mistakes[0].pitfalls: expected at least one pitfall");
    for (const std::string& e : {error_of(with_mistake(R"("terms": "DX")")), error_of(with_mistake(R"("shading": 1)"))})
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// --- The CPU reference's new pitfalls ---

TEST(ExerciseMistakes, TheSumKeepsOnlyTheTermsGiven) {
    Material m;
    m.ambient = glm::vec3(0.5f);
    m.shininess = 4.0f;
    Light light;
    light.position = {0, 2, 0};
    LightingInputs in;
    in.ambient_light = glm::vec3(0.2f);
    in.lights = std::span<const Light>(&light, 1);
    const glm::vec3 p{0.0f}, n{0, 1, 0}, eye{0, 3, 0};  // light and eye straight above: di = si = 1
    const glm::vec3 all = shade(in, m, p, n, eye);
    EXPECT_NEAR(all.x, 0.1f + 1.0f + 1.0f, 1e-5f);
    in.kept = {false, true, true};
    EXPECT_NEAR(shade(in, m, p, n, eye).x, 2.0f, 1e-5f);
    in.kept = {true, false, true};
    EXPECT_NEAR(shade(in, m, p, n, eye).x, 1.1f, 1e-5f);
    in.kept = {true, true, false};
    EXPECT_NEAR(shade(in, m, p, n, eye).x, 1.1f, 1e-5f);
}

TEST(ExerciseMistakes, LightPosWUsedWrongly) {
    Material m;
    const glm::vec3 p{3, 0, 0}, n{0, 1, 0}, e{0, 1, 0};
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {0, -1, 0};  // light_pos = (0, 1, 0, 0): straight above everywhere
    Pitfalls ignored, always;
    ignored.light_w_ignored = true;
    always.light_always_directional = true;
    EXPECT_FLOAT_EQ(light_contribution(sun, m, p, n, e, TermSet::AD, SpecularModel::Phong).di, 1.0f);
    // As a point at (0, 1, 0), seen from (3, 0, 0).
    const LightContribution as_point = light_contribution(sun, m, p, n, e, TermSet::AD, SpecularModel::Phong, ignored);
    EXPECT_NEAR(as_point.di, 1.0f / std::sqrt(10.0f), 1e-6f);
    EXPECT_FLOAT_EQ(light_contribution(sun, m, p, n, e, TermSet::AD, SpecularModel::Phong, always).di, 1.0f);

    Light lamp;
    lamp.position = {3, 2, 4};
    const glm::vec3 q{3, 0, 4};  // straight under the lamp
    EXPECT_FLOAT_EQ(light_contribution(lamp, m, q, n, e, TermSet::AD, SpecularModel::Phong).di, 1.0f);
    const LightContribution as_sun = light_contribution(lamp, m, q, n, e, TermSet::AD, SpecularModel::Phong, always);
    EXPECT_NEAR(as_sun.di, 2.0f / std::sqrt(29.0f), 1e-6f);  // normalize(light_pos.xyz).y
    EXPECT_FLOAT_EQ(light_contribution(lamp, m, q, n, e, TermSet::AD, SpecularModel::Phong, ignored).di, 1.0f);
}

TEST(ExerciseMistakes, UnclampedPowIsNanWhereTheBaseIsNegative) {
    Material m;
    m.shininess = 10.0f;
    Light light;
    light.position = {-1, 1, 0};
    const glm::vec3 n{0, 1, 0};
    Pitfalls unclamped;
    unclamped.specular_without_clamp = true;
    // The eye on the light's side: di > 0 and dot(e, r) < 0.
    const glm::vec3 behind = glm::normalize(glm::vec3(-1, 0.2f, 0));
    const LightContribution right = light_contribution(light, m, {}, n, behind, TermSet::ADS, SpecularModel::Phong);
    EXPECT_GT(right.di, 0.0f);
    EXPECT_EQ(right.si, 0.0f);
    EXPECT_TRUE(std::isnan(light_contribution(light, m, {}, n, behind, TermSet::ADS, SpecularModel::Phong, unclamped).si));
    // In the mirror direction, the same as the clamped one.
    const glm::vec3 mirror = glm::normalize(glm::vec3(1, 1, 0));
    EXPECT_EQ(light_contribution(light, m, {}, n, mirror, TermSet::ADS, SpecularModel::Phong, unclamped).si,
              light_contribution(light, m, {}, n, mirror, TermSet::ADS, SpecularModel::Phong).si);
}

// A mistake a step lists must show in some scene of that step: its
// reference differs from the right one there, or the step could never name
// it. Each of the mistakes added with terms, Blinn, Gouraud and the new
// pitfalls is listed somewhere, and only where it shows. (The first ten
// are listed more widely, in steps that do not show all of them; the
// judge skips those there.)
TEST(ExerciseMistakes, EveryListedNewMistakeShowsInItsStep) {
    const Exercise ex = load_exercise_file(lights_json());
    const std::set<std::string> added{"no_ambient",      "no_diffuse",        "no_specular",
                                      "position_w0",     "normal_in_model_space", "light_w_ignored",
                                      "light_always_directional", "blinn_half_vector", "lit_per_vertex",
                                      "specular_without_clamp"};
    ReferenceRenders refs(ex);
    std::vector<int> listed(ex.mistakes.size(), 0);
    for (const ExerciseStep& step : ex.steps)
        for (std::size_t m : step.mistakes) {
            if (!added.count(ex.mistakes[m].id)) continue;
            ++listed[m];
            bool shown = false;
            const PictureKind kind = picture_kind(step);  // a vertex step's pictures are its outputs
            for (std::size_t s : step.scenes) {
                const ReferenceImage& right = refs.correct({kind, s});
                const ImageDifference d =
                    compare_images(refs.with({kind, s}, m).to_image(), right.to_image(), judged_pixels(right));
                shown = shown || !within(d, ex.tolerance);
            }
            EXPECT_TRUE(shown) << "step " << step.id << " lists " << ex.mistakes[m].id
                               << ", which none of its scenes shows";
        }
    for (std::size_t m = 0; m < ex.mistakes.size(); ++m) {
        if (added.count(ex.mistakes[m].id)) {
            EXPECT_GT(listed[m], 0) << ex.mistakes[m].id;
        }
    }
}
