// Model loading through assimp, then our own clean-up (scene/mesh_repair.hpp).
#include "scene/model_loader.hpp"

#include "scene/embedded_texture.hpp"
#include "scene/model_import.hpp"
#include "scene/mesh_repair.hpp"

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/texture.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <map>
#include <new>
#include <optional>
#include <string_view>
#include <system_error>

namespace lightlab {

namespace {

glm::vec3 color_of(const aiMaterial* m, const char* key, unsigned type, unsigned idx, glm::vec3 fallback) {
    aiColor3D c;
    if (m->Get(key, type, idx, c) != AI_SUCCESS) return fallback;
    glm::vec3 v(c.r, c.g, c.b);
    // Colours are reflectances: a file's NaN or 1e30 must not reach the shader.
    for (int i = 0; i < 3; ++i) v[i] = std::isfinite(v[i]) ? std::clamp(v[i], 0.0f, 1.0f) : fallback[i];
    return v;
}

// Forwards assimp's progress (reading, then post-processing) as 0..0.9; our
// clean-up takes the rest.
class ProgressForwarder : public Assimp::ProgressHandler {
public:
    ProgressForwarder(const LoadProgress& progress, const std::string& path, const std::atomic<bool>* cancel)
        : progress_(progress), path_(path), cancel_(cancel) {}
    bool Update(float percentage) override {
        if (cancel_ && cancel_->load()) return false;  // assimp stops reading
        if (progress_ && percentage >= 0.0f) {
            float f = 0.9f * std::min(percentage, 1.0f);
            if (f > last_) {
                last_ = f;
                progress_(path_, f);
            }
        }
        return true;
    }

private:
    const LoadProgress& progress_;
    std::string path_;
    const std::atomic<bool>* cancel_;
    float last_ = -1.0f;
};

// An embedded texture (assimp's "*N" names, or a file name matched to one)
// as a file the texture path can read (scene/embedded_texture.hpp).
// Compressed ones (mHeight 0: PNG/JPEG bytes) are written as they are, so
// the usual header limits and decoding apply when they are read; raw texels
// are checked against the same limits and written as PNG. A failure is a
// warning, and the part is drawn without that map.
std::string embedded_texture_path(const std::string& model_path, const aiTexture* t,
                                  std::vector<std::string>& warnings) {
    try {
        if (!t->pcData) throw EmbeddedTextureError("embedded texture has no data");
        if (t->mHeight == 0) {
            if (t->mWidth > kMaxModelFileBytes) throw EmbeddedTextureError("embedded texture larger than the model limit");
            return save_embedded_texture(reinterpret_cast<const std::uint8_t*>(t->pcData), t->mWidth, t->achFormatHint);
        }
        if (t->mWidth > unsigned(kMaxImageSide) || t->mHeight > unsigned(kMaxImageSide) ||
            (long long)t->mWidth * t->mHeight > kMaxImagePixels)
            throw EmbeddedTextureError("embedded texture of " + std::to_string(t->mWidth) + "x" +
                                       std::to_string(t->mHeight) + " is over the limit of " +
                                       std::to_string(kMaxImageSide) + " pixels a side / " +
                                       std::to_string(kMaxImagePixels >> 20) + " Mpx");
        Image img(int(t->mWidth), int(t->mHeight), 4);
        for (std::size_t i = 0; i < std::size_t(t->mWidth) * t->mHeight; ++i) {
            const aiTexel& px = t->pcData[i];  // BGRA, top row first
            std::uint8_t* out = &img.pixels[i * 4];
            out[0] = px.r, out[1] = px.g, out[2] = px.b, out[3] = px.a;
        }
        return save_embedded_texture(img);
    } catch (const std::exception& e) {  // EmbeddedTextureError, bad_alloc
        warnings.push_back(model_path + ": " + e.what() + " (drawn without it)");
        return "";
    }
}

// `memory`: the file's bytes (then `path` only names it, and its extension
// tells assimp the format); null: assimp reads the file at `path`.
ImportedModel import_with_assimp(const std::string& path, const ModelOptions& options,
                            std::span<const std::uint8_t> memory = {}) {
    ModelStats stats;
    // --- Import: triangulated (quads, n-gons), node transforms applied ---
    Assimp::Importer importer;
    importer.SetProgressHandler(new ProgressForwarder(options.progress, path, options.cancel));  // the importer owns it
    // Degenerates are dropped by our own relative test (mesh_repair), which
    // also catches near-collinear triangles; assimp only marks them.
    const unsigned steps = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                           aiProcess_SortByPType | aiProcess_ValidateDataStructure;
    const std::string hint = lower_extension(path).substr(std::min<std::size_t>(1, lower_extension(path).size()));
    const aiScene* ai = memory.empty() ? importer.ReadFile(path, steps)
                                       : importer.ReadFileFromMemory(memory.data(), memory.size(), steps, hint.c_str());
    // (No aiProcess_FindInvalidData: it drops a whole mesh for one NaN
    // vertex; we drop only the triangles that use it, with a message.)
    throw_if_cancelled(path, options);  // assimp stopped early (ProgressForwarder)
    if (!ai || !ai->mRootNode) {
        std::string why = one_line(importer.GetErrorString());
        if (why.find("bad_alloc") != std::string::npos) throw std::bad_alloc();  // assimp caught it: say so as ours
        if (why.find("mNumMeshes is 0") != std::string::npos) why = "no meshes found";
        throw GeometryError(path + ": cannot read model (" + why + ")");
    }
    if (ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE) throw GeometryError(path + ": no meshes in the file");

    // --- Limits before we copy anything ---
    if (ai->mNumMeshes > kMaxModelMeshes)
        throw GeometryError(path + ": " + std::to_string(ai->mNumMeshes) + " meshes, more than the limit of " +
                            std::to_string(kMaxModelMeshes));
    std::size_t vertices = 0, faces = 0;
    for (unsigned mi = 0; mi < ai->mNumMeshes; ++mi) {
        vertices += ai->mMeshes[mi]->mNumVertices;
        faces += ai->mMeshes[mi]->mNumFaces;
    }
    if (vertices > kMaxModelVertices)
        throw GeometryError(path + ": " + std::to_string(vertices) + " vertices, more than the limit of " +
                            std::to_string(kMaxModelVertices));
    if (faces > kMaxModelTriangles)
        throw GeometryError(path + ": " + std::to_string(faces) + " faces, more than the limit of " +
                            std::to_string(kMaxModelTriangles));

    // --- Copy meshes and materials ---
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    ObjectGeometry out;
    std::vector<std::uint8_t> had_normals;
    std::map<const aiTexture*, std::string> embedded;  // written once per texture, shared by parts
    for (unsigned mi = 0; mi < ai->mNumMeshes; ++mi) {
        const aiMesh* am = ai->mMeshes[mi];
        if (!am->mVertices) continue;
        Part part;
        std::size_t triangles = 0;
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            if (am->mFaces[f].mNumIndices == 3) ++triangles;
            else stats.points_or_lines++;
        }
        if (triangles == 0) continue;
        part.mesh.vertices.resize(am->mNumVertices);
        // A file's normals are used only if all are usable (STL writers
        // often leave them zero); otherwise we make them all.
        bool normals_ok = am->mNormals != nullptr;
        for (unsigned v = 0; v < am->mNumVertices; ++v) {
            Vertex& vx = part.mesh.vertices[v];
            vx.position = {am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z};
            if (am->mNormals) {
                glm::vec3 n(am->mNormals[v].x, am->mNormals[v].y, am->mNormals[v].z);
                float len = glm::length(n);
                if (len > 0.0f && std::isfinite(len)) vx.normal = n / len;
                else normals_ok = false;
            }
            if (am->mTextureCoords[0]) {
                glm::vec2 uv(am->mTextureCoords[0][v].x, am->mTextureCoords[0][v].y);
                vx.uv = std::isfinite(uv.x) && std::isfinite(uv.y) ? uv : glm::vec2(0.0f);
            }
        }
        part.mesh.indices.reserve(triangles * 3);
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int k = 0; k < 3; ++k) part.mesh.indices.push_back(face.mIndices[k]);
        }
        if (am->mMaterialIndex < ai->mNumMaterials) {
            const aiMaterial* m = ai->mMaterials[am->mMaterialIndex];
            part.material.ambient = color_of(m, AI_MATKEY_COLOR_AMBIENT, part.material.ambient);
            part.material.diffuse = color_of(m, AI_MATKEY_COLOR_DIFFUSE, part.material.diffuse);
            part.material.specular = color_of(m, AI_MATKEY_COLOR_SPECULAR, part.material.specular);
            float ns = 0.0f;
            if (m->Get(AI_MATKEY_SHININESS, ns) == AI_SUCCESS && ns > 0.0f && std::isfinite(ns))
                part.material.shininess = std::min(ns, 10000.0f);  // the scene file's limit
            part.material.emission = color_of(m, AI_MATKEY_COLOR_EMISSIVE, part.material.emission);
            // The lighting maps (MTL map_Ks, map_Ke, bump/norm; glTF's emissive and normal textures).
            auto map_path = [&](aiTextureType type) -> std::string {
                aiString t;
                if (m->GetTexture(type, 0, &t) != AI_SUCCESS || t.length == 0) return "";
                std::string name = t.C_Str();
                if (const aiTexture* e = ai->GetEmbeddedTexture(t.C_Str())) {  // inside the file (.glb, data URI)
                    auto it = embedded.find(e);
                    if (it == embedded.end()) it = embedded.emplace(e, embedded_texture_path(path, e, out.warnings)).first;
                    return it->second;
                }
                if (name[0] == '*') {  // names an embedded texture the file does not have
                    out.warnings.push_back(path + ": texture " + name + " is not in the file (drawn without it)");
                    return "";
                }
                std::replace(name.begin(), name.end(), '\\', '/');  // paths written on Windows
                return (folder / name).lexically_normal().string();
            };
            part.maps.specular = map_path(aiTextureType_SPECULAR);
            part.maps.emission = map_path(aiTextureType_EMISSIVE);
            part.maps.normal = map_path(aiTextureType_NORMALS);
            if (part.maps.normal.empty()) part.maps.normal = map_path(aiTextureType_HEIGHT);  // OBJ's map_Bump
            part.texture = map_path(aiTextureType_DIFFUSE);  // glTF: the base colour texture
        }
        had_normals.push_back(normals_ok);
        out.parts.push_back(std::move(part));
    }
    ImportedModel imported{std::move(out), std::move(had_normals), stats.points_or_lines};
    return imported;
}

// --- The importer process -------------------------------------------------
// assimp 5.2 crashes on some malformed files (fuzz_model_import finds such
// inputs in seconds: tests/data/broken/ply_assimp_crash.ply). So the import
// runs in a forked child that sends back what it read through a pipe; if
// it dies, the file is refused with a message and our process lives on.
// Messages on the pipe: 'P' + float (progress), 'R' + u64 size + result,
// 'E' + u64 size + error text.

class Writer {
public:
    template <typename T>
    void pod(const T& v) {
        const auto* b = reinterpret_cast<const std::uint8_t*>(&v);
        bytes.insert(bytes.end(), b, b + sizeof v);
    }
    template <typename T>
    void array(const std::vector<T>& v) {
        pod(std::uint64_t(v.size()));
        if (v.empty()) return;
        const auto* b = reinterpret_cast<const std::uint8_t*>(v.data());
        bytes.insert(bytes.end(), b, b + v.size() * sizeof(T));
    }
    void text(const std::string& s) { array(std::vector<char>(s.begin(), s.end())); }
    std::vector<std::uint8_t> bytes;
};

class Reader {
public:
    explicit Reader(const std::vector<std::uint8_t>& b) : b_(b) {}
    template <typename T>
    T pod() {
        T v;
        take(&v, sizeof v);
        return v;
    }
    template <typename T>
    std::vector<T> array() {
        auto n = pod<std::uint64_t>();
        if (n > (b_.size() - at_) / sizeof(T)) throw GeometryError("importer result is malformed");
        std::vector<T> v(n);
        take(v.data(), n * sizeof(T));
        return v;
    }
    std::string text() {
        auto v = array<char>();
        return {v.begin(), v.end()};
    }

private:
    void take(void* dst, std::size_t n) {
        if (n == 0) return;  // dst may be an empty vector's null data()
        if (n > b_.size() - at_) throw GeometryError("importer result is malformed");
        std::memcpy(dst, b_.data() + at_, n);
        at_ += n;
    }
    const std::vector<std::uint8_t>& b_;
    std::size_t at_ = 0;
};

bool write_all(int fd, const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return false;
        p += w, n -= std::size_t(w);
    }
    return true;
}

void send(int fd, char tag, const std::vector<std::uint8_t>& payload) {
    std::uint64_t n = payload.size();
    write_all(fd, &tag, 1) && write_all(fd, &n, sizeof n) && write_all(fd, payload.data(), payload.size());
}

// The importer process's memory ceiling: what it has now (the parent's
// mappings, inherited: a window's GL driver alone may hold gigabytes of
// address space) plus kImporterMemoryBytes. A file whose header makes
// assimp reserve more gets std::bad_alloc at once, instead of the machine
// paging for a minute. Not under the sanitizers, whose shadow memory is
// terabytes of address space (LIGHTLAB_LEAK_CHECKED builds).
bool set_importer_memory_ceiling() {
#ifdef LIGHTLAB_LEAK_CHECKED
    return false;
#else
    std::ifstream statm("/proc/self/statm");
    unsigned long long pages = 0;
    if (!(statm >> pages)) return false;
    const unsigned long long now = pages * static_cast<unsigned long long>(sysconf(_SC_PAGESIZE));
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = rlim_t(now + kImporterMemoryBytes);
    return setrlimit(RLIMIT_AS, &limit) == 0;
#endif
}

[[noreturn]] void run_child(int fd, const std::string& path, const ModelOptions& options, int attempt) {
    // A crash here must end only this process, quietly: no core file, no
    // sanitizer report on the user's terminal.
    rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
    // Nor any text: assimp's bundled parsers print to stdout and stderr
    // (OpenGEX's "nullptr returned by creating DDLNode."), and our refusal
    // must stay one line. Everything we say goes through the pipe.
    if (int null = ::open("/dev/null", O_WRONLY); null >= 0) {
        ::dup2(null, STDOUT_FILENO), ::dup2(null, STDERR_FILENO);
        ::close(null);
    }
    if (options.crash_importer_for_test) raise(SIGSEGV);
    std::atomic<unsigned long> spin{0};  // an observable side effect: the loop stays
    while (options.hang_importer_for_test) spin.fetch_add(1, std::memory_order_relaxed);
    if (options.block_importer_for_test == 2 || (options.block_importer_for_test == 1 && attempt == 0))
        for (;;) pause();  // blocked, as on a lock the fork copied held
    const bool ceiling = set_importer_memory_ceiling();
    ModelOptions child = options;
    child.cancel = nullptr;  // the parent's flag is not shared with this process: the parent kills us instead
    if (options.progress)
        child.progress = [fd](const std::string&, float f) {
            char tag = 'P';
            write_all(fd, &tag, 1) && write_all(fd, &f, sizeof f);
        };
    try {
        if (options.allocate_in_importer_for_test) {
            std::vector<std::uint8_t> hog(options.allocate_in_importer_for_test, 1);  // throws past the ceiling
            if (hog.back() != 1) _exit(3);
        }
        ImportedModel im = import_with_assimp(path, child);
        Writer w;
        w.pod(std::uint64_t(im.geometry.parts.size()));
        for (const Part& p : im.geometry.parts) {
            w.array(p.mesh.vertices);
            w.array(p.mesh.indices);
            w.pod(p.material);
            w.text(p.texture);
            for (const std::string* map : {&p.maps.diffuse, &p.maps.specular, &p.maps.emission, &p.maps.normal})
                w.text(*map);
        }
        w.pod(std::uint64_t(im.geometry.warnings.size()));
        for (const std::string& line : im.geometry.warnings) w.text(line);
        w.array(im.had_normals);
        w.pod(std::uint64_t(im.points_or_lines));
        send(fd, 'R', w.bytes);
    } catch (const std::bad_alloc&) {
        std::string msg = path + ": needs more memory than " +
                          (ceiling ? "the importer may use (" + std::to_string(kImporterMemoryBytes >> 30) +
                                         " GiB: a header claiming more than the file holds?)"
                                   : std::string("there is"));
        send(fd, 'E', std::vector<std::uint8_t>(msg.begin(), msg.end()));
    } catch (const std::exception& e) {
        std::string msg = e.what();
        send(fd, 'E', std::vector<std::uint8_t>(msg.begin(), msg.end()));
    }
    _exit(0);  // no atexit handlers, no leak check: the parent owns the results
}

// A process's CPU time so far (user + system), from /proc/PID/stat; 0 when
// it cannot be read (the process is gone: the pipe then tells).
double process_cpu_seconds(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t close = stat.rfind(')');  // after the command name, which may hold spaces
    if (close == std::string::npos) return 0.0;
    std::istringstream fields(stat.substr(close + 1));
    std::string field;
    unsigned long long ticks = 0;
    for (int i = 3; i <= 15 && fields >> field; ++i)  // field 3 is the state; 14 utime, 15 stime
        if (i >= 14) ticks += std::strtoull(field.c_str(), nullptr, 10);
    return double(ticks) / double(sysconf(_SC_CLK_TCK));
}

ImportedModel import_isolated(const std::string& path, const ModelOptions& options, int attempt = 0) {
    int fds[2];
    if (pipe(fds) != 0) throw GeometryError(path + ": cannot start the importer (" + std::strerror(errno) + ")");
    pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]), close(fds[1]);
        throw GeometryError(path + ": cannot start the importer (" + std::strerror(errno) + ")");
    }
    if (pid == 0) {
        close(fds[0]);
        run_child(fds[1], path, options, attempt);
    }
    close(fds[1]);

    // --- Read messages until the child closes the pipe ---
    std::vector<std::uint8_t> buffer, result, error;
    bool got_result = false, got_error = false, timed_out = false;
    bool cancelled = false;
    std::uint8_t chunk[65536];
    // Waits in slices of a tenth of a second, so a cancelled load
    // (ModelOptions::cancel) ends the child that soon. The watchdog counts
    // the child's CPU time since it was last heard from, not the clock: a
    // busy machine stretches a real import's silences (a 1M-triangle OBJ's
    // longest, assimp joining vertices, was 2.9 CPU s but 24 s of wall time
    // with 5 builds running here), while a file that loops assimp burns CPU
    // at full speed. A child that is silent without working at all is
    // killed after kImporterWallSilenceFactor times as long by the clock.
    using Clock = std::chrono::steady_clock;
    const int work_limit = std::max(1, options.importer_timeout_seconds);
    const auto wall_limit = std::chrono::seconds(work_limit * kImporterWallSilenceFactor);
    auto last_heard = Clock::now();
    double cpu_when_heard = process_cpu_seconds(pid);
    // A child that neither works nor speaks for kImporterStuckSeconds is
    // stuck, not slow: the fork copied a lock another thread of ours held
    // (model_loader.hpp says where). It is started again; a real import
    // never waits that long, the file being read.
    auto last_worked = Clock::now();
    double cpu_seen = cpu_when_heard;
    bool stuck = false;
    for (;;) {
        if (options.cancel && options.cancel->load()) {
            cancelled = true;
            kill(pid, SIGKILL);
            break;
        }
        pollfd pfd{fds[0], POLLIN, 0};
        int ready = poll(&pfd, 1, 100);
        if (ready == 0) {
            const double cpu = process_cpu_seconds(pid);
            if (cpu > cpu_seen + 0.01) cpu_seen = cpu, last_worked = Clock::now();
            if (Clock::now() - last_worked >= std::chrono::seconds(std::max(1, options.importer_stuck_seconds))) {
                stuck = true;
                kill(pid, SIGKILL);
                break;
            }
            if (cpu - cpu_when_heard < work_limit && Clock::now() - last_heard < wall_limit) continue;
            timed_out = true;  // working without progress for too long: a loop inside the importer
            kill(pid, SIGKILL);
            break;
        }
        if (ready < 0 && errno == EINTR) continue;
        last_heard = last_worked = Clock::now();
        cpu_seen = cpu_when_heard = process_cpu_seconds(pid);
        ssize_t n = read(fds[0], chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        buffer.insert(buffer.end(), chunk, chunk + n);
        // Parse complete messages off the front.
        std::size_t at = 0;
        for (;;) {
            if (buffer.size() - at < 1) break;
            char tag = char(buffer[at]);
            if (tag == 'P') {
                if (buffer.size() - at < 1 + sizeof(float)) break;
                float f;
                std::memcpy(&f, &buffer[at + 1], sizeof f);
                at += 1 + sizeof f;
                if (options.progress) options.progress(path, std::clamp(f, 0.0f, 0.9f));
                continue;
            }
            std::uint64_t size;
            if (buffer.size() - at < 1 + sizeof size) break;
            std::memcpy(&size, &buffer[at + 1], sizeof size);
            if (buffer.size() - at - 1 - sizeof size < size) break;
            auto begin = buffer.begin() + std::ptrdiff_t(at + 1 + sizeof size);
            (tag == 'R' ? result : error).assign(begin, begin + std::ptrdiff_t(size));
            (tag == 'R' ? got_result : got_error) = true;
            at += 1 + sizeof size + size;
        }
        buffer.erase(buffer.begin(), buffer.begin() + std::ptrdiff_t(at));
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }

    if (cancelled) throw LoadCancelled(path + ": loading cancelled");
    if (stuck) {
        if (attempt + 1 < kImporterStuckAttempts) return import_isolated(path, options, attempt + 1);
        throw GeometryError(path + ": the model importer stopped " + std::to_string(kImporterStuckAttempts) +
                            " times without working for " + std::to_string(std::max(1, options.importer_stuck_seconds)) +
                            " s (try again)");
    }
    if (timed_out)
        throw GeometryError(path + ": the model importer made no progress in " + std::to_string(work_limit) +
                            " s of work (malformed file?)");
    if (got_error) throw GeometryError(std::string(error.begin(), error.end()));
    if (!got_result) {
        if (WIFSIGNALED(status))
            throw GeometryError(path + ": the model importer crashed reading this file (signal " +
                                std::to_string(WTERMSIG(status)) + "; malformed or unsupported file)");
        throw GeometryError(path + ": the model importer failed without a message");
    }
    Reader r(result);
    ImportedModel im;
    auto parts = r.pod<std::uint64_t>();
    if (parts > kMaxModelMeshes) throw GeometryError("importer result is malformed");
    for (std::uint64_t i = 0; i < parts; ++i) {
        Part p;
        p.mesh.vertices = r.array<Vertex>();
        p.mesh.indices = r.array<std::uint32_t>();
        p.material = r.pod<Material>();
        p.texture = r.text();
        for (std::string* map : {&p.maps.diffuse, &p.maps.specular, &p.maps.emission, &p.maps.normal})
            *map = r.text();
        im.geometry.parts.push_back(std::move(p));
    }
    auto lines = r.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < lines && i < 1000; ++i) im.geometry.warnings.push_back(r.text());
    im.had_normals = r.array<std::uint8_t>();
    im.points_or_lines = std::size_t(r.pod<std::uint64_t>());
    if (im.had_normals.size() != im.geometry.parts.size()) throw GeometryError("importer result is malformed");
    return im;
}

}  // namespace

ObjectGeometry load_model(const std::string& path, const ModelOptions& options, ModelStats* stats) {
    return guarded(path, stats, [&](ModelStats& s) {
        throw_if_cancelled(path, options);
        check_file(path);
        check_declared_counts(path);
        ImportedModel imported = options.isolate_importer ? import_isolated(path, options)
                                                     : import_with_assimp(path, options);
        return clean_up(path, options, std::move(imported), s);
    });
}

ObjectGeometry load_model_from_memory(const std::string& name, std::span<const std::uint8_t> bytes,
                                      const ModelOptions& options, ModelStats* stats) {
    return guarded(name, stats, [&](ModelStats& s) {
        throw_if_cancelled(name, options);
        check_byte_count(name, bytes.size());
        const std::string_view all(reinterpret_cast<const char*>(bytes.data()), bytes.size());
        check_declared_counts(name, all.substr(0, 4096), bytes.size(),
                              [&] { return all.find("end_header") != std::string_view::npos; });
        return clean_up(name, options, import_with_assimp(name, options, bytes), s);
    });
}

}  // namespace lightlab
