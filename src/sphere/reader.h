// reader.h - read and write streams of triangulations in any supported form.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "planar_code.h"
#include "triangulation.h"

namespace hexnode {

enum class Format { automatic, planar_code, ascii, graph6, faces, count };

/// "planar_code", "ascii", "graph6", "faces" (and "auto", "count") -> Format.
/// Throws InputError listing the accepted names.
Format parse_format(const std::string& name);
const char* format_name(Format f);

/// Streaming reader. Format::automatic looks at the first bytes: a
/// ">>planar_code" header or a control byte means binary planar_code, a line
/// "n abc,..." plantri ascii, a line of three integers a face list (the whole
/// stream is then one triangulation), anything else graph6 (one per line).
/// Every triangulation returned has passed validate(); anything else throws
/// InputError naming the record (ordinal and line or byte).
class TriangulationReader {
public:
    TriangulationReader(std::istream& in, Format f = Format::automatic);
    ~TriangulationReader();
    std::optional<Triangulation> next();
    Format format() const { return format_; }
    /// Where the last record came from, for messages ("line 3", "graph 7").
    std::string where() const { return where_; }

private:
    std::istream& in_;
    Format format_;
    std::unique_ptr<PlanarCodeReader> pc_;
    std::string where_;
    long line_ = 0;
    bool done_ = false;
};

/// Serialise one triangulation in the given form (planar_code without
/// header; ascii/graph6 lines end with '\n'; faces as to_face_list followed by
/// a blank line).
std::string serialise(const Triangulation& t, Format f);

}  // namespace hexnode
