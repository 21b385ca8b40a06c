// The processed-mesh cache (scene/mesh_cache.hpp): a second load comes from
// the cache and equals the first; editing the model invalidates it; a
// damaged cache file is ignored; with the cache off nothing is written.
#include "scene/embedded_texture.hpp"
#include "scene/image.hpp"
#include "scene/mesh_cache.hpp"
#include "scene/model_loader.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace lightlab;
namespace fs = std::filesystem;

namespace {

class MeshCache : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("lightlab-mesh-cache-" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "models");
        const char* old = std::getenv("XDG_CACHE_HOME");
        had_xdg_ = old != nullptr;
        if (old) old_xdg_ = old;
        setenv("XDG_CACHE_HOME", (root_ / "cache").c_str(), 1);
        unsetenv("LIGHTLAB_MESH_CACHE");
    }
    void TearDown() override {
        if (had_xdg_) setenv("XDG_CACHE_HOME", old_xdg_.c_str(), 1);
        else unsetenv("XDG_CACHE_HOME");
        unsetenv("LIGHTLAB_MESH_CACHE");
        fs::remove_all(root_);
    }
    std::string write_obj(const std::string& name, float top) {
        std::string path = (root_ / "models" / name).string();
        std::ofstream out(path);
        out << "v 0 0 0\nv 1 0 0\nv 0 " << top << " 0\nv 1 " << top << " 0\nf 1 2 3\nf 2 4 3\n";
        return path;
    }
    std::vector<fs::path> cache_files() const {
        std::vector<fs::path> files;
        if (fs::exists(root_ / "cache" / "lightlab"))
            for (const auto& e : fs::directory_iterator(root_ / "cache" / "lightlab")) files.push_back(e.path());
        return files;
    }
    fs::path root_;
    bool had_xdg_ = false;
    std::string old_xdg_;
};

void expect_same(const ObjectGeometry& a, const ObjectGeometry& b) {
    ASSERT_EQ(a.parts.size(), b.parts.size());
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
        const Mesh &ma = a.parts[i].mesh, &mb = b.parts[i].mesh;
        ASSERT_EQ(ma.vertices.size(), mb.vertices.size());
        EXPECT_EQ(ma.indices, mb.indices);
        for (std::size_t v = 0; v < ma.vertices.size(); ++v) {
            EXPECT_EQ(ma.vertices[v].position, mb.vertices[v].position);
            EXPECT_EQ(ma.vertices[v].normal, mb.vertices[v].normal);
            EXPECT_EQ(ma.vertices[v].uv, mb.vertices[v].uv);
        }
        EXPECT_EQ(a.parts[i].material.diffuse, b.parts[i].material.diffuse);
        EXPECT_EQ(a.parts[i].material.shininess, b.parts[i].material.shininess);
        EXPECT_EQ(a.parts[i].texture, b.parts[i].texture);
    }
}

}  // namespace

TEST_F(MeshCache, SecondLoadComesFromTheCacheAndEqualsTheFirst) {
    std::string obj = write_obj("quad.obj", 1.0f);
    bool hit = true;
    ObjectGeometry first = load_model_cached(obj, {}, &hit);
    EXPECT_FALSE(hit);
    ASSERT_EQ(cache_files().size(), 1u);
    ObjectGeometry second = load_model_cached(obj, {}, &hit);
    EXPECT_TRUE(hit);
    expect_same(second, first);
    expect_same(second, load_model(obj));
}

TEST_F(MeshCache, EditingTheModelInvalidatesIt) {
    std::string obj = write_obj("quad.obj", 1.0f);
    bool hit = false;
    load_model_cached(obj, {}, &hit);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a different mtime even on coarse clocks
    write_obj("quad.obj", 2.0f);
    ObjectGeometry edited = load_model_cached(obj, {}, &hit);
    EXPECT_FALSE(hit);
    float top = 0.0f;
    for (const Vertex& v : edited.parts[0].mesh.vertices) top = std::max(top, v.position.y);
    EXPECT_EQ(top, 2.0f);
    load_model_cached(obj, {}, &hit);
    EXPECT_TRUE(hit) << "the new version is cached in its turn";
    EXPECT_EQ(cache_files().size(), 1u) << "one file per model, replaced";
}

TEST_F(MeshCache, ADamagedCacheFileIsIgnoredAndRewritten) {
    std::string obj = write_obj("quad.obj", 1.0f);
    load_model_cached(obj);
    ASSERT_EQ(cache_files().size(), 1u);
    const fs::path file = cache_files()[0];
    fs::resize_file(file, fs::file_size(file) - 7);  // truncated
    bool hit = true;
    ObjectGeometry g = load_model_cached(obj, {}, &hit);
    EXPECT_FALSE(hit);
    expect_same(g, load_model(obj));
    {
        std::ofstream garbage(file, std::ios::binary | std::ios::trunc);
        garbage << "not a cache file at all";
    }
    g = load_model_cached(obj, {}, &hit);
    EXPECT_FALSE(hit);
    expect_same(g, load_model(obj));
    load_model_cached(obj, {}, &hit);
    EXPECT_TRUE(hit);
}

TEST_F(MeshCache, OffWritesNothingAndErrorsStayLoadModels) {
    setenv("LIGHTLAB_MESH_CACHE", "off", 1);
    std::string obj = write_obj("quad.obj", 1.0f);
    bool hit = true;
    load_model_cached(obj, {}, &hit);
    EXPECT_FALSE(hit);
    EXPECT_TRUE(cache_files().empty());
    unsetenv("LIGHTLAB_MESH_CACHE");
    const std::string missing = (root_ / "models" / "missing.obj").string();
    try {
        load_model_cached(missing);
        ADD_FAILURE() << "no error";
    } catch (const GeometryError& e) {
        EXPECT_EQ(std::string(e.what()), missing + ": cannot open: No such file or directory");
    }
}

TEST_F(MeshCache, CachedLoadGivesTheSameCleanUpWarningsAndHonoursFit) {
    // A quad plus one triangle with a NaN corner: the clean-up drops it and says so.
    std::string path = (root_ / "models" / "nan.obj").string();
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv nan 0 0\nf 1 2 3\nf 2 4 3\nf 1 2 5\n";
    bool hit = true;
    ObjectGeometry first = load_model_cached(path, {}, &hit);
    EXPECT_FALSE(hit);
    ASSERT_FALSE(first.warnings.empty());
    ObjectGeometry second = load_model_cached(path, {}, &hit);
    EXPECT_TRUE(hit);
    EXPECT_EQ(second.warnings, first.warnings);
    // Fit changes the result, so it is part of the key: not the cached unfitted mesh.
    ModelOptions fit;
    fit.fit_unit_box = true;
    ObjectGeometry fitted = load_model_cached(path, fit, &hit);
    EXPECT_FALSE(hit);
    expect_same(fitted, load_model(path, fit));
}

TEST_F(MeshCache, MtlLightingMapsAreReadAndSurviveTheCache) {
    // map_Ks, map_Ke and bump (assimp: specular, emissive, height) become the
    // part's specular, emission and normal maps, paths beside the file.
    std::ofstream(root_ / "models" / "maps.mtl") << "newmtl shiny\nKd 0.5 0.5 0.5\nKe 0.1 0.2 0.3\n"
                                                    "map_Kd wood.png\nmap_Ks spec.png\nmap_Ke glow.png\n"
                                                    "map_Bump bumps.png\n";
    std::string obj = (root_ / "models" / "maps.obj").string();
    std::ofstream(obj) << "mtllib maps.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl shiny\n"
                          "f 1/1 2/2 3/3\n";
    bool hit = true;
    ObjectGeometry g = load_model_cached(obj, {}, &hit);
    ASSERT_EQ(g.parts.size(), 1u);
    const std::string dir = (root_ / "models").string() + "/";
    EXPECT_EQ(g.parts[0].texture, dir + "wood.png");
    EXPECT_EQ(g.parts[0].maps.specular, dir + "spec.png");
    EXPECT_EQ(g.parts[0].maps.emission, dir + "glow.png");
    EXPECT_EQ(g.parts[0].maps.normal, dir + "bumps.png");
    EXPECT_EQ(g.parts[0].material.emission, glm::vec3(0.1f, 0.2f, 0.3f));
    ObjectGeometry cached = load_model_cached(obj, {}, &hit);
    EXPECT_TRUE(hit);
    EXPECT_EQ(cached.parts[0].maps.normal, g.parts[0].maps.normal);
    EXPECT_EQ(cached.parts[0].maps.emission, g.parts[0].maps.emission);
    EXPECT_EQ(cached.parts[0].material.emission, g.parts[0].material.emission);
}

// Textures inside glTF files (scene/embedded_texture.hpp): the .glb's
// bufferView image and the .gltf's data URI (both the corpus's checker.png,
// tests/data/make_corpus.py) become one content-named PNG in the cache
// folder, with the checker's pixels; the .glb's emissive texture is the same
// image. A cached model whose texture file was cleaned away is imported again.
TEST_F(MeshCache, EmbeddedTexturesBecomeFilesInTheCacheFolder) {
    const std::string data_dir = LIGHTLAB_TEST_DATA;
    const Image checker = load_image(data_dir + "/textures/checker.png");
    bool hit = true;
    ObjectGeometry glb = load_model_cached(data_dir + "/models/textured_quad.glb", {}, &hit);
    EXPECT_FALSE(hit);
    ASSERT_EQ(glb.parts.size(), 1u);
    EXPECT_TRUE(glb.warnings.empty()) << glb.warnings[0];
    const std::string tex = glb.parts[0].texture;
    EXPECT_EQ(fs::path(tex).parent_path(), root_ / "cache" / "lightlab" / "textures");
    EXPECT_TRUE(is_embedded_texture_path(tex));
    Image img = load_image(tex);
    ASSERT_EQ(img.width, checker.width);
    ASSERT_EQ(img.height, checker.height);
    EXPECT_EQ(img.pixels, checker.pixels);
    EXPECT_EQ(glb.parts[0].maps.emission, tex);
    EXPECT_EQ(glb.parts[0].mesh.vertices.size(), 4u);

    ObjectGeometry uri = load_model_cached(data_dir + "/models/textured_quad_data_uri.gltf", {}, &hit);
    ASSERT_EQ(uri.parts.size(), 1u);
    EXPECT_EQ(uri.parts[0].texture, tex) << "the same bytes, the same file";
    EXPECT_TRUE(uri.parts[0].maps.emission.empty());

    ObjectGeometry cached = load_model_cached(data_dir + "/models/textured_quad.glb", {}, &hit);
    EXPECT_TRUE(hit);
    EXPECT_EQ(cached.parts[0].texture, tex);
    fs::remove(tex);
    ObjectGeometry again = load_model_cached(data_dir + "/models/textured_quad.glb", {}, &hit);
    EXPECT_FALSE(hit) << "the texture file is gone: imported again";
    EXPECT_EQ(again.parts[0].texture, tex);
    EXPECT_TRUE(fs::is_regular_file(tex));
}

TEST_F(MeshCache, EmbeddedTexturesWithTheCacheOffGoToATemporaryFolder) {
    setenv("LIGHTLAB_MESH_CACHE", "off", 1);
    ObjectGeometry g = load_model(std::string(LIGHTLAB_TEST_DATA) + "/models/textured_quad.glb");
    ASSERT_EQ(g.parts.size(), 1u);
    EXPECT_EQ(fs::path(g.parts[0].texture).parent_path(), fs::path(embedded_texture_dir()));
    EXPECT_EQ(load_image(g.parts[0].texture).width, 16);
    EXPECT_TRUE(cache_files().empty()) << "nothing in the mesh cache";
}
