// The exercise's files (see exercise_files.hpp).
#include "app/exercise_files.hpp"

#include "app/data_dir.hpp"
#include "exercise/student_files.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

namespace lightlab {

namespace fs = std::filesystem;

std::optional<Exercise> load_exercise(const ExerciseConfig& cfg) {
    try {
        return load_exercise_file(cfg.exercise_path.empty() ? default_exercise_path() : cfg.exercise_path);
    } catch (const ExerciseError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return std::nullopt;
    }
}

std::optional<std::string> missing_student_file(const ExerciseConfig& cfg, const Exercise& exercise) {
    std::error_code ec;
    if (!fs::is_directory(cfg.dir, ec)) return cfg.dir + ": not a folder";
    for (const std::string& f : {exercise.vertex_file, exercise.fragment_file})
        if (!fs::exists(fs::path(cfg.dir) / f, ec))
            return cfg.dir + ": no " + f + " (lightlab exercise new " + cfg.dir + " writes the starting point)";
    return std::nullopt;
}

std::string default_exercise_path() { return (fs::path(data_dir()) / "exercises" / "lights.json").string(); }

StarterFiles write_starter_files(const ExerciseConfig& cfg, const Exercise& exercise) {
    StarterFiles out;
    std::error_code ec;
    const fs::path dir(cfg.dir);
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
        out.error = cfg.dir + ": not a folder";
        return out;
    }
    const std::pair<std::string, std::string> files[] = {{exercise.vertex_file, skeleton_vertex_shader()},
                                                         {exercise.fragment_file, skeleton_fragment_shader()}};
    for (const auto& [name, text] : files)
        if (fs::exists(dir / name, ec) || fs::is_symlink(dir / name, ec)) {
            out.error = (dir / name).string() + ": exists already (exercise new never overwrites)";
            return out;
        }
    fs::create_directories(dir, ec);
    if (ec) {
        out.error = cfg.dir + ": cannot make the folder (" + ec.message() + ")";
        return out;
    }
    for (const auto& [name, text] : files) {
        std::ofstream file(dir / name, std::ios::binary);
        file << text;
        if (!file.flush()) {
            out.error = (dir / name).string() + ": cannot be written";
            return out;
        }
        out.written.push_back((dir / name).string());
    }
    return out;
}

std::string student_files_stamp(const ExerciseConfig& cfg, const Exercise& exercise) {
    std::string stamp;
    for (const std::string& f : {exercise.vertex_file, exercise.fragment_file}) {
        std::error_code ec;
        const fs::path p = fs::path(cfg.dir) / f;
        const auto time = fs::last_write_time(p, ec);
        // libc++ counts file times in 128 bits (emscripten): the low 64 tell a save too.
        stamp += std::to_string(ec ? 0LL : static_cast<long long>(time.time_since_epoch().count())) + ":" +
                 std::to_string(fs::file_size(p, ec)) + ";";
    }
    return stamp;
}

}  // namespace lightlab
