// The exercise window's shader editor: the student's two files (vertex
// shader above, fragment shader below), edited in the window and saved with Ctrl+S or
// its button, which starts the check as a save from any other editor does
// (the window watches the files' stamp). In a browser it is the only
// editor there is (docs/web.md); on the desktop it opens with
// `exercise DIR --editor`, beside the student's own editor.
#pragma once

#include "app/exercise_files.hpp"
#include "scene/language.hpp"

#include <array>
#include <string>

namespace lightlab {

class ShaderEditor {
public:
    // Reads both files; a file whose text the editor holds unsaved keeps it.
    void load(const ExerciseConfig& cfg, const Exercise& exercise);
    // The window at (x, y), w x h points. True when a file was saved (its
    // message, or why it was not, in message()).
    bool draw(float x, float y, float w, float h);
    const std::string& message() const { return message_; }
    // Writes the files whose text changed (Ctrl+S, the window's key); true
    // when one was written.
    bool save();
    bool modified() const;

    struct File {
        std::string name, path;
        std::string text, saved;  // in the editor; as on disk
    };
    std::array<File, 2> files;  // vertex, fragment

private:
    std::string message_;
};

}  // namespace lightlab
