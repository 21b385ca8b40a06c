// What a browser's page offers the program: its status for scripts and
// tests, captures, the student's files kept, downloads, the system's
// clipboard (platform/page_services_web.cpp). On the desktop each is
// nothing (platform/page_services.cpp): the window title, stderr and the
// user's own disk say or do the same.
#pragma once

#include <string>

namespace lightlab {

// The page's status for scripts and tests (<pre id="status">: ready, frame
// count, GL renderer, last error, whether the program stopped and its exit code).
void page_status_frame(const std::string& renderer);
void page_status_error(const std::string& message);
void page_status_stopped(int exit_code);
// The pixel probe's last result, a JSON object's text (the status's "probe").
void page_status_probe(const std::string& json_object);
// The exercise check's last report, its JSON (docs/exercise.md; the status's "report").
void page_status_report(const std::string& json_object);

// Tests and scripts of the page ask for the next frame as a PNG
// (lightlab_web_capture() in web/web_main.cpp): true once per request. The
// window then writes it to kPageCapturePath and calls page_capture_written()
// (the status's "captures" counts them). Never true on the desktop.
inline constexpr const char* kPageCapturePath = "/capture.png";
bool page_capture_requested();
void page_request_capture();
void page_capture_written();

// In a browser: what was written under /persist (the student's exercise
// folder) is copied to the browser's storage (IndexedDB, web/shell.html),
// where the next visit finds it.
void page_persist_files();

// In a browser: the file at `path` (in the page's memory file system) is
// handed to the user as a download of the same name.
void page_offer_download(const std::string& path);

// In a browser: `text` (what ImGui's Ctrl+C or Ctrl+X took) goes to SDL's
// clipboard, and also to the system's, which SDL cannot reach there; the
// desktop's SDL does both itself. Pasting goes the other way through the
// page's paste event (web/shell.html, ImGuiSession::paste_text).
void page_copy_text(const char* text);

// In a browser: one line shown above the canvas until closed (web/page.js):
// a file of the course's server that could not be read.
void page_notice(const std::string& text);
// Where web/page.js puts its copies of the course's files: /course/HOST/PATH.
inline constexpr const char* kPageCourseDir = "/course/";
// In a browser, `text` with each such copy's path named by its URL again.
// On the desktop, `text`.
std::string page_public_text(const std::string& text);

// In a browser, the exercise page's editor and hand-in (web/page.js, the
// editor web/editor/editor.js): the student's folder, the two files' names
// and the exercise's name. The page's editor saves into that folder; the
// window sees the save, as one from any other editor, and checks it.
void page_exercise_files(const std::string& dir, const std::string& vertex, const std::string& fragment,
                         const std::string& name);

}  // namespace lightlab
