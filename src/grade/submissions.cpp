// A class's submissions (see submissions.hpp): the class zip or folder
// listed into entries, the entries grouped per student, each student's
// files read (zips inside opened from memory) and their two shaders chosen.
// Archive paths are never used as paths on disk: only the two chosen
// shaders are written, under fixed names, in a folder whose name we make.
#include "grade/submissions.hpp"

#include <archive.h>
#include <archive_entry.h>
#include <openssl/evp.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <tuple>

namespace lightlab {

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Text helpers
// ---------------------------------------------------------------------------

std::string lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return s;
}

bool ends_with(const std::string& s, std::string_view tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The code point of the UTF-8 sequence at s[i], advancing i past it; none
// (i advanced by one byte) for an invalid sequence.
std::optional<char32_t> next_code_point(std::string_view s, std::size_t& i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    int extra = 0;
    char32_t cp = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the second byte's range (overlongs, surrogates, > U+10FFFF out)
    if (c < 0x80) {
        ++i;
        return c;
    } else if (c >= 0xC2 && c <= 0xDF) {
        extra = 1, cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
        extra = 2, cp = c & 0x0F;
        if (c == 0xE0) lo = 0xA0;
        if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        extra = 3, cp = c & 0x07;
        if (c == 0xF0) lo = 0x90;
        if (c == 0xF4) hi = 0x8F;
    } else {
        ++i;
        return std::nullopt;
    }
    if (i + std::size_t(extra) >= s.size() || byte(i + 1) < lo || byte(i + 1) > hi) {
        ++i;
        return std::nullopt;
    }
    for (int k = 1; k <= extra; ++k) {
        const unsigned char b = byte(i + std::size_t(k));
        if ((b & 0xC0) != 0x80) {
            ++i;
            return std::nullopt;
        }
        cp = (cp << 6) | (b & 0x3F);
    }
    i += std::size_t(extra) + 1;
    return cp;
}

bool is_control(char32_t cp) { return cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0); }

// A name as it may go into a note, a report or JSON: one line of valid
// UTF-8 (control characters and invalid bytes become '?').
std::string printable(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t start = i;
        const std::optional<char32_t> cp = next_code_point(s, i);
        if (!cp || is_control(*cp))
            out += '?';
        else
            out.append(s.substr(start, i - start));
    }
    return out;
}

bool has_control(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::optional<char32_t> cp = next_code_point(s, i);
        if (cp && is_control(*cp)) return true;
    }
    return false;
}

// The ASCII letter of a Latin letter with a diacritic ("á" -> 'a', "ő" ->
// 'o'), for the work folder's names; 0 for anything else.
char ascii_letter(char32_t cp) {
    static constexpr std::string_view latin1 =  // U+00C0..U+00FF
        "AAAAAAACEEEEIIIIDNOOOOO_OUUUUYTsaaaaaaaceeeeiiiidnooooo_ouuuuyty";
    static constexpr std::string_view extended_a =  // U+0100..U+017F
        "AaAaAaCcCcCcCcDdDdEeEeEeEeEeGgGgGgGgHhHhIiIiIiIiIiIiJjKkkLlLlLlL"
        "lLlNnNnNnnNnOoOoOoOoRrRrRrSsSsSsSsTtTtTtUuUuUuUuUuUuWwYyYZzZzZzs";
    if (cp >= 0xC0 && cp <= 0xFF) return latin1[cp - 0xC0];
    if (cp >= 0x100 && cp <= 0x17F) return extended_a[cp - 0x100];
    return 0;
}

// Letters and digits, accents dropped, anything else one '_'; at most
// `most` characters. Never empty, never '.' or '/'.
std::string ascii_safe(std::string_view s, std::size_t most) {
    std::string out;
    for (std::size_t i = 0; i < s.size() && out.size() < most;) {
        const std::optional<char32_t> cp = next_code_point(s, i);
        char c = 0;
        if (cp && *cp < 0x80 && std::isalnum(static_cast<unsigned char>(*cp)))
            c = char(*cp);
        else if (cp)
            c = ascii_letter(*cp);
        if (c == 0 || c == '_') {
            if (!out.empty() && out.back() != '_') out += '_';
        } else {
            out += c;
        }
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out.empty() ? "student" : out;
}

std::string join(const std::vector<std::string>& parts, std::size_t from = 0, std::string_view sep = "/") {
    std::string out;
    for (std::size_t i = from; i < parts.size(); ++i) {
        if (i > from) out += sep;
        out += parts[i];
    }
    return out;
}

// "a, b, c", shortened after `most`: "a, b, ... (12 more)".
std::string listed(const std::vector<std::string>& items, std::size_t most = 10) {
    std::vector<std::string> shown(items.begin(), items.begin() + std::ptrdiff_t(std::min(most, items.size())));
    std::string out = join(shown, 0, ", ");
    if (items.size() > most) out += ", ... (" + std::to_string(items.size() - most) + " more)";
    return out;
}

std::string size_text(std::uint64_t bytes) {
    if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
    if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
    return std::to_string(bytes) + " bytes";
}

// ---------------------------------------------------------------------------
// Names: Moodle's, the shaders', the junk
// ---------------------------------------------------------------------------

// "Full Name_123456_assignsubmission_file_rest": the name, the participant
// number, the plugin ("file", "onlinetext") and what follows (a file name
// with "folders" off; empty for a folder).
struct MoodleName {
    std::string name, id, plugin, rest;
    std::string prefix() const { return name + "_" + id + "_assignsubmission_" + plugin + "_"; }
};

std::optional<MoodleName> parse_moodle(std::string_view entry) {
    constexpr std::string_view marker = "_assignsubmission_";
    const std::size_t at = entry.find(marker);
    if (at == std::string_view::npos) return std::nullopt;
    const std::string_view before = entry.substr(0, at);
    const std::size_t cut = before.rfind('_');
    if (cut == std::string_view::npos || cut == 0 || cut + 1 == before.size()) return std::nullopt;
    const std::string_view id = before.substr(cut + 1);
    if (!std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
    const std::string_view after = entry.substr(at + marker.size());
    const std::size_t end = after.find('_');
    if (end == std::string_view::npos || end == 0) return std::nullopt;
    const std::string_view plugin = after.substr(0, end);
    if (!std::all_of(plugin.begin(), plugin.end(), [](char c) { return c >= 'a' && c <= 'z'; })) return std::nullopt;
    return MoodleName{std::string(before.substr(0, cut)), std::string(id), std::string(plugin),
                      std::string(after.substr(end + 1))};
}

enum class Stage { Vertex, Fragment };

// Which stage a file's name says it is: .vert .vs .vsh / .frag .fs .fsh,
// or .glsl with "vert" in the stem or a stem ending in "vs" ("frag",
// "pixel", "fs" for a fragment shader); none when it says neither or both.
std::optional<Stage> candidate_stage(const std::string& file_name) {
    const std::string name = lower(file_name);
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0) return std::nullopt;
    const std::string ext = name.substr(dot + 1), stem = name.substr(0, dot);
    if (ext == "vert" || ext == "vs" || ext == "vsh") return Stage::Vertex;
    if (ext == "frag" || ext == "fs" || ext == "fsh") return Stage::Fragment;
    if (ext != "glsl") return std::nullopt;
    const bool vertex = stem.find("vert") != std::string::npos || ends_with(stem, "vs");
    const bool fragment =
        stem.find("frag") != std::string::npos || stem.find("pixel") != std::string::npos || ends_with(stem, "fs");
    if (vertex == fragment) return std::nullopt;
    return vertex ? Stage::Vertex : Stage::Fragment;
}

bool is_zip_name(const std::string& file_name) { return ends_with(lower(file_name), ".zip"); }

// What the zip tools of macOS and Windows and the students' tools leave
// behind: never a submission, ignored without a note.
bool is_junk(const std::vector<std::string>& parts, bool folder) {
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const bool last = i + 1 == parts.size();
        if (parts[i] == "__MACOSX") return true;
        if (parts[i][0] == '.' && (!last || folder)) return true;  // .git/, .vs/, .idea/
        if (last && (parts[i] == ".DS_Store" || parts[i].rfind("._", 0) == 0)) return true;
    }
    return false;
}

// ---------------------------------------------------------------------------
// Entries: what a zip or a folder holds
// ---------------------------------------------------------------------------

struct Entry {
    // The path's components below where it was read from; for a name
    // refused as a path ("../x", "/etc/x"), its components as written.
    std::vector<std::string> parts;
    std::string shown;    // the name as written, printable: for a note
    bool absolute = false;  // a refused name that starts at a root: nobody's
    bool bad_name = false;  // refused for its name ("..", absolute): never listed as a file
    bool folder = false;
    std::optional<std::string> refused;  // why it is not used: a note
    std::uint64_t size = 0;              // the folder input's: from stat
    std::string bytes;                   // read: a candidate or a zip
    bool has_bytes = false;
    std::string disk_path;  // the folder input's: read when the student's turn comes
};

// The components of an archive's name, or why it is refused; none for junk
// and for a name that is no file ("./").
struct NameCheck {
    bool junk = false;
    Entry entry;
};

NameCheck check_archive_name(std::string_view raw, bool folder) {
    NameCheck out;
    Entry& e = out.entry;
    e.shown = printable(raw);
    e.folder = folder;
    // A backslash is a separator: Windows' zip tools write them, and
    // "..\\x" must be seen as the ".." it is.
    std::string part;
    for (std::size_t i = 0; i <= raw.size(); ++i) {
        if (i == raw.size() || raw[i] == '/' || raw[i] == '\\') {
            if (!part.empty() && part != ".") e.parts.push_back(part);
            part.clear();
        } else {
            part += raw[i];
        }
    }
    const bool drive = raw.size() >= 2 && raw[1] == ':' && std::isalpha(static_cast<unsigned char>(raw[0]));
    e.absolute = !raw.empty() && (raw[0] == '/' || raw[0] == '\\' || drive);
    e.bad_name = true;
    if (raw.empty())
        e.refused = "a name that cannot be read";
    else if (e.absolute)
        e.refused = "an absolute path, refused";
    else if (std::find(e.parts.begin(), e.parts.end(), "..") != e.parts.end())
        e.refused = "a name with '..', refused";
    else if (has_control(raw))
        e.refused = "a control character in the name, refused";
    else
        e.bad_name = false;
    if (!e.refused && (e.parts.empty() || is_junk(e.parts, folder))) out.junk = true;
    return out;
}

// Why a file with these bytes is no shader text: binary (check_shader_text's
// test: a control byte or not UTF-8), or a NUL; none when it is text.
std::optional<std::string> binary_problem(const std::string& file, const std::string& bytes) {
    if (bytes.find('\0') != std::string::npos) return "not a text file (a NUL byte)";
    const std::optional<ShaderMessage> m = check_shader_text(file, bytes);
    if (m && m->message.rfind("not a text file", 0) == 0) return m->message;
    return std::nullopt;
}

// After a candidate's bytes are read: refused when binary.
void check_candidate(Entry& e) {
    if (auto why = binary_problem(e.parts.back(), e.bytes)) {
        e.refused = *why + ", skipped";
        e.bytes.clear();
        e.has_bytes = false;
    }
}

std::string over_file_limit(const SubmissionLimits& limits) {
    return "larger than " + size_text(limits.max_file_bytes) + ", skipped";
}

// What may still be unpacked and listed: an archive's own, and one
// student's zips together (so that zips of zips cannot multiply the work).
struct Budget {
    std::uint64_t bytes;
    std::size_t entries;
};

struct Listing {
    std::vector<Entry> entries;
    std::optional<std::string> refused;  // the whole archive: why (over a limit, unreadable)
};

// ---------------------------------------------------------------------------
// Reading a zip (libarchive, streaming, from a file or from memory)
// ---------------------------------------------------------------------------

using ArchivePtr = std::unique_ptr<archive, decltype(&archive_read_free)>;

std::string archive_message(archive* a) {
    const char* m = archive_error_string(a);
    return printable(m != nullptr ? m : "unknown error");
}

ArchivePtr new_zip_reader() {
    ArchivePtr a(archive_read_new(), &archive_read_free);
    if (a) archive_read_support_format_zip(a.get());
    return a;
}

// The entry's name as its bytes: UTF-8 when libarchive has it so, else as
// stored (libarchive gives the raw bytes in the C locale).
std::string entry_name(archive_entry* e) {
    if (const char* u = archive_entry_pathname_utf8(e)) return u;
    if (const char* p = archive_entry_pathname(e)) return p;
    return {};
}

// Why libarchive's entry is not a plain file or folder; none when it is.
std::optional<std::string> special_entry(archive_entry* e) {
    if (archive_entry_is_encrypted(e)) return "encrypted, not read";
    if (archive_entry_hardlink(e) != nullptr) return "a hard link, refused";
    const auto type = archive_entry_filetype(e);
    if (type == AE_IFLNK || archive_entry_symlink(e) != nullptr) {
        const char* target = archive_entry_symlink(e);
        return "a symbolic link" + (target ? " (to " + printable(target) + ")" : std::string()) + ", refused";
    }
    if (type != AE_IFREG && type != AE_IFDIR) return "a device or special file, refused";
    return std::nullopt;
}

struct DataRead {
    std::uint64_t bytes = 0;
    bool over = false;   // more than the cap: stopped at cap + 1
    bool failed = false;
    bool fatal = false;  // the archive cannot go on
    std::string error;
};

// The current entry's data into `out`, never more than cap + 1 bytes
// (whatever its header says).
DataRead read_entry_data(archive* a, std::uint64_t cap, std::string& out) {
    DataRead r;
    cap = std::min<std::uint64_t>(cap, 1ull << 62);  // cap + 1 stays a number
    std::array<char, 64 << 10> chunk;
    for (;;) {
        const std::uint64_t want = std::min<std::uint64_t>(chunk.size(), cap + 1 - r.bytes);
        const la_ssize_t n = archive_read_data(a, chunk.data(), std::size_t(want));
        if (n < 0) {
            r.failed = true;
            r.fatal = n == ARCHIVE_FATAL;
            r.error = archive_message(a);
            return r;
        }
        if (n == 0) return r;
        out.append(chunk.data(), std::size_t(n));
        r.bytes += std::uint64_t(n);
        if (r.bytes > cap) {
            r.over = true;
            return r;
        }
    }
}

// Every entry of an open zip: names checked, candidates and zips read (up
// to their limits), the rest only listed. `shared` (may be null) is drawn
// from as well as the archive's own limits.
Listing read_zip(archive* a, const SubmissionLimits& limits, Budget* shared) {
    Listing out;
    Budget own{limits.max_unpacked_bytes, limits.max_entries};
    const auto bytes_left = [&] { return shared ? std::min(own.bytes, shared->bytes) : own.bytes; };
    const auto over_bytes = [&] {
        return std::string(shared && shared->bytes < own.bytes ? "with the other zips of this submission, " : "") +
               "unpacks to more than " + size_text(limits.max_unpacked_bytes);
    };
    for (;;) {
        archive_entry* ae = nullptr;
        const int r = archive_read_next_header(a, &ae);
        if (r == ARCHIVE_EOF) break;
        if (r == ARCHIVE_FATAL) {
            out.refused = "cannot be read as a zip (" + archive_message(a) + ")";
            break;
        }
        if (own.entries == 0 || (shared && shared->entries == 0)) {
            out.refused = std::string(own.entries > 0 ? "with the other zips of this submission, " : "") +
                          "has more than " + std::to_string(limits.max_entries) + " entries";
            break;
        }
        --own.entries;
        if (shared) --shared->entries;

        NameCheck check = check_archive_name(entry_name(ae), archive_entry_filetype(ae) == AE_IFDIR);
        if (check.junk) continue;
        Entry e = std::move(check.entry);
        if (!e.refused && r != ARCHIVE_OK && r != ARCHIVE_WARN)  // this entry's header only: the next may do
            e.refused = "cannot be read (" + archive_message(a) + ")";
        if (!e.refused) e.refused = special_entry(ae);
        if (e.refused || e.folder) {
            out.entries.push_back(std::move(e));
            continue;
        }
        const std::string& file = e.parts.back();
        const bool candidate = candidate_stage(file).has_value(), zip = is_zip_name(file);
        if (!candidate && !zip) {  // only listed: shaders are text, nothing else is read
            // A zip inside a submission may not unpack to more than the
            // limit by its own word either (the sizes it declares): a bomb is
            // refused whole, as the teacher is told, though these files are
            // never unpacked. The class zip's own files are not counted so:
            // a class's PDFs and screenshots are no reason to refuse it.
            if (shared && archive_entry_size_is_set(ae)) {
                const std::uint64_t declared = std::uint64_t(std::max<la_int64_t>(0, archive_entry_size(ae)));
                if (declared > bytes_left()) {
                    out.refused = over_bytes();
                    break;
                }
                own.bytes -= declared;
                shared->bytes -= declared;
            }
            out.entries.push_back(std::move(e));
            continue;
        }
        const std::uint64_t cap = candidate ? std::min(limits.max_file_bytes, bytes_left()) : bytes_left();
        const DataRead d = read_entry_data(a, cap, e.bytes);
        if (d.bytes > bytes_left()) {  // the archive's limit (the cap was what was left), not the file's
            out.refused = over_bytes();
            break;
        }
        own.bytes -= d.bytes;
        if (shared) shared->bytes -= d.bytes;
        e.size = d.bytes;
        if (d.failed) {
            e.refused = "cannot be read (" + d.error + ")";
            e.bytes.clear();
        } else if (d.over) {
            e.refused = over_file_limit(limits);
            e.bytes.clear();
        } else {
            e.has_bytes = true;
            if (candidate) check_candidate(e);
        }
        out.entries.push_back(std::move(e));
        if (d.fatal) {
            out.refused = "cannot be read as a zip (" + d.error + ")";
            break;
        }
    }
    return out;
}

// ---------------------------------------------------------------------------
// Reading a folder (the class's, unpacked): listed first, read per student
// ---------------------------------------------------------------------------

// At most cap + 1 bytes of a regular file, never through a symlink (and
// never waiting on a FIFO put there after it was listed).
std::optional<std::string> read_disk_file(const std::string& path, std::uint64_t cap, bool& over) {
    over = false;
    cap = std::min<std::uint64_t>(cap, 1ull << 62);
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    struct stat st {};
    std::string out;
    bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    std::array<char, 64 << 10> chunk;
    while (ok && out.size() <= cap) {
        const std::size_t want = std::size_t(std::min<std::uint64_t>(chunk.size(), cap + 1 - out.size()));
        const ssize_t n = ::read(fd, chunk.data(), want);
        if (n < 0) ok = false;
        if (n <= 0) break;
        out.append(chunk.data(), std::size_t(n));
    }
    ::close(fd);
    if (!ok) return std::nullopt;
    over = out.size() > cap;
    return out;
}

Entry refusal(std::vector<std::string> parts, std::string shown, bool absolute, std::string why) {
    Entry e;
    e.parts = std::move(parts);
    e.shown = std::move(shown);
    e.absolute = absolute;
    e.folder = true;
    e.refused = std::move(why);
    return e;
}

std::vector<std::string> path_parts(const fs::path& relative) {
    std::vector<std::string> parts;
    for (const fs::path& p : relative) parts.push_back(p.string());
    return parts;
}

// Every file and folder below `root`, symlinks not followed (refused), at
// most max_entries below each of root's own entries (a student's folder).
Listing list_folder(const fs::path& root, const fs::path& work_dir, const SubmissionLimits& limits) {
    Listing out;
    std::error_code ec;
    const fs::path start = fs::weakly_canonical(root, ec);  // entries' paths compare with the work folder's
    fs::recursive_directory_iterator it(start, fs::directory_options::skip_permission_denied, ec), end;
    if (ec) throw SubmissionError(printable(root.string()) + ": cannot be read (" + ec.message() + ")");
    std::map<std::string, std::size_t> counts;  // entries seen below each top-level name
    for (; it != end; it.increment(ec)) {
        if (ec) {
            out.entries.push_back(
                refusal({}, printable(root.string()), true, "a folder that cannot be read (" + ec.message() + ")"));
            break;
        }
        Entry e;
        e.parts = path_parts(it->path().lexically_relative(start));
        e.shown = printable(join(e.parts));
        e.disk_path = it->path().string();
        const fs::file_status st = it->symlink_status(ec);
        e.folder = fs::is_directory(st);
        if (e.parts.empty()) continue;
        const bool work_folder = e.folder && it->path().lexically_normal() == work_dir;  // an earlier run's output
        if (is_junk(e.parts, e.folder) || work_folder) {
            if (e.folder) it.disable_recursion_pending();
            continue;
        }
        std::size_t& count = counts[e.parts[0]];
        if (++count > limits.max_entries) {
            if (e.folder) it.disable_recursion_pending();
            if (count == limits.max_entries + 1)
                out.entries.push_back(refusal({e.parts[0]}, printable(e.parts[0]), false,
                                              "more than " + std::to_string(limits.max_entries) +
                                                  " files and folders, the rest not read"));
            continue;
        }
        if (has_control(join(e.parts))) {
            e.refused = "a control character in the name, refused";
            e.bad_name = true;
            if (e.folder) it.disable_recursion_pending();
        } else if (fs::is_symlink(st)) {
            std::error_code link_ec;
            const fs::path target = fs::read_symlink(it->path(), link_ec);  // the link; its target is never opened
            e.refused = "a symbolic link" + (link_ec ? std::string() : " (to " + printable(target.string()) + ")") +
                        ", not followed";
        } else if (!e.folder && !fs::is_regular_file(st)) {
            e.refused = "a device or special file, refused";
        } else if (!e.folder) {
            e.size = it->file_size(ec);
        }
        out.entries.push_back(std::move(e));
    }
    return out;
}

// The folder input's candidates and zips are read when their student's turn
// comes (one student's files in memory at a time), drawing from `budget`.
void load_from_disk(Entry& e, const SubmissionLimits& limits, Budget& budget) {
    if (e.disk_path.empty() || e.folder || e.refused || e.has_bytes) return;
    const std::string& file = e.parts.back();
    const bool candidate = candidate_stage(file).has_value();
    if (!candidate && !is_zip_name(file)) return;
    const std::uint64_t limit = candidate ? limits.max_file_bytes : limits.max_unpacked_bytes;
    if (e.size > limit) {  // skipped without reading it
        e.refused = candidate ? over_file_limit(limits) : "larger than " + size_text(limit) + ", not opened";
        return;
    }
    if (e.size > budget.bytes) {
        e.refused = "with the other files of this submission, more than " + size_text(limits.max_unpacked_bytes) +
                    ", not read";
        return;
    }
    bool over = false;
    std::optional<std::string> bytes = read_disk_file(e.disk_path, std::min(limit, budget.bytes), over);
    if (!bytes) {
        e.refused = "cannot be read";
        return;
    }
    budget.bytes -= std::min<std::uint64_t>(bytes->size(), budget.bytes);
    if (over) {
        e.refused = candidate ? over_file_limit(limits) : "larger than " + size_text(limit) + ", not opened";
        return;
    }
    e.bytes = std::move(*bytes);
    e.has_bytes = true;
    if (candidate) check_candidate(e);
}

// ---------------------------------------------------------------------------
// Students: the class's entries grouped by Moodle's names or by folder
// ---------------------------------------------------------------------------

struct StudentFiles {
    StudentName who;
    std::string folder;                     // the primary source, as it was in SUBMISSIONS
    std::vector<std::string> sources;       // every folder or file prefix of this student
    std::vector<Entry> entries;             // parts relative to the submission
    std::vector<std::string> notes;
};

// The one folder at the class's root that holds the students (a zip of
// "Lab8-submissions/"): descended into when it is no student's own (no
// Moodle name, no shader directly in it, and something in it that looks
// like a student's folder).
std::optional<std::string> class_root(const std::vector<Entry>& entries) {
    std::set<std::string> top;
    bool root_file = false, shader_inside = false, folder_inside = false;
    for (const Entry& e : entries) {
        if (e.absolute || e.parts.empty() || (e.refused && std::count(e.parts.begin(), e.parts.end(), ".."))) continue;
        top.insert(e.parts[0]);
        if (e.parts.size() == 1 && !e.folder) root_file = true;
        if (e.parts.size() == 2 && !e.folder && candidate_stage(e.parts[1])) shader_inside = true;
        if (e.parts.size() >= 3 || (e.parts.size() == 2 && (e.folder || parse_moodle(e.parts[1]))))
            folder_inside = true;
    }
    if (top.size() != 1 || root_file || shader_inside || !folder_inside || parse_moodle(*top.begin()))
        return std::nullopt;
    return *top.begin();
}

// Who a top-level name is: Moodle's student (folder or file prefix), a
// student's zip ("alice.zip"), a plain folder; none for a stray file.
struct Owner {
    StudentName who;
    std::string source;      // the folder or file prefix
    std::string path_start;  // what the path inside the submission starts with (the rest of a prefixed name)
    bool primary = true;     // Moodle's file plugin, or no Moodle at all
};

std::optional<Owner> owner_of(const std::string& top, bool is_folder) {
    if (std::optional<MoodleName> m = parse_moodle(top)) {
        if (!is_folder && m->rest.empty()) return std::nullopt;
        // Another plugin's files (onlinetext) join the same student, in a folder named after it.
        std::string start = m->plugin == "file" ? m->rest : m->plugin + (m->rest.empty() ? "" : "/" + m->rest);
        return Owner{{m->name, m->id}, m->prefix(), start, m->plugin == "file"};
    }
    if (is_folder) return Owner{{top, ""}, top, "", true};
    if (is_zip_name(top) && top.size() > 4) return Owner{{top.substr(0, top.size() - 4), ""}, top, top, true};
    return std::nullopt;
}

std::vector<StudentFiles> group_students(std::vector<Entry> entries, std::vector<std::string>& class_notes) {
    const std::optional<std::string> root = class_root(entries);
    const std::string root_prefix = root ? *root + "/" : "";
    if (root)
        class_notes.push_back(printable(*root) + "/ is the only entry at the top: read as the folder of the students");
    std::map<std::pair<std::string, std::string>, StudentFiles> students;
    for (Entry& e : entries) {
        if (root && !e.absolute && !e.parts.empty() && e.parts[0] == *root) e.parts.erase(e.parts.begin());
        const bool outside = e.absolute || e.parts.empty() || e.parts[0] == "..";
        const bool top_is_folder = e.parts.size() >= 2 || e.folder;
        const std::optional<Owner> owner = outside ? std::nullopt : owner_of(e.parts[0], top_is_folder);
        if (!owner) {
            if (root && !e.absolute && e.parts.empty()) continue;  // the root folder's own entry
            class_notes.push_back(e.shown + ": " + e.refused.value_or("outside any student's folder, ignored"));
            continue;
        }
        StudentFiles& s = students[{owner->who.name, owner->who.id}];
        s.who = owner->who;
        const std::string source = root_prefix + owner->source;
        if (std::find(s.sources.begin(), s.sources.end(), source) == s.sources.end()) {
            s.sources.push_back(source);
            if (owner->primary && (s.folder.empty() || source < s.folder)) s.folder = source;
        }
        std::vector<std::string> inside;
        if (!owner->path_start.empty()) inside.push_back(owner->path_start);
        inside.insert(inside.end(), e.parts.begin() + 1, e.parts.end());
        if (e.refused) {
            const std::string path = printable(join(inside));
            s.notes.push_back(path.empty() ? *e.refused : path + ": " + *e.refused);
            if (e.bad_name || e.folder) continue;  // a refused file stays listed (the files seen, the candidates)
        }
        if (inside.empty()) continue;  // the student's folder itself
        e.parts = std::move(inside);
        e.shown = printable(join(e.parts));
        s.entries.push_back(std::move(e));
    }
    std::vector<StudentFiles> out;
    for (auto& [key, s] : students) {
        if (s.folder.empty()) s.folder = *std::min_element(s.sources.begin(), s.sources.end());
        s.who = {printable(s.who.name), printable(s.who.id)};  // as reported, and sorted
        s.folder = printable(s.folder);
        out.push_back(std::move(s));
    }
    return out;
}

// ---------------------------------------------------------------------------
// Zips inside a student's files
// ---------------------------------------------------------------------------

// Each zip among `entries` replaced by its files ("inner.zip/lights.frag"),
// down to max_nesting zips deep; a refused zip stays listed, with a note.
void open_inner_zips(std::vector<Entry>& entries, std::vector<std::string>& notes, const SubmissionLimits& limits,
                     Budget& budget, int depth) {
    std::vector<Entry> out;
    for (Entry& e : entries) {
        if (e.folder || e.refused || !e.has_bytes || !is_zip_name(e.parts.back())) {
            out.push_back(std::move(e));
            continue;
        }
        if (depth > limits.max_nesting) {
            notes.push_back(e.shown + ": a zip inside " + std::to_string(limits.max_nesting) +
                            " zips, not opened");
            e.bytes.clear();
            e.has_bytes = false;
            out.push_back(std::move(e));
            continue;
        }
        ArchivePtr a = new_zip_reader();
        Listing inner;
        if (!a || archive_read_open_memory(a.get(), e.bytes.data(), e.bytes.size()) != ARCHIVE_OK)
            inner.refused =
                "cannot be read as a zip (" + (a ? archive_message(a.get()) : std::string("no memory")) + ")";
        else
            inner = read_zip(a.get(), limits, &budget);
        a.reset();
        e.bytes.clear();
        e.has_bytes = false;
        if (inner.refused) {
            notes.push_back(e.shown + ": " + *inner.refused + ", not used");
            out.push_back(std::move(e));
            continue;
        }
        std::vector<Entry> files;
        for (Entry& f : inner.entries) {
            const std::string shown = e.shown + "/" + f.shown;
            if (f.refused) notes.push_back(shown + ": " + *f.refused);
            if (f.folder || f.bad_name) continue;
            f.parts.insert(f.parts.begin(), e.parts.begin(), e.parts.end());
            f.shown = shown;
            files.push_back(std::move(f));
        }
        open_inner_zips(files, notes, limits, budget, depth + 1);
        for (Entry& f : files) out.push_back(std::move(f));
    }
    entries = std::move(out);
}

// ---------------------------------------------------------------------------
// Choosing the two shaders
// ---------------------------------------------------------------------------

struct Choice {
    const Entry* chosen = nullptr;
    std::string problem;  // none, or several that differ
    bool none = false;
    std::optional<std::string> note;
};

Choice choose(Stage stage, const std::vector<Entry>& entries, const std::string& exercise_file) {
    const char* what = stage == Stage::Vertex ? "vertex shader" : "fragment shader";
    std::vector<const Entry*> candidates;
    std::vector<std::string> refused;
    for (const Entry& e : entries) {
        if (e.folder || candidate_stage(e.parts.back()) != stage) continue;
        if (e.has_bytes && !e.refused)
            candidates.push_back(&e);
        else
            refused.push_back(e.shown);
    }
    std::sort(candidates.begin(), candidates.end(), [](const Entry* a, const Entry* b) { return a->shown < b->shown; });
    std::vector<std::string> names;
    for (const Entry* c : candidates) names.push_back(c->shown);
    const std::size_t dot = exercise_file.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : " (" + exercise_file.substr(dot) + ")";
    Choice out;
    if (candidates.empty()) {
        out.none = true;
        out.problem = refused.empty() ? "no " + std::string(what) + ext + " found"
                                      : "no usable " + std::string(what) + ext + " found (refused: " +
                                            listed(refused) + ", see the notes)";
        return out;
    }
    const auto same_bytes = [](const std::vector<const Entry*>& list) {
        return std::all_of(list.begin(), list.end(), [&](const Entry* c) { return c->bytes == list[0]->bytes; });
    };
    if (same_bytes(candidates)) {
        out.chosen = candidates[0];
        if (candidates.size() > 1)
            out.note = "used " + names[0] + " (the same bytes as " +
                       listed(std::vector<std::string>(names.begin() + 1, names.end())) + ")";
        return out;
    }
    std::vector<const Entry*> named;  // named exactly as the exercise names it, in any folder
    for (const Entry* c : candidates)
        if (lower(c->parts.back()) == lower(exercise_file)) named.push_back(c);
    if (!named.empty() && same_bytes(named)) {
        out.chosen = named[0];
        out.note = "chose " + named[0]->shown + " among " + listed(names);
        return out;
    }
    out.problem = "several " + std::string(what) + "s: " + listed(names) + " (rename or remove all but one)";
    return out;
}

// ---------------------------------------------------------------------------
// One student: read, opened, chosen, written
// ---------------------------------------------------------------------------

// The student's own folder under work_dir: "007-Kovacs_Eva-123456",
// numbered in the class's sorted order so that names can never collide.
std::string work_folder_name(std::size_t index, std::size_t count, const StudentName& who) {
    std::string number = std::to_string(index + 1);
    const std::size_t width = std::max<std::size_t>(3, std::to_string(count).size());
    number.insert(0, width - number.size(), '0');
    std::string name = number + "-" + ascii_safe(who.name, 48);
    if (!who.id.empty()) name += "-" + ascii_safe(who.id, 16);
    return name;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out) throw SubmissionError(printable(path.string()) + ": cannot be written");
}

Submission finish_student(StudentFiles s, const std::string& dir, const std::string& vertex_file,
                          const std::string& fragment_file, const SubmissionLimits& limits) {
    Submission out;
    out.name = s.who.name;
    out.id = s.who.id;
    out.folder = s.folder;
    const fs::path folder(dir);
    std::error_code ec;
    fs::remove_all(folder, ec);  // an earlier run's: the folder holds exactly this run's two files, or is no more
    Budget budget{limits.max_unpacked_bytes, limits.max_entries};
    for (Entry& e : s.entries) {
        const bool was_refused = e.refused.has_value();
        load_from_disk(e, limits, budget);
        if (e.refused && !was_refused) s.notes.push_back(e.shown + ": " + *e.refused);
    }
    open_inner_zips(s.entries, s.notes, limits, budget, 1);
    out.notes = std::move(s.notes);

    const Choice vertex = choose(Stage::Vertex, s.entries, vertex_file);
    const Choice fragment = choose(Stage::Fragment, s.entries, fragment_file);
    for (const Choice* c : {&vertex, &fragment})
        if (c->note) out.notes.push_back(*c->note);
    if (!vertex.chosen || !fragment.chosen) {
        std::vector<std::string> problems;
        for (const Choice* c : {&vertex, &fragment})
            if (!c->problem.empty()) problems.push_back(c->problem);
        out.problem = join(problems, 0, "; ");
        if (vertex.none || fragment.none) {
            std::vector<std::string> seen;
            for (const Entry& e : s.entries)
                if (!e.folder) seen.push_back(e.shown);
            std::sort(seen.begin(), seen.end());
            out.problem += seen.empty() ? "; no files in the submission" : "; files: " + listed(seen);
        }
        return out;
    }

    if (!fs::create_directory(folder, ec))
        throw SubmissionError(printable(folder.string()) + ": cannot be made (" + ec.message() + ")");
    write_bytes(folder / vertex_file, vertex.chosen->bytes);
    write_bytes(folder / fragment_file, fragment.chosen->bytes);
    out.dir = folder.string();
    out.files = {{vertex.chosen->shown, sha256_hex(vertex.chosen->bytes)},
                 {fragment.chosen->shown, sha256_hex(fragment.chosen->bytes)}};
    out.fingerprint = shader_fingerprint(vertex.chosen->bytes, fragment.chosen->bytes);
    return out;
}

// The exercise's file names are written as given: plain names only.
void check_file_name(const std::string& name) {
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
        name.find('\\') != std::string::npos || has_control(name))
        throw SubmissionError(printable(name) + ": not a plain file name for a shader");
}

Listing read_class_zip(const std::string& path, const SubmissionLimits& limits) {
    ArchivePtr a = new_zip_reader();
    if (!a) throw SubmissionError(printable(path) + ": cannot be read (no memory)");
    if (archive_read_open_filename(a.get(), path.c_str(), 64 << 10) != ARCHIVE_OK)
        throw SubmissionError(printable(path) + ": not a zip archive (" + archive_message(a.get()) + ")");
    Listing listing = read_zip(a.get(), limits, nullptr);
    if (listing.refused) throw SubmissionError(printable(path) + ": " + *listing.refused);
    return listing;
}

}  // namespace

StudentName parse_student_name(const std::string& entry) {
    std::string name = entry;
    while (!name.empty() && name.back() == '/') name.pop_back();
    if (std::optional<MoodleName> m = parse_moodle(name)) return {m->name, m->id};
    return {name, ""};
}

std::string sha256_hex(std::string_view bytes) {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("SHA-256: OpenSSL's EVP_Digest failed");
    static constexpr char hex[] = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < length; ++i) {
        out += hex[digest[i] >> 4];
        out += hex[digest[i] & 0xF];
    }
    return out;
}

std::string shader_fingerprint(const std::string& vertex_text, const std::string& fragment_text) {
    const auto bare = [](const std::string& text) {
        const std::size_t bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
        std::string out;
        for (char c : without_comments(text.substr(bom)))
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') out += c;
        return out;
    };
    return sha256_hex(bare(vertex_text) + "\n" + bare(fragment_text));  // no whitespace is left: '\n' parts them
}

std::vector<IdenticalGroup> identical_groups(const std::vector<Submission>& students) {
    std::vector<IdenticalGroup> groups;
    std::map<std::string, std::size_t> group_of;  // fingerprint -> index into groups
    for (std::size_t i = 0; i < students.size(); ++i) {
        const std::string& fp = students[i].fingerprint;
        if (fp.empty()) continue;
        auto [it, added] = group_of.try_emplace(fp, groups.size());
        if (added) groups.emplace_back();
        groups[it->second].students.push_back(i);
    }
    std::erase_if(groups, [](const IdenticalGroup& g) { return g.students.size() < 2; });
    return groups;
}

ClassSubmissions collect_submissions(const std::string& submissions, const std::string& work_dir,
                                     const std::string& vertex_file, const std::string& fragment_file,
                                     const SubmissionLimits& limits) {
    check_file_name(vertex_file);
    check_file_name(fragment_file);
    if (lower(vertex_file) == lower(fragment_file))
        throw SubmissionError(printable(vertex_file) + ": the vertex and the fragment shader need two names");

    // --- The class's entries ---
    std::error_code ec;
    const fs::file_status st = fs::status(submissions, ec);  // SUBMISSIONS itself is the grader's: followed
    Listing listing;
    if (!fs::exists(st))
        throw SubmissionError(printable(submissions) + ": no such file or folder");
    else if (fs::is_directory(st))
        listing = list_folder(submissions, fs::weakly_canonical(work_dir, ec), limits);
    else if (fs::is_regular_file(st))
        listing = read_class_zip(submissions, limits);
    else
        throw SubmissionError(printable(submissions) + ": neither a folder nor a zip");

    ClassSubmissions out;
    std::vector<StudentFiles> students = group_students(std::move(listing.entries), out.notes);
    std::sort(students.begin(), students.end(), [](const StudentFiles& a, const StudentFiles& b) {
        return std::tie(a.who.name, a.who.id, a.folder) < std::tie(b.who.name, b.who.id, b.folder);
    });

    // --- Each student's shaders, in their own folder under work_dir ---
    fs::create_directories(work_dir, ec);
    if (ec || !fs::is_directory(work_dir))
        throw SubmissionError(printable(work_dir) + ": cannot be made (" + ec.message() + ")");
    const std::size_t count = students.size();
    for (std::size_t i = 0; i < count; ++i) {
        const std::string dir = (fs::path(work_dir) / work_folder_name(i, count, students[i].who)).string();
        out.students.push_back(finish_student(std::move(students[i]), dir, vertex_file, fragment_file, limits));
    }
    return out;
}

}  // namespace lightlab
