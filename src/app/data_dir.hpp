// Where LightLab finds its shaders/, scenes/ and assets/ folders.
#pragma once

#include <string>

namespace lightlab {

// $LIGHTLAB_DATA_DIR if set; else the folder above the executable if it has
// shaders/ (an installed or copied tree); else the source tree it was built from.
std::string data_dir();
std::string shader_dir();          // data_dir()/shaders
std::string default_scene_path();  // data_dir()/scenes/default.json

}  // namespace lightlab
