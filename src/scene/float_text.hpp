// The shortest text that reads back as the same float: the numbers in the
// scene file's messages (scene/scene_file.cpp) and in the files it writes
// (scene/scene_file_write.cpp).
#pragma once

#include <string>

namespace lightlab {

std::string float_text(float f);

}  // namespace lightlab
