// Model loading through assimp.
#include "scene/model_loader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <system_error>

namespace lightlab {

namespace {

glm::vec3 color_of(const aiMaterial* m, const char* key, unsigned type, unsigned idx, glm::vec3 fallback) {
    aiColor3D c;
    if (m->Get(key, type, idx, c) == AI_SUCCESS) return {c.r, c.g, c.b};
    return fallback;
}

}  // namespace

ObjectGeometry load_model(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw GeometryError(path + ": cannot open: No such file or directory");
    if (std::filesystem::is_directory(path, ec)) throw GeometryError(path + ": is a directory");

    Assimp::Importer importer;
    // Keep points and lines out: the lab lights triangles.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* ai = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                  aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_FindDegenerates |
                  aiProcess_FindInvalidData | aiProcess_ValidateDataStructure);
    if (!ai || (ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !ai->mRootNode)
        throw GeometryError(path + ": cannot read model (" + importer.GetErrorString() + ")");

    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    ObjectGeometry out;
    for (unsigned mi = 0; mi < ai->mNumMeshes; ++mi) {
        const aiMesh* am = ai->mMeshes[mi];
        if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        Part part;
        part.mesh.vertices.resize(am->mNumVertices);
        for (unsigned v = 0; v < am->mNumVertices; ++v) {
            Vertex& vx = part.mesh.vertices[v];
            vx.position = {am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z};
            if (am->mNormals) {
                glm::vec3 n(am->mNormals[v].x, am->mNormals[v].y, am->mNormals[v].z);
                float len = glm::length(n);
                vx.normal = len > 0.0f ? n / len : glm::vec3(0, 1, 0);
            }
            if (am->mTextureCoords[0]) vx.uv = {am->mTextureCoords[0][v].x, am->mTextureCoords[0][v].y};
        }
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int k = 0; k < 3; ++k) part.mesh.indices.push_back(face.mIndices[k]);
        }
        if (part.mesh.indices.empty()) continue;
        if (am->mMaterialIndex < ai->mNumMaterials) {
            const aiMaterial* m = ai->mMaterials[am->mMaterialIndex];
            part.material.ambient = color_of(m, AI_MATKEY_COLOR_AMBIENT, part.material.ambient);
            part.material.diffuse = color_of(m, AI_MATKEY_COLOR_DIFFUSE, part.material.diffuse);
            part.material.specular = color_of(m, AI_MATKEY_COLOR_SPECULAR, part.material.specular);
            float ns = 0.0f;
            if (m->Get(AI_MATKEY_SHININESS, ns) == AI_SUCCESS && ns > 0.0f) part.material.shininess = ns;
            aiString tex;
            if (m->GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS && tex.length > 0)
                part.texture = (folder / tex.C_Str()).lexically_normal().string();
        }
        out.parts.push_back(std::move(part));
    }
    if (out.parts.empty()) throw GeometryError(path + ": no triangles in the file");
    return out;
}

}  // namespace lightlab
