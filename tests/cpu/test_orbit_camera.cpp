// Camera maths of the window (src/scene/orbit_camera.hpp), without a window:
// orbit, zoom, pan, frame and reset of the orbit camera; moves, speeds and
// look of the fly camera; bounding spheres of objects.
#include "scene/orbit_camera.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include "cpu_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

constexpr float kEps = 1e-4f;

using test::expect_near;  // eps 1e-4 = kEps

Camera start_camera() {
    Camera c;
    c.eye = {0.0f, 0.0f, 10.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    c.fov_y_degrees = 60.0f;
    return c;
}

// Where a world point lands in normalized device coordinates.
glm::vec2 project(const Camera& c, float aspect, const glm::vec3& p) {
    glm::vec4 clip = c.projection(aspect) * c.view() * glm::vec4(p, 1.0f);
    return glm::vec2(clip) / clip.w;
}

TEST(OrbitCamera, StartsWhereTheSceneCameraIs) {
    Camera c;
    c.eye = {3.0f, 4.0f, 5.0f};
    c.target = {1.0f, 0.5f, -1.0f};
    OrbitCamera o(c);
    expect_near(o.eye(), c.eye);
    expect_near(o.camera().target, c.target);
    EXPECT_NEAR(o.distance, glm::length(c.eye - c.target), kEps);
}

TEST(OrbitCamera, YawTurnsAroundTheTargetKeepingTheDistance) {
    OrbitCamera o(start_camera());
    o.orbit(90.0f, 0.0f);  // eye from +z to +x
    expect_near(o.eye(), {10.0f, 0.0f, 0.0f});
    o.orbit(90.0f, 0.0f);
    expect_near(o.eye(), {0.0f, 0.0f, -10.0f});
    EXPECT_NEAR(glm::length(o.eye() - o.target), 10.0f, kEps);
}

TEST(OrbitCamera, PitchLiftsTheEyeAndStopsShortOfThePole) {
    OrbitCamera o(start_camera());
    o.orbit(0.0f, 30.0f);
    EXPECT_NEAR(o.eye().y, 10.0f * std::sin(glm::radians(30.0f)), kEps);
    o.orbit(0.0f, 500.0f);
    EXPECT_FLOAT_EQ(o.pitch_degrees, OrbitCamera::kMaxPitchDegrees);
    o.orbit(0.0f, -1000.0f);
    EXPECT_FLOAT_EQ(o.pitch_degrees, -OrbitCamera::kMaxPitchDegrees);
    // Still a valid view: lookAt's horizon exists, the matrix is finite.
    glm::mat4 v = o.camera().view();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(v[i][j]));
}

TEST(OrbitCamera, LongDragsWrapTheYaw) {
    OrbitCamera o(start_camera());
    for (int i = 0; i < 1000; ++i) o.orbit(7.3f, 0.0f);
    EXPECT_GT(o.yaw_degrees, -180.0f);
    EXPECT_LE(o.yaw_degrees, 180.0f);
    float expected = std::remainder(7300.0f, 360.0f);
    EXPECT_NEAR(o.yaw_degrees, expected, 1e-2f);
}

TEST(OrbitCamera, ZoomScalesTheDistanceWithinLimits) {
    OrbitCamera o(start_camera());
    o.zoom(1.0f);
    EXPECT_NEAR(o.distance, 9.0f, kEps);
    o.zoom(-2.0f);
    EXPECT_NEAR(o.distance, 9.0f / 0.81f, 1e-3f);
    o.zoom(1000.0f);
    EXPECT_FLOAT_EQ(o.distance, OrbitCamera::kMinDistance);
    o.zoom(-100000.0f);
    EXPECT_FLOAT_EQ(o.distance, OrbitCamera::kMaxDistance);
}

TEST(OrbitCamera, PanKeepsThePointUnderTheCursor) {
    // Drag 100 pixels right and 50 down in a 600-pixel-tall view: the
    // target's image moves by the same amount in NDC (y up in NDC).
    OrbitCamera o(start_camera());
    o.orbit(35.0f, 20.0f);
    const glm::vec3 point = o.target;
    const float aspect = 800.0f / 600.0f;
    glm::vec2 before = project(o.camera(), aspect, point);
    o.pan(100.0f, 50.0f, 600.0f);
    glm::vec2 after = project(o.camera(), aspect, point);
    EXPECT_NEAR(after.x - before.x, 2.0f * 100.0f / 800.0f, 1e-4f);
    EXPECT_NEAR(after.y - before.y, -2.0f * 50.0f / 600.0f, 1e-4f);
    EXPECT_NEAR(o.distance, glm::length(o.eye() - o.target), kEps);  // pan never zooms
}

TEST(OrbitCamera, FrameFitsTheSphereInTheNarrowerField) {
    OrbitCamera o(start_camera());
    o.orbit(40.0f, 25.0f);
    BoundingSphere s{{2.0f, 1.0f, -3.0f}, 1.5f};
    for (float aspect : {2.0f, 0.5f}) {
        o.frame(s, aspect);
        Camera c = o.camera();
        expect_near(c.target, s.centre);
        // The sphere's silhouette touches the edges of the narrower field.
        float half_y = glm::radians(c.fov_y_degrees) / 2.0f;
        float half_x = std::atan(std::tan(half_y) * aspect);
        float angular_radius = std::asin(s.radius / glm::length(c.eye - s.centre));
        EXPECT_NEAR(angular_radius, std::min(half_x, half_y), 1e-4f) << "aspect " << aspect;
        EXPECT_GT(c.far_plane, glm::length(c.eye - s.centre) + s.radius);
    }
}

TEST(OrbitCamera, ResetReturnsToTheStart) {
    Camera c = start_camera();
    OrbitCamera o(c);
    o.orbit(120.0f, -40.0f);
    o.zoom(3.0f);
    o.pan(30.0f, 30.0f, 100.0f);
    o.reset();
    expect_near(o.eye(), c.eye);
    expect_near(o.target, c.target);
}

TEST(FlyCamera, LooksWhereTheSceneCameraLooks) {
    Camera c;
    c.eye = {1.0f, 2.0f, 3.0f};
    c.target = {4.0f, 0.0f, -1.0f};
    FlyCamera f(c);
    expect_near(f.forward(), glm::normalize(c.target - c.eye));
    expect_near(f.camera().eye, c.eye);
}

TEST(FlyCamera, WasdMovesAtSpeedAndShiftAtAQuarter) {
    FlyCamera f(start_camera());  // at +z 10 looking down -z
    FlyKeys w;
    w.forward = true;
    f.move(w, 0.5f, 4.0f);
    expect_near(f.position, {0.0f, 0.0f, 8.0f});
    w.slow = true;
    f.move(w, 1.0f, 4.0f);
    expect_near(f.position, {0.0f, 0.0f, 7.0f});

    FlyKeys d;
    d.right = true;  // looking down -z, right is +x
    f.move(d, 1.0f, 2.0f);
    expect_near(f.position, {2.0f, 0.0f, 7.0f});
    FlyKeys a;
    a.left = true;
    a.back = true;  // a diagonal is no faster than a straight move
    glm::vec3 p = f.position;
    f.move(a, 1.0f, 2.0f);
    EXPECT_NEAR(glm::length(f.position - p), 2.0f, kEps);
}

TEST(FlyCamera, QAndEMoveAlongWorldYWhateverThePitch) {
    FlyCamera f(start_camera());
    f.look(0.0f, -200.0f);  // look up 50 degrees
    FlyKeys e;
    e.up = true;
    f.move(e, 1.0f, 3.0f);
    expect_near(f.position, {0.0f, 3.0f, 10.0f});
    FlyKeys q;
    q.down = true;
    f.move(q, 2.0f, 3.0f);
    expect_near(f.position, {0.0f, -3.0f, 10.0f});
}

TEST(FlyCamera, MouseLookTurnsRightAndUpAndClampsPitch) {
    FlyCamera f(start_camera());
    f.look(360.0f, 0.0f, 0.25f);  // 90 degrees to the right: looking down +x
    expect_near(f.forward(), {1.0f, 0.0f, 0.0f});
    f.look(0.0f, -10000.0f);
    EXPECT_FLOAT_EQ(f.pitch_degrees, FlyCamera::kMaxPitchDegrees);
    EXPECT_GT(f.forward().y, 0.99f);
    f.reset();
    expect_near(f.forward(), {0.0f, 0.0f, -1.0f});
}

TEST(Bounds, SphereOfAScaledObject) {
    Scene scene;
    Object o;
    o.shape = ShapeKind::Sphere;
    o.params.radius = 1.0f;
    o.transform.translate = {1.0f, 2.0f, 3.0f};
    o.transform.scale = {2.0f, 1.0f, 1.0f};
    BoundingSphere b = object_bounds(scene, o);
    expect_near(b.centre, {1.0f, 2.0f, 3.0f}, 1e-3f);
    EXPECT_NEAR(b.radius, 2.0f, 1e-3f);  // the ellipsoid's long half-axis
    // From geometry built earlier (the window's copy): the same sphere.
    BoundingSphere from_built = object_bounds(o, build_geometry(scene, o));
    expect_near(from_built.centre, b.centre);
    EXPECT_FLOAT_EQ(from_built.radius, b.radius);

    EXPECT_FLOAT_EQ(bounding_sphere({}).radius, 1.0f);
    BoundingSphere point = bounding_sphere({{5.0f, 5.0f, 5.0f}});
    expect_near(point.centre, {5.0f, 5.0f, 5.0f});
    EXPECT_GT(point.radius, 0.0f);
}

}  // namespace
}  // namespace lightlab
