// The window's background model loading (scene/geometry_job.hpp) and the
// cancellation it relies on (ModelOptions::cancel): results keyed as the
// renderer keys them, errors handed to the caller's thread, a cancelled or
// abandoned load that ends without hanging and leaves no importer process.
// No timings are asserted.
#include "scene/geometry_job.hpp"
#include "scene/model_loader.hpp"

#include "cpu_test_support.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace lightlab;
namespace fs = std::filesystem;

namespace {

using lightlab::test::data;

Object mesh_object(const std::string& path, bool fit = false) {
    Object o;
    o.shape = ShapeKind::Mesh;
    o.params.mesh = path;
    o.params.fit = fit;
    return o;
}

void wait_done(const GeometryJob& job) {
    while (!job.done()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

// A height field of n x n quads (2 n^2 triangles), written fresh (a new
// mtime, so the mesh cache never answers for it).
std::string write_big_obj(int n) {
    fs::path dir = fs::temp_directory_path() / ("lightlab-job-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string path = (dir / "big.obj").string();
    std::ofstream out(path);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) out << "v " << i << ' ' << ((i * 7 + j * 3) % 5) * 0.1 << ' ' << j << '\n';
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 1, d = c + 1;
            out << "f " << a << ' ' << c << ' ' << b << "\nf " << b << ' ' << c << ' ' << d << '\n';
        }
    return path;
}

// No child of this process is left (the importer is always reaped).
bool no_children_left() {
    int status = 0;
    return waitpid(-1, &status, WNOHANG) < 0 && errno == ECHILD;
}

}  // namespace

TEST(GeometryJob, BuildsModelsKeyedAsTheRendererKeysThem) {
    Scene scene;
    std::vector<Object> objects = {mesh_object(data("models/cube.obj")), mesh_object(data("models/cube.obj"), true),
                                   mesh_object(data("models/tetra_binary.ply"))};
    GeometryJob job(scene, objects);
    wait_done(job);
    GeometryJob::Progress p = job.progress();
    EXPECT_EQ(p.done, 3);
    EXPECT_EQ(p.total, 3);
    EXPECT_FLOAT_EQ(p.fraction, 1.0f);
    EXPECT_EQ(fs::path(p.path).filename(), "tetra_binary.ply");
    std::map<std::string, ObjectGeometry> built = job.take();
    ASSERT_EQ(built.size(), 3u);  // fit or not: two keys for the cube
    for (const Object& o : objects) {
        ASSERT_TRUE(built.count(geometry_key(scene, o))) << geometry_key(scene, o);
        EXPECT_EQ(built[geometry_key(scene, o)].parts.size(), build_geometry(scene, o).parts.size());
    }
    EXPECT_EQ(built[geometry_key(scene, objects[2])].parts[0].mesh.triangle_count(), 4u);
    EXPECT_TRUE(no_children_left());
}

TEST(GeometryJob, SameKeyBuiltOnce) {
    Scene scene;
    GeometryJob job(scene, {mesh_object(data("models/cube.obj")), mesh_object(data("models/cube.obj"))});
    wait_done(job);
    EXPECT_EQ(job.take().size(), 1u);
}

TEST(GeometryJob, AFailureIsThrownOnTheCallersThreadNamingTheFile) {
    Scene scene;
    GeometryJob job(scene, {mesh_object(data("models/cube.obj")), mesh_object(data("models/nosuch.obj"))});
    wait_done(job);
    try {
        job.take();
        FAIL() << "no error";
    } catch (const GeometryError& e) {
        EXPECT_NE(std::string(e.what()).find("nosuch.obj"), std::string::npos) << e.what();
    }
}

TEST(GeometryJob, CancelStopsTheImportAndTakeSaysSo) {
    const std::string big = write_big_obj(300);  // 180k triangles: far longer to import than to cancel
    Scene scene;
    GeometryJob job(scene, {mesh_object(big), mesh_object(data("models/cube.obj"))});
    job.cancel();
    wait_done(job);
    EXPECT_THROW(job.take(), LoadCancelled);
    EXPECT_TRUE(no_children_left()) << "the importer process was killed and reaped";
    fs::remove_all(fs::path(big).parent_path());
}

TEST(GeometryJob, DestroyedWhileLoadingEndsWithoutHanging) {
    const std::string big = write_big_obj(300);
    {
        Scene scene;
        GeometryJob job(scene, {mesh_object(big)});
        while (job.progress().path.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }  // ~GeometryJob: cancels, kills the importer, joins
    EXPECT_TRUE(no_children_left());
    fs::remove_all(fs::path(big).parent_path());
}

TEST(GeometryJob, ObjectsToLoadAreModelsNotYetReady) {
    Scene scene;
    Object sphere;
    sphere.shape = ShapeKind::Sphere;
    scene.objects = {sphere, mesh_object(data("models/cube.obj")), mesh_object(data("models/cube.obj")),
                     mesh_object(data("models/cylinder.obj"))};
    std::vector<Object> all = objects_to_load(scene, {});
    ASSERT_EQ(all.size(), 2u);  // the sphere is built in the frame loop; the cube once
    EXPECT_EQ(all[0].params.mesh, data("models/cube.obj"));
    std::vector<Object> rest = objects_to_load(scene, {geometry_key(scene, scene.objects[1])});
    ASSERT_EQ(rest.size(), 1u);
    EXPECT_EQ(rest[0].params.mesh, data("models/cylinder.obj"));
}

TEST(ModelLoaderCancel, ACancelledLoadThrowsLoadCancelled) {
    std::atomic<bool> cancel{true};
    ModelOptions options;
    options.cancel = &cancel;
    EXPECT_THROW(load_model(data("models/cube.obj"), options), LoadCancelled);
    options.isolate_importer = false;  // in-process: assimp's progress handler stops it
    EXPECT_THROW(load_model(data("models/cube.obj"), options), LoadCancelled);
    cancel = false;
    EXPECT_EQ(load_model(data("models/cube.obj"), options).parts.size(), 1u);
}
