// Model files (OBJ/MTL, glTF, PLY, STL, ... whatever assimp reads) into Parts.
#pragma once

#include "scene/geometry.hpp"

#include <string>

namespace lightlab {

// Load every mesh of the file with node transforms applied and the file's
// materials (Ka, Kd, Ks, Ns, diffuse texture). Missing normals are generated.
// Throws GeometryError "<path>: <problem>".
ObjectGeometry load_model(const std::string& path);

}  // namespace lightlab
