#include <catch2/catch.hpp>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>


#include "error.h"
#include "fixtures.h"
#include "local_mesh.h"
#include "mesh_format.h"
#include "mesh_scan.h"
#include "vtk_mesh.h"

using namespace hexnode;

namespace {

/// The (0,3,6) star: 14 hexes, coordinates with every digit used.
HexMesh star() { return local_mesh(fixtures::from(fixtures::triaugmented_prism())); }

std::string write_file(const std::string& dir, const std::string& name, const std::string& bytes) {
    const std::string path = dir + "/" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

std::string written(const HexMesh& m, const std::string& ext, MeshEncoding e, const MeshFields* fields = nullptr) {
    std::ostringstream out;
    write_hex_mesh(m, "m" + ext, out, MeshWriteOptions{"a title\nwith -- two lines", e, fields});
    return out.str();
}

/// Little-endian bytes of a value (the .vtu files built by hand below).
template <class T>
std::string le(T v) {
    std::string s(sizeof(T), '\0');
    std::memcpy(s.data(), &v, sizeof(T));
    if (std::endian::native == std::endian::big) std::reverse(s.begin(), s.end());
    return s;
}

/// One unit cube, as a .vtu with the given arrays' markup.
std::string cube_vtu(const std::string& vtkfile_attrs, const std::string& points, const std::string& cells, const std::string& appended = "") {
    return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" " + vtkfile_attrs + ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n" +
           "<Points>\n" + points + "</Points>\n<Cells>\n" + cells + "</Cells>\n</Piece>\n</UnstructuredGrid>\n" + appended + "</VTKFile>\n";
}

const char* const kCubePoints = "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1";
const std::string kAsciiCells =
    "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>\n"
    "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray>\n";
const std::string kAsciiPoints = std::string("<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">") + kCubePoints + "</DataArray>\n";

}  // namespace

TEST_CASE("vtk_mesh: every encoding of .vtk and .vtu reads back exactly", "[vtk_mesh]") {
    const HexMesh m = star();
    const std::string dir = fixtures::temp_dir();
    struct Case {
        const char* ext;
        MeshEncoding e;
    };
    for (const Case c : {Case{".vtk", MeshEncoding::ascii}, Case{".vtk", MeshEncoding::binary}, Case{".vtu", MeshEncoding::ascii},
                         Case{".vtu", MeshEncoding::binary}, Case{".vtu", MeshEncoding::compressed}, Case{".vtu", MeshEncoding::automatic}}) {
        INFO(c.ext << " encoding " << static_cast<int>(c.e));
        const std::string path = write_file(dir, std::string("m") + c.ext, written(m, c.ext, c.e));
        const HexMesh back = read_hex_mesh(path, true);
        CHECK(back.hexes == m.hexes);
        CHECK(back.points == m.points);  // binary doubles, or 17 digits: exact
        CHECK(back.warnings.empty());
    }
    // The defaults: ASCII legacy files (diffable), zlib-compressed .vtu.
    CHECK(written(m, ".vtk", MeshEncoding::automatic) == written(m, ".vtk", MeshEncoding::ascii));
    CHECK(written(m, ".vtu", MeshEncoding::automatic).find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
    CHECK(written(m, ".vtk", MeshEncoding::binary).find("\nBINARY\n") != std::string::npos);
    // The title is one line, and no "--" ends the XML comment early.
    CHECK(written(m, ".vtu", MeshEncoding::ascii).find("<!-- a title with - - two lines -->") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("vtk_mesh: point and cell data are written as ParaView reads them", "[vtk_mesh]") {
    const HexMesh m = star();
    MeshFields f;
    f.cell.push_back({"scaled_jacobian", std::vector<double>(m.hexes.size(), 0.5), false});
    f.point.push_back({"node_type", std::vector<double>(m.points.size(), 0.0), true});
    f.point[0].values[0] = 3;
    const std::string vtk = written(m, ".vtk", MeshEncoding::ascii, &f);
    CHECK(vtk.find("CELL_DATA 14\nSCALARS scaled_jacobian double 1\nLOOKUP_TABLE default\n0.5\n") != std::string::npos);
    CHECK(vtk.find("POINT_DATA " + std::to_string(m.points.size()) + "\nSCALARS node_type int 1\nLOOKUP_TABLE default\n3\n0\n") != std::string::npos);
    const std::string vtu = written(m, ".vtu", MeshEncoding::ascii, &f);
    CHECK(vtu.find("<PointData>\n        <DataArray type=\"Int32\" Name=\"node_type\" format=\"ascii\">\n          3 0 0") != std::string::npos);
    CHECK(vtu.find("<CellData>\n        <DataArray type=\"Float64\" Name=\"scaled_jacobian\" format=\"ascii\">") != std::string::npos);
    // Files with data still read back (the data is skipped), in every encoding.
    const std::string dir = fixtures::temp_dir();
    for (auto e : {MeshEncoding::ascii, MeshEncoding::binary})
        CHECK(read_hex_mesh(write_file(dir, "f.vtk", written(m, ".vtk", e, &f))).hexes == m.hexes);
    for (auto e : {MeshEncoding::ascii, MeshEncoding::binary, MeshEncoding::compressed})
        CHECK(read_hex_mesh(write_file(dir, "f.vtu", written(m, ".vtu", e, &f))).hexes == m.hexes);
    std::filesystem::remove_all(dir);
    // Data the writer must refuse, before writing anything.
    MeshFields bad = f;
    bad.cell[0].values.pop_back();
    std::ostringstream out;
    CHECK_THROWS_WITH(write_vtk(m, out, "t", MeshEncoding::ascii, &bad), "field scaled_jacobian has 13 values for 14 hexes");
    CHECK(out.str().empty());
    bad = f;
    bad.point[0].values[1] = 0.5;
    CHECK_THROWS_WITH(write_vtu(m, out, "t", MeshEncoding::ascii, &bad), "field node_type has a value that is not a finite integer");
    bad = f;
    bad.cell[0].name = "scaled Jacobian";
    CHECK_THROWS_WITH(write_vtu(m, out, "t", MeshEncoding::ascii, &bad), Catch::Contains("has whitespace"));
    CHECK(out.str().empty());
    // Formats without data, and encodings a format does not have, are refused by name.
    CHECK_THROWS_WITH(write_hex_mesh(m, "x.mesh", out, MeshWriteOptions{"t", MeshEncoding::automatic, &f}),
                      "x.mesh: MEDIT files carry no point or cell data here (write .vtk or .vtu)");
    CHECK_THROWS_WITH(write_hex_mesh(m, "x.vtk", out, MeshWriteOptions{"t", MeshEncoding::compressed, nullptr}),
                      "x.vtk: VTK files are written ascii, binary, not zlib");
    CHECK_THROWS_WITH(write_hex_mesh(m, "x.msh", out, MeshWriteOptions{"t", MeshEncoding::binary, nullptr}), "x.msh: Gmsh files are written ascii, not binary");
    CHECK(out.str().empty());
    CHECK(parse_mesh_encoding("zlib") == MeshEncoding::compressed);
    CHECK_THROWS_WITH(parse_mesh_encoding("lz4"), "unknown encoding \"lz4\" (auto, ascii, binary or zlib)");
}

TEST_CASE("vtk_mesh: files laid out as VTK, ParaView and meshio write them", "[vtk_mesh]") {
    const std::string dir = fixtures::temp_dir();
    // XML: VTK's InformationKey children after an array's values, UInt32
    // headers, appended raw data with a header per array.
    const std::string info = "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">" + std::string(kCubePoints) +
                             "\n<InformationKey name=\"L2_NORM_RANGE\" location=\"vtkDataArray\" length=\"2\"><Value index=\"0\">0</Value>"
                             "</InformationKey></DataArray>\n";
    HexMesh m = read_vtu(write_file(dir, "info.vtu", cube_vtu("version=\"0.1\" byte_order=\"LittleEndian\"", info, kAsciiCells)));
    CHECK(m.points.size() == 8);
    CHECK(m.points[6] == std::array<double, 3>{1, 1, 1});
    CHECK(m.hexes == std::vector<std::array<int, 8>>{{0, 1, 2, 3, 4, 5, 6, 7}});
    std::string raw, conn;
    for (int v = 0; v < 8; ++v) conn += le<int64_t>(v);
    std::string pts;
    for (double x : {0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0., 0., 0., 1., 1., 0., 1., 1., 1., 1., 0., 1., 1.}) pts += le<double>(x);
    const size_t o_conn = 4 + pts.size(), o_off = o_conn + 4 + conn.size(), o_types = o_off + 4 + 8;
    raw = le<uint32_t>(static_cast<uint32_t>(pts.size())) + pts + le<uint32_t>(static_cast<uint32_t>(conn.size())) + conn + le<uint32_t>(8) +
          le<int64_t>(8) + le<uint32_t>(1) + std::string(1, '\x0c');
    const std::string appended_cells = "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"" + std::to_string(o_conn) +
                                       "\"/>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"" + std::to_string(o_off) +
                                       "\"/>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" + std::to_string(o_types) + "\"/>\n";
    m = read_vtu(write_file(dir, "raw.vtu",
                            cube_vtu("version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\"",
                                     "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/>\n", appended_cells,
                                     "<AppendedData encoding=\"raw\">\n_" + raw + "\n</AppendedData>\n")));
    CHECK(m.points[6] == std::array<double, 3>{1, 1, 1});
    CHECK(m.hexes == std::vector<std::array<int, 8>>{{0, 1, 2, 3, 4, 5, 6, 7}});
    // Legacy 5.1 (OFFSETS and CONNECTIVITY), as VTK 9 writes it, ASCII.
    m = read_vtk(write_file(dir, "v51.vtk",
                            std::string("# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n") + kCubePoints +
                                "\nMETADATA\nINFORMATION 0\n\nCELLS 2 8\nOFFSETS vtktypeint64\n0 8\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\n"
                                "CELL_TYPES 1\n12\n"));
    CHECK(m.hexes == std::vector<std::array<int, 8>>{{0, 1, 2, 3, 4, 5, 6, 7}});
    // Legacy binary: big-endian, a FIELD block before POINTS.
    auto be = [](auto v) {
        std::string s = le(v);
        std::reverse(s.begin(), s.end());
        return s;
    };
    std::string bin = "# vtk DataFile Version 3.0\nbinary\nBINARY\nDATASET UNSTRUCTURED_GRID\nFIELD FieldData 1\nTIME 1 1 double\n" + be(2.5) +
                      "\nPOINTS 8 float\n";
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 1.f, 0.f, 1.f, 1.f, 1.f, 1.f, 0.f, 1.f, 1.f}) bin += be(x);
    bin += "\nCELLS 1 9\n" + be(int32_t{8});
    for (int32_t v = 0; v < 8; ++v) bin += be(v);
    bin += "\nCELL_TYPES 1\n" + be(int32_t{12}) + "\nCELL_DATA 1\nSCALARS q float 1\nLOOKUP_TABLE default\n" + be(0.5f) + "\n";
    m = read_vtk(write_file(dir, "bin.vtk", bin));
    CHECK(m.points[5] == std::array<double, 3>{1, 0, 1});
    CHECK(m.hexes == std::vector<std::array<int, 8>>{{0, 1, 2, 3, 4, 5, 6, 7}});
    std::filesystem::remove_all(dir);
}

TEST_CASE("vtk_mesh: bad files are named with the line or byte and refused", "[vtk_mesh]") {
    const std::string dir = fixtures::temp_dir();
    // The reader's message on `text` written to `name`, or "(accepted)".
    auto error_of = [&](HexMesh (*read)(const std::string&, bool), const std::string& name, const std::string& text) {
        try {
            read(write_file(dir, name, text), false);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    auto vtu_error = [&](const std::string& text) { return error_of(read_vtu, "bad.vtu", text); };
    const std::string head = "version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"";
    auto base64 = [](const std::string& bytes) {  // the test's own encoder (the library's is not public)
        static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (size_t i = 0; i < bytes.size(); i += 3) {
            uint32_t v = 0;
            const size_t n = std::min<size_t>(3, bytes.size() - i);
            for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
            for (size_t k = 0; k < 4; ++k) out += k <= n ? t[(v >> (18 - 6 * k)) & 63] : '=';
        }
        return out;
    };
    CHECK(vtu_error("<VTKFile type=\"PolyData\">") == dir + "/bad.vtu:1: a VTK XML file of type \"PolyData\", not UnstructuredGrid (.vtu)");
    CHECK(vtu_error("just text") == dir + "/bad.vtu:1: not a VTK XML file (no <VTKFile>)");
    CHECK(vtu_error(cube_vtu("compressor=\"vtkLZ4DataCompressor\"", kAsciiPoints, kAsciiCells)) ==
          dir + "/bad.vtu:2: compressor vtkLZ4DataCompressor is not supported (only vtkZLibDataCompressor; write the file uncompressed or with zlib)");
    CHECK(vtu_error(cube_vtu(head, kAsciiPoints, "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n")) ==
          dir + "/bad.vtu:4: no DataArray for the piece's cell connectivity");
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float32\" NumberOfComponents=\"2\" format=\"ascii\">0 0</DataArray>\n", kAsciiCells)) ==
          dir + "/bad.vtu:6: Points has 2 components, not 3");
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1</DataArray>\n", kAsciiCells)) ==
          dir + "/bad.vtu:6: DataArray Points has 4 values, expected 24");
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float7\" NumberOfComponents=\"3\" format=\"ascii\">0</DataArray>\n", kAsciiCells)) ==
          dir + "/bad.vtu:6: DataArray type \"Float7\" is not a VTK scalar type");
    CHECK(vtu_error(cube_vtu(head, kAsciiPoints,
                             "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 9</DataArray>\n" + kAsciiCells.substr(kAsciiCells.find("<DataArray type=\"Int32\" Name=\"offsets\"")))) ==
          dir + "/bad.vtu:9: hex 0: corner index 9 is outside 0..7");
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">AAA*</DataArray>\n", kAsciiCells))
              .find("a character that is not base64") != std::string::npos);
    // Binary data cut short: a header that promises more than follows.
    const std::string short_points = base64(le<uint64_t>(192) + std::string(16, '\0'));
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" + short_points + "</DataArray>\n", kAsciiCells))
              .find("DataArray Points says 192 bytes, but 16 follow") != std::string::npos);
    // A zlib block that is not zlib data.
    const std::string zhead = head + " compressor=\"vtkZLibDataCompressor\"";
    const std::string bad_block = base64(le<uint64_t>(1) + le<uint64_t>(192) + le<uint64_t>(192) + le<uint64_t>(4)) + base64("nope");
    CHECK(vtu_error(cube_vtu(zhead, "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" + bad_block + "</DataArray>\n", kAsciiCells))
              .find("DataArray Points's block 0 is not valid zlib data") != std::string::npos);
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/>\n", kAsciiCells)) ==
          dir + "/bad.vtu:6: an appended DataArray but no AppendedData");
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"hex\">00</DataArray>\n", kAsciiCells)) ==
          dir + "/bad.vtu:6: unknown DataArray format \"hex\"");
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 nan</DataArray>\n",
                             kAsciiCells)) == dir + "/bad.vtu:6: point 7 has a coordinate that is not a finite number");
    CHECK(vtu_error(cube_vtu(head, "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\" " + std::string(kCubePoints) + "</DataArray>\n", kAsciiCells))
              .find("of <DataArray> has no value") != std::string::npos);
    // Legacy files.
    auto vtk_error = [&](const std::string& text) { return error_of(read_vtk, "bad.vtk", text); };
    const std::string bin_head = "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n";
    CHECK(vtk_error(bin_head + std::string(40, '\0')) == dir + "/bad.vtk:5: the point count is 8, but only 40 bytes are left in the file");
    CHECK(vtk_error(bin_head + std::string(100, '\0')) == dir + "/bad.vtk:5: the file ends inside the binary data of POINTS (byte 78: 100 of 192 bytes)");
    CHECK(vtk_error("# vtk DataFile Version 3.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 quad\n" + std::string(192, '\0')) ==
          dir + "/bad.vtk:5: unknown data type \"quad\" of POINTS");
    CHECK(vtk_error("# vtk DataFile Version 3.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nFIELD f 1\nnames 1 1 string\nabc\n") ==
          dir + "/bad.vtk:6: field array names holds strings, which binary files cannot be read past");
    CHECK(vtk_error("# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n" + std::string(kCubePoints) +
                    "\nCELLS 2 8\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\n") == dir + "/bad.vtk:8: expected OFFSETS after CELLS in a version 5 file");
    CHECK(vtk_error("# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n" + std::string(kCubePoints) +
                    "\nCELLS 2 8\nOFFSETS vtktypeint64\n0 9\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\n") == dir + "/bad.vtk:11: cell 0's offset 9 is outside 0..8");
    std::filesystem::remove_all(dir);
}

TEST_CASE("vtk_mesh: every shared mesh is the same mesh, with the same nodes, through every new encoding", "[vtk_mesh][shared]") {
    const auto files = fixtures::shared_mesh_files_or_skip();
    if (files.empty()) return;
    const std::string dir = fixtures::temp_dir();
    for (const std::string& path : files) {
        INFO(path);
        HexMesh m = read_hex_mesh(path);
        m.first_index = 0;
        m.warnings.clear();
        const auto nodes = scan_hex_mesh(m, "", nullptr)["nodes"];
        for (const auto& [ext, e] : {std::pair{".vtk", MeshEncoding::binary}, std::pair{".vtu", MeshEncoding::ascii}, std::pair{".vtu", MeshEncoding::binary},
                                     std::pair{".vtu", MeshEncoding::compressed}}) {
            INFO(ext << " " << static_cast<int>(e));
            const HexMesh r = read_hex_mesh(write_file(dir, std::string("m") + ext, written(m, ext, e)));
            CHECK(r.points == m.points);
            CHECK(r.hexes == m.hexes);
            CHECK(scan_hex_mesh(r, "", nullptr)["nodes"] == nodes);
        }
    }
    CHECK(files.size() >= 14);
    std::filesystem::remove_all(dir);
}
