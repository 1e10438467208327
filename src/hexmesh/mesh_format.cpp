#include "mesh_format.h"

#include <algorithm>
#include <cctype>

#include "error.h"
#include "gmsh_mesh.h"
#include "ovm_mesh.h"

namespace hexnode {

const std::vector<MeshFormat>& mesh_formats() {
    static const std::vector<MeshFormat> formats{
        {"VTK", ".vtk", 0, read_vtk,
         [](const HexMesh& m, std::ostream& out, const MeshWriteOptions& o) {
             write_vtk(m, out, o.title, o.encoding == MeshEncoding::automatic ? MeshEncoding::ascii : o.encoding, o.fields);
         },
         "ascii, binary", true},
        {"VTK XML", ".vtu", 0, read_vtu,
         [](const HexMesh& m, std::ostream& out, const MeshWriteOptions& o) { write_vtu(m, out, o.title, o.encoding, o.fields); }, "zlib, binary, ascii",
         true},
        {"MEDIT", ".mesh", 1, read_medit, [](const HexMesh& m, std::ostream& out, const MeshWriteOptions& o) { write_medit(m, out, o.title); }, "ascii",
         false},
        {"Gmsh", ".msh", 1, read_gmsh, [](const HexMesh& m, std::ostream& out, const MeshWriteOptions& o) { write_gmsh(m, out, o.title); }, "ascii", false},
        {"OpenVolumeMesh", ".ovm", 0, read_ovm, [](const HexMesh& m, std::ostream& out, const MeshWriteOptions& o) { write_ovm(m, out, o.title); }, "ascii",
         false},
    };
    return formats;
}

const MeshFormat* mesh_format_of(const std::string& path) {
    std::string lower = path;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const auto& f : mesh_formats()) {
        const std::string e = f.extension;
        if (lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0) return &f;
    }
    return nullptr;
}

std::string mesh_extensions() {
    std::string s;
    const auto& f = mesh_formats();
    for (size_t i = 0; i < f.size(); ++i) s += std::string(i == 0 ? "" : i + 1 == f.size() ? " or " : ", ") + f[i].extension;
    return s;
}

std::string mesh_extensions_text() { return "expected " + mesh_extensions(); }

HexMesh read_hex_mesh(const std::string& path, bool strict, bool drop_cells) {
    const MeshFormat* f = mesh_format_of(path);
    if (!f) throw InputError(path + ": unknown mesh format (" + mesh_extensions_text() + ")");
    HexMesh m = f->read(path, strict);
    if (m.ignored_cells && !drop_cells) {
        std::string which;  // the reader's warning, without the path
        for (const auto& w : m.warnings)
            if (w.find(" ignored ") != std::string::npos) which = w.substr(w.find(": ignored ") + 2);
        throw InputError(path + ": " + std::to_string(m.ignored_cells) + " volume cells are not hexahedra (" + which +
                         "): hexnode reads hex meshes, and dropping them changes the part; --drop-cells reads the hexahedra alone");
    }
    return m;
}

void write_hex_mesh(const HexMesh& m, const std::string& path, std::ostream& out, const std::string& title) {
    write_hex_mesh(m, path, out, MeshWriteOptions{title});
}

void write_hex_mesh(const HexMesh& m, const std::string& path, std::ostream& out, const MeshWriteOptions& o) {
    const MeshFormat* f = mesh_format_of(path);
    if (!f) throw InputError(path + ": unknown mesh format (" + mesh_extensions_text() + ")");
    if (o.fields && !o.fields->empty() && !f->fields)
        throw InputError(path + ": " + f->name + " files carry no point or cell data here (write .vtk or .vtu)");
    if (o.encoding != MeshEncoding::automatic) {
        static const char* const names[] = {"auto", "ascii", "binary", "zlib"};
        const std::string e = names[static_cast<int>(o.encoding)];
        const std::string list = std::string(", ") + f->encodings + ",";
        if (list.find(", " + e + ",") == std::string::npos)
            throw InputError(path + ": " + f->name + " files are written " + f->encodings + ", not " + e);
    }
    f->write(m, out, o);
}

}  // namespace hexnode
