// The CPU-side cache of a scene's meshes and images (scene/asset_cache.hpp):
// geometry rebuilt only when an object's key changes, materials taken from
// the scene every time, images decoded once and forgotten when unused, and a
// model that does not load leaving the cache as it was.
#include "scene/asset_cache.hpp"
#include "scene/model_loader.hpp"

#include <gtest/gtest.h>

using namespace lightlab;

namespace {

std::string data(const std::string& rel) { return std::string(LIGHTLAB_TEST_DATA) + "/" + rel; }

Scene one_object(ShapeKind shape) {
    Scene s;
    Object o;
    o.shape = shape;
    s.objects.push_back(o);
    return s;
}

}  // namespace

TEST(AssetCache, BuildsEachObjectAndKeysIt) {
    Scene s = one_object(ShapeKind::Sphere);
    s.objects.push_back(s.objects[0]);
    s.objects[1].shape = ShapeKind::Cube;
    AssetCache cache;
    EXPECT_TRUE(cache.update(s).empty());
    ASSERT_EQ(cache.geometry().size(), 2u);
    ASSERT_EQ(cache.keys().size(), 2u);
    EXPECT_EQ(cache.keys()[0], geometry_key(s, s.objects[0]));
    EXPECT_EQ(cache.geometry()[1].parts[0].mesh.vertices.size(),
              build_geometry(s, s.objects[1]).parts[0].mesh.vertices.size());
}

TEST(AssetCache, KeepsGeometryWhoseKeyIsTheSameAndRefreshesTheMaterial) {
    Scene s = one_object(ShapeKind::Sphere);
    AssetCache cache;
    cache.update(s);
    const Mesh* mesh = &cache.geometry()[0].parts[0].mesh;
    const std::size_t vertices = mesh->vertices.size();
    s.objects[0].material.lighting.diffuse = glm::vec3(0.1f, 0.2f, 0.3f);  // not part of the key
    cache.update(s);
    EXPECT_EQ(&cache.geometry()[0].parts[0].mesh, mesh) << "not rebuilt";
    EXPECT_EQ(cache.geometry()[0].parts[0].material.diffuse, glm::vec3(0.1f, 0.2f, 0.3f));
    s.objects[0].params.slices *= 2;  // part of the key
    cache.update(s);
    EXPECT_GT(cache.geometry()[0].parts[0].mesh.vertices.size(), vertices);
}

TEST(AssetCache, UsesProvidedGeometryOnceAndKeepsItsStateOnAnError) {
    Scene s = one_object(ShapeKind::Mesh);
    s.objects[0].params.mesh = data("models/nosuch.obj");
    AssetCache cache;
    cache.provide(geometry_key(s, s.objects[0]), load_model(data("models/cube.obj")));
    EXPECT_NO_THROW(cache.update(s));
    ASSERT_EQ(cache.geometry().size(), 1u);
    EXPECT_EQ(cache.geometry()[0].parts[0].mesh.indices.size(), 36u);
    const std::string key = cache.keys()[0];
    s.objects[0].params.fit = true;  // another key: nothing given for it, so the (missing) file is read
    EXPECT_THROW(cache.update(s), GeometryError);
    EXPECT_EQ(cache.keys()[0], key) << "the previous state stays";
    EXPECT_EQ(cache.geometry()[0].parts[0].mesh.indices.size(), 36u);
}

TEST(AssetCache, DecodesTexturesOnceWarnsForAMissingOneAndForgetsUnusedOnes) {
    Scene s = one_object(ShapeKind::Plane);
    s.objects[0].material.texture = data("textures/checker.png");
    s.objects[0].material.maps.specular = data("textures/nosuch.png");
    AssetCache cache;
    std::vector<std::string> w = cache.update(s);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("nosuch.png"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("checker"), std::string::npos) << w[0];
    const Image& texture = cache.image(data("textures/checker.png"));
    EXPECT_EQ(texture.pixels, load_image(data("textures/checker.png")).pixels);
    EXPECT_EQ(cache.image(data("textures/nosuch.png")).pixels, checker_image().pixels);
    EXPECT_EQ(cache.image("").width, 1) << "white, for parts without a texture";
    EXPECT_TRUE(cache.update(s).empty()) << "decoded once: no second warning";
    s.objects[0].material.maps.specular.clear();
    cache.update(s);
    EXPECT_THROW(cache.image(data("textures/nosuch.png")), std::out_of_range) << "no part uses it now";
    EXPECT_NO_THROW(cache.image(data("textures/checker.png")));
}
