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

// "passed", "failed", "waiting", "not_applicable": the JSON's "state".
const char* state_name(StepResult::State state);

struct CheckReport {
    bool compiled = true;
    std::vector<ShaderMessage> log;       // the compile log (errors; empty when it built)
    std::vector<ShaderMessage> warnings;  // what built but may not be meant: a name LightLab never sets, no #version
    bool finished = true;                 // false: the shaders did not finish in time
    std::vector<StepResult> steps;
    // Built, finished, and every step passed or not applicable (a waiting
    // step is not done).
    bool passed() const;
};

// One step's sentence for the report and the JSON.
std::string step_message(const Exercise& exercise, const StepResult& step, Language language);

// {"passed", "compile": {"ok", "log": [...]}, "steps": [...]}: issue 12's format.
std::string report_json(const Exercise& exercise, const CheckReport& report);
// report_json read back (the exercise window reads its child's check so):
// the steps' scenes and mistakes found by name in `exercise`, so that
// step_message() can say them in the window's language. Throws
// ExerciseError, one line, for text that is not such a report.
CheckReport read_report_json(const Exercise& exercise, const nlohmann::json& report);
// What a new report says against the one before: "world_normal now
// passes", "ambient now fails", by step id, in the steps' order.
std::vector<std::string> report_changes(const CheckReport& before, const CheckReport& after);
// The checklist, one line per step and its message under a failed one.
std::string report_text(const Exercise& exercise, const CheckReport& report, Language language);

}  // namespace lightlab
