// The student's program: build, interface check, draw (see student_program.hpp).
#include "gpu/student_program.hpp"

#include "exercise/loop_guard.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/gl_features.hpp"
#include "gpu/mesh_buffer.hpp"
#include "gpu/student_build.hpp"
#include "scene/geometry.hpp"

#include <cstdio>
#include <regex>
#include <utility>

namespace lightlab {

namespace {

const char* glsl_type_name(GLenum type) {
    switch (type) {
        case GL_FLOAT: return "float";
        case GL_FLOAT_VEC2: return "vec2";
        case GL_FLOAT_VEC3: return "vec3";
        case GL_FLOAT_VEC4: return "vec4";
        case GL_FLOAT_MAT3: return "mat3";
        case GL_FLOAT_MAT4: return "mat4";
        case GL_INT: return "int";
        case GL_BOOL: return "bool";
        case GL_SAMPLER_2D: return "sampler2D";
        default: return "another type";
    }
}

}  // namespace

StudentProgram::StudentProgram(const std::string& dir, const std::string& vertex_file,
                               const std::string& fragment_file, bool guard)
    : vertex_file_(vertex_file), fragment_file_(fragment_file) {
    StudentBuild build = build_student_program(dir, vertex_file, fragment_file);  // gpu/student_build.hpp
    log_ = std::move(build.log);
    warnings_ = std::move(build.warnings);
    if (!log_.empty()) return;
    program_ = std::move(build.program);
    check_interface(build.vertex_text, build.fragment_text);
    if (!log_.empty()) {
        program_ = ShaderProgram();
        return;
    }
    if (guard) use_guarded_copy(build.vertex_text, build.fragment_text);
}

void StudentProgram::use_guarded_copy(const std::string& vertex_text, const std::string& fragment_text) {
    const std::string output = fragment_output_name(fragment_text);
    // A stopped vertex goes outside the clip volume: nothing is drawn of it.
    const std::optional<std::string> v =
        guard_loops(vertex_text, kLoopGuardLimit, "gl_Position = vec4(2.0, 2.0, 2.0, 1.0);");
    const std::optional<std::string> f = guard_loops(
        fragment_text, kLoopGuardLimit, output.empty() ? std::string() : output + " = " + kLoopCappedColour + ";");
    if (!v || !f) return;
    try {  // from the texts, as the shaders as written (gpu/student_build.hpp)
        program_ = build_student_texts(vertex_file_, *v, fragment_file_, *f);
    } catch (const std::exception& e) {  // the shaders as written still draw, unguarded
        std::fprintf(stderr, "lightlab: the guarded copy of the shaders did not build (%s); drawn as written\n",
                     e.what());
    }
}

void StudentProgram::check_interface(const std::string& vertex_text, const std::string& fragment_text) {
    auto where = [&](const std::string& name, bool vertex_first) {
        const std::string* first = vertex_first ? &vertex_text : &fragment_text;
        const std::string* second = vertex_first ? &fragment_text : &vertex_text;
        if (int line = find_name_line(*first, name)) return ShaderMessage{vertex_first ? vertex_file_ : fragment_file_, line, ""};
        int line = find_name_line(*second, name);
        return ShaderMessage{vertex_first ? fragment_file_ : vertex_file_, line, ""};
    };
    const GLuint p = program_.id();
    // The program's active uniforms or vertex inputs: name and type.
    auto active = [p](GLenum count_name, auto get) {
        std::vector<std::pair<std::string, GLenum>> out;
        GLint count = 0;
        glGetProgramiv(p, count_name, &count);
        for (GLint i = 0; i < count; ++i) {
            char name[256];
            GLint size = 0;
            GLenum type = 0;
            get(p, GLuint(i), GLsizei(sizeof name), nullptr, &size, &type, name);
            out.emplace_back(name, type);
        }
        return out;
    };
    // --- Uniforms the student declared and uses: the interface's types ---
    for (const auto& [name, type] : active(GL_ACTIVE_UNIFORMS, glGetActiveUniform))
        for (const InterfaceName& u : exercise_uniforms())
            if (name == u.name && std::string(glsl_type_name(type)) != u.glsl_type) {
                ShaderMessage m = where(u.name, u.vertex);
                m.message = std::string("uniform ") + u.name + " is declared " + glsl_type_name(type) +
                            "; the exercise's interface has uniform " + u.glsl_type + " " + u.name;
                log_.push_back(m);
            }
    // --- Vertex inputs: types and layout locations ---
    for (const auto& [name, type] : active(GL_ACTIVE_ATTRIBUTES, glGetActiveAttrib))
        for (const InterfaceName& a : exercise_vertex_inputs()) {
            if (name != a.name) continue;
            ShaderMessage m = where(a.name, true);
            if (std::string(glsl_type_name(type)) != a.glsl_type) {
                m.message = std::string("input ") + a.name + " is declared " + glsl_type_name(type) +
                            "; the exercise's interface has layout(location = " + std::to_string(a.location) +
                            ") in " + a.glsl_type + " " + a.name;
                log_.push_back(m);
            } else if (glGetAttribLocation(p, name.c_str()) != a.location) {
                m.message = std::string("input ") + a.name + " must be at layout(location = " +
                            std::to_string(a.location) + "), where the mesh's data is";
                log_.push_back(m);
            }
        }
    // --- The fragment output ---
    static const std::regex out_re(R"(\bout\s+(\w+)\s+fs_out_col\b)");
    std::smatch m;
    if (glGetFragDataLocation(p, "fs_out_col") < 0) {
        log_.push_back({fragment_file_, 0, "no output fs_out_col: the exercise's interface has out vec4 fs_out_col;"});
    } else if (std::regex_search(fragment_text, m, out_re) && m[1].str() != "vec4") {
        log_.push_back({fragment_file_, find_name_line(fragment_text, "fs_out_col"),
                        "output fs_out_col is declared " + m[1].str() + "; the exercise's interface has out vec4 fs_out_col"});
    }
}

GLuint StudentProgram::texture(const std::string& path) {
    auto it = textures_.find(path);
    if (it != textures_.end()) return it->second.id;
    // The same decoding as the CPU reference (an unreadable file: its
    // checker), uploaded as floats (texel / 255) without mipmaps: llvmpipe
    // then filters in float as the reference does, where with 8-bit texels
    // its bilinear result is rounded to 8 bits (about half a level off on
    // half the textured pixels). The checker judges the student's equation,
    // not the sampler's precision. OpenGL ES 3.0 (WebGL2) cannot filter
    // 32-bit float textures (GL_OES_texture_float_linear is optional): a
    // linear filter makes one incomplete, and it samples black. Half floats
    // filter everywhere and hold texel / 255 within 0.12 of a level.
    const Image& image = images_.get(path);
    std::vector<float> texels(std::size_t(image.width) * image.height * 4, 1.0f);
    for (int y = 0; y < image.height; ++y)  // GL's row 0 is the bottom row
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, image.height - 1 - y);
            float* t = &texels[(std::size_t(y) * image.width + x) * 4];
            for (int c = 0; c < 3; ++c) t[c] = (image.channels < 3 ? p[0] : p[c]) / 255.0f;
            t[3] = image.channels == 4 ? p[3] / 255.0f : image.channels == 2 ? p[1] / 255.0f : 1.0f;
        }
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    const GLint internal = gl_is_es() ? GL_RGBA16F : GL_RGBA32F;
    glTexImage2D(GL_TEXTURE_2D, 0, internal, image.width, image.height, 0, GL_RGBA, GL_FLOAT, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    textures_[path].id = id;
    return id;
}

StudentProgram::FloatTexture::~FloatTexture() {
    if (id) glDeleteTextures(1, &id);
}

Image StudentProgram::render(const ExerciseScene& es, int width, int height) {
    const Scene& scene = es.scene;
    Framebuffer target(width, height, 0);
    target.bind();
#ifdef GL_FRAMEBUFFER_SRGB  // desktop GL; ES (WebGL2) never converts on write
    glDisable(GL_FRAMEBUFFER_SRGB);
#endif
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);  // the reference draws both windings
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    program_.use();
    const glm::mat4 view_proj = scene.camera.projection(float(width) / float(height)) * scene.camera.view();
    const Light& light = scene.lights.at(0);
    const glm::vec4 light_pos = light.type == LightType::Directional
                                    ? glm::vec4(-glm::normalize(light.direction), 0.0f)  // towards the light
                                    : glm::vec4(light.position, 1.0f);
    program_.set("eye_pos", scene.camera.eye);
    program_.set("light_pos", light_pos);
    program_.set("La", glm::vec4(scene.ambient, 1.0f));
    program_.set("Ld", glm::vec4(light.diffuse, 1.0f));
    program_.set("Ls", glm::vec4(light.specular, 1.0f));
    program_.set("texImage", 0);
    for (const Object& object : scene.objects) {
        const glm::mat4 world = object.transform.world();
        glm::mat4 world_it = normal_matrix(world);
        world_it[3] += glm::vec4(es.normal_matrix_column3, 0.0f);  // ignored by a normal with w = 0
        program_.set("MVP", view_proj * world);
        program_.set("world", world);
        program_.set("worldIT", world_it);
        for (const Part& part : build_geometry(scene, object).parts) {
            program_.set("Ka", glm::vec4(part.material.ambient, 1.0f));
            program_.set("Kd", glm::vec4(part.material.diffuse, 1.0f));
            program_.set("Ks", glm::vec4(part.material.specular, 1.0f));
            program_.set("specular_power", part.material.shininess);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, texture(part.texture));
            MeshBuffer(part.mesh).draw();
        }
    }
    glUseProgram(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    Image image = target.read_rgb();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

std::vector<Image> render_exercise_scenes(StudentProgram& program, const Exercise& exercise) {
    std::vector<Image> images;
    for (const ExerciseScene& scene : exercise.scenes) images.push_back(program.render(scene, exercise.width, exercise.height));
    return images;
}

std::vector<Image> render_exercise_solution(const Exercise& exercise) {
    if (exercise.solution_dir.empty()) return {};
    StudentProgram solution(exercise.solution_dir, exercise.vertex_file, exercise.fragment_file);
    if (!solution.ok()) {
        const std::string why = solution.log().empty() ? "it does not build" : solution.log()[0].message;
        std::fprintf(stderr, "%s: the solution in %s does not build (%s); judged against the CPU reference only\n",
                     exercise.path.c_str(), exercise.solution_dir.c_str(), why.c_str());
        return {};
    }
    return render_exercise_scenes(solution, exercise);
}

}  // namespace lightlab
