// A class's submissions (see submissions.hpp): the class zip (listed by
// archive_listing) or folder (walked here) into entries, the entries grouped
// per student by Moodle's names, each student's files read (zips inside
// opened from memory) and their two shaders chosen (shader_candidates).
// Archive paths are never used as paths on disk: only the two chosen
// shaders are written, under fixed names, in a folder whose name we make.
#include "grade/submissions.hpp"

#include "grade/archive_listing.hpp"
#include "grade/shader_candidates.hpp"
#include "grade/submission_text.hpp"

#include <openssl/evp.h>

#include <fcntl.h>
#include <locale.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace lightlab {

using namespace grade_detail;

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Moodle's names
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

namespace {

// libarchive turns a zip's UTF-8 names (Moodle's "Kovács Éva_...") into
// the current locale's charset and gives no name at all when it cannot:
// in the C locale a program starts in, every accented name. So the
// reading thread uses a UTF-8 locale while it reads, whatever the
// teacher's environment says; the names stay the bytes they were.
class Utf8Names {
public:
    Utf8Names() {
        for (const char* name : {"C.UTF-8", "C.utf8", "en_US.UTF-8"})
            if ((locale_ = ::newlocale(LC_CTYPE_MASK, name, nullptr)) != nullptr) break;
        if (locale_ != nullptr) previous_ = ::uselocale(locale_);
    }
    ~Utf8Names() {
        if (locale_ == nullptr) return;
        ::uselocale(previous_);
        ::freelocale(locale_);
    }
    Utf8Names(const Utf8Names&) = delete;
    Utf8Names& operator=(const Utf8Names&) = delete;

private:
    locale_t locale_ = nullptr;
    locale_t previous_ = nullptr;
};

}  // namespace

ClassSubmissions collect_submissions(const std::string& submissions, const std::string& work_dir,
                                     const std::string& vertex_file, const std::string& fragment_file,
                                     const SubmissionLimits& limits) {
    const Utf8Names utf8_names;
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
