// face_list.h - a triangulation as a list of oriented triangles.
//
// Text, one triangle per line: three vertex indices "a b c", 0-based, listed
// counter-clockwise as seen from outside (so every edge is used once in each
// direction). Blank lines and lines starting with '#' are ignored. The
// vertex count is the largest index + 1; every vertex must be used.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>
#include <array>

#include "triangulation.h"

namespace hexnode {

/// Build from oriented triangles. Throws InputError naming the face (its
/// 1-based position, or the line in `lines` when given) and the vertex or
/// edge at fault: a repeated vertex, an oriented edge used twice (inconsistent
/// orientation or a non-manifold edge), an edge used in one direction only
/// (a boundary), a vertex whose faces do not close into one fan (its link is
/// not one cycle), an unused vertex. Calls validate(). Cost: O(F log F).
Triangulation from_faces(const std::vector<std::array<int, 3>>& faces,
                         const std::vector<int>& lines = {});

/// Orient triangles consistently from their adjacency alone: each connected
/// set keeps the orientation of its first triangle, and every triangle
/// sharing an edge with an oriented one is turned to traverse that edge the
/// other way. Throws InputError naming the edge when that is impossible: an
/// edge in more than two triangles, or a non-orientable surface. Cost
/// O(F log F).
void orient_faces(std::vector<std::array<int, 3>>& faces);

/// Parse the text form above. Throws InputError naming the line.
Triangulation read_face_list(std::istream& in);
Triangulation parse_face_list(const std::string& text);

/// The text form: a comment line with n and the face count, then the
/// faces of t.faces().
std::string to_face_list(const Triangulation& t);

}  // namespace hexnode
