// Model loading in the browser build (docs/web.md): OBJ with its MTL
// through tinyobjloader, glTF 2.0 (.gltf, .glb) through tinygltf, both
// Debian packages, header-only. assimp is not compiled for the web: its
// Debian source needs zlib and minizip built for WebAssembly first, and its
// import runs in a process of its own on the desktop, which a browser
// cannot start. A page is its own sandbox: a file that crashed the
// importer would end the page, not the user's machine. This file supplies only the import
// (model_import.hpp's backend); load_model (model_loader.cpp) applies the
// desktop's size and count limits before either library reads a byte, and
// the same totals, colour and shininess checks and clean-up follow.
#include "scene/model_import.hpp"

#include "scene/embedded_texture.hpp"

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE  // textures are read by our own image code, with its limits
#define TINYGLTF_NO_STB_IMAGE      // (embedded ones saved as files first, as on the desktop)
#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace lightlab {

namespace {

namespace fs = std::filesystem;

glm::vec3 reflectance(const float* c, glm::vec3 fallback) {
    return lightlab::reflectance(glm::vec3(c[0], c[1], c[2]), fallback);  // model_import.hpp
}

std::string beside(const fs::path& folder, std::string name) {
    if (name.empty()) return "";
    std::replace(name.begin(), name.end(), '\\', '/');  // paths written on Windows
    return (folder / name).lexically_normal().string();
}

// --- OBJ + MTL ---------------------------------------------------------------

ImportedModel import_obj(const std::string& path, const std::string& text) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;  // quads and n-gons, as assimp's aiProcess_Triangulate
    config.vertex_color = false;
    config.mtl_search_path = fs::path(path).parent_path().string();
    tinyobj::ObjReader reader;
    // The MTL is read from beside the file, as the OBJ names it.
    std::string mtl_text;
    const fs::path folder = fs::path(path).parent_path();
    {
        std::istringstream lines(text);
        std::string line;
        while (std::getline(lines, line))
            if (line.rfind("mtllib ", 0) == 0) {
                std::string name = line.substr(7);
                while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
                std::ifstream in(beside(folder, name), std::ios::binary);
                if (in) mtl_text.assign(std::istreambuf_iterator<char>(in), {});
                break;
            }
    }
    if (!reader.ParseFromString(text, mtl_text, config))
        throw GeometryError(path + ": cannot read model (" + one_line(reader.Error()) + ")");
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const auto& shapes = reader.GetShapes();
    const auto& materials = reader.GetMaterials();
    std::size_t triangles = 0, lines_or_points = 0;
    for (const auto& s : shapes) {
        triangles += s.mesh.num_face_vertices.size();
        lines_or_points += s.lines.num_line_vertices.size() + s.points.indices.size();
    }
    check_model_totals(path, shapes.size() * std::max<std::size_t>(materials.size(), 1), attrib.vertices.size() / 3,
                       triangles);

    ImportedModel imported;
    imported.points_or_lines = lines_or_points;
    for (const auto& s : shapes) {
        // One part per material used in the shape, as assimp splits them.
        std::map<int, std::size_t> part_of_material;
        for (std::size_t f = 0; f < s.mesh.num_face_vertices.size(); ++f) {
            if (s.mesh.num_face_vertices[f] != 3) continue;  // triangulated above; a degenerate face is skipped
            const int mat = f < s.mesh.material_ids.size() ? s.mesh.material_ids[f] : -1;
            auto [it, fresh] = part_of_material.emplace(mat, imported.geometry.parts.size());
            if (fresh) {
                Part part;
                if (mat >= 0 && std::size_t(mat) < materials.size()) {
                    const tinyobj::material_t& m = materials[std::size_t(mat)];
                    part.material.ambient = reflectance(m.ambient, part.material.ambient);
                    part.material.diffuse = reflectance(m.diffuse, part.material.diffuse);
                    part.material.specular = reflectance(m.specular, part.material.specular);
                    part.material.emission = reflectance(m.emission, part.material.emission);
                    part.material.shininess = shininess_or(m.shininess, part.material.shininess);
                    part.texture = beside(folder, m.diffuse_texname);
                    part.maps.specular = beside(folder, m.specular_texname);
                    part.maps.emission = beside(folder, m.emissive_texname);
                    part.maps.normal = beside(folder, m.normal_texname.empty() ? m.bump_texname : m.normal_texname);
                }
                imported.geometry.parts.push_back(std::move(part));
                imported.had_normals.push_back(1);
            }
            Part& part = imported.geometry.parts[it->second];
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& ix = s.mesh.indices[f * 3 + std::size_t(k)];
                Vertex v;
                if (ix.vertex_index < 0 || std::size_t(ix.vertex_index) * 3 + 2 >= attrib.vertices.size())
                    throw GeometryError(path + ": a face refers to a vertex the file does not have");
                const float* p = &attrib.vertices[std::size_t(ix.vertex_index) * 3];
                v.position = {p[0], p[1], p[2]};
                if (ix.normal_index >= 0 && std::size_t(ix.normal_index) * 3 + 2 < attrib.normals.size()) {
                    const float* n = &attrib.normals[std::size_t(ix.normal_index) * 3];
                    v.normal = {n[0], n[1], n[2]};
                    const float len = glm::length(v.normal);
                    if (std::isfinite(len) && len > 0.0f) v.normal /= len;
                    else imported.had_normals[it->second] = 0;
                } else {
                    imported.had_normals[it->second] = 0;
                }
                if (ix.texcoord_index >= 0 && std::size_t(ix.texcoord_index) * 2 + 1 < attrib.texcoords.size()) {
                    const float* t = &attrib.texcoords[std::size_t(ix.texcoord_index) * 2];
                    v.uv = {t[0], t[1]};
                }
                part.mesh.indices.push_back(std::uint32_t(part.mesh.vertices.size()));
                part.mesh.vertices.push_back(v);
            }
        }
    }
    return imported;
}

// --- glTF 2.0 ----------------------------------------------------------------

// An accessor's elements as floats (positions, normals, uvs) or indices.
template <typename T>
std::vector<T> read_accessor(const std::string& path, const tinygltf::Model& model, int index, int components) {
    if (index < 0 || std::size_t(index) >= model.accessors.size()) throw GeometryError(path + ": accessor out of range");
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    if (a.bufferView < 0 || std::size_t(a.bufferView) >= model.bufferViews.size())
        throw GeometryError(path + ": accessor without a buffer view (sparse accessors are not read)");
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(a.bufferView)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size()) throw GeometryError(path + ": buffer out of range");
    const std::vector<unsigned char>& data = model.buffers[std::size_t(bv.buffer)].data;
    const int comp_size = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
    const int n = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
    if (comp_size <= 0 || n != components) throw GeometryError(path + ": accessor of an unexpected type");
    const std::size_t stride = bv.byteStride ? bv.byteStride : std::size_t(comp_size * n);
    const std::size_t start = bv.byteOffset + a.byteOffset;
    if (a.count > 0 && (start + (a.count - 1) * stride + std::size_t(comp_size * n) > data.size() ||
                        start + (a.count - 1) * stride + std::size_t(comp_size * n) > bv.byteOffset + bv.byteLength))
        throw GeometryError(path + ": accessor reaches past its buffer");
    std::vector<T> out;
    out.reserve(a.count * std::size_t(n));
    for (std::size_t i = 0; i < a.count; ++i)
        for (int c = 0; c < n; ++c) {
            const unsigned char* at = &data[start + i * stride + std::size_t(c * comp_size)];
            switch (a.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, at, 4); out.push_back(T(f)); break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t u; std::memcpy(&u, at, 4); out.push_back(T(u)); break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t u; std::memcpy(&u, at, 2); out.push_back(T(u)); break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out.push_back(T(*at)); break;
                default: throw GeometryError(path + ": accessor component type not read");
            }
        }
    return out;
}

// A texture of the model as a file our image code reads: the file beside
// the model, or the bytes inside it (a .glb's buffer view, a data URI)
// saved as an embedded texture (scene/embedded_texture.hpp).
std::string gltf_texture(const std::string& path, const tinygltf::Model& model, int texture,
                         std::vector<std::string>& warnings) {
    if (texture < 0 || std::size_t(texture) >= model.textures.size()) return "";
    const int source = model.textures[std::size_t(texture)].source;
    if (source < 0 || std::size_t(source) >= model.images.size()) return "";
    const tinygltf::Image& img = model.images[std::size_t(source)];
    try {
        if (img.bufferView >= 0 && std::size_t(img.bufferView) < model.bufferViews.size()) {
            const tinygltf::BufferView& bv = model.bufferViews[std::size_t(img.bufferView)];
            const auto& data = model.buffers.at(std::size_t(bv.buffer)).data;
            if (bv.byteOffset + bv.byteLength > data.size()) throw EmbeddedTextureError("embedded texture reaches past its buffer");
            return save_embedded_texture(&data[bv.byteOffset], bv.byteLength, img.mimeType == "image/png" ? "png" : "jpg");
        }
        if (!img.image.empty())  // a data URI, kept undecoded (TINYGLTF_NO_STB_IMAGE)
            return save_embedded_texture(img.image.data(), img.image.size(), img.mimeType == "image/png" ? "png" : "jpg");
        return beside(fs::path(path).parent_path(), img.uri);
    } catch (const std::exception& e) {
        warnings.push_back(path + ": " + e.what() + " (drawn without it)");
        return "";
    }
}

// tinygltf decodes no image here; it keeps an image's bytes as they are.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*) {
    image->image.assign(bytes, bytes + size);
    return true;
}

glm::mat4 node_matrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = float(n.matrix[std::size_t(i)]);
        return m;
    }
    glm::mat4 m(1.0f);
    if (n.translation.size() == 3) m = glm::translate(m, glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4)
        m *= glm::mat4_cast(glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2])));
    if (n.scale.size() == 3) m = glm::scale(m, glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

void add_primitive(const std::string& path, const tinygltf::Model& model, const tinygltf::Primitive& prim,
                   const glm::mat4& transform, ImportedModel& imported) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
        ++imported.points_or_lines;
        return;
    }
    auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) return;
    const std::vector<float> p = read_accessor<float>(path, model, pos->second, 3);
    std::vector<float> n, t;
    if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) n = read_accessor<float>(path, model, it->second, 3);
    if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) t = read_accessor<float>(path, model, it->second, 2);
    const std::size_t count = p.size() / 3;
    Part part;
    part.mesh.vertices.resize(count);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    bool normals_ok = n.size() == p.size();
    for (std::size_t i = 0; i < count; ++i) {
        Vertex& v = part.mesh.vertices[i];
        v.position = glm::vec3(transform * glm::vec4(p[i * 3], p[i * 3 + 1], p[i * 3 + 2], 1.0f));
        if (normals_ok) {
            glm::vec3 nn = normal_matrix * glm::vec3(n[i * 3], n[i * 3 + 1], n[i * 3 + 2]);
            const float len = glm::length(nn);
            if (std::isfinite(len) && len > 0.0f) v.normal = nn / len;
            else normals_ok = false;
        }
        if (t.size() == count * 2) v.uv = {t[i * 2], 1.0f - t[i * 2 + 1]};  // glTF's v runs downwards
    }
    if (prim.indices >= 0) {
        const std::vector<std::uint32_t> idx = read_accessor<std::uint32_t>(path, model, prim.indices, 1);
        part.mesh.indices.assign(idx.begin(), idx.end() - std::ptrdiff_t(idx.size() % 3));
    } else {
        for (std::uint32_t i = 0; i + 2 < count; i += 3) part.mesh.indices.insert(part.mesh.indices.end(), {i, i + 1, i + 2});
    }
    if (prim.material >= 0 && std::size_t(prim.material) < model.materials.size()) {
        const tinygltf::Material& m = model.materials[std::size_t(prim.material)];
        const auto& base = m.pbrMetallicRoughness.baseColorFactor;
        if (base.size() >= 3) {
            const float c[3] = {float(base[0]), float(base[1]), float(base[2])};
            part.material.diffuse = reflectance(c, part.material.diffuse);
            part.material.ambient = part.material.diffuse;
        }
        if (m.emissiveFactor.size() == 3) {
            const float e[3] = {float(m.emissiveFactor[0]), float(m.emissiveFactor[1]), float(m.emissiveFactor[2])};
            part.material.emission = reflectance(e, part.material.emission);
        }
        part.texture = gltf_texture(path, model, m.pbrMetallicRoughness.baseColorTexture.index, imported.geometry.warnings);
        part.maps.emission = gltf_texture(path, model, m.emissiveTexture.index, imported.geometry.warnings);
        part.maps.normal = gltf_texture(path, model, m.normalTexture.index, imported.geometry.warnings);
    }
    imported.geometry.parts.push_back(std::move(part));
    imported.had_normals.push_back(normals_ok);
}

ImportedModel import_gltf(const std::string& path, const std::string& bytes) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keep_image_bytes, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string folder = fs::path(path).parent_path().string();
    const bool binary = lower_extension(path) == ".glb";
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                                         reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         unsigned(bytes.size()), folder)
                           : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), folder);
    if (!ok) throw GeometryError(path + ": cannot read model (" + one_line(err) + ")");
    std::size_t vertices = 0, meshes = 0;
    for (const auto& a : model.accessors) vertices += a.count;
    for (const auto& m : model.meshes) meshes += m.primitives.size();
    check_model_totals(path, meshes, vertices / 2, 0);  // positions and normals at least: the count at most halved
    ImportedModel imported;
    // The default scene's nodes (or every root), their transforms applied.
    std::vector<std::pair<int, glm::mat4>> todo;
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (std::size_t(scene) < model.scenes.size())
        for (int n : model.scenes[std::size_t(scene)].nodes) todo.push_back({n, glm::mat4(1.0f)});
    std::size_t visited = 0;
    while (!todo.empty()) {
        auto [n, parent] = todo.back();
        todo.pop_back();
        if (n < 0 || std::size_t(n) >= model.nodes.size() || ++visited > model.nodes.size() * 4 + 16)
            throw GeometryError(path + ": the node tree refers to a node the file does not have, or loops");
        const tinygltf::Node& node = model.nodes[std::size_t(n)];
        const glm::mat4 m = parent * node_matrix(node);
        if (node.mesh >= 0 && std::size_t(node.mesh) < model.meshes.size())
            for (const auto& prim : model.meshes[std::size_t(node.mesh)].primitives) add_primitive(path, model, prim, m, imported);
        for (int c : node.children) todo.push_back({c, m});
    }
    std::size_t triangles = 0;
    for (const Part& p : imported.geometry.parts) triangles += p.mesh.indices.size() / 3;
    check_model_totals(path, imported.geometry.parts.size(), 0, triangles);
    if (!warn.empty()) imported.geometry.warnings.push_back(path + ": " + one_line(warn));
    return imported;
}

ImportedModel import_bytes(const std::string& path, const std::string& bytes) {
    const std::string ext = lower_extension(path);
    if (ext == ".obj") return import_obj(path, bytes);
    if (ext == ".gltf" || ext == ".glb") return import_gltf(path, bytes);
    throw GeometryError(path + ": the browser build reads OBJ (with MTL) and glTF (.gltf, .glb) model files, not " +
                        (ext.empty() ? std::string("files without an extension") : ext));
}

}  // namespace

ImportedModel import_model_file(const std::string& path, const ModelOptions& options) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    if (options.progress) options.progress(path, 0.5f);
    return import_bytes(path, bytes);
}

ModelFormats model_formats() { return ModelFormats::ObjAndGltf; }

ImportedModel import_model_bytes(const std::string& name, std::span<const std::uint8_t> bytes, const ModelOptions&) {
    return import_bytes(name, std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace lightlab
