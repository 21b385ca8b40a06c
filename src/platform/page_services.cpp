// The page's services on the desktop, where there is no page: each does
// nothing (see page_services.hpp; the browser's are page_services_web.cpp).
#include "platform/page_services.hpp"

namespace lightlab {

void page_status_frame(const std::string&) {}
void page_status_error(const std::string&) {}
void page_status_stopped(int) {}
void page_status_probe(const std::string&) {}
void page_status_report(const std::string&) {}
bool page_capture_requested() { return false; }
void page_request_capture() {}
void page_capture_written() {}
void page_persist_files() {}
void page_offer_download(const std::string&) {}
void page_copy_text(const char*) {}
void page_notice(const std::string&) {}
std::string page_public_text(const std::string& text) { return text; }
void page_exercise_files(const std::string&, const std::string&, const std::string&, const std::string&) {}

}  // namespace lightlab
