// The model loaders' shared steps: file checks, header counts, clean-up.
#include "scene/model_import.hpp"

#include "scene/mesh_repair.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>
#include <system_error>

namespace lightlab {

// assimp's messages may span lines; ours are one line.
std::string one_line(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s.empty() ? "unknown error" : s;
}

void check_model_totals(const std::string& path, std::size_t meshes, std::size_t vertices, std::size_t faces) {
    if (meshes > kMaxModelMeshes)
        throw GeometryError(path + ": " + std::to_string(meshes) + " meshes, more than the limit of " +
                            std::to_string(kMaxModelMeshes));
    if (vertices > kMaxModelVertices)
        throw GeometryError(path + ": " + std::to_string(vertices) + " vertices, more than the limit of " +
                            std::to_string(kMaxModelVertices));
    if (faces > kMaxModelTriangles)
        throw GeometryError(path + ": " + std::to_string(faces) + " faces, more than the limit of " +
                            std::to_string(kMaxModelTriangles));
}

// Colours are reflectances: a file's NaN or 1e30 must not reach the shader.
glm::vec3 reflectance(glm::vec3 colour, glm::vec3 fallback) {
    for (int i = 0; i < 3; ++i) colour[i] = std::isfinite(colour[i]) ? std::clamp(colour[i], 0.0f, 1.0f) : fallback[i];
    return colour;
}

float shininess_or(float exponent, float fallback) {
    return exponent > 0.0f && std::isfinite(exponent) ? std::min(exponent, kMaxShininess) : fallback;
}

void throw_if_cancelled(const std::string& path, const ModelOptions& options) {
    if (options.cancel && options.cancel->load()) throw LoadCancelled(path + ": loading cancelled");
}

void check_byte_count(const std::string& name, std::uintmax_t bytes) {
    if (bytes == 0) throw GeometryError(name + ": empty file");
    if (bytes > kMaxModelFileBytes)
        throw GeometryError(name + ": file is " + std::to_string(bytes >> 20) + " MiB, larger than the limit of " +
                            std::to_string(kMaxModelFileBytes >> 20) + " MiB");
}

void check_file(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) throw GeometryError(path + ": cannot open: No such file or directory");
    if (fs::is_directory(st)) throw GeometryError(path + ": is a directory, not a model file");
    if (!fs::is_regular_file(st)) throw GeometryError(path + ": not a regular file");
    std::uintmax_t bytes = fs::file_size(path, ec);
    if (ec) throw GeometryError(path + ": cannot read: " + ec.message());
    check_byte_count(path, bytes);
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw GeometryError(path + ": cannot open: permission denied or unreadable");
}

// --- Header counts against the file's size ------------------------------
// Formats whose header declares counts: refuse a header that asks for more
// than the limits, or for more elements than the file could hold, before
// assimp reserves memory for them (a 200-byte PLY may claim 2e9 vertices,
// an OFF file 2e9 faces; a binary STL's 32-bit count times 50 wraps around
// in assimp's own size check, so 85,899,346 triangles pass it in 90 bytes).

namespace {

void check_count(const std::string& path, unsigned long long n, const std::string& what, std::size_t limit) {
    if (n > limit)
        throw GeometryError(path + ": declares " + std::to_string(n) + " " + what + ", more than the limit of " +
                            std::to_string(limit));
}

void check_fits(const std::string& path, unsigned long long total, unsigned long long bytes_each,
                std::uintmax_t bytes) {
    if (total * bytes_each > bytes)
        throw GeometryError(path + ": declares " + std::to_string(total) + " elements but holds only " +
                            std::to_string(bytes) + " bytes (truncated?)");
}

// A decimal count of at most 19 digits, or nullopt.
std::optional<unsigned long long> parse_count(std::string_view text) {
    if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string_view::npos)
        return std::nullopt;
    return std::stoull(std::string(text));
}

// `has_end_header`: whether the whole file holds "end_header" (the header
// may be longer than `head`).
void check_ply_counts(const std::string& path, std::string_view head, std::uintmax_t bytes,
                      const std::function<bool()>& has_end_header) {
    std::size_t end = head.find("end_header");
    if (end == std::string_view::npos) {
        // assimp 5.2 reads a PLY header without one forever (an endless loop
        // at the end of the file; tests/data/broken/ply_assimp_hang.ply).
        if (!has_end_header()) throw GeometryError(path + ": PLY header without end_header (truncated or not PLY)");
        return;  // a header longer than `head`: assimp checks it
    }
    const bool ascii = head.find("format ascii") < end;
    std::size_t pos = 0;
    unsigned long long total = 0;
    while ((pos = head.find("element ", pos)) != std::string_view::npos && pos < end) {
        std::size_t eol = std::min(head.find_first_of("\r\n", pos), head.size());
        std::string_view line = head.substr(pos, eol - pos);
        pos = eol;
        std::size_t sp = line.find_last_of(' ');
        if (sp == std::string_view::npos || sp < 8) continue;
        std::string name(line.substr(8, sp - 8));
        auto n = parse_count(line.substr(sp + 1));
        if (!n) continue;
        check_count(path, *n, name + " elements", name == "face" ? kMaxModelTriangles : kMaxModelVertices);
        total += *n;
    }
    check_fits(path, total, ascii ? 2 : 1, bytes);  // at least "0\n" (ASCII) or one byte (binary) each
}

// OFF: "[ST][C][N][4][n]OFF", then (on that line or after # comments) the
// vertex, face and edge counts.
void check_off_counts(const std::string& path, std::string_view head, std::uintmax_t bytes) {
    std::size_t at = head.find_first_not_of(" \t\r\n");
    if (at == std::string_view::npos) return;
    std::size_t token_end = std::min(head.find_first_of(" \t\r\n", at), head.size());
    std::string_view token = head.substr(at, token_end - at);
    if (token.size() < 3 || token.substr(token.size() - 3) != "OFF") return;
    at = token_end;
    std::vector<unsigned long long> counts;
    while (counts.size() < 2 && at < head.size()) {
        at = head.find_first_not_of(" \t\r\n", at);
        if (at == std::string_view::npos) return;
        if (head[at] == '#') {  // a comment line
            at = head.find_first_of("\r\n", at);
            continue;
        }
        std::size_t e = std::min(head.find_first_of(" \t\r\n", at), head.size());
        auto n = parse_count(head.substr(at, e - at));
        if (!n) return;  // not counts: assimp reports it
        counts.push_back(*n);
        at = e;
    }
    if (counts.size() < 2) return;
    check_count(path, counts[0], "vertices", kMaxModelVertices);
    check_count(path, counts[1], "faces", kMaxModelTriangles);
    // A vertex is at least "0 0 0\n", a face at least "3 0 1 2\n".
    if (counts[0] * 6 + counts[1] * 8 > bytes)
        throw GeometryError(path + ": declares " + std::to_string(counts[0]) + " vertices and " +
                            std::to_string(counts[1]) + " faces but holds only " + std::to_string(bytes) +
                            " bytes (truncated?)");
}

// Binary STL: an 80-byte header, a 32-bit triangle count, 50 bytes each.
// assimp reads a file as ASCII when it starts with "solid" and its first
// 500 bytes are 7-bit; the same rule here.
void check_stl_counts(const std::string& path, std::string_view head, std::uintmax_t bytes) {
    std::size_t at = head.find_first_not_of(" \t\r\n");
    if (at != std::string_view::npos && head.substr(at, 5) == "solid") {
        bool ascii = true;
        if (bytes >= 500)
            for (std::size_t i = at; i < std::min<std::size_t>(head.size(), at + 500); ++i)
                if (static_cast<unsigned char>(head[i]) > 127) ascii = false;
        if (ascii) return;
    }
    if (head.size() < 84) return;  // assimp: too small for the header
    std::uint32_t n = 0;
    std::memcpy(&n, head.data() + 80, sizeof n);  // little-endian, as x86 and ARM
    check_count(path, n, "triangles", kMaxModelTriangles);
    if (84 + 50ull * n > bytes)
        throw GeometryError(path + ": declares " + std::to_string(n) + " triangles (" +
                            std::to_string(84 + 50ull * n) + " bytes) but holds only " + std::to_string(bytes) +
                            " bytes (truncated?)");
}

}  // namespace

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

void check_declared_counts(const std::string& path, std::string_view head, std::uintmax_t bytes,
                           const std::function<bool()>& has_end_header) {
    const std::string ext = lower_extension(path);
    if (head.rfind("ply", 0) == 0) check_ply_counts(path, head, bytes, has_end_header);
    else if (ext == ".stl") check_stl_counts(path, head, bytes);
    else check_off_counts(path, head, bytes);  // by its magic, as assimp finds it (any extension)
}

void check_declared_counts(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    std::error_code ec;
    check_declared_counts(path, head, std::filesystem::file_size(path, ec), [&] {
        std::ifstream all(path, std::ios::binary);
        std::string window;
        char chunk[65536];
        while (all.read(chunk, sizeof chunk), all.gcount() > 0) {  // the last 9 bytes carry over a chunk's edge
            window.append(chunk, std::size_t(all.gcount()));
            if (window.find("end_header") != std::string::npos) return true;
            window.erase(0, window.size() > 9 ? window.size() - 9 : 0);
        }
        return false;
    });
}

ObjectGeometry clean_up(const std::string& path, const ModelOptions& options, ImportedModel imported,
                        ModelStats& stats) {
    ObjectGeometry out = std::move(imported.geometry);
    const std::vector<std::uint8_t>& had_normals = imported.had_normals;
    stats.points_or_lines = imported.points_or_lines;
    if (out.parts.empty()) {
        if (stats.points_or_lines > 0)
            throw GeometryError(path + ": no triangles in the file (only " + std::to_string(stats.points_or_lines) +
                                " points or lines)");
        throw GeometryError(path + ": no triangles in the file");
    }

    // --- Clean-up: bad triangles, winding, normals ---
    std::vector<Part> kept;
    for (std::size_t i = 0; i < out.parts.size(); ++i) {
        throw_if_cancelled(path, options);
        Part& part = out.parts[i];
        DropCounts dropped = drop_bad_triangles(part.mesh);
        stats.non_finite_dropped += dropped.non_finite;
        stats.degenerate_dropped += dropped.degenerate;
        stats.out_of_range_dropped += dropped.out_of_range;
        if (part.mesh.indices.empty()) continue;
        stats.winding_repaired += orient_consistently(part.mesh, had_normals[i]);
        throw_if_cancelled(path, options);
        if (!had_normals[i]) {
            generate_smooth_normals(part.mesh, options.crease_angle_degrees);
            ++stats.normals_generated;
        }
        stats.triangles += part.mesh.triangle_count();
        kept.push_back(std::move(part));
    }
    out.parts = std::move(kept);
    if (stats.non_finite_dropped)
        out.warnings.push_back(path + ": " + std::to_string(stats.non_finite_dropped) +
                               " triangles with NaN or infinite coordinates dropped");
    if (stats.out_of_range_dropped)
        out.warnings.push_back(path + ": " + std::to_string(stats.out_of_range_dropped) +
                               " triangles with indices out of range dropped");
    if (stats.winding_repaired)
        out.warnings.push_back(path + ": " + std::to_string(stats.winding_repaired) +
                               " triangles had the opposite winding of their neighbours (repaired)");
    if (out.parts.empty())
        throw GeometryError(path + ": no drawable triangles (all degenerate or with NaN or infinite coordinates)");

    if (options.fit_unit_box) {
        std::vector<Mesh*> meshes;
        for (Part& p : out.parts) meshes.push_back(&p.mesh);
        fit_unit_box(meshes);
    }
    stats.meshes = out.parts.size();
    throw_if_cancelled(path, options);
    if (options.progress) options.progress(path, 1.0f);
    return out;
}

}  // namespace lightlab
