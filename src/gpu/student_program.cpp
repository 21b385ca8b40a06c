// The student's program: build, interface check, draw (see student_program.hpp).
#include "gpu/student_program.hpp"

#include "exercise/interface_names.hpp"
#include "exercise/report.hpp"
#include "exercise/loop_guard.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/gl_features.hpp"
#include "gpu/mesh_buffer.hpp"
#include "gpu/student_build.hpp"
#include "scene/geometry.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <regex>
#include <utility>

#include <unistd.h>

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

// A program's active uniforms (GL_ACTIVE_UNIFORMS, glGetActiveUniform) or
// vertex inputs (GL_ACTIVE_ATTRIBUTES, glGetActiveAttrib): name and type.
template <class Get>
std::vector<std::pair<std::string, GLenum>> active_variables(GLuint program, GLenum count_name, Get get) {
    std::vector<std::pair<std::string, GLenum>> out;
    GLint count = 0;
    glGetProgramiv(program, count_name, &count);
    for (GLint i = 0; i < count; ++i) {
        char name[256];
        GLint size = 0;
        GLenum type = 0;
        get(program, GLuint(i), GLsizei(sizeof name), nullptr, &size, &type, name);
        out.emplace_back(name, type);
    }
    return out;
}

}  // namespace

StudentProgram::StudentProgram(const std::string& dir, const std::string& vertex_file,
                               const std::string& fragment_file, bool guard, const ExerciseInterface& interface)
    : vertex_file_(vertex_file), fragment_file_(fragment_file), interface_(interface) {
    build(read_shader_file(dir, vertex_file), read_shader_file(dir, fragment_file), guard);
}

StudentProgram::StudentProgram(const ShaderFile& vertex, const ShaderFile& fragment, bool guard,
                               const ExerciseInterface& interface)
    : vertex_file_(vertex.file), fragment_file_(fragment.file), interface_(interface) {
    build(vertex, fragment, guard);
}

void StudentProgram::build(const ShaderFile& vertex, const ShaderFile& fragment, bool guard) {
    StudentBuild build = build_student_files(vertex, fragment, attribute_locations(interface_));  // gpu/student_build.hpp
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
        program_ = build_student_texts(vertex_file_, *v, fragment_file_, *f, attribute_locations(interface_));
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
    auto active = [p](GLenum count_name, auto get) { return active_variables(p, count_name, get); };
    // --- Uniforms the student declared and uses: the interface's types ---
    auto one_of = [](const std::vector<std::string>& types) {
        std::string s = types[0];
        for (std::size_t i = 1; i < types.size(); ++i) s += (i + 1 == types.size() ? " or " : ", ") + types[i];
        return s;
    };
    for (const auto& [name, type] : active(GL_ACTIVE_UNIFORMS, glGetActiveUniform))
        if (const InterfaceVariable* u = interface_.find(interface_.uniforms, name))
            if (std::find(u->types.begin(), u->types.end(), glsl_type_name(type)) == u->types.end()) {
                ShaderMessage m = where(name, false);
                m.message = "uniform " + name + " is declared " + glsl_type_name(type) +
                            "; the exercise's interface has uniform " + one_of(u->types) + " " + name;
                log_.push_back(m);
            }
    // --- Vertex inputs: types and locations (bound by name before linking,
    // so only a layout(location) of the student's own can move one) ---
    for (const auto& [name, type] : active(GL_ACTIVE_ATTRIBUTES, glGetActiveAttrib)) {
        const InterfaceVariable* a = interface_.find(interface_.inputs, name);
        if (!a) continue;
        ShaderMessage m = where(name, true);
        if (std::find(a->types.begin(), a->types.end(), glsl_type_name(type)) == a->types.end()) {
            m.message = "input " + name + " is declared " + glsl_type_name(type) + "; the exercise's interface has in " +
                        one_of(a->types) + " " + name;
            log_.push_back(m);
        } else if (glGetAttribLocation(p, name.c_str()) != a->location) {
            m.message = "input " + name + " must be at layout(location = " + std::to_string(a->location) +
                        "), where the mesh's data is";
            log_.push_back(m);
        }
    }
    // --- The fragment output ---
    const std::string& output = interface_.output;
    const std::regex out_re("\\bout\\s+(\\w+)\\s+" + output + "\\b");
    std::smatch m;
    if (glGetFragDataLocation(p, output.c_str()) < 0) {
        log_.push_back({fragment_file_, 0, "no output " + output + ": the exercise's interface has out vec4 " + output + ";"});
    } else if (std::regex_search(fragment_text, m, out_re) && m[1].str() != "vec4") {
        log_.push_back({fragment_file_, find_name_line(fragment_text, output),
                        "output " + output + " is declared " + m[1].str() + "; the exercise's interface has out vec4 " + output});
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

GLenum StudentProgram::uniform_type(const char* name) const {
    for (const auto& [n, type] : active_variables(program_.id(), GL_ACTIVE_UNIFORMS, glGetActiveUniform))
        if (n == name) return type;
    return 0;
}

std::string StudentProgram::cannot_draw(const ExerciseScene& es) {
    const GLenum pos = uniform_type("light_pos"), dir = uniform_type("light_dir");
    const bool directional = es.scene.lights.at(0).type == LightType::Directional;
    if (directional && pos == GL_FLOAT_VEC3 && dir != GL_FLOAT_VEC3) return kOnlyPointLight;
    if (!directional && dir == GL_FLOAT_VEC3 && pos == 0) return kOnlyDirectionalLight;
    return {};
}

Image StudentProgram::render(const ExerciseScene& es, int width, int height) {
    Framebuffer target(width, height, 0);
    target.bind();
    draw(es, width, height);
    Image image = target.read_rgb();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

Image StudentProgram::render_output(const ExerciseScene& es, int width, int height, PictureKind kind) {
    // A float target: the output as the fragment shader received it, not
    // rounded to 8 bits by the GPU (whose rounding differs from ours); the
    // picture is then made by the same function as the CPU reference's.
    GLuint fbo = 0, color = 0, depth = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    std::vector<float> rgba(std::size_t(width) * height * 4, 0.0f);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (complete) {
        glViewport(0, 0, width, height);
        draw(es, width, height, /*clear_to_zero=*/true);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(1, &depth);
    glDeleteRenderbuffers(1, &color);
    glDeleteFramebuffers(1, &fbo);
    if (!complete) throw std::runtime_error("this GPU cannot draw into a float target (RGBA32F)");
    std::vector<glm::vec3> values(std::size_t(width) * height);
    for (int y = 0; y < height; ++y)  // GL's row 0 is the bottom row
        for (int x = 0; x < width; ++x) {
            const float* p = &rgba[(std::size_t(height - 1 - y) * width + x) * 4];
            values[std::size_t(y) * width + x] = glm::vec3(p[0], p[1], p[2]);
        }
    std::vector<ObjectGeometry> geometry;
    for (const Object& o : es.scene.objects) geometry.push_back(build_geometry(es.scene, o));
    return output_picture(kind, values, width, height, output_box(es.scene, geometry));
}

void StudentProgram::draw(const ExerciseScene& es, int width, int height, bool clear_to_zero) {
    const Scene& scene = es.scene;
#ifdef GL_FRAMEBUFFER_SRGB  // desktop GL; ES (WebGL2) never converts on write
    glDisable(GL_FRAMEBUFFER_SRGB);
#endif
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);  // the reference draws both windings
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    if (clear_to_zero) glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    else glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    program_.use();
    const glm::mat4 view_proj = scene.camera.projection(float(width) / float(height)) * scene.camera.view();
    const Light& light = scene.lights.at(0);
    const bool directional = light.type == LightType::Directional;
    const glm::vec3 towards = -glm::normalize(light.direction);
    program_.set("eye_pos", scene.camera.eye);
    // The light as the shaders declare it (cannot_draw() says when they cannot take it).
    if (uniform_type("light_pos") == GL_FLOAT_VEC3) {
        if (!directional) program_.set("light_pos", light.position);
    } else {
        program_.set("light_pos", directional ? glm::vec4(towards, 0.0f) : glm::vec4(light.position, 1.0f));
    }
    if (directional && uniform_type("light_dir") == GL_FLOAT_VEC3)
        program_.set("light_dir", interface_.light_dir_towards_light ? towards : -towards);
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
}

std::vector<Image> render_exercise_scenes(StudentProgram& program, const Exercise& exercise) {
    std::vector<Image> images;
    for (const ExerciseScene& scene : exercise.scenes) images.push_back(program.render(scene, exercise.width, exercise.height));
    return images;
}

std::string vertex_output_shader(const std::string& varying) {
    return "#version 330 core\n"
           "// LightLab's checker: the vertex shader's output as the fragment stage receives it,\n"
           "// written unchanged into a float target, so that the vertex shader is judged alone.\n"
           "in vec3 " + varying + ";\nout vec4 fs_out_col;\nvoid main()\n{\n\tfs_out_col = vec4(" + varying + ", 1.0);\n}\n";
}

namespace {

bool needs_kind(const std::vector<PictureKey>& needed, PictureKind kind) {
    return std::any_of(needed.begin(), needed.end(), [kind](const PictureKey& k) { return k.first == kind; });
}

// The vertex pictures of `vertex` (the student's or the solution's vertex
// shader) into `out`, read by the name `vertex` gives the output; a shader
// that does not link with the checker's output shader (it has no such
// output) leaves the reason instead.
void render_outputs(const Exercise& exercise, const std::vector<PictureKey>& needed, const ShaderFile& vertex,
                    bool guard, Pictures& out) {
    for (PictureKind kind : {PictureKind::Position, PictureKind::Normal}) {
        if (!needs_kind(needed, kind)) continue;
        const std::string name =
            student_varying(vertex.text, kind == PictureKind::Normal ? "vs_out_norm" : "vs_out_pos", exercise.interface);
        ShaderFile output;
        output.file = kVertexOutputShader;
        output.text = vertex_output_shader(name);
        // The checker's shader writes the interface's output whatever it is called.
        output.text = rename_word(output.text, "fs_out_col", exercise.interface.output);
        // Declared at all? A fragment input no vertex output writes still
        // links on some drivers (Mesa reads zero): the picture would be black.
        const InterfaceVariable* v =
            exercise.interface.find(exercise.interface.varyings, kind == PictureKind::Normal ? "vs_out_norm" : "vs_out_pos");
        if (v && declared_name(vertex.text, "out", v->names).empty()) {
            out.missing[kind] = "the vertex shader gives no output the checker can read: out vec3 " + name + ";";
            continue;
        }
        StudentProgram program(vertex, output, guard, exercise.interface);
        if (!program.ok()) {
            // Reasons in the checker's words (exercise/report.cpp says them in Hungarian).
            std::string why = "the vertex shader gives no output the checker can read: out vec3 " + name + ";";
            if (!program.log().empty() && program.log()[0].file == vertex.file)
                why = "the vertex shader does not build with the checker's output shader (" + vertex.file +
                      (program.log()[0].line > 0 ? ":" + std::to_string(program.log()[0].line) : "") + ": " +
                      program.log()[0].message + ")";
            out.missing[kind] = why;
            continue;
        }
        for (const PictureKey& key : needed)
            if (key.first == kind)
                out.images[key] =
                    program.render_output(exercise.scenes[key.second], exercise.width, exercise.height, kind);
    }
}

// The colour pictures `program` draws of `needed`'s scenes of `kind`; a
// scene whose light it cannot take is said in `inexpressible` instead.
void render_colour(const Exercise& exercise, const std::vector<PictureKey>& needed, PictureKind kind,
                   StudentProgram& program, Pictures& out) {
    for (const PictureKey& key : needed) {
        if (key.first != kind) continue;
        const ExerciseScene& scene = exercise.scenes[key.second];
        if (std::string why = program.cannot_draw(scene); !why.empty()) {
            out.inexpressible[key.second] = why;
            continue;
        }
        out.images[key] = program.render(scene, exercise.width, exercise.height);
    }
}

}  // namespace

StagePictures render_exercise_pictures(StudentProgram& program, const Exercise& exercise, const std::string& dir,
                                       bool guard, Language language) {
    const bool hu = language == Language::Hungarian;
    StagePictures out;
    const std::vector<PictureKey> needed = pictures_needed(exercise);
    const ShaderFile vertex = read_shader_file(dir, exercise.vertex_file);
    const ShaderFile fragment = read_shader_file(dir, exercise.fragment_file);
    // Names LightLab never sets: silently zero in a shader, so said here.
    for (const ShaderMessage& m : unknown_names(vertex.file, vertex.text, true, exercise.interface, language))
        out.warnings.push_back(m);
    for (const ShaderMessage& m : unknown_names(fragment.file, fragment.text, false, exercise.interface, language))
        out.warnings.push_back(m);
    // The fragment steps: the solution's vertex shader, speaking the
    // student's names for the varyings, feeds the student's fragment
    // shader, so that a vertex mistake fails only its own steps.
    std::optional<StudentProgram> fragment_stage;
    if (needs_kind(needed, PictureKind::Fragment) && !exercise.solution_dir.empty()) {
        ShaderFile solution_vertex = read_shader_file(exercise.solution_dir, exercise.vertex_file);
        if (!solution_vertex.problem) {
            solution_vertex.text = with_student_varyings(solution_vertex.text, fragment.text, exercise.interface);
            // An input the exercise's vertex shader does not write (a colour
            // lit per vertex): some drivers link it all the same and read
            // zero (Mesa), so it is looked for in the text first.
            std::string unmatched;
            std::vector<std::string> outputs;
            for (const Declaration& d : declarations(solution_vertex.text))
                if (d.storage == "out") outputs.push_back(d.name);
            for (const Declaration& d : declarations(fragment.text))
                if (d.storage == "in" && std::find(outputs.begin(), outputs.end(), d.name) == outputs.end()) unmatched = d.name;
            if (unmatched.empty()) fragment_stage.emplace(solution_vertex, fragment, guard, exercise.interface);
            if (!fragment_stage || !fragment_stage->ok()) {
                const std::string why = !unmatched.empty()
                                            ? (hu ? "a(z) " + unmatched + " bemenetet csak a te vertex shadered írja"
                                                  : "it reads " + unmatched + ", which only your vertex shader writes")
                                        : fragment_stage->log().empty() ? "it does not link"
                                                                        : fragment_stage->log()[0].message;
                out.warnings.push_back(
                    {exercise.fragment_file, 0,
                     hu ? exercise.fragment_file + " nem rajzolható a feladat saját vertex shaderével (" + why +
                              "): a lépéseit a te " + exercise.vertex_file + " fájloddal értékeljük"
                        : exercise.fragment_file + " cannot be drawn with the exercise's own vertex shader (" + why +
                              "): its steps are judged with your " + exercise.vertex_file});
                fragment_stage.reset();
            }
        }
    }
    render_colour(exercise, needed, PictureKind::Together, program, out.student);
    render_colour(exercise, needed, PictureKind::Fragment, fragment_stage ? *fragment_stage : program, out.student);
    render_outputs(exercise, needed, vertex, guard, out.student);
    return out;
}

Pictures render_exercise_solution(const Exercise& exercise) {
    if (exercise.solution_dir.empty()) return {};
    StudentProgram solution(exercise.solution_dir, exercise.vertex_file, exercise.fragment_file, false, exercise.interface);
    if (!solution.ok()) {
        const std::string why = solution.log().empty() ? "it does not build" : solution.log()[0].message;
        std::fprintf(stderr, "%s: the solution in %s does not build (%s); judged against the CPU reference only\n",
                     exercise.path.c_str(), exercise.solution_dir.c_str(), why.c_str());
        return {};
    }
    Pictures out;
    const std::vector<PictureKey> needed = pictures_needed(exercise);
    for (const PictureKey& key : needed)
        if (key.first == PictureKind::Fragment || key.first == PictureKind::Together)
            out.images[key] = solution.render(exercise.scenes[key.second], exercise.width, exercise.height);
    render_outputs(exercise, needed, read_shader_file(exercise.solution_dir, exercise.vertex_file), false, out);
    out.missing.clear();  // the solution's: never a reason to fail the student
    out.inexpressible.clear();
    return out;
}

}  // namespace lightlab
