// write_file_atomically (scene/atomic_file.hpp): the new file whole, or the
// old one untouched, and never a temporary left behind.
#include "scene/atomic_file.hpp"

#include "cpu_test_support.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace lightlab;
using lightlab::test::listing;
using lightlab::test::read_file;
using lightlab::test::TempDir;
using lightlab::test::write_file;

namespace {

std::string error_of(const std::string& path, const std::string& bytes) {
    try {
        write_file_atomically(path, bytes);
    } catch (const FileWriteError& e) {
        return e.what();
    }
    return "";
}

TEST(AtomicFile, WritesANewFileWhole) {
    TempDir dir;
    std::string bytes(3 << 20, 'x');
    bytes[12345] = '\0';  // binary-safe
    write_file_atomically(dir / "new.bin", bytes);
    EXPECT_EQ(read_file(dir / "new.bin"), bytes);
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"new.bin"});
}

TEST(AtomicFile, ReplacesAnOldFileAndWritesEmptyFiles) {
    TempDir dir;
    write_file(dir / "f", std::string(100000, 'o'));
    write_file_atomically(dir / "f", "new");
    EXPECT_EQ(read_file(dir / "f"), "new");
    write_file_atomically(dir / "f", "");
    EXPECT_TRUE(std::filesystem::exists(dir / "f"));
    EXPECT_EQ(read_file(dir / "f"), "");
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"f"});
}

TEST(AtomicFile, IntoAMissingFolderFailsAndLeavesNothing) {
    TempDir dir;
    EXPECT_EQ(error_of(dir / "missing/f", "x"), "No such file or directory");
    EXPECT_TRUE(listing(dir.path()).empty());
}

// The temporary is written, the rename fails: the folder keeps its place
// and the temporary goes.
TEST(AtomicFile, OverAFolderFailsAndRemovesItsTemporary) {
    TempDir dir;
    std::filesystem::create_directory(dir / "taken");
    EXPECT_EQ(error_of(dir / "taken", "x"), "Is a directory");
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"taken"});
    EXPECT_TRUE(std::filesystem::is_empty(dir / "taken"));
}

// A write that fails half-way (the file size limit, which binds root too):
// the old file is kept as it was, no temporary is left. In a child process,
// so the limit does not reach the other tests.
TEST(AtomicFile, AWriteFailingHalfWayKeepsTheOldFile) {
    TempDir dir;
    const std::string old(5000, 'o');
    write_file(dir / "f", old);
    pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing
        rlimit limit{65536, 65536};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        const std::string reason = error_of(dir / "f", std::string(1 << 20, 'n'));
        ::_exit(reason == "File too large" ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "expected the write to fail with \"File too large\"";
    EXPECT_EQ(read_file(dir / "f"), old);
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"f"});
}

}  // namespace
