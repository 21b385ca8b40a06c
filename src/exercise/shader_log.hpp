// The drivers' compile and link logs of the student's shaders, read as
// file:line messages. Each stage is compiled on its own, from one source
// string, so a log belongs to one file whatever its format says; five
// formats are known (one line each):
//   Mesa            0:12(5): error: syntax error, unexpected ...
//   NVIDIA          0(12) : error C0000: syntax error, unexpected ...
//   ANGLE (WebGL)   ERROR: 0:49: 'xyz' : syntax error
//   AMD             ERROR: 0:49: error(#132) Syntax error: ...
//   Intel, Windows  ERROR: 0:49: 'xyz' : syntax error   (or ERROR: 0:49: ...)
// The last three do not say the stage: which is why each stage's log is read
// with its own file name. Pure text, no GL. See also student_files.hpp.
#pragma once

#include "exercise/student_files.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lightlab {

// Where one log line says it is: the source string, the line (0 where the
// driver gives none) and the rest, with the severity first ("error: ...",
// "error C0000: ...", "error(#132) ..."). Nullopt for a line in none of the
// five formats.
struct LogPosition {
    int source = 0;
    int line = 0;
    std::string message;
};
std::optional<LogPosition> parse_log_position(const std::string& line);

// One stage's compile log as messages of `file`. A line in no known format
// is kept whole as a message about the file (line 0); the drivers' closing
// summaries ("ERROR: 2 compilation errors.  No code generated.") are left
// out where a positioned message says more. Never empty: an empty log of a
// failed compile says so.
std::vector<ShaderMessage> parse_compile_log(const std::string& log, const std::string& file);

// The link log: every line a message about a whole file, the vertex file's
// where the line names the vertex stage alone, else the fragment file's
// (where the stages' inputs meet the outputs and the output is written).
std::vector<ShaderMessage> parse_link_log(const std::string& log, const std::string& vertex_file,
                                          const std::string& fragment_file);

}  // namespace lightlab
