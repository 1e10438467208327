// _core.cpp - the Python bindings of the hexnode library (pybind11): the
// module hexnode._core, which hexnode/__init__.py re-exports (docs/python.md).
//
// Arrays: meshes come in as numpy arrays, points (V, 3) float64 and hexes
// (H, 8) of any integer type (VTK corner order, hex_mesh.h, 0-based), each
// copied once into the library's HexMesh; arrays going out (points, hexes,
// per-hex quality, faces) take over the library's buffers, with no copy.
// Reports are the command line's JSON reports as Python dicts.
//
// Errors: the library's InputError is raised as ValueError with its message;
// anything else the library throws (an internal error) as RuntimeError.
//
// Long calls (scan, quality, decompose, optimize, enumerate) run on a worker
// thread with the GIL released; the calling thread looks for signals every
// 50 ms, and on Ctrl-C stops the call at its next checkpoint (an inflation
// of decompose, a continuation step or stage of optimize, the next type of
// enumerate; scan and quality run to the end) and raises KeyboardInterrupt.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#include "atomic_file.h"
#include "boundary_features.h"
#include "canonical.h"
#include "certificate_db.h"
#include "cycles.h"
#include "decompose_report.h"
#include "decomposition.h"
#include "error.h"
#include "face_list.h"
#include "generator.h"
#include "git_commit.h"
#include "local_mesh.h"
#include "mesh_format.h"
#include "mesh_optimizer.h"
#include "mesh_quality.h"
#include "mesh_scan.h"
#include "vtk_mesh.h"
#include "planar_code.h"
#include "recipe_tree.h"
#include "shape_comparison.h"
#include "shape_optimizer.h"
#include "signature.h"
#include "split.h"
#include "type_query.h"
#include "vocabulary.h"

namespace py = pybind11;
using namespace hexnode;

namespace {

// ---------------------------------------------------------------------------
// Running library code off the GIL, interruptibly.

/// Thrown at a checkpoint of a call whose caller pressed Ctrl-C.
struct Interrupted : std::exception {
    const char* what() const noexcept override { return "interrupted"; }
};

/// Run f(stop) on a worker thread with the GIL released, and return its
/// result (or rethrow its exception). Every 50 ms the calling thread takes
/// the GIL to check for signals; on one (Ctrl-C: KeyboardInterrupt set) it
/// sets stop, waits for the worker to reach a checkpoint that throws
/// Interrupted (or to finish), and raises the signal's exception. f must
/// not touch Python objects.
template <class F>
auto run_released(F&& f) {
    using R = std::invoke_result_t<F&, const std::atomic<bool>&>;
    std::atomic<bool> stop{false};
    std::mutex mu;
    std::condition_variable cv;
    bool done = false;
    std::optional<R> out;
    std::exception_ptr error;
    std::thread worker([&] {
        try {
            out.emplace(f(stop));
        } catch (...) {
            error = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mu);
        done = true;
        cv.notify_one();
    });
    for (;;) {
        bool finished;
        {
            py::gil_scoped_release nogil;
            std::unique_lock<std::mutex> lock(mu);
            finished = cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; });
        }
        if (finished) break;
        if (PyErr_CheckSignals() != 0) {
            stop = true;
            {
                py::gil_scoped_release nogil;
                worker.join();
            }
            throw py::error_already_set();
        }
    }
    worker.join();
    if (error) std::rethrow_exception(error);
    return std::move(*out);
}

/// A progress hook that throws Interrupted once stop is set: the library's
/// checkpoints.
std::function<void(const std::string&)> checkpoint(const std::atomic<bool>& stop) {
    return [&stop](const std::string&) {
        if (stop) throw Interrupted();
    };
}

// ---------------------------------------------------------------------------
// Arrays and dicts.

/// A numpy array over v's buffer, v moved into the array's owner (no copy).
template <class T, class Elem>
py::array_t<T> adopt(std::vector<Elem>&& v, std::vector<py::ssize_t> shape) {
    static_assert(sizeof(Elem) % sizeof(T) == 0, "an element is a whole number of values");
    auto* owned = new std::vector<Elem>(std::move(v));
    py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<Elem>*>(p); });
    return py::array_t<T>(shape, reinterpret_cast<const T*>(owned->data()), owner);
}

py::array_t<double> points_array(std::vector<std::array<double, 3>>&& p) {
    const auto n = static_cast<py::ssize_t>(p.size());
    return adopt<double>(std::move(p), {n, 3});
}

py::array_t<int> hexes_array(std::vector<std::array<int, 8>>&& h) {
    const auto n = static_cast<py::ssize_t>(h.size());
    return adopt<int>(std::move(h), {n, 8});
}

using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;

/// The mesh of points (V, 3) and hexes (H, 8), 0-based. Throws InputError
/// naming the first bad shape, non-finite coordinate or corner out of range.
HexMesh mesh_of(const PointArray& points, const IndexArray& hexes) {
    if (points.ndim() != 2 || points.shape(1) != 3)
        throw InputError("points must have shape (V, 3), not " + std::to_string(points.ndim()) + "-dimensional" +
                         (points.ndim() == 2 ? " (V, " + std::to_string(points.shape(1)) + ")" : std::string()));
    if (hexes.ndim() != 2 || hexes.shape(1) != 8)
        throw InputError("hexes must have shape (H, 8) (VTK corner order), not " + std::to_string(hexes.ndim()) + "-dimensional" +
                         (hexes.ndim() == 2 ? " (H, " + std::to_string(hexes.shape(1)) + ")" : std::string()));
    HexMesh m;
    const auto nv = points.shape(0), nh = hexes.shape(0);
    m.points.resize(static_cast<size_t>(nv));
    auto p = points.unchecked<2>();
    for (py::ssize_t i = 0; i < nv; ++i)
        for (int j = 0; j < 3; ++j) {
            if (!std::isfinite(p(i, j))) throw InputError("point " + std::to_string(i) + " has a coordinate that is not a finite number");
            m.points[static_cast<size_t>(i)][static_cast<size_t>(j)] = p(i, j);
        }
    m.hexes.resize(static_cast<size_t>(nh));
    auto h = hexes.unchecked<2>();
    for (py::ssize_t i = 0; i < nh; ++i)
        for (int c = 0; c < 8; ++c) {
            const int64_t v = h(i, c);
            if (v < 0 || v >= nv)
                throw InputError("hex " + std::to_string(i) + " corner " + std::to_string(c) + " is vertex " + std::to_string(v) + ", outside 0.." +
                                 std::to_string(nv - 1));
            m.hexes[static_cast<size_t>(i)][static_cast<size_t>(c)] = static_cast<int>(v);
        }
    return m;
}

/// A JSON value as the Python object json.loads makes of it.
py::object python_of(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

/// MeshFields from {name: array of n values} (None: none); integer dtypes
/// become integer fields. Throws InputError naming a field of the wrong
/// length or shape.
std::vector<MeshField> fields_of(const py::object& data, size_t n, const char* what) {
    std::vector<MeshField> out;
    if (data.is_none()) return out;
    for (auto [key, value] : data.cast<py::dict>()) {
        MeshField f;
        f.name = key.cast<std::string>();
        const py::array a = py::array::ensure(value);
        if (!a || a.ndim() != 1 || static_cast<size_t>(a.shape(0)) != n)
            throw InputError(std::string(what) + " data " + f.name + " must be one value per " + what + " (" + std::to_string(n) + ")");
        f.integer = a.dtype().kind() == 'i' || a.dtype().kind() == 'u' || a.dtype().kind() == 'b';
        f.values = py::cast<std::vector<double>>(py::array_t<double, py::array::forcecast>(a));
        out.push_back(std::move(f));
    }
    return out;
}

/// Python's warnings.warn for each message.
void warn_all(const std::vector<std::string>& messages) {
    if (messages.empty()) return;
    auto warnings = py::module_::import("warnings");
    for (const auto& w : messages) warnings.attr("warn")(w, py::module_::import("builtins").attr("UserWarning"), 2);
}

// ---------------------------------------------------------------------------
// The certificate database argument: a CertificateDb, a path, None (recipes
// found on the fly) or "default" (the repository's committed database when
// it is there, as the command line's --db default; else on the fly).

struct DbArgument {
    CertificateDb* db = nullptr;
    std::shared_ptr<CertificateDb> owned;
};

DbArgument db_of(const py::object& arg) {
    DbArgument a;
    if (arg.is_none()) return a;
    if (py::isinstance<CertificateDb>(arg)) {
        a.db = arg.cast<CertificateDb*>();
        return a;
    }
    std::string path = arg.cast<std::string>();
    if (path == "default") {
        const py::object d = py::module_::import("hexnode._core").attr("_default_database");
        if (d.is_none()) return a;
        path = d.cast<std::string>();
    }
    if (!database_exists(path)) throw InputError("database " + path + " does not exist");
    a.owned = std::make_shared<CertificateDb>(path, DbAccess::read_only);
    a.db = a.owned.get();
    return a;
}

// ---------------------------------------------------------------------------
// Triangulations.

std::string class_text(const Triangulation& t) { return classify(t).str(); }

py::tuple signature_tuple(const Triangulation& t) { return py::tuple(py::cast(signature_of(t).counts)); }

/// The nested dict of a recipe tree below node i: {signature, key, leaf} or
/// {signature, key, k, cycle, left, right}.
py::dict tree_dict(const RecipeTree& tree, int i) {
    const auto& x = tree.nodes[static_cast<size_t>(i)];
    py::dict d;
    d["signature"] = x.signature;
    d["key"] = x.key;
    if (x.is_leaf()) {
        d["leaf"] = x.leaf;
        return d;
    }
    d["k"] = x.k;
    d["cycle"] = x.cycle;
    d["left"] = tree_dict(tree, x.left);
    d["right"] = tree_dict(tree, x.right);
    return d;
}

/// A recipe tree as a dict: {source, splits, depth, quality_bound,
/// leaf_valences, tree, lines, text}; None when none was found.
py::object recipe_dict(const RecipeTree& tree) {
    if (!tree.found()) return py::none();
    py::dict d;
    d["source"] = tree.source;
    d["splits"] = tree.splits();
    d["depth"] = tree.depth();
    d["quality_bound"] = tree.quality_bound();
    d["leaf_valences"] = tree.leaf_valences();
    d["tree"] = tree_dict(tree, 0);
    const auto lines = tree.lines();
    d["lines"] = lines;
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    d["text"] = text;
    return d;
}

/// enumerate(): the generator on a worker thread, handing the types over in
/// generation order through a bounded queue (the worker waits when it is
/// full). Dropping the iterator stops the worker at its next type.
class Enumeration {
public:
    explicit Enumeration(const GeneratorOptions& o) {
        check_options(o);
        worker_ = std::thread([this, o] {
            try {
                generate(o, [this](const GeneratedMap& g) {
                    std::unique_lock<std::mutex> lock(mu_);
                    space_.wait(lock, [this] { return stop_ || queue_.size() < kQueue; });
                    if (stop_) throw Interrupted();
                    queue_.push_back(g.to_triangulation());
                    ready_.notify_one();
                });
            } catch (const Interrupted&) {
            } catch (...) {
                std::lock_guard<std::mutex> lock(mu_);
                error_ = std::current_exception();
            }
            std::lock_guard<std::mutex> lock(mu_);
            finished_ = true;
            ready_.notify_one();
        });
    }
    ~Enumeration() {
        {
            std::lock_guard<std::mutex> lock(mu_);
            stop_ = true;
        }
        space_.notify_one();
        if (worker_.joinable()) {
            py::gil_scoped_release nogil;
            worker_.join();
        }
    }
    Enumeration(const Enumeration&) = delete;
    Enumeration& operator=(const Enumeration&) = delete;

    Triangulation next() {
        for (;;) {
            {
                py::gil_scoped_release nogil;
                std::unique_lock<std::mutex> lock(mu_);
                ready_.wait_for(lock, std::chrono::milliseconds(50), [this] { return !queue_.empty() || finished_; });
                if (!queue_.empty()) {
                    Triangulation t = std::move(queue_.front());
                    queue_.pop_front();
                    space_.notify_one();
                    return t;
                }
                if (finished_) {
                    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
                    throw py::stop_iteration();
                }
            }
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        }
    }

private:
    static constexpr size_t kQueue = 4096;
    std::mutex mu_;
    std::condition_variable ready_, space_;
    std::deque<Triangulation> queue_;
    bool stop_ = false, finished_ = false;
    std::exception_ptr error_;
    std::thread worker_;
};

// ---------------------------------------------------------------------------
// Meshes.

py::dict quality_dict(QualityReport&& q) {
    py::dict d;
    d["hexes"] = q.hexes;
    d["min"] = q.min;
    d["mean"] = q.mean;
    d["inverted"] = q.inverted;
    d["histogram"] = std::vector<long>(q.histogram.begin(), q.histogram.end());
    py::list worst;
    for (const auto& w : q.worst) {
        py::dict x;
        x["hex"] = w.hex;
        x["quality"] = w.quality;
        x["centroid"] = std::vector<double>(w.centroid.begin(), w.centroid.end());
        worst.append(x);
    }
    d["worst"] = worst;
    d["flipped"] = q.flipped;
    const auto n = static_cast<py::ssize_t>(q.per_hex.size());
    d["per_hex"] = adopt<double>(std::move(q.per_hex), {n});
    return d;
}

py::dict optimize_mesh_py(HexMesh& m, const std::string& boundary, int max_iterations, double feature_angle) {
    kOptimizeMaxIterations.check(max_iterations);
    nlohmann::json j;
    if (boundary == "shape") {
        if (m.hexes.empty()) throw InputError("the mesh has no hexes");
        const HexMesh input = m;
        const BoundaryFeatures features(m, feature_angle);
        features.label(m);
        const auto [r, c] = run_released([&](const std::atomic<bool>& stop) {
            ShapeOptimizeOptions so;
            so.progress = checkpoint(stop);
            const ShapeOptimizeResult sr = optimize_keeping_shape(m, features, so);
            return std::pair(sr, compare_shapes(input, m, feature_angle));
        });
        m.face_patch.clear();
        j = {{"hexes", m.hexes.size()},     {"boundary", boundary},         {"min_sj_before", r.before},
             {"min_sj_after", r.after},     {"rounds", r.rounds},           {"corners", r.corners_fixed},
             {"curve_vertices", r.curve_vertices}, {"surface_vertices", r.surface_vertices}, {"boundary_to_input", c.b_to_a},
             {"input_to_boundary", c.a_to_b}, {"input_features", c.a_features}, {"input_features_kept", c.a_features_kept},
             {"seconds", r.seconds}};
    } else {
        OptimizeOptions p;
        if (boundary == "fixed") p.fixed_boundary = true;
        else if (boundary == "sliding") p.sliding_boundary = true;
        else if (boundary != "free") throw InputError("boundary \"" + boundary + "\" is none of free, fixed, sliding and shape");
        p.max_iterations = max_iterations;
        const OptimizeResult r = run_released([&](const std::atomic<bool>& stop) {
            p.progress = checkpoint(stop);
            return optimize_mesh(m, p);
        });
        j = {{"hexes", m.hexes.size()},   {"boundary", boundary},   {"min_sj_before", r.before},
             {"min_sj_after", r.after},   {"evaluations", r.evaluations}, {"steps", r.steps},
             {"shortest_edge_ratio", r.shortest_edge_ratio}, {"boundary_drift", r.boundary_drift}, {"seconds", r.seconds}};
        if (p.sliding_boundary) j["surface_distance"] = r.surface_distance, j["fixed_features"] = r.fixed_features;
    }
    return python_of(j);
}

}  // namespace

PYBIND11_MODULE(_core, mod) {
    mod.doc() = "hexnode's library: sphere triangulations of hex mesh nodes, their splits and certificates, and hex meshes";
    mod.attr("__version__") = HEXNODE_VERSION;
    mod.attr("commit") = HEXNODE_GIT_COMMIT;
    mod.attr("_default_database") = py::none();

    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const Interrupted&) {
            PyErr_SetString(PyExc_KeyboardInterrupt, "interrupted");
        }
    });

    // --- Triangulations -----------------------------------------------------
    py::class_<Triangulation>(mod, "Triangulation", R"(A sphere triangulation T(v): the link of a hex mesh vertex.

Triangulation(faces): from oriented triangles, an (F, 3) array-like of vertex
numbers 0..n-1, every edge in two triangles, every vertex's triangles one fan
(ValueError naming the face otherwise).)")
        .def(py::init([](const std::vector<std::array<int, 3>>& faces) { return from_faces(faces); }), py::arg("faces"))
        .def_static(
            "from_planar_code",
            [](const py::bytes& data) {
                std::istringstream in(std::string(data), std::ios::binary);
                PlanarCodeReader reader(in);
                std::vector<Triangulation> out;
                while (auto t = reader.next()) out.push_back(std::move(*t));
                return out;
            },
            py::arg("data"), "Every triangulation in binary planar code (plantri's, with or without its header), in order. ValueError naming the record when malformed.")
        .def_static("from_rotation", &Triangulation::from_rotation, py::arg("rotation"),
                    "From counter-clockwise neighbour lists: rotation[v] = v's neighbours in order. ValueError when they are not a sphere triangulation.")
        .def_property_readonly("n", &Triangulation::n, "the number of vertices")
        .def_property_readonly("num_edges", &Triangulation::num_edges)
        .def_property_readonly("num_faces", &Triangulation::num_faces)
        .def_property_readonly(
            "degrees",
            [](const Triangulation& t) {
                std::vector<int> d = t.degrees();
                const auto n = static_cast<py::ssize_t>(d.size());
                return adopt<int>(std::move(d), {n});
            },
            "the vertex degrees (mesh edge valences), an (n,) int32 array")
        .def(
            "faces",
            [](const Triangulation& t) {
                std::vector<std::array<int, 3>> f = t.faces();
                const auto n = static_cast<py::ssize_t>(f.size());
                return adopt<int>(std::move(f), {n, 3});
            },
            "the triangles, counter-clockwise, an (F, 3) int32 array")
        .def("rotation", &Triangulation::rotation, "counter-clockwise neighbour lists, rotation[v]")
        .def_property_readonly("signature", &signature_tuple, "vertex counts by degree from 3 up, at least three entries: (0, 0, 12) for the icosahedron")
        .def_property_readonly(
            "signature_text", [](const Triangulation& t) { return signature_of(t).str(); }, "the signature as written in the paper: \"(0,0,12)\"")
        .def_property_readonly(
            "kind", [](const Triangulation& t) { return classify(t).name(); }, "\"regular\" (the octahedron), \"curve\" (two vertices of degree != 4), \"node\" or \"anomaly\"")
        .def_property_readonly("class_text", &class_text, "the class with its valences: \"curve(5)\", \"regular\", \"node\"")
        .def_property_readonly(
            "key", [](const Triangulation& t) { return canonical_key(t); }, "the canonical key: graph6 of nauty's canonical labelling (equal for isomorphic types)")
        .def_property_readonly(
            "automorphisms", [](const Triangulation& t) { return canonical_form(t).aut_order; }, "|Aut(T)|, reflections included")
        .def(
            "planar_code",
            [](const Triangulation& t) {
                std::string out = planar_code_header();
                append_planar_code(t, out);
                return py::bytes(out);
            },
            "binary planar code with plantri's header")
        .def(
            "split",
            [](const Triangulation& t, const std::vector<int>& cycle) {
                SplitResult r = split(t, cycle);
                return py::make_tuple(std::move(r.t1), std::move(r.t2));
            },
            py::arg("cycle"),
            "T = T1 +k T2 along a simple cycle (vertex numbers in order, k >= 3): (T1, T2), T1 left of the cycle; each side closed by a new vertex of degree k, "
            "the last of its child. ValueError when the cycle is not simple or not closed by edges. Cost O(n).")
        .def(
            "cycles",
            [](const Triangulation& t, int min_length, int max_length) {
                std::vector<std::vector<int>> out;
                for_each_simple_cycle(t, min_length, max_length <= 0 ? t.n() : max_length, [&](const std::vector<int>& c) {
                    if (!is_vertex_link(t, c)) out.push_back(c);
                    return true;
                });
                return out;
            },
            py::arg("min_length") = 3, py::arg("max_length") = 0,
            "Every simple cycle that is not a vertex's link (the splits of T), each once, of length min_length..max_length (0: n). Exponential in n.")
        .def("validate", &Triangulation::validate, "check the rotation system's invariants (RuntimeError naming the first broken one)")
        .def("__eq__", [](const Triangulation& a, const Triangulation& b) { return canonical_key(a) == canonical_key(b); })
        .def("__hash__", [](const Triangulation& t) { return py::hash(py::str(canonical_key(t))); })
        .def("__repr__", [](const Triangulation& t) { return "Triangulation(n=" + std::to_string(t.n()) + ", signature=" + signature_of(t).str() + ")"; });

    py::class_<Enumeration>(mod, "_Enumeration").def("__iter__", [](py::object self) { return self; }).def("__next__", &Enumeration::next);
    mod.def(
        "enumerate",
        [](int max_n, int min_n, int max_degree) {
            GeneratorOptions o;
            o.min_n = min_n;
            o.max_n = max_n;
            o.max_degree = max_degree;
            return std::make_unique<Enumeration>(o);
        },
        py::arg("max_n"), py::arg("min_n") = 4, py::arg("max_degree") = 0,
        "Every node type (sphere triangulation, degrees >= 3) with min_n <= n <= max_n and every degree <= max_degree (0: no bound), each once up to "
        "isomorphism and reflection, as an iterator in the generator's order (hexnode enumerate's). ValueError for bounds outside 4 <= min_n <= max_n <= 64.");
    mod.def(
        "types",
        [](const std::string& signature) {
            const Signature sig = parse_signature(signature);
            return run_released([&](const std::atomic<bool>&) { return types_with_signature(sig); });
        },
        py::arg("signature"), "Every type with this signature (\"(0,0,12)\"; n <= 16), sorted by key. ValueError for a signature no triangulation has.");
    mod.def(
        "parse_signature", [](const std::string& text) { return py::tuple(py::cast(parse_signature(text).counts)); }, py::arg("text"),
        "The counts of a signature written \"(0,2,8,1)\", as a tuple. ValueError naming the character at fault.");

    // --- Certificates ---------------------------------------------------------
    py::class_<CertificateDb, std::shared_ptr<CertificateDb>>(mod, "CertificateDb", "A certificate database (results/certificates-n12.sqlite), opened read-only.")
        .def(py::init([](const std::string& path) {
                 if (!database_exists(path)) throw InputError("database " + path + " does not exist");
                 return std::make_shared<CertificateDb>(path, DbAccess::read_only);
             }),
             py::arg("path"))
        .def_property_readonly("path", &CertificateDb::path)
        .def("count_types", &CertificateDb::count_types)
        .def(
            "query",
            [](CertificateDb& db, const py::object& what) {
                std::vector<TypeRow> rows;
                if (py::isinstance<Triangulation>(what)) {
                    const auto& t = what.cast<const Triangulation&>();
                    auto r = db.type(canonical_key(t));
                    if (!r) throw InputError("type " + canonical_key(t) + " (" + signature_of(t).str() + ") is not in " + db.path());
                    rows.push_back(*r);
                } else {
                    rows = query_rows(db, parse_signature(what.cast<std::string>()));
                }
                py::list out;
                for (const auto& r : rows) {
                    TypeQuery q = query_type(db, r);
                    py::dict d = python_of(q.json);
                    std::string text;
                    for (const auto& l : q.lines) text += l + "\n";
                    d["text"] = text;
                    d["aut"] = r.aut;
                    out.append(d);
                }
                return out;
            },
            py::arg("type"),
            "What hexnode query says of a signature (\"(0,0,12)\") or a Triangulation: one dict per stored type, as query --json, with \"text\" the lines "
            "query prints. ValueError when the database has no such type (saying why).")
        .def(
            "recipe", [](CertificateDb& db, const Triangulation& t) { return recipe_dict(recipe_tree(&db, t)); }, py::arg("t"),
            "The decomposition tree of t: the database's certificate, else found on the fly (see hexnode.recipe).");
    mod.def(
        "recipe",
        [](const Triangulation& t, const py::object& db) {
            const DbArgument a = db_of(db);
            return recipe_dict(run_released([&](const std::atomic<bool>&) { return recipe_tree(a.db, t); }));
        },
        py::arg("t"), py::arg("db") = "default",
        "The decomposition tree of t as a dict {source, splits, depth, quality_bound, leaf_valences, tree, lines, text} (tree: nested {signature, key, "
        "leaf} or {signature, key, k, cycle, left, right}), from the database when t is certified there, else found on the fly; None when none is found. "
        "db: a CertificateDb, a path, None (on the fly) or \"default\" (the repository's results/certificates-n12.sqlite when present).");

    // --- Hex meshes -----------------------------------------------------------
    mod.def(
        "read_mesh",
        [](const std::string& path, bool strict, bool drop_cells) {
            HexMesh m = read_hex_mesh(path, strict, drop_cells);
            warn_all(m.warnings);
            return py::make_tuple(points_array(std::move(m.points)), hexes_array(std::move(m.hexes)));
        },
        py::arg("path"), py::arg("strict") = false, py::arg("drop_cells") = false,
        "(points, hexes) of a hex mesh file (.vtk, .vtu, .mesh, .msh, .ovm by extension), 0-based whatever the file's numbering. Boundary faces, "
        "lines and points are dropped; other volume cells (tetrahedra, prisms) raise ValueError unless drop_cells (with a warning); strict refuses "
        "every cell that is not a hexahedron. ValueError naming the file and line for a malformed file.");
    mod.def(
        "local_mesh",
        [](const py::object& type, bool optimised) {
            const Triangulation t = py::isinstance<Triangulation>(type) ? type.cast<Triangulation>() : [&] {
                const auto all = types_with_signature(parse_signature(type.cast<std::string>()));
                if (all.size() != 1)
                    throw InputError("signature " + type.cast<std::string>() + " has " + std::to_string(all.size()) + " types: pass one of hexnode.types() instead");
                return all[0];
            }();
            HexMesh m = run_released([&](const std::atomic<bool>&) { return local_mesh(t, optimised); });
            return py::make_tuple(points_array(std::move(m.points)), hexes_array(std::move(m.hexes)));
        },
        py::arg("type"), py::arg("optimised") = true,
        "(points, hexes) of the star of a node type (hexnode local-mesh): one hex per triangle of T around a centre vertex whose link is T, "
        "optimised by default. type: a Triangulation, or a signature with one type. ValueError when no valid embedding is reached.");
    mod.def(
        "write_mesh",
        [](const std::string& path, const PointArray& points, const IndexArray& hexes, const std::string& title, const std::string& encoding,
           const py::object& point_data, const py::object& cell_data) {
            const HexMesh m = mesh_of(points, hexes);
            MeshFields fields;
            fields.point = fields_of(point_data, m.points.size(), "point");
            fields.cell = fields_of(cell_data, m.hexes.size(), "cell");
            const MeshWriteOptions o{title, parse_mesh_encoding(encoding), &fields};
            if (!mesh_format_of(path)) throw InputError(path + ": " + mesh_extensions_text());
            AtomicFile f(path);
            write_hex_mesh(m, path, f.stream(), o);
            f.commit();
        },
        py::arg("path"), py::arg("points"), py::arg("hexes"), py::arg("title") = "hexnode", py::arg("encoding") = "auto", py::arg("point_data") = py::none(),
        py::arg("cell_data") = py::none(),
        "Write a hex mesh in the format its extension names (.vtk, .vtu, .mesh, .msh), atomically (a temporary file renamed into place). encoding: "
        "\"auto\" (the format's default: ASCII .vtk, zlib-compressed .vtu), \"ascii\", \"binary\" or \"zlib\" (.vtu). point_data, cell_data: {name: "
        "one value per point / hex} written as VTK point and cell data (integer arrays as Int32), .vtk and .vtu only. ValueError for an encoding "
        "or data the format does not have.");
    mod.def(
        "scan",
        [](const PointArray& points, const IndexArray& hexes, const py::object& db) {
            const HexMesh m = mesh_of(points, hexes);
            const DbArgument a = db_of(db);
            return python_of(run_released([&](const std::atomic<bool>&) { return scan_hex_mesh(m, "(numpy arrays)", a.db); }));
        },
        py::arg("points"), py::arg("hexes"), py::arg("db") = "default",
        "The singular structure of a hex mesh: hexnode scan --json's report as a dict {hexes, vertices, singular_edges, nodes: [{vertex, position, "
        "signature, key, recipe, splits, recipe_source}], curves: [{valence, closed, edges, ends}], summary}, vertices 0-based. ValueError for a "
        "face in more than two hexes. Cost: the mesh's size plus one canonical form and recipe per node.");
    mod.def(
        "annotate",
        [](const PointArray& points, const IndexArray& hexes, const py::object& db) {
            const HexMesh m = mesh_of(points, hexes);
            const DbArgument a = db_of(db);
            ScanFields sf = run_released([&](const std::atomic<bool>&) { return scan_fields(m, scan_hex_mesh(m, "(numpy arrays)", a.db)); });
            auto data = [](std::vector<MeshField>& fs) {
                py::dict d;
                for (auto& f : fs) {
                    const auto n = static_cast<py::ssize_t>(f.values.size());
                    if (f.integer) {
                        std::vector<int32_t> v(f.values.begin(), f.values.end());
                        d[py::str(f.name)] = adopt<int32_t>(std::move(v), {n});
                    } else {
                        d[py::str(f.name)] = adopt<double>(std::move(f.values), {n});
                    }
                }
                return d;
            };
            py::dict out;
            out["point_data"] = data(sf.fields.point);
            out["cell_data"] = data(sf.fields.cell);
            out["legend"] = sf.legend;
            return out;
        },
        py::arg("points"), py::arg("hexes"), py::arg("db") = "default",
        "What ParaView colours a mesh by (scan --annotate): {point_data: {node_type, curve_valence}, cell_data: {scaled_jacobian}, legend}, "
        "node_type k >= 1 naming legend[k - 1] (0: not a node), curve_valence the valence of the singular curve through a vertex (0 elsewhere). "
        "Pass them to write_mesh or to_meshio.");
    mod.def(
        "quality",
        [](const PointArray& points, const IndexArray& hexes, const std::string& metric, int worst) {
            HexMesh m = mesh_of(points, hexes);
            QualityMetric qm = QualityMetric::corners;
            if (metric == "verdict") qm = QualityMetric::verdict;
            else if (metric != "corners") throw InputError("metric \"" + metric + "\" is neither corners nor verdict");
            if (worst < 0) throw InputError("worst = " + std::to_string(worst) + " is negative");
            return quality_dict(run_released([&](const std::atomic<bool>&) { return quality_report(m, qm, worst); }));
        },
        py::arg("points"), py::arg("hexes"), py::arg("metric") = "corners", py::arg("worst") = 10,
        "The scaled Jacobian of every hex (8 corners, or \"verdict\": and the centre): {hexes, min, mean, inverted, histogram (10 bins over (0, 1]), "
        "worst: [{hex, scaled_jacobian, centroid}], flipped (every hex was inverted and was read mirrored), per_hex: an (H,) float64 array}. Cost O(H log H).");

    const DecomposeOptions d;
    mod.def(
        "decompose",
        [](const PointArray& points, const IndexArray& hexes, const py::object& db, unsigned seed, int max_inflations, int max_candidates, int variants,
           int backtracks, int restarts, int escapes, bool relax, bool crossing, bool minimise, int relax_placements, double max_boundary_distance,
           int rings, bool keep_shape, double feature_angle, bool optimize, bool untangle, bool keep_inverted) {
            const HexMesh m = mesh_of(points, hexes);
            const DbArgument a = db_of(db);
            DecomposeOptions o;
            o.seed = seed, o.max_inflations = max_inflations, o.max_candidates = max_candidates, o.variants = variants;
            o.backtracks = backtracks, o.restarts = restarts, o.escapes = escapes, o.relax = relax, o.crossing = crossing;
            o.minimise = minimise, o.relax_placements = relax_placements, o.max_boundary_distance = max_boundary_distance, o.rings = rings;
            o.keep_shape = keep_shape, o.feature_angle = feature_angle, o.optimize = optimize, o.untangle = untangle, o.keep_inverted = keep_inverted;
            auto [r, report] = run_released([&](const std::atomic<bool>& stop) {
                o.progress = checkpoint(stop);
                o.stop = &stop;
                DecomposeResult r = decompose(m, a.db, o);
                const nlohmann::json result = scan_hex_mesh(r.mesh, "(numpy arrays)", a.db);
                nlohmann::json report = decompose_report(r, "(numpy arrays)", "", result, o.keep_shape);
                return std::pair(std::move(r), std::move(report));
            });
            return py::make_tuple(points_array(std::move(r.mesh.points)), hexes_array(std::move(r.mesh.hexes)), python_of(report));
        },
        py::arg("points"), py::arg("hexes"), py::arg("db") = "default", py::arg("seed") = d.seed, py::arg("max_inflations") = d.max_inflations,
        py::arg("max_candidates") = d.max_candidates, py::arg("variants") = d.variants, py::arg("backtracks") = d.backtracks, py::arg("restarts") = d.restarts,
        py::arg("escapes") = d.escapes, py::arg("relax") = d.relax, py::arg("crossing") = d.crossing, py::arg("minimise") = d.minimise,
        py::arg("relax_placements") = d.relax_placements, py::arg("max_boundary_distance") = d.max_boundary_distance, py::arg("rings") = d.rings,
        py::arg("keep_shape") = d.keep_shape, py::arg("feature_angle") = d.feature_angle, py::arg("optimize") = d.optimize, py::arg("untangle") = d.untangle,
        py::arg("keep_inverted") = d.keep_inverted,
        "Remove every singular node by sheet inflations (hexnode decompose; the same defaults, the options named as DecomposeOptions' fields: "
        "keep_shape=False is --free-boundary, crossing=False --no-crossing, optimize=False --no-optimize). Returns (points, hexes, report), the "
        "report as decompose --json's (report[\"complete\"] False when nodes are left: the mesh is then as far as it got). ValueError for an invalid "
        "input mesh or an option out of range. Ctrl-C stops it within one candidate sheet.");
    mod.def(
        "optimize",
        [](const PointArray& points, const IndexArray& hexes, const std::string& boundary, int max_iterations, double feature_angle) {
            HexMesh m = mesh_of(points, hexes);
            py::dict report = optimize_mesh_py(m, boundary, max_iterations, feature_angle);
            return py::make_tuple(points_array(std::move(m.points)), report);
        },
        py::arg("points"), py::arg("hexes"), py::arg("boundary") = "free", py::arg("max_iterations") = OptimizeOptions{}.max_iterations,
        py::arg("feature_angle") = d.feature_angle,
        "Maximise the minimum scaled Jacobian over the vertex positions (hexnode optimize): boundary \"free\" (the paper's protocol), \"fixed\", "
        "\"sliding\" (tangent planes, sharp edges fixed) or \"shape\" (--keep-shape: patches, feature curves and corners of the mesh's own boundary "
        "kept). Returns (points, report), the report as optimize --json's. Ctrl-C stops it at the next step.");
}
