"""hexnode: the singular nodes of hexahedral meshes, from Python.

The library of the hexnode command line (docs/python.md): sphere
triangulations of node types (Triangulation, enumerate, types), their
decomposition recipes (CertificateDb, recipe), and hex meshes as numpy arrays
(read_mesh, write_mesh, scan, annotate, quality, decompose, optimize), with meshio
conversions (to_meshio, from_meshio) for every format meshio reads.

    import hexnode
    ico = hexnode.types("(0,0,12)")[0]
    print(ico.key, ico.automorphisms)          # K~{ACoJwDYHa@... 120
    print(hexnode.recipe(ico)["text"])

Meshes are (points, hexes): points a (V, 3) float64 array, hexes an (H, 8)
integer array of 0-based vertex numbers in VTK's corner order. Bad input
raises ValueError with the library's message; Ctrl-C interrupts the long
calls.
"""

import os as _os

# The compiled module: beside this file when installed (cmake --install),
# else in a build folder: $HEXNODE_BUILD, or build/ next to this package in
# the repository.
_here = _os.path.dirname(_os.path.abspath(__file__))
_root = _os.path.dirname(_here)
for _build in (_os.environ.get("HEXNODE_BUILD"), _os.path.join(_root, "build")):
    if _build:
        _candidate = _os.path.join(_build, "python", "hexnode")
        if _os.path.isdir(_candidate) and _candidate not in __path__:
            __path__.append(_candidate)
try:
    from . import _core
except ImportError as _error:  # pragma: no cover - a message for a missing build
    raise ImportError(
        "hexnode's compiled module (_core) was not found beside "
        + _here
        + " nor in a build folder (HEXNODE_BUILD, or build/ in the repository): build it with "
        "`cmake -S . -B build && cmake --build build` (README, Quick start)"
    ) from _error

# The repository's committed database, the default of scan, recipe and
# decompose (as the command line's --db default), when it is there.
_database = _os.path.join(_root, "results", "certificates-n12.sqlite")
_core._default_database = _database if _os.path.isfile(_database) else None

from ._core import (  # noqa: E402
    CertificateDb,
    annotate,
    Triangulation,
    __version__,
    commit,
    decompose,
    enumerate,
    local_mesh,
    optimize,
    parse_signature,
    quality,
    read_mesh,
    recipe,
    scan,
    types,
    write_mesh,
)
from ._meshio import from_meshio, to_meshio  # noqa: E402

__all__ = [
    "CertificateDb",
    "annotate",
    "Triangulation",
    "__version__",
    "commit",
    "decompose",
    "enumerate",
    "from_meshio",
    "local_mesh",
    "optimize",
    "parse_signature",
    "quality",
    "read_mesh",
    "recipe",
    "scan",
    "to_meshio",
    "types",
    "write_mesh",
]
