"""scan and quality throughput, in hexes per second (a benchmark, not a test).

    python3 tests/python/bench_throughput.py [MESH ...]

For each mesh (default: the largest of ../shared/meshes, and grids of 10^3,
50^3 and 100^3 hexes built here with their interior vertices jittered):
  - Python, compute only (the arrays in memory): hexnode.quality and
    hexnode.scan, best of 5 runs;
  - the baseline measured in the same run: the same 8-corner scaled Jacobian
    written in numpy (vectorised over the hexes), whose result must agree;
  - the command line, end to end (process start, reading the file, the
    report): hexnode quality and hexnode scan on the mesh written as .vtu.
The goal (issue 42): at least a million hexes per second for quality.
"""

import os
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
import hexnode  # noqa: E402

BUILD = os.environ.get("HEXNODE_BUILD") or os.path.join(ROOT, "build")
CLI = os.path.join(BUILD, "hexnode")
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "meshes"))

# The corners' frames (src/hexmesh/hex_mesh.h's kCornerFrame).
FRAME = np.array([[1, 3, 4], [2, 0, 5], [3, 1, 6], [0, 2, 7], [7, 5, 0], [4, 6, 1], [5, 7, 2], [6, 4, 3]])


def numpy_scaled_jacobian(points, hexes):
    """The 8-corner scaled Jacobian of every hex, in numpy."""
    corner = points[hexes]  # (H, 8, 3)
    e = corner[:, FRAME, :] - corner[:, :, None, :]  # (H, 8, 3 edges, 3)
    det = np.einsum("hci,hci->hc", e[:, :, 0], np.cross(e[:, :, 1], e[:, :, 2]))
    lengths = np.prod(np.linalg.norm(e, axis=3), axis=2)
    sj = np.where(lengths > 0, det / np.where(lengths > 0, lengths, 1), -1.0)
    return sj.min(axis=1)


def grid(n, jitter=0.3, seed=1):
    r = np.arange(n + 1, dtype=float)
    z, y, x = np.meshgrid(r, r, r, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    i, j, k = i.ravel(order="F"), j.ravel(order="F"), k.ravel(order="F")

    def v(a, b, c):
        return (c * (n + 1) + b) * (n + 1) + a

    hexes = np.stack([v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k), v(i, j + 1, k), v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1),
                      v(i, j + 1, k + 1)], axis=1)
    inner = np.all((points > 0) & (points < n), axis=1)
    points[inner] += np.random.default_rng(seed).uniform(-jitter, jitter, (int(inner.sum()), 3))
    return points, hexes


def best(f, runs=5):
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def cli_seconds(*args):
    t = time.perf_counter()
    subprocess.run([CLI, *args], check=True, capture_output=True)
    return time.perf_counter() - t


def main(paths):
    meshes = []
    if paths:
        meshes = [(os.path.basename(p), *hexnode.read_mesh(p)) for p in paths]
    else:
        if os.path.isdir(SHARED):
            sizes = []
            for name in sorted(os.listdir(SHARED)):
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        p, h = hexnode.read_mesh(os.path.join(SHARED, name))
                except ValueError:
                    continue
                sizes.append((len(h), name, p, h))
            _, name, p, h = max(sizes, key=lambda s: s[0])
            meshes.append((name, p, h))
        else:
            print("(../shared/meshes is absent: grids only)")
        for n in (10, 50, 100):
            meshes.append(("grid %d^3" % n, *grid(n)))
    head = "%-16s %9s | %13s %13s %8s | %13s | %13s %13s %13s"
    print(head % ("mesh", "hexes", "quality (py)", "numpy SJ", "ratio", "scan (py)", "quality .vtk", "quality .vtu", "scan .vtk"))
    print(head % ("", "", "hexes/s", "hexes/s", "", "hexes/s", "CLI hexes/s", "CLI hexes/s", "CLI hexes/s"))
    with tempfile.TemporaryDirectory() as tmp:
        for name, points, hexes in meshes:
            h = len(hexes)
            ours = hexnode.quality(points, hexes, worst=0)["per_hex"]
            assert np.allclose(ours, numpy_scaled_jacobian(points, hexes), atol=1e-12), name
            tq = best(lambda: hexnode.quality(points, hexes, worst=0))
            tn = best(lambda: numpy_scaled_jacobian(points, hexes))
            ts = best(lambda: hexnode.scan(points, hexes), runs=3)
            vtk, vtu = os.path.join(tmp, "mesh.vtk"), os.path.join(tmp, "mesh.vtu")
            hexnode.write_mesh(vtk, points, hexes, encoding="binary")
            hexnode.write_mesh(vtu, points, hexes)
            cq = min(cli_seconds("quality", vtk, "--worst", "0") for _ in range(3))
            cu = min(cli_seconds("quality", vtu, "--worst", "0") for _ in range(3))
            cs = min(cli_seconds("scan", vtk) for _ in range(3))
            print("%-16s %9d | %13.3g %13.3g %7.1fx | %13.3g | %13.3g %13.3g %13.3g" % (name, h, h / tq, h / tn, tn / tq, h / ts, h / cq, h / cu, h / cs))


if __name__ == "__main__":
    main(sys.argv[1:])
