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

}  // namespace lightlab
