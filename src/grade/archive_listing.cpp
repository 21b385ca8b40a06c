// What an archive lists (see archive_listing.hpp): a zip read entry by entry
// with libarchive, streaming from the class's file or from a zip inside held
// in memory, never extracted. Every name is checked before it is kept; only
// candidates and zips are unpacked, each under its own cap and the
// archive's (and the student's) budget, whatever the headers declare.
#include "grade/archive_listing.hpp"

#include "grade/shader_candidates.hpp"
#include "grade/submission_text.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <memory>
#include <string_view>

namespace lightlab::grade_detail {

namespace {

// ---------------------------------------------------------------------------
// Names: checked before anything is kept
// ---------------------------------------------------------------------------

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

}  // namespace

bool is_zip_name(const std::string& file_name) { return ends_with(lower(file_name), ".zip"); }

bool is_junk(const std::vector<std::string>& parts, bool folder) {
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const bool last = i + 1 == parts.size();
        if (parts[i] == "__MACOSX") return true;
        if (parts[i][0] == '.' && (!last || folder)) return true;  // .git/, .vs/, .idea/
        if (last && (parts[i] == ".DS_Store" || parts[i].rfind("._", 0) == 0)) return true;
    }
    return false;
}

std::string over_file_limit(const SubmissionLimits& limits) {
    return "larger than " + size_text(limits.max_file_bytes) + ", skipped";
}

// ---------------------------------------------------------------------------
// The class zip, and the zips inside a student's files
// ---------------------------------------------------------------------------

Listing read_class_zip(const std::string& path, const SubmissionLimits& limits) {
    ArchivePtr a = new_zip_reader();
    if (!a) throw SubmissionError(printable(path) + ": cannot be read (no memory)");
    if (archive_read_open_filename(a.get(), path.c_str(), 64 << 10) != ARCHIVE_OK)
        throw SubmissionError(printable(path) + ": not a zip archive (" + archive_message(a.get()) + ")");
    Listing listing = read_zip(a.get(), limits, nullptr);
    if (listing.refused) throw SubmissionError(printable(path) + ": " + *listing.refused);
    return listing;
}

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

}  // namespace lightlab::grade_detail
