// The languages LightLab speaks (English, Hungarian: the course's). Here,
// below the UI, because texts outside the UI are bilingual too: the
// exercise file's steps and mistakes (src/exercise/). The UI's strings and
// tr() are in ui/strings.hpp.
#pragma once

namespace lightlab {

enum class Language { English, Hungarian };

}  // namespace lightlab
