"""Conversions between hexnode's (points, hexes) arrays and meshio.Mesh.

meshio's "hexahedron" cells use VTK's corner order, hexnode's too, so the
conversion reorders nothing.
"""


def to_meshio(points, hexes, point_data=None, cell_data=None):
    """A meshio.Mesh of the hexes.

    points: (V, 3) array; hexes: (H, 8) array of 0-based vertex numbers.
    point_data: {name: (V,) or (V, k) array}; cell_data: {name: (H,) or
    (H, k) array}, one value per hex (meshio keeps one block, the hexes).
    Raises ValueError for arrays of the wrong shape.
    """
    import meshio
    import numpy as _np

    points = _np.asarray(points, dtype=_np.float64)
    hexes = _np.asarray(hexes)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError("points must have shape (V, 3), not %s" % (points.shape,))
    if hexes.ndim != 2 or hexes.shape[1] != 8:
        raise ValueError("hexes must have shape (H, 8), not %s" % (hexes.shape,))
    point_data = dict(point_data or {})
    for name, values in point_data.items():
        if len(values) != len(points):
            raise ValueError("point data %r has %d values for %d points" % (name, len(values), len(points)))
    cells = {}
    for name, values in (cell_data or {}).items():
        if len(values) != len(hexes):
            raise ValueError("cell data %r has %d values for %d hexes" % (name, len(values), len(hexes)))
        cells[name] = [_np.asarray(values)]
    return meshio.Mesh(points, [("hexahedron", hexes)], point_data=point_data, cell_data=cells)


def from_meshio(mesh):
    """(points, hexes) of a meshio.Mesh's hexahedra.

    Every "hexahedron" block is kept, in order; other cells are dropped.
    Points with two coordinates get z = 0. Raises ValueError when the mesh
    has no hexahedron, naming the cell types it has.
    """
    import numpy as _np

    blocks = [block.data for block in mesh.cells if block.type == "hexahedron"]
    if not blocks:
        kinds = sorted({block.type for block in mesh.cells})
        raise ValueError("the mesh has no hexahedron cells (it has: %s)" % (", ".join(kinds) or "no cells"))
    points = _np.asarray(mesh.points, dtype=_np.float64)
    if points.ndim != 2 or points.shape[1] not in (2, 3):
        raise ValueError("the mesh's points have shape %s, not (V, 3)" % (points.shape,))
    if points.shape[1] == 2:
        points = _np.hstack([points, _np.zeros((len(points), 1))])
    return _np.ascontiguousarray(points), _np.ascontiguousarray(_np.concatenate(blocks), dtype=_np.int64)
