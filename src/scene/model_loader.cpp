// load_model and load_model_from_memory, for every build: the checks before
// the import, the import itself (this build's backend, model_import.hpp),
// the clean-up after it.
#include "scene/model_loader.hpp"

#include "scene/model_import.hpp"

#include <string_view>

namespace lightlab {

ObjectGeometry load_model(const std::string& path, const ModelOptions& options, ModelStats* stats) {
    return guarded(path, stats, [&](ModelStats& s) {
        throw_if_cancelled(path, options);
        check_file(path);
        check_declared_counts(path);
        return clean_up(path, options, import_model_file(path, options), s);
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
        return clean_up(name, options, import_model_bytes(name, bytes, options), s);
    });
}

}  // namespace lightlab
