// vtk_mesh.cpp - see vtk_mesh.h.
//
// The .vtu reader scans the XML with a small scanner of its own (tags,
// attributes, comments, the text of a DataArray, the AppendedData block):
// the packages this project may use (README) include no XML parser, and a
// VTK file needs no more than this. Base64 is written here for the same
// reason; compression is zlib's.
#include "vtk_mesh.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "error.h"
#include "mesh_tokens.h"

namespace hexnode {

namespace {

using mesh_text::Tokens;
using Fail = std::function<void(const std::string&)>;  // throws

constexpr int kHexahedron = 12, kVoxel = 11;
constexpr size_t kBlock = 32768;  // zlib block size of a .vtu array, VTK's default

// ---------------------------------------------------------------------------
// Binary values.

/// Scalar types by their VTK XML names and sizes.
enum class Scalar { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

size_t size_of(Scalar s) {
    switch (s) {
        case Scalar::i8:
        case Scalar::u8: return 1;
        case Scalar::i16:
        case Scalar::u16: return 2;
        case Scalar::i32:
        case Scalar::u32:
        case Scalar::f32: return 4;
        default: return 8;
    }
}

std::optional<Scalar> xml_scalar(const std::string& name) {
    static const std::map<std::string, Scalar> names{{"Int8", Scalar::i8},     {"UInt8", Scalar::u8},   {"Int16", Scalar::i16},
                                                     {"UInt16", Scalar::u16},  {"Int32", Scalar::i32},  {"UInt32", Scalar::u32},
                                                     {"Int64", Scalar::i64},   {"UInt64", Scalar::u64}, {"Float32", Scalar::f32},
                                                     {"Float64", Scalar::f64}, {"Char", Scalar::i8},    {"UChar", Scalar::u8}};
    auto it = names.find(name);
    return it == names.end() ? std::nullopt : std::optional(it->second);
}

/// Legacy VTK's type names (POINTS, OFFSETS, FIELD arrays).
std::optional<Scalar> legacy_scalar(const std::string& name) {
    static const std::map<std::string, Scalar> names{
        {"char", Scalar::i8},           {"unsigned_char", Scalar::u8},   {"short", Scalar::i16},        {"unsigned_short", Scalar::u16},
        {"int", Scalar::i32},           {"unsigned_int", Scalar::u32},   {"long", Scalar::i64},         {"unsigned_long", Scalar::u64},
        {"vtktypeint64", Scalar::i64},  {"vtktypeuint64", Scalar::u64},  {"vtktypeint32", Scalar::i32}, {"vtktypeuint32", Scalar::u32},
        {"float", Scalar::f32},         {"double", Scalar::f64},         {"vtkIdType", Scalar::i64}};
    auto it = names.find(name);
    return it == names.end() ? std::nullopt : std::optional(it->second);
}

template <class T>
T load(const char* p, bool big) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (big == (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

template <class T>
void store(std::string& out, T v, bool big) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big == (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
    out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

double load_scalar(Scalar s, const char* p, bool big) {
    switch (s) {
        case Scalar::i8: return static_cast<int8_t>(*p);
        case Scalar::u8: return static_cast<uint8_t>(*p);
        case Scalar::i16: return load<int16_t>(p, big);
        case Scalar::u16: return load<uint16_t>(p, big);
        case Scalar::i32: return load<int32_t>(p, big);
        case Scalar::u32: return load<uint32_t>(p, big);
        case Scalar::i64: return static_cast<double>(load<int64_t>(p, big));
        case Scalar::u64: return static_cast<double>(load<uint64_t>(p, big));
        case Scalar::f32: return load<float>(p, big);
        case Scalar::f64: return load<double>(p, big);
    }
    return 0;
}

/// count values of type s from `bytes` (exactly count x size bytes).
std::vector<double> values_of(const std::string& bytes, Scalar s, size_t count, bool big) {
    std::vector<double> v(count);
    const size_t w = size_of(s);
    for (size_t i = 0; i < count; ++i) v[i] = load_scalar(s, bytes.data() + i * w, big);
    return v;
}

// ---------------------------------------------------------------------------
// Base64 (RFC 4648). The decoder skips whitespace and accepts padding in
// the middle of the text: VTK and meshio encode a compressed array's header
// and its blocks as two base64 texts, one after the other.

constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64_encode(const std::string& in) {
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4);
    for (size_t i = 0; i < in.size(); i += 3) {
        const size_t n = std::min<size_t>(3, in.size() - i);
        uint32_t v = 0;
        for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(in[i + k]) : 0u);
        for (size_t k = 0; k < 4; ++k) out.push_back(k <= n ? kBase64[(v >> (18 - 6 * k)) & 63] : '=');
    }
    return out;
}

/// Decodes text[begin, end); fail(offset of the bad character) for anything
/// but base64 characters, padding and whitespace.
std::string base64_decode(const std::string& text, size_t begin, size_t end, const std::function<void(size_t)>& fail) {
    static const auto table = [] {
        std::array<int8_t, 256> t{};
        t.fill(-1);
        for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(kBase64[i])] = static_cast<int8_t>(i);
        return t;
    }();
    std::string out;
    out.reserve((end - begin) / 4 * 3);
    uint32_t v = 0;
    int bits = 0;
    for (size_t i = begin; i < end; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '=') {  // the end of one encoded text: drop its partial bits
            v = 0, bits = 0;
            continue;
        }
        if (std::isspace(c)) continue;
        const int d = table[c];
        if (d < 0) fail(i);
        v = v << 6 | static_cast<uint32_t>(d);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<char>((v >> bits) & 0xff));
        }
    }
    return out;
}

// ---------------------------------------------------------------------------
// Hexahedra from VTK cells (both formats).

/// VTK's cells of dimension 0 to 2 (vertex, poly-vertex, line, poly-line,
/// triangle, strip, polygon, pixel, quad, and their quadratic forms): a
/// mesh's boundary faces, feature edges or marked points, not its volume.
bool lower_dimensional(long type) { return (type >= 1 && type <= 9) || (type >= 21 && type <= 23) || type == 28 || type == 30 || type == 36 || type == 37; }

/// Cells as VTK lays them out: cell i's corners are conn[start[i]] up to
/// conn[start[i + 1]], its type types[i] (flat: a million cells are three
/// arrays, not a million vectors).
struct CellList {
    std::vector<long> conn;
    std::vector<size_t> start{0};
    std::vector<long> types;
    size_t size() const { return start.size() - 1; }
};

/// m.hexes from the cells and their VTK types: see vtk_mesh.h.
void keep_hexahedra(CellList& cells, bool strict, const Fail& fail, HexMesh& m, const std::string& path) {
    long relabelled = 0, voxels = 0;
    std::string examples;  // the first volume cells dropped
    const long np = static_cast<long>(m.points.size());
    m.hexes.reserve(cells.size());
    for (size_t i = 0; i < cells.size(); ++i) {
        long* c = cells.conn.data() + cells.start[i];
        const size_t corners = cells.start[i + 1] - cells.start[i];
        long& type = cells.types[i];
        if (type == kVoxel && corners == 8) {
            // A voxel lists its corners x fastest, then y, then z: corners
            // 2 and 3, 6 and 7 swap.
            std::swap(c[2], c[3]);
            std::swap(c[6], c[7]);
            type = kHexahedron;
            ++voxels;
        }
        if (type != kHexahedron && corners == 8 && !strict) {
            // Some writers label hexahedra with another type; 8 corners
            // (not a voxel's, above) can only be a hexahedron.
            ++relabelled;
            type = kHexahedron;
        }
        if (type != kHexahedron) {
            if (strict) fail("cell " + std::to_string(i) + " has type " + std::to_string(type) + ", not 12 (hexahedron), and --strict is on");
            if (lower_dimensional(type)) continue;  // a boundary face, edge or point: not part of the volume
            if (m.ignored_cells < 3) examples += (examples.empty() ? "" : ", ") + std::string("cell ") + std::to_string(i) + " of type " + std::to_string(type);
            ++m.ignored_cells;
            continue;
        }
        if (corners != 8) fail("hexahedron " + std::to_string(i) + " has " + std::to_string(corners) + " corners");
        std::array<int, 8> h{};
        for (int k = 0; k < 8; ++k) {
            const long v = c[k];
            if (v < 0 || v >= np) fail("hex " + std::to_string(i) + ": corner index " + std::to_string(v) + " is outside 0.." + std::to_string(np - 1));
            h[static_cast<size_t>(k)] = static_cast<int>(v);
            for (int j = 0; j < k; ++j)
                if (h[static_cast<size_t>(j)] == h[static_cast<size_t>(k)]) fail("hex " + std::to_string(i) + ": corner " + std::to_string(v) + " is repeated");
        }
        m.hexes.push_back(h);
    }
    if (m.ignored_cells)
        m.warnings.push_back(path + ": ignored " + std::to_string(m.ignored_cells) + " volume cells that are not hexahedra (" + examples +
                             (m.ignored_cells > 3 ? ", ..." : "") + ")");
    if (voxels) m.warnings.push_back(path + ": read " + std::to_string(voxels) + " voxels (cell type 11) as hexahedra, in the voxel's corner order");
    if (relabelled)
        m.warnings.push_back(path + ": " + std::to_string(relabelled) +
                             " cells with 8 corners carry a cell type other than 12; read as hexahedra (VTK corner order)");
    if (m.hexes.empty()) fail("no hexahedra");
}

/// A whole number that fits a long, or fail naming it.
long index_of(double x, const std::string& what, const Fail& fail) {
    if (!(x == std::floor(x)) || std::abs(x) > 9e15) fail(what + " is not an integer index (" + std::to_string(x) + ")");
    return static_cast<long>(x);
}

/// Append `count` cells from VTK's offsets (count + 1 of them, from 0, or
/// count of them, the ends: both layouts occur) and connectivity, their
/// corners shifted by `base` (the points of the pieces before).
template <class Number>
void append_cells(CellList& cells, const std::vector<Number>& offsets, const std::vector<Number>& conn, size_t count, long base, const Fail& fail) {
    const bool with_zero = offsets.size() == count + 1;
    if (!with_zero && offsets.size() != count)
        fail(std::to_string(offsets.size()) + " offsets for " + std::to_string(count) + " cells");
    long at = with_zero ? index_of(static_cast<double>(offsets[0]), "offset 0", fail) : 0;
    for (size_t i = 0; i < count; ++i) {
        const long end = index_of(static_cast<double>(offsets[with_zero ? i + 1 : i]), "offset " + std::to_string(i), fail);
        if (end < at || end > static_cast<long>(conn.size()))
            fail("cell " + std::to_string(i) + "'s offset " + std::to_string(end) + " is outside " + std::to_string(at) + ".." + std::to_string(conn.size()));
        for (long k = at; k < end; ++k)
            cells.conn.push_back(base + index_of(static_cast<double>(conn[static_cast<size_t>(k)]), "a corner of cell " + std::to_string(i), fail));
        cells.start.push_back(cells.conn.size());
        at = end;
    }
}

// ---------------------------------------------------------------------------
// Writing.

void check_writable(const HexMesh& m, const MeshFields* fields) {
    for (size_t v = 0; v < m.points.size(); ++v)
        for (double x : m.points[v])
            if (!std::isfinite(x)) throw std::logic_error("refusing to write vertex " + std::to_string(v + m.first_index) + ": a coordinate is not finite");
    if (!fields) return;
    auto check = [](const std::vector<MeshField>& fs, size_t n, const char* what) {
        for (const auto& f : fs) {
            if (f.values.size() != n)
                throw std::logic_error("field " + f.name + " has " + std::to_string(f.values.size()) + " values for " + std::to_string(n) + " " + what);
            if (f.name.empty() || f.name.find_first_of(" \t\r\n\"'<>&") != std::string::npos)
                throw std::logic_error("field name \"" + f.name + "\" is empty or has whitespace, quotes or markup");
            for (double x : f.values)
                if (!std::isfinite(x) || (f.integer && x != std::floor(x)))
                    throw std::logic_error("field " + f.name + " has a value that is not a finite " + (f.integer ? "integer" : "number"));
        }
    };
    check(fields->point, m.points.size(), "points");
    check(fields->cell, m.hexes.size(), "hexes");
}

std::string one_line(const std::string& title) {
    std::string line = title;
    for (char& c : line)
        if (c == '\n' || c == '\r') c = ' ';
    return line;
}

void write_legacy_field(std::ostream& out, const MeshField& f, bool binary) {
    out << "SCALARS " << f.name << (f.integer ? " int" : " double") << " 1\nLOOKUP_TABLE default\n";
    if (binary) {
        std::string b;
        for (double x : f.values) f.integer ? store<int32_t>(b, static_cast<int32_t>(x), true) : store<double>(b, x, true);
        out << b << "\n";
        return;
    }
    for (double x : f.values) {
        if (f.integer) out << static_cast<long>(x) << "\n";
        else out << x << "\n";
    }
}

/// A .vtu DataArray's payload: the bytes, with their UInt64 header (and
/// zlib blocks when compressed), base64-encoded.
std::string vtu_binary(const std::string& data, bool compressed) {
    std::string header;
    if (!compressed) {
        store<uint64_t>(header, data.size(), false);
        return base64_encode(header + data);
    }
    const size_t blocks = (data.size() + kBlock - 1) / kBlock;
    std::string body;
    std::vector<uint64_t> sizes;
    for (size_t b = 0; b < blocks; ++b) {
        const size_t n = std::min(kBlock, data.size() - b * kBlock);
        uLongf len = compressBound(static_cast<uLong>(n));
        std::string z(len, '\0');
        if (compress2(reinterpret_cast<Bytef*>(z.data()), &len, reinterpret_cast<const Bytef*>(data.data() + b * kBlock), static_cast<uLong>(n),
                      Z_DEFAULT_COMPRESSION) != Z_OK)
            throw std::runtime_error("zlib could not compress a block");
        z.resize(len);
        sizes.push_back(len);
        body += z;
    }
    store<uint64_t>(header, blocks, false);
    store<uint64_t>(header, kBlock, false);
    store<uint64_t>(header, blocks ? data.size() - (blocks - 1) * kBlock : 0, false);
    for (uint64_t s : sizes) store<uint64_t>(header, s, false);
    return base64_encode(header) + base64_encode(body);
}

/// One DataArray: doubles (Float64), or integers as Int64 / UInt8.
void write_vtu_array(std::ostream& out, const std::string& attrs, const std::vector<double>& values, Scalar s, MeshEncoding e, int per_line) {
    const char* type = s == Scalar::f64 ? "Float64" : s == Scalar::i64 ? "Int64" : s == Scalar::i32 ? "Int32" : "UInt8";
    out << "        <DataArray type=\"" << type << "\" " << attrs << " format=\"" << (e == MeshEncoding::ascii ? "ascii" : "binary") << "\">\n";
    if (e == MeshEncoding::ascii) {
        for (size_t i = 0; i < values.size(); ++i) {
            if (i % static_cast<size_t>(per_line) == 0) out << "          ";
            if (s == Scalar::f64) out << values[i];
            else out << static_cast<long>(values[i]);
            out << ((i + 1) % static_cast<size_t>(per_line) == 0 || i + 1 == values.size() ? "\n" : " ");
        }
    } else {
        std::string data;
        for (double x : values) {
            if (s == Scalar::f64) store<double>(data, x, false);
            else if (s == Scalar::i64) store<int64_t>(data, static_cast<int64_t>(x), false);
            else if (s == Scalar::i32) store<int32_t>(data, static_cast<int32_t>(x), false);
            else data.push_back(static_cast<char>(static_cast<uint8_t>(x)));
        }
        out << "          " << vtu_binary(data, e == MeshEncoding::compressed) << "\n";
    }
    out << "        </DataArray>\n";
}

// ---------------------------------------------------------------------------
// The .vtu scanner.

struct Tag {
    std::string name;
    std::map<std::string, std::string> attr;
    bool closing = false, self_closing = false;
    size_t begin = 0, end = 0;  ///< '<' and one past '>'
    std::string get(const std::string& key, const std::string& dflt = "") const {
        auto it = attr.find(key);
        return it == attr.end() ? dflt : it->second;
    }
};

class VtuFile {
public:
    explicit VtuFile(const std::string& path) : path_(path) {
        std::ifstream in(path, std::ios::binary | std::ios::ate);
        if (!in) throw InputError("cannot open " + path);
        const std::streamoff size = in.tellg();
        if (size < 0) throw InputError("cannot read " + path);
        text_.resize(static_cast<size_t>(size));
        in.seekg(0);
        if (!in.read(text_.data(), size)) throw InputError("cannot read " + path);
    }
    const std::string& text() const { return text_; }

    [[noreturn]] void fail_at(size_t offset, const std::string& what) const {
        const long line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(std::min(offset, text_.size())), '\n');
        throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
    }
    [[noreturn]] void fail_byte(size_t offset, const std::string& what) const {
        throw InputError(path_ + ": byte " + std::to_string(offset) + ": " + what);
    }

    /// The next tag from pos (comments, declarations and text skipped), or
    /// none at the end.
    std::optional<Tag> next_tag(size_t& pos) const {
        for (;;) {
            pos = text_.find('<', pos);
            if (pos == std::string::npos) return std::nullopt;
            if (text_.compare(pos, 4, "<!--") == 0) {
                const size_t e = text_.find("-->", pos + 4);
                if (e == std::string::npos) fail_at(pos, "a comment that does not end");
                pos = e + 3;
                continue;
            }
            if (text_.compare(pos, 2, "<?") == 0 || text_.compare(pos, 2, "<!") == 0) {
                const size_t e = text_.find('>', pos);
                if (e == std::string::npos) fail_at(pos, "a declaration that does not end");
                pos = e + 1;
                continue;
            }
            return parse_tag(pos);
        }
    }

private:
    Tag parse_tag(size_t& pos) const {
        Tag t;
        t.begin = pos;
        size_t i = pos + 1;
        if (i < text_.size() && text_[i] == '/') t.closing = true, ++i;
        auto name_end = [&](size_t k) {
            while (k < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[k])) || text_[k] == '_' || text_[k] == ':' || text_[k] == '-')) ++k;
            return k;
        };
        size_t e = name_end(i);
        if (e == i) fail_at(pos, "a '<' that starts no tag");
        t.name = text_.substr(i, e - i);
        i = e;
        for (;;) {
            while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
            if (i >= text_.size()) fail_at(pos, "the tag <" + t.name + "> does not end");
            if (text_[i] == '>') break;
            if (text_.compare(i, 2, "/>") == 0) {
                t.self_closing = true;
                ++i;
                break;
            }
            e = name_end(i);
            if (e == i) fail_at(i, "unexpected '" + std::string(1, text_[i]) + "' in the tag <" + t.name + ">");
            const std::string key = text_.substr(i, e - i);
            i = e;
            while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
            if (i >= text_.size() || text_[i] != '=') fail_at(i, "attribute " + key + " of <" + t.name + "> has no value");
            ++i;
            while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
            if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\'')) fail_at(i, "attribute " + key + " of <" + t.name + "> is not quoted");
            const size_t q = text_.find(text_[i], i + 1);
            if (q == std::string::npos) fail_at(i, "attribute " + key + " of <" + t.name + "> does not end");
            t.attr[key] = text_.substr(i + 1, q - i - 1);
            i = q + 1;
        }
        t.end = i + 1;
        pos = t.end;
        return t;
    }

    std::string path_, text_;
};

/// A DataArray of a Piece, as found.
struct Array {
    std::string parent;   ///< Points, Cells, PointData, CellData, FieldData
    Tag tag;
    size_t text_begin = 0, text_end = 0;  ///< its inline text
};

struct Piece {
    size_t begin = 0;  ///< its tag, for messages
    long points = 0, cells = 0;
    std::vector<Array> arrays;
};

class VtuReader {
public:
    VtuReader(const std::string& path, bool strict) : path_(path), strict_(strict), f_(path) {}

    HexMesh read() {
        scan();
        HexMesh m;
        CellList cells;
        for (const Piece& p : pieces_) {
            const long base = static_cast<long>(m.points.size());
            const Array& pts = find(p, "Points", "", "the piece's Points");
            if (pts.tag.get("NumberOfComponents", "1") != "3") f_.fail_at(pts.tag.begin, "Points has " + pts.tag.get("NumberOfComponents", "1") + " components, not 3");
            const std::vector<double> xyz = decode(pts, static_cast<size_t>(p.points) * 3);
            m.points.reserve(m.points.size() + static_cast<size_t>(p.points));
            for (long i = 0; i < p.points; ++i) {
                std::array<double, 3> x{xyz[static_cast<size_t>(3 * i)], xyz[static_cast<size_t>(3 * i + 1)], xyz[static_cast<size_t>(3 * i + 2)]};
                for (double c : x)
                    if (!std::isfinite(c)) f_.fail_at(pts.tag.begin, "point " + std::to_string(base + i) + " has a coordinate that is not a finite number");
                m.points.push_back(x);
            }
            const Array& off = find(p, "Cells", "offsets", "the piece's cell offsets");
            const Array& con = find(p, "Cells", "connectivity", "the piece's cell connectivity");
            const Array& typ = find(p, "Cells", "types", "the piece's cell types");
            const std::vector<double> offsets = decode(off, static_cast<size_t>(p.cells));
            const size_t conn_size = offsets.empty() ? 0 : static_cast<size_t>(index_of(offsets.back(), "the last offset", fail(off)));
            append_cells(cells, offsets, decode(con, conn_size), static_cast<size_t>(p.cells), base, fail(off));
            for (double x : decode(typ, static_cast<size_t>(p.cells))) cells.types.push_back(index_of(x, "a cell type", fail(typ)));
        }
        const Array& first_cells = find(pieces_.front(), "Cells", "connectivity", "the piece's cell connectivity");
        keep_hexahedra(cells, strict_, fail(first_cells), m, path_);
        return m;
    }

private:
    Fail fail(const Array& a) const {
        return [this, &a](const std::string& w) { f_.fail_at(a.tag.begin, w); };
    }

    /// The VTKFile's attributes, the pieces and their arrays, the appended block.
    void scan() {
        size_t pos = 0;
        std::optional<Tag> t;
        while ((t = f_.next_tag(pos)) && t->name != "VTKFile") {
        }
        if (!t) f_.fail_at(0, "not a VTK XML file (no <VTKFile>)");
        if (t->get("type") != "UnstructuredGrid")
            f_.fail_at(t->begin, "a VTK XML file of type \"" + t->get("type") + "\", not UnstructuredGrid (.vtu)");
        const std::string order = t->get("byte_order", "LittleEndian");
        if (order != "LittleEndian" && order != "BigEndian") f_.fail_at(t->begin, "unknown byte_order \"" + order + "\"");
        big_ = order == "BigEndian";
        const std::string header = t->get("header_type", "UInt32");
        if (header != "UInt32" && header != "UInt64") f_.fail_at(t->begin, "unknown header_type \"" + header + "\"");
        header_ = header == "UInt64" ? Scalar::u64 : Scalar::u32;
        const std::string compressor = t->get("compressor");
        if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
            f_.fail_at(t->begin, "compressor " + compressor + " is not supported (only vtkZLibDataCompressor; write the file uncompressed or with zlib)");
        compressed_ = !compressor.empty();
        std::vector<std::string> open;  // the elements around pos
        while ((t = f_.next_tag(pos))) {
            if (t->name == "AppendedData") {
                appended_encoding_ = t->get("encoding", "raw");
                if (appended_encoding_ != "raw" && appended_encoding_ != "base64") f_.fail_at(t->begin, "unknown AppendedData encoding \"" + appended_encoding_ + "\"");
                const size_t u = f_.text().find('_', t->end);
                if (u == std::string::npos) f_.fail_at(t->begin, "AppendedData without its '_' mark");
                appended_ = u + 1;
                break;  // raw bytes follow: no more markup to read
            }
            if (t->closing) {
                if (!open.empty()) open.pop_back();
                continue;
            }
            if (t->name == "Piece") {
                Piece p;
                p.begin = t->begin;
                p.points = count(*t, "NumberOfPoints");
                p.cells = count(*t, "NumberOfCells");
                pieces_.push_back(p);
            } else if (t->name == "DataArray") {
                if (pieces_.empty() || open.empty()) f_.fail_at(t->begin, "a DataArray outside a Piece");
                Array a{open.back(), *t, t->end, t->end};
                if (!t->self_closing) {
                    // Its text ends at its first child (VTK writes
                    // InformationKey elements after the values) or its end.
                    const size_t e = f_.text().find('<', t->end);
                    if (e == std::string::npos) f_.fail_at(t->begin, "a DataArray that does not end");
                    a.text_end = e;
                    pos = e;
                }
                pieces_.back().arrays.push_back(a);
            }
            if (!t->self_closing) open.push_back(t->name);
        }
        if (pieces_.empty()) f_.fail_at(0, "no Piece");
    }

    long count(const Tag& t, const std::string& key) {
        const std::string v = t.get(key);
        char* end = nullptr;
        const long n = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end || n < 0 || n > 100000000) f_.fail_at(t.begin, "<Piece> " + key + "=\"" + v + "\" is not a count");
        return n;
    }

    const Array& find(const Piece& p, const std::string& parent, const std::string& name, const std::string& what) const {
        for (const Array& a : p.arrays)
            if (a.parent == parent && (name.empty() || a.tag.get("Name") == name)) return a;
        f_.fail_at(p.begin, "no DataArray for " + what);
    }

    /// The `count` values of array a, in any of its formats.
    std::vector<double> decode(const Array& a, size_t count) const {
        const auto s = xml_scalar(a.tag.get("type"));
        if (!s) f_.fail_at(a.tag.begin, "DataArray type \"" + a.tag.get("type") + "\" is not a VTK scalar type");
        const std::string format = a.tag.get("format", "ascii");
        if (format == "ascii") return ascii(a, count);
        std::string decoded;
        std::string_view bytes;
        size_t where = a.text_begin;  // for messages: where the encoded data starts
        if (format == "binary") {
            bytes = decoded = base64_decode(f_.text(), a.text_begin, a.text_end, [&](size_t i) { f_.fail_byte(i, "a character that is not base64"); });
        } else if (format == "appended") {
            if (!appended_) f_.fail_at(a.tag.begin, "an appended DataArray but no AppendedData");
            char* end = nullptr;
            const std::string o = a.tag.get("offset");
            const unsigned long long off = std::strtoull(o.c_str(), &end, 10);
            if (o.empty() || *end || *appended_ + off > f_.text().size()) f_.fail_at(a.tag.begin, "offset \"" + o + "\" is outside the AppendedData");
            where = *appended_ + static_cast<size_t>(off);
            if (appended_encoding_ == "raw") {
                bytes = std::string_view(f_.text()).substr(where);  // the payload below takes what it needs
            } else {
                size_t e = f_.text().find('<', where);
                if (e == std::string::npos) e = f_.text().size();
                bytes = decoded = base64_decode(f_.text(), where, e, [&](size_t i) { f_.fail_byte(i, "a character that is not base64"); });
            }
        } else {
            f_.fail_at(a.tag.begin, "unknown DataArray format \"" + format + "\"");
        }
        const std::string data = payload(bytes, where, a);
        const size_t need = count * size_of(*s);
        if (data.size() != need)
            f_.fail_byte(where, "DataArray " + a.tag.get("Name", a.parent) + " has " + std::to_string(data.size()) + " bytes, expected " +
                                    std::to_string(need) + " (" + std::to_string(count) + " values)");
        return values_of(data, *s, count, big_);
    }

    std::vector<double> ascii(const Array& a, size_t count) const {
        std::vector<double> v;
        v.reserve(count);
        const char* p = f_.text().c_str() + a.text_begin;
        const char* end = f_.text().c_str() + a.text_end;
        while (p < end) {
            while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
            if (p >= end) break;
            char* q = nullptr;
            const double x = std::strtod(p, &q);
            if (q == p || q > end) f_.fail_at(static_cast<size_t>(p - f_.text().c_str()), "expected a number in DataArray " + a.tag.get("Name", a.parent));
            v.push_back(x);
            p = q;
        }
        if (v.size() != count)
            f_.fail_at(a.tag.begin, "DataArray " + a.tag.get("Name", a.parent) + " has " + std::to_string(v.size()) + " values, expected " + std::to_string(count));
        return v;
    }

    /// The data of one binary array: after its header (a byte count), or
    /// its zlib blocks inflated.
    std::string payload(std::string_view bytes, size_t where, const Array& a) const {
        const size_t h = size_of(header_);
        auto header_at = [&](size_t i) -> uint64_t {
            if (bytes.size() < (i + 1) * h) f_.fail_byte(where, "DataArray " + a.tag.get("Name", a.parent) + " ends inside its header");
            return static_cast<uint64_t>(load_scalar(header_, bytes.data() + i * h, big_));
        };
        if (!compressed_) {
            const uint64_t n = header_at(0);
            if (bytes.size() - h < n)
                f_.fail_byte(where, "DataArray " + a.tag.get("Name", a.parent) + " says " + std::to_string(n) + " bytes, but " + std::to_string(bytes.size() - h) +
                                        " follow");
            return std::string(bytes.substr(h, static_cast<size_t>(n)));
        }
        const uint64_t blocks = header_at(0), block = header_at(1), last = header_at(2);
        if (blocks > bytes.size()) f_.fail_byte(where, "DataArray " + a.tag.get("Name", a.parent) + " has an absurd block count " + std::to_string(blocks));
        size_t at = (3 + static_cast<size_t>(blocks)) * h;
        header_at(2 + static_cast<size_t>(blocks));
        if (blocks && (block > (uint64_t{1} << 32) || last > block))
            f_.fail_byte(where, "DataArray " + a.tag.get("Name", a.parent) + " has blocks of " + std::to_string(block) + " bytes, the last " + std::to_string(last));
        const uint64_t total = blocks ? (blocks - 1) * block + (last ? last : block) : 0;
        if (total > (uint64_t{1} << 40)) f_.fail_byte(where, "DataArray " + a.tag.get("Name", a.parent) + " is absurdly large");
        std::string out(static_cast<size_t>(total), '\0');  // each block inflated in place
        for (uint64_t b = 0; b < blocks; ++b) {
            const uint64_t zsize = header_at(3 + static_cast<size_t>(b));
            const uint64_t size = b + 1 == blocks && last ? last : block;
            if (at + zsize > bytes.size())
                f_.fail_byte(where, "DataArray " + a.tag.get("Name", a.parent) + "'s block " + std::to_string(b) + " is cut short");
            uLongf len = static_cast<uLongf>(size);
            if (uncompress(reinterpret_cast<Bytef*>(out.data() + b * block), &len, reinterpret_cast<const Bytef*>(bytes.data() + at), static_cast<uLong>(zsize)) !=
                    Z_OK ||
                len != size)
                f_.fail_byte(where, "DataArray " + a.tag.get("Name", a.parent) + "'s block " + std::to_string(b) + " is not valid zlib data");
            at += static_cast<size_t>(zsize);
        }
        return out;
    }

    std::string path_;
    bool strict_;
    VtuFile f_;
    std::vector<Piece> pieces_;
    bool big_ = false, compressed_ = false;
    Scalar header_ = Scalar::u32;
    std::optional<size_t> appended_;
    std::string appended_encoding_;
};

// ---------------------------------------------------------------------------
// The legacy reader's data sections.

/// n values of a legacy section: text, or big-endian binary of type `type`.
std::vector<double> legacy_values(Tokens& tk, bool binary, const std::string& type, size_t n, const std::string& what) {
    const auto s = legacy_scalar(type);
    if (!s) tk.fail("unknown data type \"" + type + "\" of " + what);
    if (binary) return values_of(tk.raw(n * size_of(*s), what), *s, n, true);
    std::vector<double> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = tk.real("a value of " + what);
    return v;
}

std::vector<long> legacy_integers(Tokens& tk, bool binary, const std::string& type, size_t n, const std::string& what) {
    std::vector<long> v(n);
    if (!binary) {
        for (size_t i = 0; i < n; ++i) v[i] = tk.integer(what);
        return v;
    }
    // Decoded straight from the bytes (a million hexes' CELLS are 9 million
    // integers: no array of doubles on the way).
    const auto s = legacy_scalar(type);
    if (!s || *s == Scalar::f32 || *s == Scalar::f64) tk.fail("data type \"" + type + "\" of " + what + " is not an integer type");
    const std::string bytes = tk.raw(n * size_of(*s), what);
    const size_t w = size_of(*s);
    for (size_t i = 0; i < n; ++i) {
        const char* p = bytes.data() + i * w;
        switch (*s) {
            case Scalar::i32: v[i] = load<int32_t>(p, true); break;
            case Scalar::i64: v[i] = load<int64_t>(p, true); break;
            default: v[i] = static_cast<long>(load_scalar(*s, p, true));
        }
    }
    return v;
}

}  // namespace

MeshEncoding parse_mesh_encoding(const std::string& name) {
    if (name == "auto") return MeshEncoding::automatic;
    if (name == "ascii") return MeshEncoding::ascii;
    if (name == "binary") return MeshEncoding::binary;
    if (name == "zlib") return MeshEncoding::compressed;
    throw InputError("unknown encoding \"" + name + "\" (auto, ascii, binary or zlib)");
}

HexMesh read_vtk(const std::string& path, bool strict) {
    Tokens tk(path);
    HexMesh m;
    std::string t;
    int version = 0;  // the major file version: 5 has OFFSETS and CONNECTIVITY
    {
        std::ifstream in(path);
        std::string l1;
        std::getline(in, l1);
        if (l1.rfind("# vtk DataFile", 0) != 0) tk.fail("not a legacy VTK file (first line \"" + l1.substr(0, 40) + "\")");
        const size_t v = l1.find("Version");
        if (v != std::string::npos) version = std::atoi(l1.c_str() + v + 7);
    }
    while (tk.next(t) && t != "ASCII" && t != "BINARY") {
    }
    if (t != "ASCII" && t != "BINARY") tk.fail("no ASCII or BINARY keyword");
    const bool binary = t == "BINARY";
    if (tk.need("DATASET") != "DATASET" || tk.need("UNSTRUCTURED_GRID") != "UNSTRUCTURED_GRID") tk.fail("expected DATASET UNSTRUCTURED_GRID");
    CellList cells;
    while (tk.next(t)) {
        if (t == "POINTS") {
            const long n = tk.count("the point count", binary ? 12 : 6);  // "0 0 0\n"; three floats
            const std::string type = tk.need("the point type");
            if (n > 100000000) tk.fail("absurd point count " + std::to_string(n));
            m.points.resize(static_cast<size_t>(n));
            if (binary) {
                const auto s = legacy_scalar(type);
                if (!s) tk.fail("unknown data type \"" + type + "\" of POINTS");
                const std::string bytes = tk.raw(static_cast<size_t>(3 * n) * size_of(*s), "POINTS");
                for (long i = 0; i < n; ++i)
                    for (int k = 0; k < 3; ++k) {
                        const double c = load_scalar(*s, bytes.data() + static_cast<size_t>(3 * i + k) * size_of(*s), true);
                        if (!std::isfinite(c)) tk.fail("a coordinate of point " + std::to_string(i) + " is not a finite number");
                        m.points[static_cast<size_t>(i)][static_cast<size_t>(k)] = c;
                    }
            } else {
                for (long i = 0; i < n; ++i)
                    for (int k = 0; k < 3; ++k) m.points[static_cast<size_t>(i)][static_cast<size_t>(k)] = tk.real("a coordinate of point " + std::to_string(i));
            }
        } else if (t == "CELLS" && version >= 5) {
            // 5.x: CELLS <offsets> <connectivity size>, then both arrays.
            const long no = tk.count("the offset count", binary ? 4 : 2), nc = tk.count("the connectivity size", binary ? 4 : 2);
            if (no > 100000001 || nc > 1000000000) tk.fail("absurd CELLS header");
            if (tk.need("OFFSETS") != "OFFSETS") tk.fail("expected OFFSETS after CELLS in a version 5 file");
            const std::vector<long> off = legacy_integers(tk, binary, tk.need("the offsets' type"), static_cast<size_t>(no), "OFFSETS");
            if (tk.need("CONNECTIVITY") != "CONNECTIVITY") tk.fail("expected CONNECTIVITY after OFFSETS");
            const std::vector<long> conn = legacy_integers(tk, binary, tk.need("the connectivity's type"), static_cast<size_t>(nc), "CONNECTIVITY");
            cells = CellList();
            append_cells(cells, off, conn, no > 0 ? static_cast<size_t>(no - 1) : 0, 0, [&](const std::string& w) { tk.fail(w); });
        } else if (t == "CELLS") {
            const long n = tk.count("the cell count", 4);                      // "1 0\n"; one int
            const long size = tk.count("the cell list size", binary ? 4 : 2);  // one number and a space each
            if (n > 100000000 || size < n) tk.fail("absurd CELLS header");
            cells = CellList();
            cells.conn.reserve(static_cast<size_t>(size - n));
            cells.start.reserve(static_cast<size_t>(n + 1));
            if (binary) {
                const std::vector<long> list = legacy_integers(tk, true, "int", static_cast<size_t>(size), "CELLS");
                size_t at = 0;
                for (long i = 0; i < n; ++i) {
                    const long k = at < list.size() ? list[at++] : -1;
                    if (k < 1 || k > 1000 || at + static_cast<size_t>(k) > list.size())
                        tk.fail("cell " + std::to_string(i) + " has " + std::to_string(k) + " corners, or more than the CELLS list holds");
                    cells.conn.insert(cells.conn.end(), list.begin() + static_cast<long>(at), list.begin() + static_cast<long>(at) + k);
                    cells.start.push_back(cells.conn.size());
                    at += static_cast<size_t>(k);
                }
            } else {
                for (long i = 0; i < n; ++i) {
                    const long k = tk.integer("the corner count of cell " + std::to_string(i));
                    if (k < 1 || k > 1000) tk.fail("cell " + std::to_string(i) + " has " + std::to_string(k) + " corners");
                    for (long j = 0; j < k; ++j) cells.conn.push_back(tk.integer("a corner of cell " + std::to_string(i)));
                    cells.start.push_back(cells.conn.size());
                }
            }
        } else if (t == "CELL_TYPES") {
            const long n = tk.count("the cell type count", binary ? 4 : 2);
            if (n != static_cast<long>(cells.size())) tk.fail("CELL_TYPES " + std::to_string(n) + " but CELLS " + std::to_string(cells.size()));
            cells.types = legacy_integers(tk, binary, "int", static_cast<size_t>(n), "CELL_TYPES");
        } else if (t == "FIELD" && binary) {
            // Field data (before POINTS or among the attributes): skipped,
            // each array's binary block by its size.
            tk.need("the field's name");
            const long arrays = tk.count("the field's array count", 8);
            for (long a = 0; a < arrays; ++a) {
                const std::string name = tk.need("a field array's name");
                const long comps = tk.count("the components of " + name, 1), tuples = tk.count("the tuples of " + name, 1);
                const std::string type = tk.need("the type of " + name);
                if (comps > 1000 || tuples > 1000000000) tk.fail("absurd size of field array " + name);
                if (type == "string") tk.fail("field array " + name + " holds strings, which binary files cannot be read past");
                legacy_values(tk, true, type, static_cast<size_t>(comps * tuples), "field array " + name);
            }
        } else if (t == "CELL_DATA" || t == "POINT_DATA") {
            break;  // attributes are not needed
        }
    }
    if (cells.types.size() != cells.size()) tk.fail("missing CELL_TYPES");
    keep_hexahedra(cells, strict, [&](const std::string& w) { tk.fail(w); }, m, path);
    return m;
}

void write_vtk(const HexMesh& m, std::ostream& out, const std::string& title, MeshEncoding encoding, const MeshFields* fields) {
    check_writable(m, fields);
    if (encoding == MeshEncoding::compressed) throw InputError("legacy VTK (.vtk) has no compression: write .vtu for zlib, or use ascii or binary");
    const bool binary = encoding == MeshEncoding::binary;
    out << "# vtk DataFile Version 3.0\n" << one_line(title) << "\n" << (binary ? "BINARY" : "ASCII") << "\nDATASET UNSTRUCTURED_GRID\nPOINTS " << m.points.size()
        << " double\n";
    out.precision(17);
    if (binary) {
        std::string b;
        for (auto& p : m.points)
            for (double x : p) store<double>(b, x, true);
        out << b << "\nCELLS " << m.hexes.size() << " " << 9 * m.hexes.size() << "\n";
        b.clear();
        for (auto& h : m.hexes) {
            store<int32_t>(b, 8, true);
            for (int c : h) store<int32_t>(b, c, true);
        }
        out << b << "\nCELL_TYPES " << m.hexes.size() << "\n";
        b.clear();
        for (size_t i = 0; i < m.hexes.size(); ++i) store<int32_t>(b, kHexahedron, true);
        out << b << "\n";
    } else {
        for (auto& p : m.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
        out << "CELLS " << m.hexes.size() << " " << 9 * m.hexes.size() << "\n";
        for (auto& h : m.hexes) {
            out << 8;
            for (int c : h) out << " " << c;
            out << "\n";
        }
        out << "CELL_TYPES " << m.hexes.size() << "\n";
        for (size_t i = 0; i < m.hexes.size(); ++i) out << "12\n";
    }
    if (!fields) return;
    if (!fields->cell.empty()) {
        out << "CELL_DATA " << m.hexes.size() << "\n";
        for (const auto& f : fields->cell) write_legacy_field(out, f, binary);
    }
    if (!fields->point.empty()) {
        out << "POINT_DATA " << m.points.size() << "\n";
        for (const auto& f : fields->point) write_legacy_field(out, f, binary);
    }
}

HexMesh read_vtu(const std::string& path, bool strict) {
    if (std::error_code ec; std::filesystem::is_directory(path, ec)) throw InputError(path + " is a directory, not a mesh file");
    return VtuReader(path, strict).read();
}

void write_vtu(const HexMesh& m, std::ostream& out, const std::string& title, MeshEncoding encoding, const MeshFields* fields) {
    check_writable(m, fields);
    if (encoding == MeshEncoding::automatic) encoding = MeshEncoding::compressed;
    std::string comment = one_line(title);
    for (size_t p; (p = comment.find("--")) != std::string::npos;) comment.replace(p, 2, "- -");
    out << "<?xml version=\"1.0\"?>\n<!-- " << comment << " -->\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\""
        << (encoding == MeshEncoding::compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\""
        << m.points.size() << "\" NumberOfCells=\"" << m.hexes.size() << "\">\n";
    out.precision(17);
    auto data = [&](const char* element, const std::vector<MeshField>& fs) {
        if (fs.empty()) return;
        out << "      <" << element << ">\n";
        for (const auto& f : fs) write_vtu_array(out, "Name=\"" + f.name + "\"", f.values, f.integer ? Scalar::i32 : Scalar::f64, encoding, 6);
        out << "      </" << element << ">\n";
    };
    if (fields) data("PointData", fields->point), data("CellData", fields->cell);
    std::vector<double> v;
    v.reserve(3 * m.points.size());
    for (auto& p : m.points) v.insert(v.end(), p.begin(), p.end());
    out << "      <Points>\n";
    write_vtu_array(out, "Name=\"Points\" NumberOfComponents=\"3\"", v, Scalar::f64, encoding, 3);
    out << "      </Points>\n      <Cells>\n";
    v.clear();
    for (auto& h : m.hexes) v.insert(v.end(), h.begin(), h.end());
    write_vtu_array(out, "Name=\"connectivity\"", v, Scalar::i64, encoding, 8);
    v.clear();
    for (size_t i = 1; i <= m.hexes.size(); ++i) v.push_back(static_cast<double>(8 * i));
    write_vtu_array(out, "Name=\"offsets\"", v, Scalar::i64, encoding, 8);
    write_vtu_array(out, "Name=\"types\"", std::vector<double>(m.hexes.size(), kHexahedron), Scalar::u8, encoding, 16);
    out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace hexnode
