"""The Python module (hexnode/): every function, with exact values.

Run by ctest (test "python"), or by hand from the repository root:
    python3 -m pytest -q tests/python
The module is looked for in build/ (HEXNODE_BUILD names another build).
Tests on ../shared/meshes say that they were skipped where it is absent.
"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
import warnings

import numpy as np
import pytest

import hexnode

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("HEXNODE_BUILD") or os.path.join(ROOT, "build")
CLI = os.path.join(BUILD, "hexnode")
DB = os.path.join(ROOT, "results", "certificates-n12.sqlite")
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "meshes"))

needs_shared = pytest.mark.skipif(not os.path.isdir(SHARED), reason="skipped: ../shared/meshes is absent")

TETRAHEDRON = [(0, 1, 2), (0, 2, 3), (0, 3, 1), (1, 3, 2)]
ICOSAHEDRON_KEY = "K}iWBDRIol@r"
ICOSAHEDRON_RECIPE = [
    "(0,0,12) = (0,2,8,1) +6 (0,4,4,1)",
    "  (0,2,8,1) = (0,4,4,1) +6 (0,4,4,2)",
    "    (0,4,4,1) = (0,4,4) +4 (0,5,2)",
    "      (0,4,4) = (0,5,2) +4 (0,5,2)",
    "        (0,5,2) curve, valence 5",
    "        (0,5,2) curve, valence 5",
    "      (0,5,2) curve, valence 5",
    "    (0,4,4,2) = (0,4,4) +4 (0,4,4)",
    "      (0,4,4) = (0,5,2) +4 (0,5,2)",
    "        (0,5,2) curve, valence 5",
    "        (0,5,2) curve, valence 5",
    "      (0,4,4) = (0,5,2) +4 (0,5,2)",
    "        (0,5,2) curve, valence 5",
    "        (0,5,2) curve, valence 5",
    "  (0,4,4,1) = (0,4,4) +4 (0,5,2)",
    "    (0,4,4) = (0,5,2) +4 (0,5,2)",
    "      (0,5,2) curve, valence 5",
    "      (0,5,2) curve, valence 5",
    "    (0,5,2) curve, valence 5",
]


def cli(*args):
    """stdout of build/hexnode with these arguments (it must exit 0)."""
    return subprocess.run([CLI, *args], check=True, capture_output=True, text=True, cwd=ROOT).stdout


def grid(n, jitter=0.0, seed=1):
    """An n x n x n grid of unit cubes (VTK corner order), its interior
    vertices moved by up to `jitter` in each coordinate."""
    r = np.arange(n + 1, dtype=float)
    z, y, x = np.meshgrid(r, r, r, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)

    def v(i, j, k):
        return (k * (n + 1) + j) * (n + 1) + i

    hexes = [
        [v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k), v(i, j + 1, k), v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1), v(i, j + 1, k + 1)]
        for k in range(n)
        for j in range(n)
        for i in range(n)
    ]
    if jitter:
        rng = np.random.default_rng(seed)
        inner = np.all((points > 0) & (points < n), axis=1)
        points[inner] += rng.uniform(-jitter, jitter, (int(inner.sum()), 3))
    return points, np.array(hexes)


# --- the module --------------------------------------------------------------


def test_version_is_the_projects():
    cmake = open(os.path.join(ROOT, "CMakeLists.txt")).read()
    assert hexnode.__version__ == re.search(r"project\(hexnode VERSION ([0-9.]+)", cmake).group(1)
    assert cli("--version").split() == [hexnode.__version__, "(" + hexnode.commit + ")"]


# --- triangulations ------------------------------------------------------------


def test_tetrahedron_from_faces():
    t = hexnode.Triangulation(TETRAHEDRON)
    t.validate()
    assert (t.n, t.num_edges, t.num_faces) == (4, 6, 4)
    assert t.signature == (4, 0, 0)
    assert t.signature_text == "(4,0,0)"
    assert t.kind == "node"
    assert t.automorphisms == 24
    assert list(t.degrees) == [3, 3, 3, 3]
    assert t.faces().shape == (4, 3) and t.faces().dtype == np.int32
    assert hexnode.Triangulation(t.faces()) == t


def test_icosahedron_key_signature_class_and_group():
    (ico,) = hexnode.types("(0,0,12)")
    assert ico.key == ICOSAHEDRON_KEY
    assert ico.signature == (0, 0, 12)
    assert ico.kind == "node" and ico.class_text == "node"
    assert ico.automorphisms == 120
    assert repr(ico) == "Triangulation(n=12, signature=(0,0,12))"


def test_classes_of_the_octahedron_and_a_bipyramid():
    (octa,) = hexnode.types("(0,6,0)")
    assert octa.kind == "regular" and octa.class_text == "regular"
    (bipyramid,) = hexnode.types("(0,5,2)")
    assert bipyramid.kind == "curve" and bipyramid.class_text == "curve(5)"


def test_bad_faces_raise_value_error_naming_the_problem():
    with pytest.raises(ValueError, match="boundary|one direction"):
        hexnode.Triangulation(TETRAHEDRON[:3])
    with pytest.raises(ValueError):
        hexnode.Triangulation([(0, 0, 1)])


def test_planar_code_round_trip():
    ico = hexnode.types("(0,0,12)")[0]
    data = ico.planar_code()
    assert data.startswith(b">>planar_code<<")
    (back,) = hexnode.Triangulation.from_planar_code(data)
    assert back == ico and back.key == ICOSAHEDRON_KEY
    assert hexnode.Triangulation.from_rotation(ico.rotation()) == ico
    with pytest.raises(ValueError):
        hexnode.Triangulation.from_planar_code(b">>planar_code<<\x05\x02")


def test_split_of_the_icosahedron_along_a_five_cycle():
    ico = hexnode.types("(0,0,12)")[0]
    five = ico.cycles(5, 5)
    assert len(five) == 60  # vertex links excluded
    t1, t2 = ico.split(five[0])
    t1.validate()
    t2.validate()
    assert t1.n + t2.n == ico.n + 5 + 2
    assert sorted([t1.signature_text, t2.signature_text]) == ["(0,1,10,2)", "(2,2,2)"]
    with pytest.raises(ValueError):
        ico.split([0, 1])


def test_enumerate_counts_are_oeis_a000109():
    counts = {}
    for t in hexnode.enumerate(10):
        counts[t.n] = counts.get(t.n, 0) + 1
    assert counts == {4: 1, 5: 1, 6: 2, 7: 5, 8: 14, 9: 50, 10: 233}


def test_enumerate_with_a_valence_bound_gives_the_papers_eight_nodes():
    types = list(hexnode.enumerate(12, max_degree=5))
    assert len(types) == 11
    nodes = sorted(t.signature_text for t in types if t.kind == "node")
    assert nodes == ["(0,0,12)", "(0,2,8)", "(0,3,6)", "(0,4,4)", "(1,3,3)", "(2,0,6)", "(2,2,2)", "(4,0,0)"]


def test_enumerate_stops_when_dropped_and_refuses_bad_bounds():
    it = hexnode.enumerate(16)
    first = next(it)
    assert first.signature == (4, 0, 0)
    start = time.monotonic()
    del it  # the worker stops at its next type instead of generating n <= 16
    assert time.monotonic() - start < 10
    with pytest.raises(ValueError, match="max_n"):
        hexnode.enumerate(100)
    with pytest.raises(ValueError):
        hexnode.types("(1,0,0)")
    assert hexnode.parse_signature("(0, 2, 8, 1)") == (0, 2, 8, 1)


# --- certificates --------------------------------------------------------------


def test_query_prints_what_the_command_line_prints():
    db = hexnode.CertificateDb(DB)
    (q,) = db.query("(0,0,12)")
    assert q["key"] == ICOSAHEDRON_KEY and q["tree_size"] == 9 and q["aut"] == 120
    assert q["split"]["k"] == 6
    assert q["text"] == cli("query", "(0,0,12)", "--db", DB)
    assert q["text"].splitlines()[2:] == ["  " + line for line in ICOSAHEDRON_RECIPE]
    assert db.query(hexnode.types("(0,0,12)")[0])[0]["key"] == ICOSAHEDRON_KEY
    assert json.loads(cli("query", "(0,0,12)", "--db", DB, "--json"))[0] == {k: v for k, v in q.items() if k not in ("text", "aut")}


def test_query_of_a_missing_signature_says_why():
    db = hexnode.CertificateDb(DB)
    with pytest.raises(ValueError, match="Euler"):
        db.query("(1,0,0)")
    with pytest.raises(ValueError, match="does not exist"):
        hexnode.CertificateDb("/nonexistent/hexnode.sqlite")


def test_recipe_from_the_database_and_on_the_fly():
    ico = hexnode.types("(0,0,12)")[0]
    stored = hexnode.recipe(ico)
    assert stored["lines"] == ICOSAHEDRON_RECIPE
    assert stored["splits"] == 9 and stored["depth"] == 4
    assert stored["leaf_valences"] == [5] * 10
    assert stored["tree"]["k"] == 6 and stored["tree"]["left"]["signature"] == "(0,2,8,1)"
    assert hexnode.CertificateDb(DB).recipe(hexnode.types("(0,0,12)")[0])["lines"] == ICOSAHEDRON_RECIPE
    assert hexnode.CertificateDb(DB).count_types() == 9150
    fly = hexnode.recipe(hexnode.types("(2,2,2)")[0], db=None)
    assert fly["source"] == "on the fly" and fly["splits"] == 1


# --- hex meshes ----------------------------------------------------------------


def test_scan_and_quality_of_a_grid():
    points, hexes = grid(3)
    report = hexnode.scan(points, hexes)
    assert (report["hexes"], report["vertices"], len(report["nodes"])) == (27, 64, 0)
    q = hexnode.quality(points, hexes)
    assert q["min"] == 1.0 and q["inverted"] == 0 and q["histogram"][9] == 27
    assert q["per_hex"].shape == (27,) and q["per_hex"].dtype == np.float64


def test_bad_meshes_raise_value_error():
    points, hexes = grid(1)
    with pytest.raises(ValueError, match=r"shape \(H, 8\)"):
        hexnode.scan(points, hexes[:, :6])
    bad = hexes.copy()
    bad[0, 3] = 99
    with pytest.raises(ValueError, match="hex 0 corner 3 is vertex 99"):
        hexnode.quality(points, bad)
    nan = points.copy()
    nan[2, 1] = np.nan
    with pytest.raises(ValueError, match="point 2"):
        hexnode.scan(nan, hexes)
    with pytest.raises(ValueError, match="metric"):
        hexnode.quality(points, hexes, metric="aspect")


def test_local_mesh_scan_and_decompose():
    points, hexes = hexnode.local_mesh("(2,2,2)")
    assert hexes.shape == (8, 8)
    (node,) = hexnode.scan(points, hexes)["nodes"]
    assert node["signature"] == "(2,2,2)" and node["recipe"] == "(2,2,2) = (2,3,0) +4 (0,5,2)"
    out_points, out_hexes, report = hexnode.decompose(points, hexes)
    assert report["complete"] and report["nodes_before"] == 1 and len(report["inflations"]) == 1
    assert out_hexes.shape == (12, 8) and out_points.shape[1] == 3
    assert [s["stage"] for s in report["stages"]] == ["input", "inflations", "shape optimisation"]
    assert report["result"]["nodes"] == 0
    assert hexnode.scan(out_points, out_hexes)["nodes"] == []


def test_decompose_equals_the_command_line(tmp_path):
    points, hexes = hexnode.local_mesh("(0,0,12)")
    mesh = str(tmp_path / "ico.vtk")
    hexnode.write_mesh(mesh, points, hexes)
    out_points, out_hexes, report = hexnode.decompose(points, hexes)
    assert report["complete"] and len(report["inflations"]) == 9 and out_hexes.shape == (155, 8)
    cli_out = str(tmp_path / "ico-out.vtk")
    log = json.loads(cli("decompose", mesh, "-o", cli_out, "--db", DB, "--json"))
    assert [s["split"] for s in log["inflations"]] == [s["split"] for s in report["inflations"]]
    cli_points, cli_hexes = hexnode.read_mesh(cli_out)
    assert np.array_equal(cli_hexes, out_hexes)
    assert np.allclose(cli_points, out_points, rtol=0, atol=1e-9)  # VTK text keeps 17 digits


def test_decompose_options_are_checked():
    points, hexes = hexnode.local_mesh("(2,2,2)")
    with pytest.raises(ValueError, match="DecomposeOptions::rings = 20 outside 1..16"):
        hexnode.decompose(points, hexes, rings=20)


def test_optimize_equals_the_command_line(tmp_path):
    points, hexes = grid(4, jitter=0.35)
    mesh = str(tmp_path / "jitter.vtk")
    hexnode.write_mesh(mesh, points, hexes)
    for boundary, flags in (("fixed", ["--fixed-boundary"]), ("shape", ["--keep-shape"])):
        moved, report = hexnode.optimize(points, hexes, boundary=boundary)
        assert report["min_sj_after"] > report["min_sj_before"]
        log = json.loads(cli("optimize", mesh, "-o", str(tmp_path / "out.vtk"), "--json", *flags))
        assert report["min_sj_after"] == pytest.approx(log["min_sj_after"], abs=1e-12)
        assert report["min_sj_before"] == log["min_sj_before"]
    with pytest.raises(ValueError, match="free, fixed, sliding and shape"):
        hexnode.optimize(points, hexes, boundary="loose")


def test_ctrl_c_interrupts_decompose():
    points, hexes = hexnode.local_mesh("(0,0,12)")
    start = time.monotonic()
    hexnode.decompose(points, hexes)
    whole = time.monotonic() - start
    timer = threading.Timer(whole / 8, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        hexnode.decompose(points, hexes)
    assert time.monotonic() - start < whole  # stopped at an inflation, not at the end


def test_meshio_round_trip(tmp_path):
    meshio = pytest.importorskip("meshio")
    points, hexes = grid(2, jitter=0.2)
    q = hexnode.quality(points, hexes)
    m = hexnode.to_meshio(points, hexes, cell_data={"scaled_jacobian": q["per_hex"]})
    path = str(tmp_path / "grid.vtu")
    m.write(path)
    back_points, back_hexes = hexnode.from_meshio(meshio.read(path))
    assert np.array_equal(back_hexes, hexes)
    assert np.allclose(back_points, points)
    assert np.allclose(meshio.read(path).cell_data["scaled_jacobian"][0], q["per_hex"])
    # meshio's own writers (the reference): every encoding it has, read by hexnode.
    mesh = meshio.Mesh(points, [("hexahedron", hexes)])
    for ext, options in ((".vtu", {"binary": False}), (".vtu", {"binary": True, "compression": None}), (".vtu", {"binary": True, "compression": "zlib"}),
                         (".vtk", {"binary": True}), (".vtk", {"binary": False})):
        path = str(tmp_path / ("meshio" + ext))
        meshio.write(path, mesh, **options)
        p, h = hexnode.read_mesh(path)
        assert np.array_equal(h, hexes) and np.allclose(p, points), (ext, options)
    # And meshio reads hexnode's, with their data.
    for ext, encoding in ((".vtk", "ascii"), (".vtk", "binary"), (".vtu", "ascii"), (".vtu", "binary"), (".vtu", "zlib")):
        path = str(tmp_path / ("hexnode" + ext))
        hexnode.write_mesh(path, points, hexes, encoding=encoding, cell_data={"scaled_jacobian": q["per_hex"]})
        back = meshio.read(path)
        assert np.array_equal(back.cells[0].data, hexes) and np.allclose(back.points, points), (ext, encoding)
        assert np.allclose(np.ravel(back.cell_data["scaled_jacobian"][0]), q["per_hex"]), (ext, encoding)
    with pytest.raises(ValueError, match="no hexahedron"):
        hexnode.from_meshio(meshio.Mesh(points[:4], [("tetra", np.array([[0, 1, 2, 3]]))]))


def test_read_and_write_every_format(tmp_path):
    points, hexes = grid(2, jitter=0.2)
    for ext, encoding in ((".vtk", "auto"), (".vtk", "binary"), (".vtu", "auto"), (".vtu", "ascii"), (".vtu", "binary"), (".mesh", "auto"), (".msh", "ascii")):
        path = str(tmp_path / ("grid" + ext))
        hexnode.write_mesh(path, points, hexes, encoding=encoding)
        p, h = hexnode.read_mesh(path)
        assert np.array_equal(h, hexes) and np.array_equal(p, points), (ext, encoding)
    path = str(tmp_path / "grid.ovm")  # OpenVolumeMesh keeps no first corner: each hex may come back turned about its axis
    hexnode.write_mesh(path, points, hexes)
    p, h = hexnode.read_mesh(path)
    assert np.array_equal(p, points) and sorted(map(sorted, h.tolist())) == sorted(map(sorted, hexes.tolist()))
    assert np.array_equal(hexnode.quality(p, h)["per_hex"], hexnode.quality(points, hexes)["per_hex"])
    with pytest.raises(ValueError, match="VTK files are written ascii, binary, not zlib"):
        hexnode.write_mesh(str(tmp_path / "grid.vtk"), points, hexes, encoding="zlib")
    with pytest.raises(ValueError, match="MEDIT files carry no point or cell data"):
        hexnode.write_mesh(str(tmp_path / "grid.mesh"), points, hexes, cell_data={"q": np.zeros(len(hexes))})
    with pytest.raises(ValueError, match="one value per cell"):
        hexnode.write_mesh(str(tmp_path / "grid.vtu"), points, hexes, cell_data={"q": np.zeros(3)})
    with pytest.raises(ValueError, match="expected"):
        hexnode.write_mesh(str(tmp_path / "grid.stl"), points, hexes)
    with pytest.raises(ValueError, match="cannot open|No such file|does not exist"):
        hexnode.read_mesh(str(tmp_path / "missing.vtk"))


def test_vtk_reads_and_writes_what_hexnode_does(tmp_path):
    vtk = pytest.importorskip("vtk", reason="skipped: VTK's Python module (python3-vtk9) is not installed")
    from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

    points, hexes = grid(2, jitter=0.2)
    annotations = hexnode.annotate(points, hexes)
    for ext, encoding in ((".vtk", "ascii"), (".vtk", "binary"), (".vtu", "ascii"), (".vtu", "binary"), (".vtu", "zlib")):
        path = str(tmp_path / ("hexnode" + ext))
        hexnode.write_mesh(path, points, hexes, encoding=encoding, point_data=annotations["point_data"], cell_data=annotations["cell_data"])
        reader = vtk.vtkUnstructuredGridReader() if ext == ".vtk" else vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(path)
        if ext == ".vtk":
            reader.ReadAllScalarsOn()
        reader.Update()
        g = reader.GetOutput()
        assert np.array_equal(vtk_to_numpy(g.GetPoints().GetData()), points), (ext, encoding)
        assert np.array_equal(vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 8), hexes)
        assert {g.GetCellType(i) for i in range(g.GetNumberOfCells())} == {12}
        assert np.allclose(vtk_to_numpy(g.GetCellData().GetArray("scaled_jacobian")), annotations["cell_data"]["scaled_jacobian"])
        assert np.array_equal(vtk_to_numpy(g.GetPointData().GetArray("node_type")), annotations["point_data"]["node_type"])
    grid_vtk = vtk.vtkUnstructuredGrid()
    vtk_points = vtk.vtkPoints()
    vtk_points.SetData(numpy_to_vtk(points.copy()))
    grid_vtk.SetPoints(vtk_points)
    for cell in hexes:
        ids = vtk.vtkIdList()
        for v in cell:
            ids.InsertNextId(int(v))
        grid_vtk.InsertNextCell(12, ids)
    written = []
    for mode in ("ascii", "binary", "appended raw", "appended base64"):
        for compressed in (False, True):
            w = vtk.vtkXMLUnstructuredGridWriter()
            path = str(tmp_path / ("vtk-%s-%d.vtu" % (mode.replace(" ", "-"), compressed)))
            w.SetFileName(path)
            w.SetInputData(grid_vtk)
            {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary}.get(mode, w.SetDataModeToAppended)()
            w.SetEncodeAppendedData(mode == "appended base64")
            w.SetCompressorTypeToZLib() if compressed else w.SetCompressorTypeToNone()
            w.Write()
            written.append(path)
    for version in (42, 51):
        for binary in (False, True):
            w = vtk.vtkUnstructuredGridWriter()
            path = str(tmp_path / ("vtk-%d-%d.vtk" % (version, binary)))
            w.SetFileName(path)
            w.SetInputData(grid_vtk)
            if version == 42:
                w.SetFileVersion(42)
            if binary:
                w.SetFileTypeToBinary()
            w.Write()
            written.append(path)
    for path in written:
        p, h = hexnode.read_mesh(path)
        assert np.array_equal(h, hexes), path
        assert np.allclose(p, points, rtol=0, atol=1e-6), path  # VTK's legacy ASCII writer keeps fewer digits


def test_gmsh_writes_what_hexnode_reads(tmp_path):
    if not shutil.which("gmsh"):
        pytest.skip("skipped: gmsh is not installed")
    geo = tmp_path / "box.geo"
    geo.write_text(
        "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};\n"
        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
        "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
        "Transfinite Curve {1, 2, 3, 4} = 4; Transfinite Surface {1}; Recombine Surface {1};\n"
        "Extrude {0, 0, 1} { Surface{1}; Layers{3}; Recombine; }\n"
    )
    for fmt, ext in (("msh41", ".msh"), ("vtk", ".vtk")):
        out = str(tmp_path / ("box" + ext))
        subprocess.run(["gmsh", "-3", str(geo), "-format", fmt, "-o", out, "-v", "1"], check=True, capture_output=True, timeout=120)
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # its points, lines and boundary quads are dropped silently: no warning
            points, hexes = hexnode.read_mesh(out)
        assert hexes.shape == (27, 8) and points.shape[1] == 3
        q = hexnode.quality(points, hexes)
        assert q["inverted"] == 0 and q["min"] == pytest.approx(1.0)
        assert hexnode.scan(points, hexes)["nodes"] == []


def test_volume_cells_that_are_not_hexahedra_are_refused_unless_dropped(tmp_path):
    points, hexes = grid(1)
    path = tmp_path / "mixed.vtk"
    hexnode.write_mesh(str(path), points, hexes)
    text = path.read_text().replace("CELLS 1 9\n", "CELLS 2 14\n4 0 1 2 4\n").replace("CELL_TYPES 1\n", "CELL_TYPES 2\n10\n")
    path.write_text(text)
    with pytest.raises(ValueError, match=r"1 volume cells are not hexahedra \(ignored 1 volume cells that are not hexahedra \(cell 0 of type 10\)\).*--drop-cells"):
        hexnode.read_mesh(str(path))
    with pytest.warns(UserWarning, match="cell 0 of type 10"):
        p, h = hexnode.read_mesh(str(path), drop_cells=True)
    assert h.shape == (1, 8)


def test_annotate_marks_nodes_and_curves():
    points, hexes = hexnode.local_mesh("(2,2,2)")
    a = hexnode.annotate(points, hexes)
    assert a["legend"] == ["(2,2,2)"]
    node_type = a["point_data"]["node_type"]
    assert node_type.dtype == np.int32 and sorted(np.flatnonzero(node_type)) == [hexnode.scan(points, hexes)["nodes"][0]["vertex"]]
    valence = a["point_data"]["curve_valence"]
    assert sorted(valence[valence > 0]) == [3, 3, 5, 5]  # the four curves' boundary ends: two of valence 3, two of 5
    assert np.array_equal(a["cell_data"]["scaled_jacobian"], hexnode.quality(points, hexes)["per_hex"])


# --- the shared meshes ---------------------------------------------------------

SHARED_NODES = {
    "Cpadded.vtk": 16,
    "Lpadded.vtk": 12,
    "hex_ellipsoid_coarse.vtk": 8,
    "hex_sphere.vtk": 8,
    "sing1.vtk": 1,
    "sing2.vtk": 0,
    "sing3.vtk": 1,
    "tetpadded.vtk": 5,
    "unit.vtk": 0,
    "bone.mesh": 18,
    "cactus.mesh": 24,
    "cube_minus_sphere.mesh": 1,
    "knob.mesh": 22,
    "lever_arm.mesh": 24,
}


@needs_shared
@pytest.mark.filterwarnings("ignore:.*carry a cell type other than 12")
@pytest.mark.parametrize("name", sorted(SHARED_NODES))
def test_shared_mesh_nodes_as_the_command_line_scans_them(name):
    path = os.path.join(SHARED, name)
    points, hexes = hexnode.read_mesh(path)
    report = hexnode.scan(points, hexes)
    assert len(report["nodes"]) == SHARED_NODES[name]
    scanned = json.loads(cli("scan", path, "--json"))
    first = scanned["first_vertex_number"]
    assert [(n["vertex"] + first, n["signature"], n["recipe"]) for n in report["nodes"]] == [
        (n["vertex"], n["signature"], n["recipe"]) for n in scanned["nodes"]
    ]
    assert report["summary"] == scanned["summary"]


# --- the documents' examples -----------------------------------------------------

EXAMPLES = [
    (doc, i, block)
    for doc in ("README.md", "docs/python.md")
    for i, block in enumerate(re.findall(r"```python\n(.*?)```", open(os.path.join(ROOT, doc)).read(), re.S))
]


@pytest.mark.parametrize("doc,index,code", EXAMPLES, ids=["%s:%d" % (d, i) for d, i, _ in EXAMPLES])
def test_the_documents_python_examples_print_what_they_say(doc, index, code, tmp_path):
    """Every ```python block of README.md and docs/python.md runs (its /tmp/
    paths moved to a sandbox), and each print(...) line's trailing comment
    is in what it prints."""
    if "../shared/" in code and not os.path.isdir(SHARED):
        pytest.skip("skipped: ../shared/meshes is absent")
    run = subprocess.run(
        [sys.executable, "-c", code.replace("/tmp/", str(tmp_path) + "/")],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=dict(os.environ, PYTHONPATH=ROOT),
    )
    assert run.returncode == 0, run.stderr
    for line in code.splitlines():
        if line.startswith("print(") and "#" in line:
            assert line.split("#", 1)[1].strip() in run.stdout
    for written in re.findall(r'"/tmp/([^"]+)"', code):
        assert os.path.getsize(str(tmp_path / written)) > 0
