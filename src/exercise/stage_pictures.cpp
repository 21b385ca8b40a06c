// The pictures a check judges (see stage_pictures.hpp).
#include "exercise/stage_pictures.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

PictureKind picture_kind(const ExerciseStep& step) {
    switch (step.stage) {
        case StepStage::Vertex: return step.output == StageOutput::Normal ? PictureKind::Normal : PictureKind::Position;
        case StepStage::Fragment: return PictureKind::Fragment;
        case StepStage::Together: return PictureKind::Together;
    }
    return PictureKind::Fragment;
}

const char* picture_kind_name(PictureKind kind) {
    switch (kind) {
        case PictureKind::Position: return "position";
        case PictureKind::Normal: return "normal";
        case PictureKind::Fragment: return "fragment";
        case PictureKind::Together: return "together";
    }
    return "fragment";
}

bool picture_kind_from_name(const std::string& name, PictureKind& kind) {
    for (PictureKind k : {PictureKind::Position, PictureKind::Normal, PictureKind::Fragment, PictureKind::Together})
        if (name == picture_kind_name(k)) {
            kind = k;
            return true;
        }
    return false;
}

std::vector<PictureKey> pictures_needed(const Exercise& exercise) {
    std::vector<PictureKey> out;
    for (const ExerciseStep& step : exercise.steps)
        for (std::size_t s : step.scenes) {
            const PictureKey key{picture_kind(step), s};
            if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
        }
    return out;
}

const Image* Pictures::find(PictureKind kind, std::size_t scene) const {
    auto it = images.find({kind, scene});
    return it == images.end() ? nullptr : &it->second;
}

Box output_box(const Scene& scene, const std::vector<ObjectGeometry>& geometry) {
    Box box;
    for (std::size_t o = 0; o < scene.objects.size() && o < geometry.size(); ++o) {
        const glm::mat4 world = scene.objects[o].transform.world();
        for (const Part& part : geometry[o].parts)
            for (const Vertex& v : part.mesh.vertices) box.add(glm::vec3(world * glm::vec4(v.position, 1.0f)));
    }
    if (box.empty()) return Box{glm::vec3(-1.0f), glm::vec3(1.0f)};
    // Grown, and never flat: a plane's box has no height, and the picture
    // must still tell a point lifted off it.
    const glm::vec3 size = box.hi - box.lo;
    const float pad = std::max(0.01f * std::max({size.x, size.y, size.z}), 1e-3f);
    box.lo -= glm::max(glm::vec3(pad), 0.5f * (glm::vec3(4.0f * pad) - size));
    box.hi += glm::max(glm::vec3(pad), 0.5f * (glm::vec3(4.0f * pad) - size));
    return box;
}

glm::vec3 encode_output(PictureKind kind, const glm::vec3& value, const Box& box) {
    if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z)) return glm::vec3(0.0f);
    if (kind == PictureKind::Normal) {
        const float length = glm::length(value);
        if (!(length > 1e-12f)) return glm::vec3(0.0f);
        return glm::clamp(value / length * 0.5f + 0.5f, 0.0f, 1.0f);
    }
    return glm::clamp((value - box.lo) / (box.hi - box.lo), 0.0f, 1.0f);
}

Image output_picture(PictureKind kind, const std::vector<glm::vec3>& values, int width, int height, const Box& box) {
    Image out(width, height, 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * width + x;
            const glm::vec3 c = i < values.size() ? encode_output(kind, values[i], box) : glm::vec3(0.0f);
            std::uint8_t* o = out.at(x, y);
            for (int k = 0; k < 3; ++k) o[k] = std::uint8_t(std::lround(c[k] * 255.0f));
        }
    return out;
}

}  // namespace lightlab
