// The student's two shaders (the exercise's fixed interface, docs/exercise.md)
// built into a program, checked against the interface, and drawn on an
// exercise scene into an offscreen framebuffer with the uniforms set from
// the scene. The checker (exercise/judge.hpp) compares what comes back with
// the CPU reference. See also exercise/student_files.hpp (the text side).
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/stage_pictures.hpp"
#include "exercise/student_files.hpp"
#include "gpu/shader_program.hpp"
#include "reference/rasterizer.hpp"
#include "scene/image.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

class StudentProgram {
public:
    // Reads DIR/vertex_file and DIR/fragment_file, checks their text, compiles
    // each from its text (gpu/student_build.hpp: never through the #include of
    // ShaderProgram's files), links and checks the interface. Never throws for the student's mistakes:
    // ok() is false and log() says what and where. Needs a current GL context.
    // With `guard_loops` (in a browser: exercise/loop_guard.hpp) the program
    // that draws is a copy of the shaders whose loops stop after
    // kLoopGuardLimit iterations; the shaders as written are still what is
    // compiled first and checked, so the log is the student's own.
    StudentProgram(const std::string& dir, const std::string& vertex_file, const std::string& fragment_file,
                   bool guard_loops = false, const ExerciseInterface& interface = {});
    // The same from two texts already read (a stage of the student's with
    // one of the solution's or the checker's: the stages of a check,
    // exercise/stage_pictures.hpp). Their `problem`s are the log.
    StudentProgram(const ShaderFile& vertex, const ShaderFile& fragment, bool guard_loops = false,
                   const ExerciseInterface& interface = {});

    bool ok() const { return program_.valid(); }
    const std::vector<ShaderMessage>& log() const { return log_; }
    // What was compiled other than as written (no #version, an older one),
    // whether or not it built: the report's warnings.
    const std::vector<ShaderMessage>& warnings() const { return warnings_; }

    // Draw the scene (width x height, one sample per pixel, cleared to the
    // scene's background) and read it back, top row first. Needs ok().
    Image render(const ExerciseScene& scene, int width, int height);
    // Why these shaders cannot be given `scene`'s light, as a reason code
    // (exercise/report.hpp: kOnlyPointLight for a vec3 light_pos,
    // kOnlyDirectionalLight for a light_dir alone); empty when they can.
    // Needs ok().
    std::string cannot_draw(const ExerciseScene& scene);
    // The interpolated vertex output the program's fragment shader writes
    // (the checker's: vertex_output_shader) drawn into a float target and
    // read back as its picture (exercise/stage_pictures.hpp). Needs ok().
    Image render_output(const ExerciseScene& scene, int width, int height, PictureKind kind);

private:
    void build(const ShaderFile& vertex, const ShaderFile& fragment, bool guard);
    void draw(const ExerciseScene& scene, int width, int height, bool clear_to_zero = false);
    void check_interface(const std::string& vertex_text, const std::string& fragment_text);
    // program_ becomes the guarded copy, if it builds (else it stays as written).
    void use_guarded_copy(const std::string& vertex_text, const std::string& fragment_text);
    GLuint texture(const std::string& path);

    // A float texture of the image's texels, level 0 only (texture() says why).
    struct FloatTexture {
        GLuint id = 0;
        FloatTexture() = default;
        FloatTexture(const FloatTexture&) = delete;
        FloatTexture& operator=(const FloatTexture&) = delete;
        ~FloatTexture();
    };

    // The type of a uniform the program uses (GL_FLOAT_VEC4, ...); 0 when unused.
    GLenum uniform_type(const char* name) const;

    std::string vertex_file_, fragment_file_;
    ExerciseInterface interface_;
    ShaderProgram program_;
    std::vector<ShaderMessage> log_;
    std::vector<ShaderMessage> warnings_;
    TextureCache images_;
    std::map<std::string, FloatTexture> textures_;  // by resolved path; "" white
};

// Every scene of `exercise` drawn by `program` at the exercise's image
// size, in the exercise's order. Needs ok().
std::vector<Image> render_exercise_scenes(StudentProgram& program, const Exercise& exercise);

// The checker's fragment shader of a vertex step: it writes the
// interpolated output `varying` (the student's name for vs_out_pos or
// vs_out_norm) as it came, so that only the vertex shader is judged.
// File name: kVertexOutputShader.
inline constexpr const char* kVertexOutputShader = "lightlab_vertex_output.frag";
std::string vertex_output_shader(const std::string& varying);

// What a check draws (exercise/stage_pictures.hpp), each stage on its own:
// the student's vertex shader with the checker's output shader, the
// solution's vertex shader with the student's fragment shader, and both of
// the student's. `program` is the student's own pair (ok()); the others are
// built here. A fragment shader that cannot pair with the solution's vertex
// shader (it reads an output only the student's writes) is drawn with the
// student's vertex shader, said in `warnings`.
struct StagePictures {
    Pictures student;
    std::vector<ShaderMessage> warnings;
};
StagePictures render_exercise_pictures(StudentProgram& program, const Exercise& exercise, const std::string& dir,
                                       bool guard_loops = false, Language language = Language::English);

// The exercise's own solution (Exercise::solution_dir) drawn the same way
// on this GPU, every picture the check needs: the judge's second reference
// (exercise/judge.hpp). Empty when the exercise has none; a solution that
// does not build is the exercise file's fault, said on stderr, and the
// judge has only the CPU's.
Pictures render_exercise_solution(const Exercise& exercise);

}  // namespace lightlab
