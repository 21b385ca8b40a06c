// Scene files (JSON, docs/scene-format.md): load with validation, save.
// Every problem is reported as one line naming the file and the key path:
//   scene.json: objects[1].material.shininess: expected a number >= 0, got "high"
#pragma once

#include "scene/scene.hpp"

#include <nlohmann/json_fwd.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab {

namespace json_reader {
class Warnings;
}

// Thrown for any bad scene file or value; what() is the one-line message.
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct SceneLoadResult {
    Scene scene;
    std::vector<std::string> warnings;  // e.g. unknown keys, one line each
};

// Parse JSON text; `name` is used in messages (usually the file path) and
// `base_dir` becomes Scene::base_dir. Throws SceneError.
SceneLoadResult parse_scene(const std::string& json_text, const std::string& name,
                            const std::string& base_dir);

// A scene from JSON parsed already by json_reader::parse_json (an exercise
// file's scenes, exercise/exercise.cpp): key paths from `root`, warnings
// added to `warnings`. Throws json_reader::Problem; base_dir is left empty.
Scene scene_from_json(const nlohmann::json& root, json_reader::Warnings& warnings);

// Read and parse a file; base_dir is the file's folder. Throws SceneError
// (also for a missing file, a directory, unreadable or oversized file).
SceneLoadResult load_scene_file(const std::string& path);

// Serialize every key (so a loaded and saved scene round-trips).
std::string scene_to_json(const Scene& scene);

// Write atomically (scene/atomic_file.hpp: the old file stays whole until
// the new one is). Paths in the scene are written as they are held. Throws
// SceneError.
void save_scene_file(const Scene& scene, const std::string& path);

}  // namespace lightlab
