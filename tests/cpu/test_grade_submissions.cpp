// A class's submissions (grade/submissions.hpp) without GL: Moodle's zips
// (folders on and off, accents, a root folder, zips inside), the shaders
// chosen among renamed and duplicated files, and hostile entries (names
// with "..", absolute paths, symlinks, oversized, binary and encrypted
// files, archives over their limits) refused with a note while nothing is
// read or written outside the work folder. The zips are made here with
// libarchive's writer.
#include "grade/submissions.hpp"

#include "cpu_test_support.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace lightlab;
namespace fs = std::filesystem;

namespace {

// A zip made in memory, entry by entry, names written as given.
class ZipWriter {
public:
    ZipWriter() : a_(archive_write_new()) {
        archive_write_set_format_zip(a_);
        archive_write_set_bytes_in_last_block(a_, 1);
    }
    ~ZipWriter() { archive_write_free(a_); }
    ZipWriter(const ZipWriter&) = delete;
    ZipWriter& operator=(const ZipWriter&) = delete;

    // Every entry after this one is encrypted (ZipCrypto, passphrase "pw").
    ZipWriter& encrypted() {
        EXPECT_EQ(archive_write_set_options(a_, "zip:encryption=zipcrypt"), ARCHIVE_OK) << archive_error_string(a_);
        EXPECT_EQ(archive_write_set_passphrase(a_, "pw"), ARCHIVE_OK);
        return *this;
    }
    ZipWriter& file(const std::string& name, const std::string& data) { return add(name, AE_IFREG, data, ""); }
    ZipWriter& folder(const std::string& name) { return add(name, AE_IFDIR, "", ""); }
    ZipWriter& symlink(const std::string& name, const std::string& target) { return add(name, AE_IFLNK, "", target); }
    std::string bytes() {
        if (open_) {
            EXPECT_EQ(archive_write_close(a_), ARCHIVE_OK) << archive_error_string(a_);
        }
        open_ = false;
        return bytes_;
    }

private:
    static la_ssize_t append(struct archive*, void* client, const void* buffer, size_t length) {
        static_cast<std::string*>(client)->append(static_cast<const char*>(buffer), length);
        return la_ssize_t(length);
    }
    ZipWriter& add(const std::string& name, int type, const std::string& data, const std::string& target) {
        if (!open_) {
            EXPECT_EQ(archive_write_open(a_, &bytes_, nullptr, &append, nullptr), ARCHIVE_OK);
            open_ = true;
        }
        archive_entry* e = archive_entry_new();
        archive_entry_set_pathname_utf8(e, name.c_str());
        archive_entry_set_filetype(e, unsigned(type));
        archive_entry_set_perm(e, type == AE_IFDIR ? 0755 : 0644);
        if (!target.empty()) archive_entry_set_symlink(e, target.c_str());
        archive_entry_set_size(e, la_int64_t(data.size()));
        EXPECT_EQ(archive_write_header(a_, e), ARCHIVE_OK) << name << ": " << archive_error_string(a_);
        if (!data.empty()) {
            EXPECT_EQ(archive_write_data(a_, data.data(), data.size()), la_ssize_t(data.size()));
        }
        archive_entry_free(e);
        return *this;
    }

    struct archive* a_;
    std::string bytes_;
    bool open_ = false;
};

// `zip` with the Unix mode of the entry `name` set to `mode` in its central
// directory (libarchive's writer makes no devices): the type a reader sees.
std::string with_unix_mode(std::string zip, const std::string& name, unsigned mode) {
    const std::string signature("PK\x01\x02", 4);
    for (std::size_t at = zip.find(signature); at != std::string::npos; at = zip.find(signature, at + 4)) {
        if (at + 46 > zip.size()) break;
        const std::size_t name_length = std::uint8_t(zip[at + 28]) | std::size_t(std::uint8_t(zip[at + 29])) << 8;
        if (name_length != name.size() || zip.compare(at + 46, name_length, name) != 0) continue;
        zip[at + 40] = char(mode & 0xFF);  // external attributes' high half: st_mode
        zip[at + 41] = char(mode >> 8);
        return zip;
    }
    ADD_FAILURE() << name << " is not in the zip";
    return zip;
}

// A shader that check_shader_text accepts; `body` makes it differ.
std::string shader(const std::string& body) { return "#version 330 core\nvoid main() {\n    " + body + "\n}\n"; }
const std::string kVertex = shader("gl_Position = vec4(0.0);");
const std::string kFragment = shader("fs_out_col = vec4(1.0);");

// A scratch folder under GoogleTest's, removed with everything in it.
class GradeSubmissions : public ::testing::Test {
protected:
    void SetUp() override {
        std::string name = ::testing::TempDir() + "/lightlab-submissions-XXXXXX";
        ASSERT_NE(::mkdtemp(name.data()), nullptr) << name;
        root_ = name;
        work_ = (root_ / "work").string();
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(root_, ec);
    }

    std::string write_zip(ZipWriter& zip, const std::string& name = "class.zip") {
        const std::string path = (root_ / name).string();
        test::write_file(path, zip.bytes());
        return path;
    }
    ClassSubmissions collect(const std::string& submissions, const SubmissionLimits& limits = {}) {
        return collect_submissions(submissions, work_, "lights.vert", "lights.frag", limits);
    }
    // Every path under the scratch folder (symlinks not followed), relative to it.
    std::vector<std::string> tree() const {
        std::vector<std::string> paths;
        for (const auto& e : fs::recursive_directory_iterator(root_))
            paths.push_back(e.path().lexically_relative(root_).generic_string());
        std::sort(paths.begin(), paths.end());
        return paths;
    }
    // What collect_submissions made: work/ and below only, besides `inputs`.
    void expect_written_only_in_work(const std::vector<std::string>& inputs) const {
        for (const std::string& p : tree()) {
            const bool input = std::any_of(inputs.begin(), inputs.end(), [&](const std::string& i) {
                return p == i || p.rfind(i + "/", 0) == 0;
            });
            EXPECT_TRUE(input || p == "work" || p.rfind("work/", 0) == 0) << p << " is outside the work folder";
        }
    }

    fs::path root_;
    std::string work_;
};

// The one gradable submission's two files, as written.
void expect_written(const Submission& s, const std::string& vertex, const std::string& fragment) {
    ASSERT_FALSE(s.dir.empty()) << s.name << ": " << s.problem;
    EXPECT_EQ(test::listing(s.dir), (std::vector<std::string>{"lights.frag", "lights.vert"}));
    EXPECT_EQ(test::read_file(s.dir + "/lights.vert"), vertex);
    EXPECT_EQ(test::read_file(s.dir + "/lights.frag"), fragment);
    ASSERT_EQ(s.files.size(), 2u);
    EXPECT_EQ(s.files[0].sha256, sha256_hex(vertex));
    EXPECT_EQ(s.files[1].sha256, sha256_hex(fragment));
    EXPECT_EQ(s.fingerprint, shader_fingerprint(vertex, fragment));
    EXPECT_TRUE(s.problem.empty()) << s.problem;
}

bool has_note(const std::vector<std::string>& notes, const std::string& part) {
    return std::any_of(notes.begin(), notes.end(),
                       [&](const std::string& n) { return n.find(part) != std::string::npos; });
}

std::string all_notes(const std::vector<std::string>& notes) {
    std::string out;
    for (const std::string& n : notes) out += "\n  " + n;
    return out;
}

}  // namespace

// --- Names and hashes ---

TEST(GradeSubmissionNames, MoodleFoldersAndFilesGiveTheNameAndTheNumber) {
    const StudentName folder = parse_student_name("Kovács Éva_123456_assignsubmission_file_");
    EXPECT_EQ(folder.name, "Kovács Éva");
    EXPECT_EQ(folder.id, "123456");
    const StudentName slash = parse_student_name("Kovács Éva_123456_assignsubmission_file_/");
    EXPECT_EQ(slash.name, "Kovács Éva");
    EXPECT_EQ(slash.id, "123456");
    const StudentName text = parse_student_name("Nagy Péter_7_assignsubmission_onlinetext_");
    EXPECT_EQ(text.name, "Nagy Péter");
    EXPECT_EQ(text.id, "7");
    const StudentName file = parse_student_name("Full Name_123456_assignsubmission_file_lights.frag");
    EXPECT_EQ(file.name, "Full Name");
    EXPECT_EQ(file.id, "123456");
    const StudentName underscores = parse_student_name("Anna_Maria Kiss_42_assignsubmission_file_my_lights.frag");
    EXPECT_EQ(underscores.name, "Anna_Maria Kiss");
    EXPECT_EQ(underscores.id, "42");
}

TEST(GradeSubmissionNames, AnyOtherNameIsTheStudentsWithNoNumber) {
    for (const std::string plain : {"alice", "Kovács Éva", "lights_1_frag", "Bob_12a_assignsubmission_file_",
                                    "Carol_12_assignsubmission__x", "_12_assignsubmission_file_"}) {
        const StudentName s = parse_student_name(plain);
        EXPECT_EQ(s.name, plain);
        EXPECT_EQ(s.id, "") << plain;
    }
}

TEST(GradeSubmissionHash, Sha256IsOpenSslsInHex) {
    EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(GradeSubmissionHash, TheFingerprintIgnoresCommentsAndWhitespaceOnly) {
    const std::string v = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    const std::string f = "void main() { fs_out_col = vec4(1.0); }";
    const std::string v2 =
        "\xEF\xBB\xBF// mine!\r\n#version 330 core\r\nvoid main()\r\n{\r\n"
        "\tgl_Position = vec4( 0.0 ); /* x */\r\n}\r\n";
    const std::string f2 = "/* Kovács Éva */ void   main() {\n  fs_out_col = vec4(1.0); // done\n}\n";
    EXPECT_EQ(shader_fingerprint(v, f), shader_fingerprint(v2, f2));
    EXPECT_EQ(shader_fingerprint(v, f).size(), 64u);
    EXPECT_NE(shader_fingerprint(v, f), shader_fingerprint(v, "void main() { fs_out_col = vec4(0.5); }"));
    EXPECT_NE(shader_fingerprint("ab", "c"), shader_fingerprint("a", "bc"));  // the text moved between files
}

TEST(GradeSubmissionHash, IdenticalGroupsAreTwoOrMoreInOrder) {
    std::vector<Submission> s(6);
    const char* fingerprints[] = {"b", "", "a", "b", "a", "c"};
    for (std::size_t i = 0; i < s.size(); ++i) s[i].fingerprint = fingerprints[i];
    s[1].fingerprint = "";
    const std::vector<IdenticalGroup> groups = identical_groups(s);
    ASSERT_EQ(groups.size(), 2u);
    EXPECT_EQ(groups[0].students, (std::vector<std::size_t>{0, 3}));
    EXPECT_EQ(groups[1].students, (std::vector<std::size_t>{2, 4}));
    std::vector<Submission> ungraded(3);  // empty fingerprints are no group
    EXPECT_TRUE(identical_groups(ungraded).empty());
}

// --- Moodle's zips ---

TEST_F(GradeSubmissions, MoodleFoldersWithAccentsRenamedFilesAndJunk) {
    const std::string v2 = shader("gl_Position = vec4(2.0);"), f2 = shader("fs_out_col = vec4(0.2);");
    const std::string v3 = shader("gl_Position = vec4(3.0);"), f3 = shader("fs_out_col = vec4(0.3);");
    ZipWriter zip;
    zip.folder("Szabó Anna_345678_assignsubmission_file_/")
        .file("Szabó Anna_345678_assignsubmission_file_/shaders/lights_vert.glsl", v3)
        .file("Szabó Anna_345678_assignsubmission_file_/shaders/pixel.glsl", f3)
        .file("Szabó Anna_345678_assignsubmission_file_/shaders/lighting.glsl", "// a shared include")
        .file("Kovács Éva_123456_assignsubmission_file_/lights.vert", kVertex)
        .file("Kovács Éva_123456_assignsubmission_file_/lights.frag", kFragment)
        .file("Kovács Éva_123456_assignsubmission_file_/.DS_Store", std::string(10, '\0'))
        .file("Kovács Éva_123456_assignsubmission_file_/._lights.frag", std::string(10, '\0'))
        .file("Kovács Éva_123456_assignsubmission_file_/.git/lights.frag", "old")
        .file("__MACOSX/Kovács Éva_123456_assignsubmission_file_/._lights.vert", std::string(10, '\0'))
        .file("Nagy Péter_234567_assignsubmission_file_/week8/Lights.VERT", v2)
        .file("Nagy Péter_234567_assignsubmission_file_/week8/lights (1).frag", f2)
        .file("Nagy Péter_234567_assignsubmission_file_/week8/notes.txt", "hello");
    const ClassSubmissions c = collect(write_zip(zip));

    EXPECT_TRUE(c.notes.empty()) << all_notes(c.notes);
    ASSERT_EQ(c.students.size(), 3u);
    const Submission &eva = c.students[0], &peter = c.students[1], &anna = c.students[2];
    EXPECT_EQ(eva.name, "Kovács Éva");
    EXPECT_EQ(eva.id, "123456");
    EXPECT_EQ(eva.folder, "Kovács Éva_123456_assignsubmission_file_");
    EXPECT_TRUE(eva.notes.empty()) << all_notes(eva.notes);  // the junk goes without a word
    ASSERT_NO_FATAL_FAILURE(expect_written(eva, kVertex, kFragment));
    EXPECT_EQ(eva.files[0].path, "lights.vert");
    EXPECT_EQ(eva.files[1].path, "lights.frag");

    EXPECT_EQ(peter.name, "Nagy Péter");
    ASSERT_NO_FATAL_FAILURE(expect_written(peter, v2, f2));
    EXPECT_EQ(peter.files[0].path, "week8/Lights.VERT");
    EXPECT_EQ(peter.files[1].path, "week8/lights (1).frag");

    EXPECT_EQ(anna.name, "Szabó Anna");
    ASSERT_NO_FATAL_FAILURE(expect_written(anna, v3, f3));
    EXPECT_EQ(anna.files[0].path, "shaders/lights_vert.glsl");
    EXPECT_EQ(anna.files[1].path, "shaders/pixel.glsl");

    // The work folders: numbered in order, ASCII, under work/.
    EXPECT_EQ(test::listing(work_), (std::vector<std::string>{"001-Kovacs_Eva-123456", "002-Nagy_Peter-234567",
                                                             "003-Szabo_Anna-345678"}));
    EXPECT_EQ(eva.dir, work_ + "/001-Kovacs_Eva-123456");
    expect_written_only_in_work({"class.zip"});
}

TEST_F(GradeSubmissions, MoodleWithFoldersOffGroupsFilesByTheirPrefix) {
    const std::string v2 = shader("gl_Position = vec4(2.0);");
    ZipWriter zip;
    zip.file("Kovács Éva_123456_assignsubmission_file_lights.vert", kVertex)
        .file("Kovács Éva_123456_assignsubmission_file_lights.frag", kFragment)
        .file("Kovács Éva_123456_assignsubmission_onlinetext_onlinetext.html", "<p>done</p>")
        .file("Kiss Ádám_99_assignsubmission_file_vertex.glsl", v2)
        .file("Kiss Ádám_99_assignsubmission_file_lights.fs", kFragment)
        .file("readme.txt", "the teacher's");
    const ClassSubmissions c = collect(write_zip(zip));

    ASSERT_EQ(c.students.size(), 2u);
    EXPECT_EQ(c.students[0].name, "Kiss Ádám");
    EXPECT_EQ(c.students[0].id, "99");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[0], v2, kFragment));
    EXPECT_EQ(c.students[0].files[0].path, "vertex.glsl");
    EXPECT_EQ(c.students[0].files[1].path, "lights.fs");
    // The online text joins the same student; the folder is the file plugin's prefix.
    EXPECT_EQ(c.students[1].name, "Kovács Éva");
    EXPECT_EQ(c.students[1].folder, "Kovács Éva_123456_assignsubmission_file_");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[1], kVertex, kFragment));
    ASSERT_EQ(c.notes.size(), 1u);
    EXPECT_EQ(c.notes[0], "readme.txt: outside any student's folder, ignored");
}

TEST_F(GradeSubmissions, AZipOfOneRootFolderIsDescendedInto) {
    ZipWriter zip;
    zip.folder("Lab8-submissions/")
        .file("Lab8-submissions/Bob/lights.vert", kVertex)
        .file("Lab8-submissions/Bob/lights.frag", kFragment)
        .file("Lab8-submissions/Alice/src/lights.vert", kVertex)
        .file("Lab8-submissions/Alice/src/lights.frag", kFragment);
    const ClassSubmissions c = collect(write_zip(zip));
    ASSERT_EQ(c.students.size(), 2u);
    EXPECT_EQ(c.students[0].name, "Alice");
    EXPECT_EQ(c.students[0].id, "");
    EXPECT_EQ(c.students[0].folder, "Lab8-submissions/Alice");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[0], kVertex, kFragment));
    EXPECT_EQ(c.students[0].files[0].path, "src/lights.vert");
    EXPECT_EQ(c.students[1].name, "Bob");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[1], kVertex, kFragment));
    EXPECT_TRUE(has_note(c.notes, "Lab8-submissions/")) << all_notes(c.notes);  // the choice is reported
}

TEST_F(GradeSubmissions, AStudentsOneFolderIsNoClassFolder) {
    ZipWriter zip;
    zip.file("Alice/lights.vert", kVertex).file("Alice/lights.frag", kFragment);
    const ClassSubmissions c = collect(write_zip(zip));
    ASSERT_EQ(c.students.size(), 1u);
    EXPECT_EQ(c.students[0].name, "Alice");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[0], kVertex, kFragment));
    EXPECT_TRUE(c.notes.empty()) << all_notes(c.notes);
}

TEST_F(GradeSubmissions, ZipsInsideAStudentsFilesJoinThem) {
    const std::string v2 = shader("gl_Position = vec4(2.0);");
    ZipWriter inner;
    inner.file("lab8/lights.vert", kVertex)
        .file("lab8/lights.frag", kFragment)
        .file("__MACOSX/lab8/._lights.vert", "x");
    ZipWriter third, second, first;
    third.file("lights.vert", v2).file("lights.frag", kFragment);
    second.file("third.zip", third.bytes());
    first.file("second.zip", second.bytes());
    ZipWriter zip;
    zip.file("Kovács Éva_123456_assignsubmission_file_/kovacs-lab8.zip", inner.bytes())
        .file("Nagy Péter_234567_assignsubmission_file_lab8.zip", inner.bytes())
        .file("Deep_3_assignsubmission_file_/first.zip", first.bytes());
    const std::string path = write_zip(zip);

    const ClassSubmissions c = collect(path);
    ASSERT_EQ(c.students.size(), 3u);
    EXPECT_EQ(c.students[0].name, "Deep");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[0], v2, kFragment));  // three zips deep: the limit
    EXPECT_EQ(c.students[0].files[0].path, "first.zip/second.zip/third.zip/lights.vert");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[1], kVertex, kFragment));
    EXPECT_EQ(c.students[1].files[0].path, "kovacs-lab8.zip/lab8/lights.vert");
    EXPECT_EQ(c.students[1].files[1].path, "kovacs-lab8.zip/lab8/lights.frag");
    EXPECT_TRUE(c.students[1].notes.empty()) << all_notes(c.students[1].notes);
    // Folders off: the zip is the prefixed file.
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[2], kVertex, kFragment));
    EXPECT_EQ(c.students[2].files[0].path, "lab8.zip/lab8/lights.vert");

    SubmissionLimits shallow;
    shallow.max_nesting = 2;
    const ClassSubmissions s = collect(path, shallow);
    EXPECT_EQ(s.students[0].dir, "");
    EXPECT_TRUE(has_note(s.students[0].notes, "first.zip/second.zip/third.zip: a zip inside 2 zips, not opened"))
        << all_notes(s.students[0].notes);
    EXPECT_NE(s.students[0].problem.find("files: first.zip/second.zip/third.zip"), std::string::npos)
        << s.students[0].problem;
}

TEST_F(GradeSubmissions, AnEmptySubmissionHasAProblemAndNoFolder) {
    ZipWriter zip;
    zip.folder("Bob_1_assignsubmission_file_/")
        .file("Alice_2_assignsubmission_file_/lights.vert", kVertex)
        .file("Alice_2_assignsubmission_file_/report.pdf", "%PDF")
        .file("Alice_2_assignsubmission_file_/lights.frag.txt", kFragment);
    const ClassSubmissions c = collect(write_zip(zip));
    ASSERT_EQ(c.students.size(), 2u);
    const Submission &alice = c.students[0], &bob = c.students[1];
    EXPECT_EQ(bob.name, "Bob");
    EXPECT_EQ(bob.dir, "");
    EXPECT_EQ(bob.fingerprint, "");
    EXPECT_TRUE(bob.files.empty());
    EXPECT_EQ(bob.problem,
              "no vertex shader (.vert) found; no fragment shader (.frag) found; no files in the submission");
    EXPECT_EQ(alice.dir, "");
    EXPECT_EQ(alice.problem, "no fragment shader (.frag) found; files: lights.frag.txt, lights.vert, report.pdf");
    EXPECT_EQ(test::listing(work_), std::vector<std::string>{});  // nothing to grade, nothing written
}

TEST_F(GradeSubmissions, TwoIdenticalSubmissionsMakeOneGroup) {
    const std::string v2 = "// Nagy Péter\n#version 330 core\nvoid main()\n{\n\tgl_Position = vec4(0.0);\n}\n";
    const std::string f2 = "#version 330 core\n/* my own work */ void main() { fs_out_col = vec4(1.0); }";
    ZipWriter zip;
    zip.file("Kovács Éva_1_assignsubmission_file_/lights.vert", kVertex)
        .file("Kovács Éva_1_assignsubmission_file_/lights.frag", kFragment)
        .file("Kiss Ádám_2_assignsubmission_file_/lights.vert", kVertex)
        .file("Kiss Ádám_2_assignsubmission_file_/lights.frag", shader("fs_out_col = vec4(0.5);"))
        .file("Nagy Péter_3_assignsubmission_file_/lights.vert", v2)
        .file("Nagy Péter_3_assignsubmission_file_/lights.frag", f2)
        .folder("Zoltán_4_assignsubmission_file_/");
    const ClassSubmissions c = collect(write_zip(zip));
    ASSERT_EQ(c.students.size(), 4u);
    const std::vector<IdenticalGroup> groups = identical_groups(c.students);
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].students, (std::vector<std::size_t>{1, 2}));  // Kovács Éva, Nagy Péter
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[2], v2, f2));
    EXPECT_NE(c.students[1].files[0].sha256, c.students[2].files[0].sha256);  // the bytes differ
}

// --- Choosing among several candidates ---

TEST_F(GradeSubmissions, SeveralCandidatesAreChosenOnlyWhenItIsClearAndSaid) {
    const std::string f2 = shader("fs_out_col = vec4(0.5);");
    ZipWriter zip;
    // The same bytes twice: either one, said.
    zip.file("Anna/lights.vert", kVertex)
        .file("Anna/backup/lights.vert", kVertex)
        .file("Anna/lights.frag", kFragment)
        // Different, one named as the exercise names it: that one, said.
        .file("Bea/lights.vert", kVertex)
        .file("Bea/old/Lights (1).frag", f2)
        .file("Bea/src/LIGHTS.frag", kFragment)
        // Different, none named so: a problem naming them.
        .file("Cecil/lights.vert", kVertex)
        .file("Cecil/a.frag", kFragment)
        .file("Cecil/b.frag", f2)
        // Two named as the exercise, different: no guess either.
        .file("Dora/lights.vert", kVertex)
        .file("Dora/week7/lights.frag", kFragment)
        .file("Dora/week8/lights.frag", f2);
    const ClassSubmissions c = collect(write_zip(zip));
    ASSERT_EQ(c.students.size(), 4u);

    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[0], kVertex, kFragment));
    EXPECT_EQ(c.students[0].files[0].path, "backup/lights.vert");
    EXPECT_EQ(c.students[0].notes, std::vector<std::string>{"used backup/lights.vert (the same bytes as lights.vert)"});

    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[1], kVertex, kFragment));
    EXPECT_EQ(c.students[1].files[1].path, "src/LIGHTS.frag");
    EXPECT_EQ(c.students[1].notes,
              std::vector<std::string>{"chose src/LIGHTS.frag among old/Lights (1).frag, src/LIGHTS.frag"});

    EXPECT_EQ(c.students[2].dir, "");
    EXPECT_EQ(c.students[2].problem, "several fragment shaders: a.frag, b.frag (rename or remove all but one)");
    EXPECT_EQ(c.students[3].dir, "");
    EXPECT_EQ(c.students[3].problem,
              "several fragment shaders: week7/lights.frag, week8/lights.frag (rename or remove all but one)");
}

// --- Hostile entries ---

TEST_F(GradeSubmissions, HostileEntriesAreRefusedWithANoteAndTheRestIsRead) {
    const std::string big = shader("fs_out_col = vec4(1.0);" + std::string(300 << 10, ' '));
    std::string binary = "\x89PNG\r\n\x1a\n";
    binary += std::string("\0\0\0\rIHDR", 8) + kFragment;
    ZipWriter zip;
    zip.file("../evil.frag", kFragment)
        .file("/etc/x.frag", kFragment)
        .file("C:/evil.frag", kFragment)
        .file("..\\evil2.frag", kFragment)
        .file("Mallory/../../evil.vert", kVertex)
        .file("Mallory/lights.frag", binary)
        .symlink("Mallory/shaders/lights.frag", "/etc/passwd")
        .symlink("Mallory/lights.vert", "../../../../etc/passwd")
        .file("Mallory/big.frag", big)
        .file("Mallory/device.vert", "")
        .file("Mallory/src/real.vert", kVertex)
        .file("Mallory/src/real.frag", kFragment)
        .file("Trent/lights.vert", kVertex)
        .file("Trent/lights.frag", kFragment);
    const std::string path = (root_ / "class.zip").string();
    test::write_file(path, with_unix_mode(zip.bytes(), "Mallory/device.vert", 0020644));  // a character device
    const ClassSubmissions c = collect(path);

    EXPECT_TRUE(has_note(c.notes, "../evil.frag: a name with '..', refused")) << all_notes(c.notes);
    EXPECT_TRUE(has_note(c.notes, "/etc/x.frag: an absolute path, refused")) << all_notes(c.notes);
    EXPECT_TRUE(has_note(c.notes, "C:/evil.frag: an absolute path, refused")) << all_notes(c.notes);
    EXPECT_TRUE(has_note(c.notes, "evil2.frag: a name with '..', refused")) << all_notes(c.notes);
    ASSERT_EQ(c.students.size(), 2u);
    const Submission& m = c.students[0];
    EXPECT_EQ(m.name, "Mallory");
    ASSERT_NO_FATAL_FAILURE(expect_written(m, kVertex, kFragment));  // the two plain shaders, the rest refused
    EXPECT_EQ(m.files[0].path, "src/real.vert");
    EXPECT_EQ(m.files[1].path, "src/real.frag");
    EXPECT_TRUE(has_note(m.notes, "../../evil.vert: a name with '..', refused")) << all_notes(m.notes);
    EXPECT_TRUE(has_note(m.notes, "lights.frag: not a text file")) << all_notes(m.notes);
    EXPECT_TRUE(has_note(m.notes, "shaders/lights.frag: a symbolic link (to /etc/passwd), refused"))
        << all_notes(m.notes);
    EXPECT_TRUE(has_note(m.notes, "lights.vert: a symbolic link")) << all_notes(m.notes);
    EXPECT_TRUE(has_note(m.notes, "big.frag: larger than 256 KiB, skipped")) << all_notes(m.notes);
    EXPECT_TRUE(has_note(m.notes, "device.vert: a device or special file, refused")) << all_notes(m.notes);
    for (const std::string& n : m.notes) EXPECT_EQ(n.find('\n'), std::string::npos) << n;
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[1], kVertex, kFragment));  // the next student is read as usual

    // Nothing was written but the two students' folders.
    expect_written_only_in_work({"class.zip"});
    EXPECT_EQ(test::listing(work_), (std::vector<std::string>{"001-Mallory", "002-Trent"}));
}

TEST_F(GradeSubmissions, RefusedCandidatesAreSaidInTheProblem) {
    ZipWriter zip;
    zip.file("Mallory/lights.vert", kVertex).symlink("Mallory/lights.frag", "/etc/passwd");
    const ClassSubmissions c = collect(write_zip(zip));
    ASSERT_EQ(c.students.size(), 1u);
    EXPECT_EQ(c.students[0].dir, "");
    EXPECT_EQ(c.students[0].problem.rfind("no usable fragment shader (.frag) found (refused: lights.frag", 0), 0u)
        << c.students[0].problem;
}

TEST_F(GradeSubmissions, AnEncryptedZipInsideIsNotRead) {
    ZipWriter secret;
    secret.encrypted().file("lights.frag", kFragment);
    ZipWriter zip;
    zip.file("Mallory/lights.vert", kVertex).file("Mallory/secret.zip", secret.bytes());
    const ClassSubmissions c = collect(write_zip(zip));
    ASSERT_EQ(c.students.size(), 1u);
    EXPECT_EQ(c.students[0].dir, "");
    EXPECT_TRUE(has_note(c.students[0].notes, "secret.zip/lights.frag: encrypted, not read"))
        << all_notes(c.students[0].notes);
}

TEST_F(GradeSubmissions, AClassZipOverItsLimitsIsNoClass) {
    ZipWriter zip;
    for (int i = 0; i < 8; ++i)
        zip.file("Student" + std::to_string(i) + "/lights.vert", kVertex)
            .file("Student" + std::to_string(i) + "/lights.frag", kFragment);
    const std::string path = write_zip(zip);
    SubmissionLimits small_bytes;
    small_bytes.max_unpacked_bytes = 4 * kVertex.size();
    test::expect_refused<SubmissionError>([&](const std::string& p) { collect(p, small_bytes); }, path,
                                          "unpacks to more than");
    SubmissionLimits few_entries;
    few_entries.max_entries = 10;
    test::expect_refused<SubmissionError>([&](const std::string& p) { collect(p, few_entries); }, path,
                                          "has more than 10 entries");
    EXPECT_FALSE(fs::exists(work_));  // refused before anything is written
    EXPECT_EQ(collect(path).students.size(), 8u);  // within the default limits
}

TEST_F(GradeSubmissions, AZipInsideOverItsLimitsIsRefusedAndTheClassGoesOn) {
    ZipWriter bomb;
    for (int i = 0; i < 20; ++i) bomb.file("f" + std::to_string(i) + ".frag", shader(std::string(4000, ' ')));
    ZipWriter many;
    for (int i = 0; i < 30; ++i) many.file("n" + std::to_string(i) + ".txt", "x");
    ZipWriter zip;
    zip.file("Mallory/lights.vert", kVertex)
        .file("Mallory/bomb.zip", bomb.bytes())
        .file("Oscar/lights.vert", kVertex)
        .file("Oscar/many.zip", many.bytes())
        .file("Trent/lights.vert", kVertex)
        .file("Trent/lights.frag", kFragment);
    SubmissionLimits limits;
    limits.max_unpacked_bytes = 32 << 10;  // each zip (and the class zip, ~1 KiB of shaders)
    limits.max_entries = 25;
    const ClassSubmissions c = collect(write_zip(zip), limits);
    ASSERT_EQ(c.students.size(), 3u);
    const Submission &m = c.students[0], &o = c.students[1];
    EXPECT_EQ(m.dir, "");
    EXPECT_EQ(m.notes, std::vector<std::string>{"bomb.zip: unpacks to more than 32 KiB, not used"});
    EXPECT_EQ(m.problem, "no fragment shader (.frag) found; files: bomb.zip, lights.vert");
    EXPECT_EQ(o.notes, std::vector<std::string>{"many.zip: has more than 25 entries, not used"});
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[2], kVertex, kFragment));
}

// A zip inside declares what it unpacks to: over the limit it is refused
// whole though its files are never unpacked (none is a shader), while the
// same files directly in the class zip are only listed and refuse nothing.
TEST_F(GradeSubmissions, AZipInsideDeclaringMoreThanTheLimitIsRefusedButTheClassZipsOwnFilesAreNot) {
    const std::string page(4000, 'x');  // deflates to little: the zips stay small, their declared sizes do not
    ZipWriter docs;
    for (int i = 0; i < 20; ++i) docs.file("page" + std::to_string(i) + ".png", page);  // 80000 bytes declared
    const std::string docs_zip = docs.bytes();
    ZipWriter zip;
    zip.file("Eve/lights.vert", kVertex).file("Eve/docs.zip", docs_zip).file("Eve/lights.frag", kFragment);
    zip.file("Frank/lights.vert", kVertex).file("Frank/lights.frag", kFragment);
    for (int i = 0; i < 20; ++i) zip.file("Frank/page" + std::to_string(i) + ".png", page);
    SubmissionLimits limits;
    limits.max_unpacked_bytes = 32 << 10;
    ASSERT_LT(docs_zip.size(), limits.max_unpacked_bytes) << "the inner zip itself is read from the class zip";

    const ClassSubmissions c = collect(write_zip(zip), limits);
    EXPECT_TRUE(c.notes.empty()) << all_notes(c.notes);
    ASSERT_EQ(c.students.size(), 2u);
    const Submission &eve = c.students[0], &frank = c.students[1];
    EXPECT_EQ(eve.name, "Eve");
    EXPECT_EQ(eve.notes, std::vector<std::string>{"docs.zip: unpacks to more than 32 KiB, not used"});
    ASSERT_NO_FATAL_FAILURE(expect_written(eve, kVertex, kFragment));  // her other files still used
    EXPECT_EQ(frank.name, "Frank");
    EXPECT_TRUE(frank.notes.empty()) << all_notes(frank.notes);
    ASSERT_NO_FATAL_FAILURE(expect_written(frank, kVertex, kFragment));
    expect_written_only_in_work({"class.zip"});
    // Within the default limits the zip inside is opened: its declared size was the only reason.
    const ClassSubmissions within = collect(write_zip(zip), {});
    EXPECT_TRUE(within.students[0].notes.empty()) << all_notes(within.students[0].notes);
}

TEST_F(GradeSubmissions, InputThatIsNoClassThrows) {
    const std::string text = (root_ / "class.zip").string();
    test::write_file(text, "this is not a zip\n");
    test::expect_refused<SubmissionError>([&](const std::string& p) { collect(p); }, text, "not a zip archive");
    const std::string empty = (root_ / "empty.zip").string();
    test::write_file(empty, "");
    test::expect_refused<SubmissionError>([&](const std::string& p) { collect(p); }, empty, "not a zip archive");
    ZipWriter good;
    good.file("Alice/lights.vert", kVertex).file("Alice/lights.frag", kFragment);
    std::string cut = good.bytes();
    cut.resize(cut.size() / 2);
    const std::string truncated = (root_ / "truncated.zip").string();
    test::write_file(truncated, cut);
    EXPECT_THROW(collect(truncated), SubmissionError);
    const std::string missing = (root_ / "missing.zip").string();
    test::expect_refused<SubmissionError>([&](const std::string& p) { collect(p); }, missing, "no such file");
    test::expect_refused<SubmissionError>([&](const std::string& p) { collect(p); }, "/dev/null",
                                          "neither a folder nor a zip");
}

// --- The folder input ---

TEST_F(GradeSubmissions, AFolderIsWalkedWithoutFollowingSymlinks) {
    const fs::path outside = root_ / "grader";
    const fs::path cls = root_ / "class";
    fs::create_directories(outside / "secrets");
    const std::string secret = shader("fs_out_col = vec4(1.0); // GRADER'S SECRET");
    test::write_file((outside / "secret.frag").string(), secret);
    test::write_file((outside / "secrets" / "lights.frag").string(), secret);
    test::write_file((outside / "secrets" / "lights.vert").string(), kVertex);

    fs::create_directories(cls / "zoe" / "src");
    test::write_file((cls / "zoe" / "src" / "Lights.vert").string(), kVertex);
    fs::create_symlink(outside / "secret.frag", cls / "zoe" / "src" / "lights.frag");  // lights.frag -> outside
    test::write_file((cls / "zoe" / "big.frag").string(), std::string(300 << 10, 'x'));
    fs::permissions(cls / "zoe" / "big.frag", fs::perms::none);  // skipped by its size: never opened
    fs::create_directories(cls / "Adam_2_assignsubmission_file_" / ".git");
    test::write_file((cls / "Adam_2_assignsubmission_file_" / ".git" / "lights.frag").string(), "old");
    test::write_file((cls / "Adam_2_assignsubmission_file_" / "lights.vert").string(), kVertex);
    test::write_file((cls / "Adam_2_assignsubmission_file_" / "lights.frag").string(), kFragment);
    fs::create_directories(cls / "Adam_1_assignsubmission_file_");
    {
        ZipWriter z;
        z.file("lights.vert", kVertex).file("lights.frag", kFragment);
        test::write_file((cls / "Adam_1_assignsubmission_file_" / "lab.zip").string(), z.bytes());
    }
    fs::create_directory_symlink(outside / "secrets", cls / "eve");  // a student's folder -> outside
    fs::create_directories(cls / "adam");
    test::write_file((cls / "adam" / "x.vert").string(), kVertex);
    test::write_file((cls / "adam" / "x.frag").string(), kFragment);

    const ClassSubmissions c = collect(cls.string());

    // Sorted by name, then id, then folder (bytes: upper case first).
    ASSERT_EQ(c.students.size(), 4u);
    EXPECT_EQ(c.students[0].name, "Adam");
    EXPECT_EQ(c.students[0].id, "1");
    EXPECT_EQ(c.students[1].name, "Adam");
    EXPECT_EQ(c.students[1].id, "2");
    EXPECT_EQ(c.students[2].name, "adam");
    EXPECT_EQ(c.students[2].id, "");
    EXPECT_EQ(c.students[3].name, "zoe");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[0], kVertex, kFragment));
    EXPECT_EQ(c.students[0].files[0].path, "lab.zip/lights.vert");
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[1], kVertex, kFragment));
    EXPECT_TRUE(c.students[1].notes.empty()) << all_notes(c.students[1].notes);  // .git/ ignored
    ASSERT_NO_FATAL_FAILURE(expect_written(c.students[2], kVertex, kFragment));
    EXPECT_EQ(test::listing(work_), (std::vector<std::string>{"001-Adam-1", "002-Adam-2", "003-adam"}));

    const Submission& zoe = c.students[3];
    EXPECT_EQ(zoe.dir, "");
    EXPECT_TRUE(has_note(zoe.notes, "src/lights.frag: a symbolic link (to " + (outside / "secret.frag").string() +
                                        "), not followed"))
        << all_notes(zoe.notes);
    EXPECT_TRUE(has_note(zoe.notes, "big.frag: larger than 256 KiB, skipped")) << all_notes(zoe.notes);
    EXPECT_TRUE(has_note(c.notes, "eve: a symbolic link")) << all_notes(c.notes);

    // The grader's files were never copied: no file under work/ holds the secret.
    for (const auto& e : fs::recursive_directory_iterator(work_))
        if (e.is_regular_file()) {
            EXPECT_EQ(test::read_file(e.path().string()).find("SECRET"), std::string::npos) << e.path();
        }
    expect_written_only_in_work({"class", "grader"});
}

TEST_F(GradeSubmissions, ARunAgainGivesTheSameFoldersHoldingOnlyTheTwoFiles) {
    ZipWriter zip;
    zip.file("Alice/lights.vert", kVertex).file("Alice/lights.frag", kFragment);
    const std::string path = write_zip(zip);
    const ClassSubmissions first = collect(path);
    ASSERT_EQ(first.students.size(), 1u);
    test::write_file(first.students[0].dir + "/stale.txt", "from before");
    const ClassSubmissions again = collect(path);
    ASSERT_EQ(again.students.size(), 1u);
    EXPECT_EQ(again.students[0].dir, first.students[0].dir);
    ASSERT_NO_FATAL_FAILURE(expect_written(again.students[0], kVertex, kFragment));  // exactly the two files
}

TEST_F(GradeSubmissions, TheWorkFolderIsMadeAndTheExercisesNamesArePlain) {
    ZipWriter zip;
    zip.file("Alice/lights.vert", kVertex).file("Alice/lights.frag", kFragment);
    const std::string path = write_zip(zip);
    const std::string deep = (root_ / "out" / "deeper" / "work").string();
    const ClassSubmissions c = collect_submissions(path, deep, "lights.vert", "lights.frag");
    ASSERT_EQ(c.students.size(), 1u);
    EXPECT_EQ(c.students[0].dir, deep + "/001-Alice");
    EXPECT_THROW(collect_submissions(path, work_, "../lights.vert", "lights.frag"), SubmissionError);
    EXPECT_THROW(collect_submissions(path, work_, "lights.vert", "sub/lights.frag"), SubmissionError);
    EXPECT_THROW(collect_submissions(path, work_, "lights.frag", "Lights.frag"), SubmissionError);
}

TEST_F(GradeSubmissions, DamagedZipsAreRefusedNeverACrash) {
    ZipWriter inner;
    inner.file("lab8/lights.vert", kVertex).file("lab8/lights.frag", kFragment);
    ZipWriter zip;
    zip.file("Alice_1_assignsubmission_file_/lights.vert", kVertex)
        .file("Alice_1_assignsubmission_file_/lights.frag", kFragment)
        .file("Bob_2_assignsubmission_file_/bob.zip", inner.bytes());
    const std::string good = zip.bytes();
    const std::string path = (root_ / "class.zip").string();
    // Every 13th byte set to 0 and to 255, the class zip cut at every 17th
    // byte: whatever libarchive makes of it, we refuse it or read it.
    int refused = 0, read = 0;
    for (std::size_t at = 0; at < good.size(); at += 13)
        for (char value : {'\0', '\xff'}) {
            std::string bad = good;
            bad[at] = value;
            test::write_file(path, bad);
            try {
                const ClassSubmissions c = collect(path);
                ++read;
                for (const Submission& s : c.students) EXPECT_EQ(s.dir.empty(), s.files.empty());
            } catch (const SubmissionError&) {
                ++refused;
            }
        }
    for (std::size_t size = 0; size < good.size(); size += 17) {
        test::write_file(path, good.substr(0, size));
        try {
            collect(path);
            ++read;
        } catch (const SubmissionError&) {
            ++refused;
        }
    }
    EXPECT_GT(refused, 0);
    EXPECT_GT(read, 0);
    expect_written_only_in_work({"class.zip"});
}
