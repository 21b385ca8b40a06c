// The interface's names in the student's text (see interface_names.hpp).
#include "exercise/interface_names.hpp"

#include <algorithm>
#include <regex>
#include <sstream>

namespace lightlab {

std::vector<Declaration> declarations(const std::string& text) {
    // One declaration per statement at the top level: `[layout(...)]
    // [flat|smooth|...] [precision] storage type name [= value | [n]] ;`.
    static const std::regex decl(
        R"((?:layout\s*\([^)]*\)\s*)?(?:(?:flat|smooth|noperspective|centroid|highp|mediump|lowp)\s+)*)"
        R"(\b(uniform|in|out)\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*(?:=|;|\[))");
    std::vector<Declaration> out;
    const std::string code = without_comments(text);
    int depth = 0, line = 1;
    std::size_t statement = 0;  // where the current top-level statement starts
    for (std::size_t i = 0; i <= code.size(); ++i) {
        const char c = i < code.size() ? code[i] : ';';
        if (c == '{') ++depth;
        if (c == '}') --depth, statement = i + 1;
        if (c != ';' || depth != 0) continue;
        const std::string s = code.substr(statement, i + 1 - statement);
        std::smatch m;
        if (std::regex_search(s, m, decl)) {
            const std::size_t at = statement + std::size_t(m.position(1));
            line = 1 + int(std::count(code.begin(), code.begin() + std::ptrdiff_t(at), '\n'));
            out.push_back({m[1].str(), m[2].str(), m[3].str(), line});
        }
        statement = i + 1;
    }
    return out;
}

std::string declared_name(const std::string& text, const std::string& storage, const std::vector<std::string>& names) {
    for (const Declaration& d : declarations(text))
        if (d.storage == storage && std::find(names.begin(), names.end(), d.name) != names.end()) return d.name;
    return {};
}

std::string rename_word(const std::string& text, const std::string& from, const std::string& to) {
    if (from == to || from.empty()) return text;
    return std::regex_replace(text, std::regex("\\b" + from + "\\b"), to);
}

std::string with_student_varyings(const std::string& solution_vertex, const std::string& student_fragment,
                                  const ExerciseInterface& interface) {
    std::string out = solution_vertex;
    for (const InterfaceVariable& v : interface.varyings) {
        const std::string theirs = declared_name(student_fragment, "in", v.names);
        const std::string ours = declared_name(solution_vertex, "out", v.names);
        if (!theirs.empty() && !ours.empty()) out = rename_word(out, ours, theirs);
    }
    return out;
}

std::string student_varying(const std::string& student_vertex, const std::string& sheet_name,
                            const ExerciseInterface& interface) {
    if (const InterfaceVariable* v = interface.find(interface.varyings, sheet_name)) {
        const std::string theirs = declared_name(student_vertex, "out", v->names);
        if (!theirs.empty()) return theirs;
    }
    return sheet_name;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::vector<ShaderMessage> unknown_names(const std::string& file, const std::string& text, bool vertex,
                                         const ExerciseInterface& interface, Language language) {
    const bool hu = language == Language::Hungarian;
    std::vector<ShaderMessage> out;
    for (const Declaration& d : declarations(text)) {
        if (d.name.rfind("gl_", 0) == 0) continue;
        // What LightLab sets or reads for this storage in this stage: a
        // vertex shader's inputs are the mesh's, a fragment shader's one
        // output is read; uniforms in either.
        // Varyings between the student's own two shaders are theirs to name
        // (a colour for Gouraud shading, say): not checked.
        const std::vector<InterfaceVariable>* list = nullptr;
        std::vector<InterfaceVariable> output{{{interface.output}, {"vec4"}, -1}};
        if (d.storage == "uniform") list = &interface.uniforms;
        else if (d.storage == "in" && vertex) list = &interface.inputs;
        else if (d.storage == "out" && !vertex) list = &output;
        else continue;
        if (interface.find(*list, d.name)) continue;
        // The nearest known name, if it is near: a typo or another course's spelling.
        std::string nearest;
        std::size_t best = std::max<std::size_t>(3, d.name.size() / 2) + 1;
        for (const InterfaceVariable& v : *list)
            for (const std::string& n : v.names)
                if (std::size_t e = edit_distance(d.name, n); e < best) best = e, nearest = n;
        const char* what = d.storage == "uniform" ? (hu ? "értékét a LightLab sosem állítja be" : "is never set by LightLab")
                           : d.storage == "in"
                               ? (hu ? "bemenetet a LightLab nem tölti fel (a mesh-nek nincs ilyen adata)"
                                     : "is never fed by LightLab (the mesh has no such data)")
                               : (hu ? "kimenetet a LightLab nem olvassa" : "is never read by LightLab");
        std::string message = "`" + d.name + "` " + what;
        if (!nearest.empty()) message += (hu ? ": talán `" : ": did you mean `") + nearest + "`?";
        out.push_back({file, d.line, message});
    }
    return out;
}

}  // namespace lightlab
