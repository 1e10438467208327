// mesh_picture.h - a hex mesh rendered as an SVG picture: its boundary
// quads seen from a fixed oblique direction, shaded, translucent in front,
// and its singular edges through them, coloured by valence as the drawings
// colour degrees (drawing.h: 3 red, 5 green, 6 and more blue), nodes black.
// For the small meshes a viewer would otherwise need ParaView for: the
// atlas's local meshes, local-mesh --picture.
#pragma once

#include <string>

#include "hex_mesh.h"

namespace hexnode {

struct MeshPictureOptions {
    double size = 360;        ///< picture width and height in px
    double azimuth = 35;      ///< view direction, degrees about z
    double elevation = 25;    ///< and above the xy-plane
    std::string caption;      ///< drawn on top, may be empty
};

/// A standalone SVG document of m, o.size x (o.size + 24) px: back faces
/// first, then the singular edges and nodes, then the front faces over them
/// (fill-opacity 0.45), each group painted far to near. Deterministic (the
/// same mesh gives the same bytes). Throws InputError for a mesh without
/// hexes or with a face in more than two hexes. Cost O(hexes log hexes).
std::string svg_mesh_picture(const HexMesh& m, const MeshPictureOptions& o = {});

}  // namespace hexnode
