#include "reader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <istream>
#include <regex>

#include "error.h"
#include "face_list.h"
#include "graph6.h"

namespace hexnode {

Format parse_format(const std::string& name) {
    if (name == "auto") return Format::automatic;
    if (name == "planar_code" || name == "planar-code" || name == "pc") return Format::planar_code;
    if (name == "ascii") return Format::ascii;
    if (name == "graph6" || name == "g6") return Format::graph6;
    if (name == "faces") return Format::faces;
    if (name == "count") return Format::count;
    throw InputError("unknown format \"" + name + "\" (expected planar_code, ascii, graph6, faces or count)");
}

const char* format_name(Format f) {
    switch (f) {
        case Format::automatic: return "auto";
        case Format::planar_code: return "planar_code";
        case Format::ascii: return "ascii";
        case Format::graph6: return "graph6";
        case Format::faces: return "faces";
        case Format::count: return "count";
    }
    return "?";
}

namespace {

/// A graph6 line: every character in 63..126 (a trailing '\r' aside).
bool is_graph6_line(std::string s) {
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= 63 && c <= 126; });
}

/// Why the first record fits no format, naming each candidate's first
/// problem (the text formats) or the bytes (binary data).
std::string no_format_message(const std::string& line, long ln) {
    auto hex = [](const std::string& s) {
        std::string o;
        char b[4];
        for (size_t i = 0; i < s.size() && i < 8; ++i) {
            std::snprintf(b, sizeof b, "%02x", static_cast<unsigned char>(s[i]));
            o += (i ? " " : "") + std::string(b);
        }
        return o;
    };
    const bool binary = std::any_of(line.begin(), line.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 127 || (u < 32 && u != '\t' && u != '\r');
    });
    if (binary)
        return "the input is binary but not planar_code (no \">>planar_code<<\" header, and it does not start with a vertex count): "
               "its first bytes are " + hex(line) + (line.rfind("\x89PNG", 0) == 0 ? " (a PNG image)" : "") + "; use --format if it is planar_code";
    std::string g6;
    for (size_t i = 0; i < line.size(); ++i)
        if (line[i] != '\r' && (line[i] < 63 || line[i] > 126)) {
            g6 = "character '" + std::string(1, line[i]) + "' at column " + std::to_string(i + 1) + " is outside graph6's '?'..'~'";
            break;
        }
    const std::string shown = line.size() > 60 ? line.substr(0, 60) + "..." : line;
    return "line " + std::to_string(ln) + " (\"" + shown + "\") fits no triangulation format: not plantri ascii (a vertex count, a space and "
           "the neighbour letters, as in \"4 bcd,adc,abd,acb\"), not a face list (three vertex indices per line), not graph6 (" + g6 +
           "); name the format with --format to see that reader's own message";
}

}  // namespace

TriangulationReader::TriangulationReader(std::istream& in, Format f) : in_(in), format_(f) {
    if (format_ == Format::automatic) {
        int c = in_.peek();
        if (c == EOF) {
            format_ = Format::graph6;  // empty input: nothing to read
        } else if (c == '>') {
            // Header: planar_code or graph6.
            std::string head;
            std::streampos p = in_.tellg();
            for (int i = 0; i < 10 && in_.peek() != EOF; ++i) head += static_cast<char>(in_.get());
            in_.clear();
            in_.seekg(p);
            if (!in_) throw InputError("input starts with a header but cannot be rewound (use --format)");
            format_ = head.rfind(">>planar_c", 0) == 0 ? Format::planar_code : Format::graph6;
        } else if (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != ' ') {
            format_ = Format::planar_code;
        } else {
            // Peek a line without consuming: read it, then decide; keep it.
            std::streampos p = in_.tellg();
            std::string line, first;
            long ln = 0;
            while (std::getline(in_, line)) {
                ++ln;
                if (first.empty()) first = line;
                size_t q = line.find_first_not_of(" \t\r");
                if (q != std::string::npos && line[q] != '#') break;
            }
            in_.clear();
            in_.seekg(p);
            if (!in_) throw InputError("cannot detect the input format of a non-seekable stream (use --format)");
            // A hex mesh is not a triangulation: say what it is.
            if (first.rfind("# vtk DataFile", 0) == 0)
                throw InputError("this is a hex mesh (legacy VTK), not a triangulation: use hexnode scan");
            if (line.find("MeshVersionFormatted") != std::string::npos)
                throw InputError("this is a hex mesh (MEDIT .mesh), not a triangulation: use hexnode scan");
            static const std::regex ascii_re(R"(^\s*\d+ [a-z,]+\s*$)");
            static const std::regex faces_re(R"(^\s*-?\d+\s+-?\d+\s+-?\d+.*$)");
            if (std::regex_match(line, ascii_re)) format_ = Format::ascii;
            else if (std::regex_match(line, faces_re)) format_ = Format::faces;
            else if (is_graph6_line(line)) format_ = Format::graph6;
            else throw InputError(no_format_message(line, ln));
        }
    }
    if (format_ == Format::planar_code) pc_ = std::make_unique<PlanarCodeReader>(in_);
}

TriangulationReader::~TriangulationReader() = default;

std::optional<Triangulation> TriangulationReader::next() {
    if (done_) return std::nullopt;
    switch (format_) {
        case Format::planar_code: {
            auto t = pc_->next();
            where_ = "planar_code graph " + std::to_string(pc_->count());
            if (!t) done_ = true;
            return t;
        }
        case Format::faces: {
            done_ = true;
            where_ = "face list";
            return read_face_list(in_);
        }
        case Format::ascii:
        case Format::graph6: {
            std::string line;
            while (std::getline(in_, line)) {
                ++line_;
                if (!line.empty() && line.back() == '\r') line.pop_back();
                if (line.empty() || line[0] == '#') continue;
                if (format_ == Format::graph6 && line.rfind(">>graph6<<", 0) == 0) line = line.substr(10);
                where_ = "line " + std::to_string(line_);
                try {
                    return format_ == Format::ascii ? from_planar_ascii(line) : from_graph6(line);
                } catch (const InputError& e) {
                    throw InputError(where_ + ": " + e.what());
                }
            }
            done_ = true;
            return std::nullopt;
        }
        default: throw InputError(std::string("cannot read format ") + format_name(format_));
    }
}

std::string serialise(const Triangulation& t, Format f) {
    switch (f) {
        case Format::planar_code: {
            std::string s;
            append_planar_code(t, s);
            return s;
        }
        case Format::ascii: return to_planar_ascii(t) + "\n";
        case Format::graph6: return to_graph6(t) + "\n";
        case Format::faces: return to_face_list(t) + "\n";
        default: throw InputError(std::string("cannot write format ") + format_name(f));
    }
}

}  // namespace hexnode
