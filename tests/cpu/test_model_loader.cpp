// Model files through the loader: counts, materials, transforms, normals,
// winding, and every broken input of the corpus refused with one line
// naming the file (tests/data/, made by tests/data/make_corpus.py).
#include "scene/geometry.hpp"
#include "scene/model_loader.hpp"
#include "scene/scene_file.hpp"

#include "cpu_test_support.hpp"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>
#include <filesystem>
#include <set>
#include <string>

namespace lightlab {
namespace {

using lightlab::test::data;

// An importer that misbehaves on purpose (tests/importer/fake_importer.cpp).
std::string fake_importer(const std::string& behaviour) {
    return std::string(LIGHTLAB_FAKE_IMPORTER_DIR) + "/fake_importer_" + behaviour;
}

std::size_t triangles(const ObjectGeometry& g) {
    std::size_t n = 0;
    for (const Part& p : g.parts) n += p.mesh.triangle_count();
    return n;
}

glm::vec3 face_normal(const Mesh& m, std::size_t t) {
    const glm::vec3& a = m.vertices[m.indices[3 * t]].position;
    const glm::vec3& b = m.vertices[m.indices[3 * t + 1]].position;
    const glm::vec3& c = m.vertices[m.indices[3 * t + 2]].position;
    return glm::normalize(glm::cross(b - a, c - a));
}

glm::vec3 centroid(const Mesh& m, std::size_t t) {
    return (m.vertices[m.indices[3 * t]].position + m.vertices[m.indices[3 * t + 1]].position +
            m.vertices[m.indices[3 * t + 2]].position) /
           3.0f;
}

// Every triangle of a convex solid around the origin faces outwards.
void expect_outward(const ObjectGeometry& g) {
    for (const Part& p : g.parts)
        for (std::size_t t = 0; t < p.mesh.triangle_count(); ++t)
            EXPECT_GT(glm::dot(face_normal(p.mesh, t), centroid(p.mesh, t)), 0.0f) << "triangle " << t;
}

// The message is one line, names the file and says what is wrong.
void expect_refused(const std::string& rel, const std::string& problem) {
    test::expect_refused<GeometryError>([](const std::string& path) { load_model(path); }, data(rel), problem);
}

// --- Real files ---

TEST(ModelLoader, ObjCubeWithMtlMaterialAndTexture) {
    ModelStats stats;
    ObjectGeometry g = load_model(data("models/cube.obj"), {}, &stats);
    ASSERT_EQ(g.parts.size(), 1u);
    const Part& p = g.parts[0];
    EXPECT_EQ(p.mesh.triangle_count(), 12u);  // 6 quads
    // "newmtl red plastic": the name with a space still finds its colours.
    EXPECT_NEAR(p.material.ambient.r, 0.2f, 1e-6);
    EXPECT_NEAR(p.material.diffuse.r, 0.8f, 1e-6);
    EXPECT_NEAR(p.material.diffuse.g, 0.1f, 1e-6);
    EXPECT_NEAR(p.material.specular.b, 0.5f, 1e-6);
    EXPECT_NEAR(p.material.shininess, 32.0f, 1e-6);
    EXPECT_EQ(std::filesystem::path(p.texture), std::filesystem::path(data("textures/checker.png")).lexically_normal());
    EXPECT_EQ(stats.normals_generated, 1u);
    EXPECT_EQ(stats.winding_repaired, 0u);
    EXPECT_TRUE(g.warnings.empty());
    expect_outward(g);
}

TEST(ModelLoader, GeneratedNormalsKeepTheCubesEdgesHard) {
    ObjectGeometry g = load_model(data("models/cube.obj"));
    const Mesh& m = g.parts[0].mesh;
    EXPECT_EQ(m.vertices.size(), 24u);  // each corner split three ways
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(glm::dot(m.vertices[m.indices[3 * t + k]].normal, face_normal(m, t)), 1.0f, 1e-5);
}

TEST(ModelLoader, GeneratedNormalsAreSmoothBelowTheCreaseAngle) {
    ObjectGeometry g = load_model(data("models/cylinder.obj"));
    const Mesh& m = g.parts[0].mesh;
    int side = 0, cap = 0;
    for (const Vertex& v : m.vertices) {
        if (std::abs(v.normal.y) > 0.999f) {
            ++cap;  // caps meet the side at 90 degrees: hard, the cap normal is (0, +-1, 0)
        } else {
            ++side;
            // Side faces meet at 30 degrees: smoothed into the radial direction.
            glm::vec3 radial = glm::normalize(glm::vec3(v.position.x, 0.0f, v.position.z));
            EXPECT_NEAR(glm::dot(v.normal, radial), 1.0f, 1e-4);
        }
    }
    EXPECT_EQ(side, 24);  // one per corner position: shared by the side faces
    EXPECT_EQ(cap, 24);
    // With a crease angle below 30 degrees every side face is flat again.
    ModelOptions sharp;
    sharp.crease_angle_degrees = 20.0f;
    ObjectGeometry f = load_model(data("models/cylinder.obj"), sharp);
    EXPECT_EQ(f.parts[0].mesh.vertices.size(), 4u * 12 + 24);
}

TEST(ModelLoader, FlippedFacesAreRepairedAndReported) {
    ModelStats stats;
    ObjectGeometry g = load_model(data("models/cube_flipped.obj"), {}, &stats);
    EXPECT_EQ(stats.winding_repaired, 4u);  // two quads
    ASSERT_EQ(g.warnings.size(), 1u);
    EXPECT_NE(g.warnings[0].find("cube_flipped.obj: 4 triangles had the opposite winding"), std::string::npos);
    expect_outward(g);
    // Normals were generated after the repair: all outward too.
    for (const Vertex& v : g.parts[0].mesh.vertices) EXPECT_GT(glm::dot(v.normal, v.position), 0.0f);
}

TEST(ModelLoader, AnInsideOutClosedModelIsTurnedByItsVolume) {
    ModelStats stats;
    ObjectGeometry g = load_model(data("models/cube_inside_out.obj"), {}, &stats);
    EXPECT_EQ(stats.winding_repaired, 12u);
    expect_outward(g);
}

TEST(ModelLoader, AnOpenSurfaceFollowsTheMajority) {
    ModelStats stats;
    ObjectGeometry g = load_model(data("models/grid_one_flipped.obj"), {}, &stats);
    EXPECT_EQ(stats.winding_repaired, 2u);  // the one quad (two triangles)
    const Mesh& m = g.parts[0].mesh;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) EXPECT_GT(face_normal(m, t).y, 0.99f);
}

TEST(ModelLoader, OtherToolsConventions) {
    // BOM, CRLF, no final newline, negative indices, a quad and a pentagon,
    // two objects with two materials named with spaces.
    ModelStats stats;
    ObjectGeometry g = load_model(data("models/two_parts.obj"), {}, &stats);
    ASSERT_EQ(g.parts.size(), 2u);
    EXPECT_EQ(triangles(g), 2u + 3u);
    std::set<std::size_t> counts{g.parts[0].mesh.triangle_count(), g.parts[1].mesh.triangle_count()};
    EXPECT_EQ(counts, (std::set<std::size_t>{2, 3}));
    for (const Part& p : g.parts) {
        if (p.mesh.triangle_count() == 2) {  // ground: "Green Matte"
            EXPECT_NEAR(p.material.diffuse.g, 0.7f, 1e-6);
            for (const Vertex& v : p.mesh.vertices) EXPECT_NEAR(v.normal.y, 1.0f, 1e-6);  // the file's vn
        } else {  // roof: "Blue Gloss"
            EXPECT_NEAR(p.material.diffuse.b, 0.8f, 1e-6);
            EXPECT_NEAR(p.material.shininess, 100.0f, 1e-4);
            for (const Vertex& v : p.mesh.vertices) EXPECT_NEAR(v.position.y, 1.0f, 1e-6);
        }
        for (std::size_t t = 0; t < p.mesh.triangle_count(); ++t) EXPECT_GT(face_normal(p.mesh, t).y, 0.99f);
    }
}

// Both glTF nodes: mesh 0 translated by (2,0,0.5), mesh 1 scaled by 3.
void expect_two_triangles(const std::string& rel) {
    SCOPED_TRACE(rel);
    ObjectGeometry g = load_model(data(rel));
    ASSERT_EQ(g.parts.size(), 2u);
    bool saw_translated = false, saw_scaled = false;
    for (const Part& p : g.parts) {
        ASSERT_EQ(p.mesh.triangle_count(), 1u);
        glm::vec3 lo(1e9f), hi(-1e9f);
        for (const Vertex& v : p.mesh.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
        if (std::abs(lo.x - 2.0f) < 1e-5f && std::abs(hi.x - 3.0f) < 1e-5f) {
            saw_translated = true;
            EXPECT_NEAR(p.material.diffuse.r, 1.0f, 1e-5);  // baseColorFactor [1, 0.5, 0]
            EXPECT_NEAR(p.material.diffuse.g, 0.5f, 1e-5);
        } else if (std::abs(hi.x - 3.0f) < 1e-5f && std::abs(hi.y - 3.0f) < 1e-5f && std::abs(lo.x) < 1e-5f) {
            saw_scaled = true;
            EXPECT_NEAR(p.material.diffuse.b, 0.5f, 1e-5);
        }
        for (const Vertex& v : p.mesh.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-5);  // generated, +z
    }
    EXPECT_TRUE(saw_translated);
    EXPECT_TRUE(saw_scaled);
}

TEST(ModelLoader, GltfEmbeddedBuffer) { expect_two_triangles("models/two_triangles_embedded.gltf"); }
TEST(ModelLoader, GltfExternalBuffer) { expect_two_triangles("models/two_triangles_external.gltf"); }
TEST(ModelLoader, Glb) { expect_two_triangles("models/two_triangles.glb"); }

TEST(ModelLoader, PlyAndStlAsciiAndBinary) {
    for (const char* rel : {"models/tetra_ascii.ply", "models/tetra_binary.ply", "models/tetra_ascii.stl",
                            "models/tetra_binary.stl"}) {
        SCOPED_TRACE(rel);
        ModelStats stats;
        ObjectGeometry g = load_model(data(rel), {}, &stats);
        EXPECT_EQ(triangles(g), 4u);
        EXPECT_EQ(stats.winding_repaired, 0u);
        expect_outward(g);
        for (const Part& p : g.parts)  // a tetrahedron's edges are all sharp: flat normals
            for (std::size_t t = 0; t < p.mesh.triangle_count(); ++t)
                EXPECT_NEAR(glm::dot(p.mesh.vertices[p.mesh.indices[3 * t]].normal, face_normal(p.mesh, t)), 1.0f,
                            1e-4);
    }
}

TEST(ModelLoader, FitToUnitBox) {
    ModelOptions fit;
    fit.fit_unit_box = true;
    ObjectGeometry g = load_model(data("models/two_triangles.glb"), fit);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const Part& p : g.parts)
        for (const Vertex& v : p.mesh.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    glm::vec3 size = hi - lo;  // the file spans x 0..3, y 0..3: a square of side 3
    EXPECT_NEAR(std::max({size.x, size.y, size.z}), 1.0f, 1e-6);
    EXPECT_NEAR(lo.x + hi.x, 0.0f, 1e-6);  // centred
    EXPECT_NEAR(lo.y + hi.y, 0.0f, 1e-6);
}

TEST(ModelLoader, ProgressGoesFromZeroToOne) {
    std::vector<float> seen;
    ModelOptions opt;
    opt.progress = [&](const std::string& path, float f) {
        EXPECT_EQ(path, data("models/cylinder.obj"));
        seen.push_back(f);
    };
    load_model(data("models/cylinder.obj"), opt);
    ASSERT_GE(seen.size(), 2u);
    EXPECT_FLOAT_EQ(seen.back(), 1.0f);
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1.0f), 1);
}

// --- Broken files ---

TEST(ModelLoaderBadInput, MissingEmptyDirectory) {
    expect_refused("models/nosuch.obj", "No such file");
    expect_refused("models", "is a directory");
    expect_refused("broken/empty.obj", "empty file");
}

TEST(ModelLoaderBadInput, GarbageTruncatedMalformed) {
    expect_refused("broken/garbage.obj", "cannot read model");
    expect_refused("broken/truncated.glb", "cannot read model");
    expect_refused("broken/truncated.ply", "cannot read model");
    expect_refused("broken/bad_json.gltf", "cannot read model");
}

TEST(ModelLoaderBadInput, OnlyPointsOrLines) { expect_refused("broken/points_only.obj", "no triangles"); }

// Refused by our own header check, before any importer runs: the message
// names the file and the limit or the bytes, and it is not the watchdog's
// (which would mean kImporterSilenceSeconds of waiting).
TEST(ModelLoaderBadInput, HeadersClaimingMoreThanTheFileHolds) {
    expect_refused("broken/huge_claim.ply", "declares 2000000000 vertex elements, more than the limit of 8000000");
    expect_refused("broken/tight_claim.ply", "declares 7000001 elements but holds only");
    expect_refused("broken/huge_claim.off", "declares 2000000000 vertices, more than the limit of 8000000");
    expect_refused("broken/tight_claim.off", "declares 7000000 vertices and 7000000 faces but holds only 73 bytes");
    expect_refused("broken/huge_claim.stl", "declares 4294967280 triangles, more than the limit of 8000000");
    expect_refused("broken/wrap_claim.stl", "declares 85899346 triangles, more than the limit of 8000000");
    expect_refused("broken/tight_claim.stl",
                   "declares 7000000 triangles (350000084 bytes) but holds only 184 bytes");
}

// OBJ declares no counts: a face naming vertex 2e9 is assimp's error, at once.
TEST(ModelLoaderBadInput, ObjIndexFarBeyondItsVertices) {
    const auto start = std::chrono::steady_clock::now();
    try {
        load_model(data("broken/huge_index.obj"));
        ADD_FAILURE() << "huge_index.obj was accepted";
    } catch (const GeometryError& e) {
        std::string what = e.what();
        EXPECT_EQ(what.rfind(data("broken/huge_index.obj") + ": ", 0), 0u) << what;
        EXPECT_EQ(what.find("made no progress"), std::string::npos) << what;
    }
    std::printf("huge_index.obj refused after %.2f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// The same header checks guard the in-memory import (the fuzzer's path).
TEST(ModelLoaderBadInput, HeaderChecksAlsoGuardTheInMemoryImport) {
    for (const char* rel : {"broken/huge_claim.ply", "broken/tight_claim.off", "broken/wrap_claim.stl"}) {
        std::ifstream in(data(rel), std::ios::binary);
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::string from_file, from_memory;
        try { load_model(data(rel)); } catch (const GeometryError& e) { from_file = e.what(); }
        try { load_model_from_memory(data(rel), bytes); } catch (const GeometryError& e) { from_memory = e.what(); }
        EXPECT_FALSE(from_file.empty()) << rel;
        EXPECT_EQ(from_file, from_memory) << rel;
    }
}

// A file that gets past every header check and still makes the importer
// reserve gigabytes meets the child's memory ceiling: bad_alloc there, a
// message here, in well under a second instead of a minute of paging.
TEST(ModelLoaderBadInput, ImporterMemoryCeilingRefusesAtOnce) {
#ifdef LIGHTLAB_LEAK_CHECKED
    GTEST_SKIP() << "no memory ceiling under the sanitizers (their shadow memory is terabytes of address space)";
#else
    ModelOptions hog;
    hog.importer_executable = fake_importer("hog");  // fills 5 GiB first
    static_assert(kImporterMemoryBytes < (5ull << 30));
    try {
        load_model(data("models/cube.obj"), hog);
        ADD_FAILURE() << "no error";
    } catch (const GeometryError& e) {
        EXPECT_NE(std::string(e.what()).find("cube.obj: needs more memory than the importer may use (4 GiB"),
                  std::string::npos)
            << e.what();
    }
    ModelOptions within;
    within.importer_executable = fake_importer("hog_within");  // fills 256 MiB first
    EXPECT_EQ(load_model(data("models/cube.obj"), within).parts.size(), 1u);
#endif
}

// Bytes in memory give the same geometry as the file.
TEST(ModelLoader, InMemoryImportMatchesTheFile) {
    for (const char* rel : {"models/cube.obj", "models/tetra_ascii.ply", "models/tetra_binary.ply",
                            "models/tetra_binary.stl", "models/tetra_ascii.stl", "models/tetra.off",
                            "models/two_triangles.glb"}) {
        std::ifstream in(data(rel), std::ios::binary);
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ObjectGeometry a = load_model(data(rel));
        ObjectGeometry b = load_model_from_memory(data(rel), bytes);
        ASSERT_EQ(a.parts.size(), b.parts.size()) << rel;
        for (std::size_t i = 0; i < a.parts.size(); ++i) {
            EXPECT_EQ(a.parts[i].mesh.indices, b.parts[i].mesh.indices) << rel;
            ASSERT_EQ(a.parts[i].mesh.vertices.size(), b.parts[i].mesh.vertices.size()) << rel;
        }
    }
}

// Inputs that crash (under ASan) or leak inside assimp 5.2: refused with a
// message.
TEST(ModelLoaderBadInput, FilesThatBreakAssimpAreRefused) {
    // assimp either reports this file or crashes on it (it does under ASan):
    // refused with one line naming the file either way.
    try {
        load_model(data("broken/ply_assimp_crash.ply"));
        ADD_FAILURE() << "ply_assimp_crash.ply was accepted";
    } catch (const GeometryError& e) {
        std::string what = e.what();
        EXPECT_EQ(what.rfind(data("broken/ply_assimp_crash.ply") + ": ", 0), 0u) << what;
        EXPECT_TRUE(what.find("cannot read model") != std::string::npos ||
                    what.find("importer crashed") != std::string::npos)
            << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    expect_refused("broken/stl_assimp_leak.stl", "cannot read model");
}

// The importer runs in a process of its own: its crash is a message, not ours.
TEST(ModelLoaderBadInput, ImporterCrashIsAMessage) {
    ModelOptions crash;
    crash.importer_executable = fake_importer("crash");
    try {
        load_model(data("models/cube.obj"), crash);
        ADD_FAILURE() << "no error";
    } catch (const GeometryError& e) {
        EXPECT_NE(std::string(e.what()).find("cube.obj: the model importer crashed reading this file (signal 11"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(load_model(data("models/cube.obj")).parts.size(), 1u);  // and we carry on
}

// assimp 5.2 reads a PLY header without end_header forever: our header
// check refuses it first.
TEST(ModelLoaderBadInput, PlyWithoutEndHeaderIsRefusedBeforeAssimpHangs) {
    expect_refused("broken/ply_assimp_hang.ply", "PLY header without end_header");
}

// An importer that loops (as assimp did on that file) is killed by the
// watchdog after the given CPU seconds of work without progress.
TEST(ModelLoaderBadInput, ImporterThatLoopsIsRefusedAfterTheTimeout) {
    ModelOptions quick;
    quick.importer_timeout_seconds = 1;
    quick.importer_executable = fake_importer("loop");
    try {
        load_model(data("models/cube.obj"), quick);
        ADD_FAILURE() << "no error";
    } catch (const GeometryError& e) {
        EXPECT_NE(std::string(e.what()).find("cube.obj: the model importer made no progress in 1 s of work"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(load_model(data("models/cube.obj")).parts.size(), 1u);  // and we carry on
}

// An importer that cannot be started is a message naming it.
TEST(ModelLoaderBadInput, ImporterThatCannotStartIsAMessage) {
    ModelOptions missing;
    missing.importer_executable = "/nonexistent/lightlab";
    try {
        load_model(data("models/cube.obj"), missing);
        ADD_FAILURE() << "no error";
    } catch (const GeometryError& e) {
        EXPECT_NE(std::string(e.what()).find("cube.obj: cannot start the importer /nonexistent/lightlab (No such file"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ModelLoaderBadInput, ImporterErrorsAreTheSameInProcess) {
    ModelOptions in_process;
    in_process.isolate_importer = false;
    for (const char* rel : {"broken/out_of_range.obj", "broken/garbage.obj", "broken/points_only.obj"}) {
        std::string isolated, direct;
        try { load_model(data(rel)); } catch (const GeometryError& e) { isolated = e.what(); }
        try { load_model(data(rel), in_process); } catch (const GeometryError& e) { direct = e.what(); }
        EXPECT_EQ(isolated, direct);
        EXPECT_FALSE(isolated.empty()) << rel;
    }
    ModelStats a, b;
    ObjectGeometry g1 = load_model(data("models/two_parts.obj"), {}, &a);
    ObjectGeometry g2 = load_model(data("models/two_parts.obj"), in_process, &b);
    ASSERT_EQ(g1.parts.size(), g2.parts.size());
    for (std::size_t i = 0; i < g1.parts.size(); ++i) {
        EXPECT_EQ(g1.parts[i].mesh.indices, g2.parts[i].mesh.indices);
        EXPECT_EQ(g1.parts[i].mesh.vertices.size(), g2.parts[i].mesh.vertices.size());
        EXPECT_EQ(g1.parts[i].material.diffuse, g2.parts[i].material.diffuse);
        EXPECT_EQ(g1.parts[i].texture, g2.parts[i].texture);
    }
    EXPECT_EQ(a.triangles, b.triangles);
}

TEST(ModelLoaderBadInput, NonFiniteCoordinatesDropped) {
    ModelStats stats;
    ObjectGeometry g = load_model(data("broken/nan.obj"), {}, &stats);
    EXPECT_EQ(triangles(g), 1u);
    EXPECT_EQ(stats.non_finite_dropped, 2u);
    ASSERT_FALSE(g.warnings.empty());
    EXPECT_NE(g.warnings[0].find("nan.obj: 2 triangles with NaN or infinite coordinates dropped"), std::string::npos);
    for (const Part& p : g.parts)
        for (std::uint32_t i : p.mesh.indices) EXPECT_TRUE(std::isfinite(p.mesh.vertices[i].position.x));
    expect_refused("broken/all_nan.obj", "no drawable triangles");
}

TEST(ModelLoaderBadInput, IndicesOutOfRange) { expect_refused("broken/out_of_range.obj", "out of range"); }

TEST(ModelLoaderBadInput, DegenerateTrianglesDropped) {
    ModelStats stats;
    ObjectGeometry g = load_model(data("broken/degenerate.obj"), {}, &stats);
    EXPECT_EQ(triangles(g), 1u);
    EXPECT_GE(stats.degenerate_dropped, 1u);  // assimp may already have removed the repeated corner
}

// --- Through the scene: "fit" and the geometry key ---

TEST(ModelLoaderScene, FitKeyReachesTheLoader) {
    SceneLoadResult r = load_scene_file(data("scenes/model_fit.json"));
    EXPECT_TRUE(r.warnings.empty());
    ASSERT_EQ(r.scene.objects.size(), 1u);
    EXPECT_TRUE(r.scene.objects[0].params.fit);
    ObjectGeometry g = build_geometry(r.scene, r.scene.objects[0]);
    float longest = 0;
    for (const Vertex& v : g.parts[0].mesh.vertices) longest = std::max(longest, std::abs(v.position.x));
    EXPECT_NEAR(longest, 0.5f, 1e-6);  // the cube of side 2 became side 1
    Object unfit = r.scene.objects[0];
    unfit.params.fit = false;
    EXPECT_NE(geometry_key(r.scene, unfit), geometry_key(r.scene, r.scene.objects[0]));
}

TEST(ModelLoaderScene, FitKeyRoundTripsAndBelongsToMeshesOnly) {
    SceneLoadResult r = parse_scene(R"({"objects": [{"mesh": "a.obj", "fit": true}, {"mesh": "b.obj"}]})", "s.json", "");
    EXPECT_TRUE(r.scene.objects[0].params.fit);
    EXPECT_FALSE(r.scene.objects[1].params.fit);  // the default
    std::string json = scene_to_json(r.scene);
    SceneLoadResult again = parse_scene(json, "again.json", "");
    EXPECT_TRUE(again.scene.objects[0].params.fit);
    EXPECT_FALSE(again.scene.objects[1].params.fit);
    EXPECT_TRUE(again.warnings.empty());
    // On a shape it is an unknown key: a warning naming it, and not read.
    SceneLoadResult shape = parse_scene(R"({"objects": [{"shape": "sphere", "fit": true}]})", "s.json", "");
    ASSERT_EQ(shape.warnings.size(), 1u);
    EXPECT_NE(shape.warnings[0].find("objects[0].fit: unknown key"), std::string::npos) << shape.warnings[0];
    EXPECT_FALSE(shape.scene.objects[0].params.fit);
    try {
        parse_scene(R"({"objects": [{"mesh": "a.obj", "fit": 1}]})", "s.json", "");
        ADD_FAILURE() << "fit: 1 accepted";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("s.json: objects[0].fit: expected true or false, got 1"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace lightlab
