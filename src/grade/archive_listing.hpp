// What an archive lists, inside grade/ only: the entries of the class zip
// or of a zip inside a student's files, read with libarchive from a file or
// from memory (never extracted), with names checked, limits and budgets
// kept, and only candidates and zips unpacked; zips inside opened in place.
// See also grade/submissions.cpp (the folder input's walk, which lists the
// same Entry) and grade/shader_candidates.hpp (what a candidate is).
#pragma once

#include "grade/submissions.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lightlab::grade_detail {

// What a zip or a folder holds.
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

bool is_zip_name(const std::string& file_name);

// What the zip tools of macOS and Windows and the students' tools leave
// behind: never a submission, ignored without a note.
bool is_junk(const std::vector<std::string>& parts, bool folder);

// The note for a candidate over max_file_bytes.
std::string over_file_limit(const SubmissionLimits& limits);

// The class zip at `path`, every entry listed; throws SubmissionError when
// it is no zip or is over its limits (its own files' declared sizes are not
// counted: a class's PDFs and screenshots are no reason to refuse it).
Listing read_class_zip(const std::string& path, const SubmissionLimits& limits);

// Each zip among `entries` replaced by its files ("inner.zip/lights.frag"),
// down to max_nesting zips deep, drawing from the student's `budget`; a
// refused zip stays listed, with a note. `depth` is 1 for a student's own.
void open_inner_zips(std::vector<Entry>& entries, std::vector<std::string>& notes, const SubmissionLimits& limits,
                     Budget& budget, int depth);

}  // namespace lightlab::grade_detail
