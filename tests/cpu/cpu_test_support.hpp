// Helpers shared by the CPU tests (no GL): a scratch folder, whole-file
// reads and writes, a folder's listing, vector comparisons. The GL tests
// include it too (tests/gl/gl_test_support.hpp adds the image helpers).
#pragma once

#include "scene/enum_names.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <tuple>
#include <vector>

namespace lightlab::test {

// A unique folder under /tmp, removed with everything in it (made writable
// first: a test may have taken its permissions away).
class TempDir {
public:
    explicit TempDir(const std::string& prefix = "lightlab-test") {
        std::string name = "/tmp/" + prefix + "-XXXXXX";
        if (::mkdtemp(name.data()) == nullptr) ADD_FAILURE() << "mkdtemp " << name;
        path_ = name;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ec);
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::string& path() const { return path_; }
    std::string operator/(const std::string& name) const { return (std::filesystem::path(path_) / name).string(); }

private:
    std::string path_;
};

// A file of tests/data/ (LIGHTLAB_TEST_DATA, set by CMakeLists.txt).
inline std::string data(const std::string& rel) { return std::string(LIGHTLAB_TEST_DATA) + "/" + rel; }

inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void write_file(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// The file names in `folder`, sorted.
inline std::vector<std::string> listing(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(folder)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

inline void expect_near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f, const char* what = "") {
    EXPECT_NEAR(a.x, b.x, eps) << what;
    EXPECT_NEAR(a.y, b.y, eps) << what;
    EXPECT_NEAR(a.z, b.z, eps) << what;
}

// `load(path)` throws Error with a one-line message that starts with
// "<path>: " and says `problem`.
template <class Error, class Load>
void expect_refused(Load load, const std::string& path, const std::string& problem) {
    try {
        load(path);
        ADD_FAILURE() << path << " was accepted";
    } catch (const Error& e) {
        std::string what = e.what();
        EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
        EXPECT_NE(what.find(problem), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
}

// A gtest parameter name from the enums' names (scene/enum_names.hpp), in
// the tuple's order: "phong_di_blinn".
template <class... E>
std::string enum_param_name(const ::testing::TestParamInfo<std::tuple<E...>>& info) {
    std::string name;
    std::apply([&](auto... e) { ((name += (name.empty() ? "" : "_") + std::string(to_string(e))), ...); },
               info.param);
    return name;
}

}  // namespace lightlab::test
