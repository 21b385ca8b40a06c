// The window's background load queue (app/load_queue.hpp) without a
// window: a request that needs no model is ready at once, one that does
// waits for its job and comes back with the geometry keyed as the renderer
// keys it, a failed model comes back as its error, a scene load cancels
// what was queued, and added or edited objects are merged into the scene.
// No timings are asserted.
#include "app/load_queue.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace lightlab;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& rel) { return std::string(LIGHTLAB_TEST_DATA) + "/" + rel; }

Object mesh_object(const std::string& path) {
    Object o;
    o.shape = ShapeKind::Mesh;
    o.params.mesh = path;
    o.name = fs::path(path).stem().string();
    return o;
}

Object sphere() {
    Object o;
    o.shape = ShapeKind::Sphere;
    o.name = "sphere";
    return o;
}

// Queues a request that adds `o` (as the panel's "add a model" does).
void push_added(LoadQueue& queue, const Object& o) {
    LoadRequest add;
    add.added.push_back(o);
    queue.push(std::move(add));
}

// Polls as the frame loop does until the front job is done.
ReadyLoad wait_finished(LoadQueue& queue) {
    for (;;) {
        if (std::optional<ReadyLoad> r = queue.take_finished()) return std::move(*r);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

}  // namespace

TEST(LoadQueue, RequestWithoutModelsIsReadyAtOnce) {
    LoadQueue queue;
    push_added(queue, sphere());
    EXPECT_FALSE(queue.empty());
    Scene current;
    std::optional<ReadyLoad> ready = queue.start_next(current, {});
    ASSERT_TRUE(ready.has_value());
    EXPECT_TRUE(ready->error.empty());
    EXPECT_TRUE(ready->geometry.empty());
    ASSERT_EQ(ready->request.added.size(), 1u);
    EXPECT_TRUE(queue.empty());
    EXPECT_FALSE(queue.start_next(current, {}).has_value());  // nothing left
}

TEST(LoadQueue, ModelLoadsInTheBackgroundThenComesBackWithItsGeometry) {
    LoadQueue queue;
    Scene current;
    const Object cube = mesh_object(data("models/cube.obj"));
    push_added(queue, cube);
    push_added(queue, sphere());  // waits behind the first

    EXPECT_FALSE(queue.start_next(current, {}).has_value());  // its job started
    ASSERT_NE(queue.running(), nullptr);
    EXPECT_EQ(queue.waiting(), 1u);
    EXPECT_FALSE(queue.start_next(current, {}).has_value());  // the front runs: nothing else starts

    ReadyLoad ready = wait_finished(queue);
    EXPECT_TRUE(ready.error.empty()) << ready.error;
    const std::string key = geometry_key(current, cube);
    ASSERT_EQ(ready.geometry.count(key), 1u);
    EXPECT_FALSE(ready.geometry.at(key).parts.empty());
    ASSERT_EQ(ready.request.added.size(), 1u);

    // The next request needs no model: ready as soon as it is asked for.
    std::optional<ReadyLoad> next = queue.start_next(current, {key});
    ASSERT_TRUE(next.has_value());
    EXPECT_EQ(next->request.added.at(0).name, "sphere");
    EXPECT_TRUE(queue.empty());
    EXPECT_FALSE(queue.busy());
}

TEST(LoadQueue, ModelAlreadyBuiltNeedsNoJob) {
    LoadQueue queue;
    Scene current;
    const Object cube = mesh_object(data("models/cube.obj"));
    LoadRequest edit;
    edit.replaced.emplace_back(0, cube);
    queue.push(std::move(edit));
    std::optional<ReadyLoad> ready = queue.start_next(current, {geometry_key(current, cube)});
    ASSERT_TRUE(ready.has_value());
    EXPECT_EQ(queue.running(), nullptr);
    ASSERT_EQ(ready->request.replaced.size(), 1u);
}

TEST(LoadQueue, ModelThatDoesNotLoadComesBackAsItsError) {
    LoadQueue queue;
    Scene current;
    push_added(queue, mesh_object(data("models/no_such_model.obj")));
    EXPECT_FALSE(queue.start_next(current, {}).has_value());
    ReadyLoad ready = wait_finished(queue);
    EXPECT_NE(ready.error.find("no_such_model.obj"), std::string::npos) << ready.error;
    EXPECT_TRUE(ready.geometry.empty());
    EXPECT_TRUE(queue.empty());
}

TEST(LoadQueue, SceneLoadCancelsWhatWasQueued) {
    LoadQueue queue;
    Scene current;
    push_added(queue, mesh_object(data("models/cylinder.obj")));
    push_added(queue, sphere());
    EXPECT_FALSE(queue.start_next(current, {}).has_value());  // the cylinder's job runs

    SceneLoadResult next;
    next.scene.objects.push_back(sphere());
    const std::vector<std::string> cancelled = queue.load_scene(std::move(next), "next.json");
    ASSERT_EQ(cancelled.size(), 1u);  // only the running job is cancelled; the waiting request is dropped
    EXPECT_NE(cancelled[0].find(": loading cancelled"), std::string::npos) << cancelled[0];
    EXPECT_EQ(queue.waiting(), 0u);
    EXPECT_EQ(queue.running(), nullptr);

    std::optional<ReadyLoad> ready = queue.start_next(current, {});  // a sphere: no model to load
    ASSERT_TRUE(ready.has_value());
    EXPECT_TRUE(ready->request.scene_load);
    EXPECT_EQ(ready->request.path, "next.json");
    EXPECT_EQ(ready->request.loaded.scene.objects.size(), 1u);
    EXPECT_TRUE(queue.empty());
    while (queue.busy()) {  // the cancelled job stops by itself and is dropped
        EXPECT_FALSE(queue.take_finished().has_value());
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

TEST(LoadQueue, MergeReplacesByIndexAndAppendsRelativeToTheScene) {
    Scene scene;
    scene.base_dir = data("scenes");
    scene.objects = {sphere(), sphere()};
    LoadRequest r;
    Object edited = mesh_object(data("models/cube.obj"));
    edited.name = "edited";
    r.replaced.emplace_back(1, edited);
    r.replaced.emplace_back(5, edited);  // removed meanwhile: dropped
    r.added.push_back(mesh_object(fs::absolute(data("models/cube.obj")).lexically_normal().string()));
    merge_objects(scene, r);
    ASSERT_EQ(scene.objects.size(), 3u);
    EXPECT_EQ(scene.objects[0].name, "sphere");
    EXPECT_EQ(scene.objects[1].name, "edited");
    EXPECT_EQ(scene.objects[2].params.mesh, "../models/cube.obj");
    EXPECT_EQ(fs::path(scene.resolve(scene.objects[2].params.mesh)).lexically_normal(),
              fs::absolute(data("models/cube.obj")).lexically_normal());
}
