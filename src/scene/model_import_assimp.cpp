// The desktop's model import: assimp, its result copied into our types
// (scene/model_import.hpp), in the importer process unless the options say
// otherwise (scene/importer_process.hpp); the browser's is
// scene/model_loader_web.cpp.
#include "scene/embedded_texture.hpp"
#include "scene/importer_process.hpp"
#include "scene/model_import.hpp"

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/texture.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <new>
#include <string_view>

namespace lightlab {

namespace {


glm::vec3 color_of(const aiMaterial* m, const char* key, unsigned type, unsigned idx, glm::vec3 fallback) {
    aiColor3D c;
    if (m->Get(key, type, idx, c) != AI_SUCCESS) return fallback;
    return reflectance({c.r, c.g, c.b}, fallback);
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
    std::size_t vertices = 0, faces = 0;
    for (unsigned mi = 0; mi < ai->mNumMeshes; ++mi) {
        vertices += ai->mMeshes[mi]->mNumVertices;
        faces += ai->mMeshes[mi]->mNumFaces;
    }
    check_model_totals(path, ai->mNumMeshes, vertices, faces);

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
            if (m->Get(AI_MATKEY_SHININESS, ns) == AI_SUCCESS) part.material.shininess = shininess_or(ns, part.material.shininess);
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

}  // namespace

ImportedModel import_model_file(const std::string& path, const ModelOptions& options) {
    return options.isolate_importer ? import_in_importer_process(path, options) : import_with_assimp(path, options);
}

ImportedModel import_model_bytes(const std::string& name, std::span<const std::uint8_t> bytes,
                                 const ModelOptions& options) {
    return import_with_assimp(name, options, bytes);
}

ModelFormats model_formats() { return ModelFormats::Assimp; }

void run_model_importer(const std::string& path, bool report_progress) {
    serve_model_import(kImporterResultFd, path, report_progress,
                       [&](const ModelOptions& options) { return import_with_assimp(path, options); });
}

}  // namespace lightlab
