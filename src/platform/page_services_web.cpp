// The page's services in a browser (see page_services.hpp): the status is
// one JSON object in <pre id="status">, written again at each change; the
// rest goes to the page's JavaScript (EM_ASM) and web/shell.html.
#include "platform/page_services.hpp"

#include <SDL.h>
#include <emscripten.h>

#include <nlohmann/json.hpp>

#include <string>
#include <utility>

namespace lightlab {

namespace {

struct PageStatus {
    bool ready = false;
    long long frames = 0;
    std::string renderer, error;
    bool stopped = false;
    int exit_code = 0;
    nlohmann::json probe, report;  // parsed once when given, written every frame
    bool capture_requested = false;
    long long captures = 0;
};

PageStatus& status() {
    static PageStatus s;
    return s;
}

void write_status() {
    const PageStatus& s = status();
    nlohmann::json j = {{"ready", s.ready},       {"frames", s.frames}, {"renderer", s.renderer},
                        {"error", s.error},       {"stopped", s.stopped}, {"exit_code", s.exit_code},
                        {"captures", s.captures}, {"probe", s.probe},
                        {"report", s.report}};
    const std::string text = j.dump();
    EM_ASM({ var e = document.getElementById('status'); if (e) e.textContent = UTF8ToString($0); }, text.c_str());
}

}  // namespace

void page_status_frame(const std::string& renderer) {
    PageStatus& s = status();
    s.ready = true;
    ++s.frames;
    if (s.renderer.empty()) s.renderer = renderer;
    write_status();
}

void page_status_error(const std::string& message) {
    status().error = message;
    write_status();
}

void page_status_stopped(int exit_code) {
    status().exit_code = exit_code;
    status().stopped = true;
    write_status();
}

void page_status_probe(const std::string& json_object) {
    status().probe = nlohmann::json::parse(json_object, nullptr, false);
    write_status();
}

void page_status_report(const std::string& json_object) {
    status().report = nlohmann::json::parse(json_object, nullptr, false);
    write_status();
    // The page's editor marks the compile messages' lines (web/page.js).
    EM_ASM({ if (window.LightLabPage) LightLabPage.report(UTF8ToString($0)); }, json_object.c_str());
}

bool page_capture_requested() { return std::exchange(status().capture_requested, false); }
void page_request_capture() { status().capture_requested = true; }
void page_capture_written() {
    ++status().captures;
    write_status();
}

void page_persist_files() {
    EM_ASM({
        FS.syncfs(false, function(err) {
            if (err) console.error('LightLab: the exercise folder was not stored in the browser: ' + err);
        });
    });
}

void page_offer_download(const std::string& path) {
    EM_ASM(
        {
            var path = UTF8ToString($0);
            LightLabPage.offer(path.split('/').pop(), FS.readFile(path), 'application/octet-stream');
        },
        path.c_str());
}

void page_notice(const std::string& text) {
    EM_ASM({ if (window.LightLabPage) LightLabPage.notice(UTF8ToString($0)); }, text.c_str());
}

std::string page_public_text(const std::string& text) {
    // page.js's localPath(): /course/HOST/PATH is the copy of
    // PROTOCOL//HOST/PATH; a path begins the text or follows a space or a quote.
    static const std::string protocol = emscripten_run_script_string("location.protocol");
    static const std::string prefix = kPageCourseDir;
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const bool starts = i == 0 || text[i - 1] == ' ' || text[i - 1] == '"' || text[i - 1] == '\'';
        if (starts && text.compare(i, prefix.size(), prefix) == 0) {
            out += protocol + "//";
            i += prefix.size();
        } else {
            out += text[i++];
        }
    }
    return out;
}

void page_exercise_files(const std::string& dir, const std::string& vertex, const std::string& fragment,
                         const std::string& name) {
    EM_ASM({ if (window.LightLabPage) LightLabPage.setExercise(UTF8ToString($0), UTF8ToString($1), UTF8ToString($2), UTF8ToString($3)); },
           dir.c_str(), vertex.c_str(), fragment.c_str(), name.c_str());
}

void page_copy_text(const char* text) {
    SDL_SetClipboardText(text);  // SDL's own copy, inside the page (ImGui's paste reads it)
    EM_ASM(
        {
            // A secure page (https or localhost) only; elsewhere the copy
            // stays inside the page, as it is without this.
            if (navigator.clipboard && navigator.clipboard.writeText)
                navigator.clipboard.writeText(UTF8ToString($0)).catch(function() {});
        },
        text);
}

}  // namespace lightlab
