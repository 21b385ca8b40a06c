// Writing a file whole or not at all: the bytes go to a temporary file in
// the same folder (`.<name>.tmp-<pid>-<n>`), are flushed to disk (fsync),
// and the temporary is renamed over `path`. A reader, or a crash, sees the
// old file or the new one, never half of one; on any failure the old file
// is left as it was and the temporary is removed.
// Used by every file LightLab writes: scene save (scene_file_write.cpp), PNGs
// (image.cpp), embedded textures (embedded_texture.cpp) and the mesh cache
// (mesh_cache.cpp). See also tests/cpu/test_atomic_file.cpp.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace lightlab {

// what() is the reason alone ("No such file or directory"); callers add the
// path in their own words.
struct FileWriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws FileWriteError.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace lightlab
