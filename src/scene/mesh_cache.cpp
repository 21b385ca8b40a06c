// The processed-mesh cache (see mesh_cache.hpp).
#include "scene/mesh_cache.hpp"

#include "scene/atomic_file.hpp"
#include "scene/embedded_texture.hpp"
#include "scene/model_loader.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <system_error>

namespace lightlab {

namespace {

namespace fs = std::filesystem;

// 04: tangents, warnings, maps; 05: embedded textures as files (older files
// have them missing). Bump with the layout or the meaning of a field.
constexpr char kMagic[8] = {'L', 'L', 'M', 'E', 'S', 'H', '0', '5'};
constexpr std::uint32_t kMaxCount = 1u << 28;                          // sanity bound on any count

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// "absolute path|size|mtime in ns": changes when the file is edited or replaced.
std::string key_of(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return "";
    std::error_code ec;
    std::string abs = fs::absolute(path, ec).lexically_normal().string();
    if (ec) return "";
    return abs + "|" + std::to_string(st.st_size) + "|" +
           std::to_string(std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec);
}

fs::path cache_file_for(const std::string& dir, const std::string& key) {
    char name[32];
    std::snprintf(name, sizeof name, "%016zx.mesh", std::hash<std::string>{}(key.substr(0, key.find('|'))));
    return fs::path(dir) / name;
}

// The file is built in memory, then written whole (atomic_file.hpp).
void write_bytes(std::string& out, const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }
void write_u32(std::string& out, std::uint32_t v) { write_bytes(out, &v, 4); }
void write_string(std::string& out, const std::string& s) {
    write_u32(out, std::uint32_t(s.size()));
    write_bytes(out, s.data(), s.size());
}
void write_material(std::string& out, const Material& m) {
    const float v[15] = {m.ambient.x,  m.ambient.y,  m.ambient.z,  m.diffuse.x,  m.diffuse.y,
                         m.diffuse.z,  m.specular.x, m.specular.y, m.specular.z, m.shininess,
                         m.emission.x, m.emission.y, m.emission.z, m.unlit ? 1.0f : 0.0f, m.opacity};
    write_bytes(out, v, sizeof v);
}

bool read_bytes(std::FILE* f, void* p, std::size_t n) { return n == 0 || std::fread(p, 1, n, f) == n; }
bool read_u32(std::FILE* f, std::uint32_t& v) { return read_bytes(f, &v, 4) && v <= kMaxCount; }
bool read_string(std::FILE* f, std::string& s) {
    std::uint32_t n = 0;
    if (!read_u32(f, n) || n > 65536) return false;
    s.resize(n);
    return read_bytes(f, s.data(), n);
}
bool read_material(std::FILE* f, Material& m) {
    float v[15];
    if (!read_bytes(f, v, sizeof v)) return false;
    m.ambient = {v[0], v[1], v[2]};
    m.diffuse = {v[3], v[4], v[5]};
    m.specular = {v[6], v[7], v[8]};
    m.shininess = v[9];
    m.emission = {v[10], v[11], v[12]};
    m.unlit = v[13] != 0.0f;
    m.opacity = v[14];
    return true;
}

// The cached geometry if the file holds exactly this key; false otherwise.
bool read_cache(const fs::path& file, const std::string& key, ObjectGeometry& out) {
    File f(std::fopen(file.c_str(), "rb"));
    if (!f) return false;
    char magic[8];
    std::string stored_key;
    std::uint32_t parts = 0;
    if (!read_bytes(f.get(), magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return false;
    if (!read_string(f.get(), stored_key) || stored_key != key || !read_u32(f.get(), parts)) return false;
    ObjectGeometry g;
    g.parts.resize(parts);
    for (Part& p : g.parts) {
        std::uint32_t nv = 0, ni = 0;
        if (!read_material(f.get(), p.material) || !read_string(f.get(), p.texture) ||
            !read_string(f.get(), p.maps.diffuse) || !read_string(f.get(), p.maps.specular) ||
            !read_string(f.get(), p.maps.emission) || !read_string(f.get(), p.maps.normal) || !read_u32(f.get(), nv))
            return false;
        p.mesh.vertices.resize(nv);
        if (!read_bytes(f.get(), p.mesh.vertices.data(), nv * sizeof(Vertex)) || !read_u32(f.get(), ni)) return false;
        p.mesh.indices.resize(ni);
        if (!read_bytes(f.get(), p.mesh.indices.data(), ni * sizeof(std::uint32_t))) return false;
        for (std::uint32_t i : p.mesh.indices)
            if (i >= nv) return false;  // a damaged file must not index out of bounds
    }
    std::uint32_t warnings = 0;
    if (!read_u32(f.get(), warnings) || warnings > 1000) return false;
    g.warnings.resize(warnings);
    for (std::string& w : g.warnings)
        if (!read_string(f.get(), w)) return false;
    if (std::fgetc(f.get()) != EOF) return false;  // trailing bytes: not ours
    out = std::move(g);
    return true;
}

void write_cache(const fs::path& file, const std::string& key, const ObjectGeometry& g) {
    std::string out;
    write_bytes(out, kMagic, 8);
    write_string(out, key);
    write_u32(out, std::uint32_t(g.parts.size()));
    for (const Part& p : g.parts) {
        write_material(out, p.material);
        for (const std::string* t : {&p.texture, &p.maps.diffuse, &p.maps.specular, &p.maps.emission, &p.maps.normal})
            write_string(out, *t);
        write_u32(out, std::uint32_t(p.mesh.vertices.size()));
        write_bytes(out, p.mesh.vertices.data(), p.mesh.vertices.size() * sizeof(Vertex));
        write_u32(out, std::uint32_t(p.mesh.indices.size()));
        write_bytes(out, p.mesh.indices.data(), p.mesh.indices.size() * sizeof(std::uint32_t));
    }
    // The clean-up's warnings too: a cached load reports what the first one did.
    write_u32(out, std::uint32_t(g.warnings.size()));
    for (const std::string& w : g.warnings) write_string(out, w);
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    try {
        write_file_atomically(file.string(), out);
    } catch (const FileWriteError&) {
        // No cache this time: the next load imports the model again.
    }
}

// The files a cached model's embedded textures were written to
// (embedded_texture.hpp) may have been cleaned away since: then import again.
bool embedded_textures_present(const ObjectGeometry& g) {
    for (const Part& p : g.parts)
        for (const std::string* t : {&p.texture, &p.maps.diffuse, &p.maps.specular, &p.maps.emission, &p.maps.normal}) {
            std::error_code ec;
            if (is_embedded_texture_path(*t) && !fs::is_regular_file(*t, ec)) return false;
        }
    return true;
}

}  // namespace

std::string mesh_cache_dir() {
    const char* off = std::getenv("LIGHTLAB_MESH_CACHE");
    if (off && std::strcmp(off, "off") == 0) return "";
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "lightlab").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (fs::path(home) / ".cache" / "lightlab").string();
    return "";
}

ObjectGeometry load_model_cached(const std::string& path, const ModelOptions& options, bool* from_cache) {
    if (from_cache) *from_cache = false;
    const std::string dir = mesh_cache_dir();
    std::string key = dir.empty() ? "" : key_of(path);
    if (key.empty()) return load_model(path, options);  // no cache, or not a regular file: load_model says why
    key += "|fit=" + std::to_string(int(options.fit_unit_box)) + "|crease=" + std::to_string(options.crease_angle_degrees);
    const fs::path file = cache_file_for(dir, key);
    ObjectGeometry g;
    if (read_cache(file, key, g) && embedded_textures_present(g)) {
        if (from_cache) *from_cache = true;
        return g;
    }
    g = load_model(path, options);
    write_cache(file, key, g);
    return g;
}

}  // namespace lightlab
