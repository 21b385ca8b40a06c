// What the checker found (exercise/judge.hpp): one result per step, the
// compile log; and the checklist it makes, as text for the terminal and as
// JSON for tools, the window and the page, with the JSON read back. No GL.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/student_files.hpp"
#include "scene/image_compare.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace lightlab {

// What one step came to. Judged: passed, or failed with the difference
// and the mistakes that match. Not judged: `failure` (the shaders did not
// build or finish), `waiting_for` (a step whose part this one needs does
// not pass yet: the exercise file's "needs"), or `not_applicable` (the
// step's lights cannot be given to these shaders, e.g. a vec3 light_pos is
// a point light only: the reason). Only a judged step can pass or fail.
struct StepResult {
    std::string id;
    bool passed = false;
    ImageDifference diff;              // in the worst scene
    std::size_t scene = 0;             // that scene (into Exercise::scenes)
    std::vector<std::size_t> mistakes;  // matching mistakes (into Exercise::mistakes)
    std::string failure;               // set when the step could not be judged (compile, timeout)
    std::string waiting_for;           // set: not judged yet, this step (an id) does not pass
    std::string not_applicable;        // set: not judged, these shaders cannot express the step (why)

    enum class State { Passed, Failed, Waiting, NotApplicable };
    State state() const;
    bool judged() const { return failure.empty() && waiting_for.empty() && not_applicable.empty(); }
};

// StepResult::not_applicable's reasons, as the JSON has them: the step's
// scene (StepResult::scene) has a directional light and the shaders only a
// point light (a vec3 light_pos), or the other way round (a light_dir alone).
inline constexpr const char* kOnlyPointLight = "only_point_light";
inline constexpr const char* kOnlyDirectionalLight = "only_directional_light";

// "passed", "failed", "waiting", "not_applicable": the JSON's "state".
const char* state_name(StepResult::State state);

struct CheckReport {
    bool compiled = true;
    std::vector<ShaderMessage> log;       // the compile log (errors; empty when it built)
    std::vector<ShaderMessage> warnings;  // what built but may not be meant: a name LightLab never sets, no #version
    bool finished = true;                 // false: the shaders did not finish in time
    std::vector<StepResult> steps;
    // The language of report_json's messages, titles and hints (the JSON's
    // "language", read back): `lightlab check --language`, the window's own
    // when the window starts the check.
    Language language = Language::English;
    // Built, finished, and every step passed or not applicable (a waiting
    // step is not done).
    bool passed() const;
};

// The sum of the points (ExerciseStep::points) of the steps that passed or
// do not apply (a correct solution in the course's conventions, with a vec3
// light_pos, has no directional light to judge: it is not marked down for
// it, as passed() does not fail it); a failed or waiting step, and every
// step of shaders that did not build or finish, scores 0.
double report_score(const Exercise& exercise, const CheckReport& report);

// A compile-log or warning message in `language`: the checker's own
// messages (an empty or binary file, no main, #include refused, no
// #version, an interface type or location, ...) said in Hungarian, by the
// parts they are made of; the driver's messages, and every name and
// number, stay as written.
std::string log_message_text(const std::string& message, Language language);

// One step's sentence for the report and the JSON: why it was not judged
// (the checker's reasons in `language`), or how it differs and which
// mistake that looks like.
std::string step_message(const Exercise& exercise, const StepResult& step, Language language);

// {"passed", "language", "compile": {"ok", "log"}, "finished", "warnings",
// "steps": [{"id", "title", "hint", "state", "message", ...}]}
// (docs/exercise.md): ids as they are, texts in report.language.
std::string report_json(const Exercise& exercise, const CheckReport& report);
// report_json read back (the exercise window reads its child's check so):
// the steps must be the exercise's, in its order; their scenes and
// mistakes are found by name in `exercise`, the reason a step was not
// judged from "failure" (the checker's own words, not the translated
// message), so that step_message() can say them in any language. Throws
// ExerciseError, one line, for text that is not such a report.
CheckReport read_report_json(const Exercise& exercise, const nlohmann::json& report);
// What a new report says against the one before: "world_normal now
// passes", "ambient now fails", by step id, in the steps' order.
std::vector<std::string> report_changes(const CheckReport& before, const CheckReport& after);
// The checklist: the compile log and the warnings, one line per step ([ok],
// [XX], or [--] for a step not judged), the message and the hint under a
// cross, the message under [--], and the count of passed, failed and
// waiting steps.
std::string report_text(const Exercise& exercise, const CheckReport& report, Language language);
// The line after the checklist about the pictures of the failed steps
// (`lightlab check --out`, written for judged failed steps only): where
// they are when `out_dir` is set, else how to get them, and what the
// three pictures show. Empty when no judged step failed.
std::string report_pictures_line(const CheckReport& report, const std::string& out_dir, Language language);
// The steps that --out draws: judged and failed.
bool has_pictures(const StepResult& step);

}  // namespace lightlab
