#include "quality_table.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "decomposition.h"
#include "error.h"
#include "generator.h"
#include "local_mesh.h"
#include "mesh_format.h"
#include "signature.h"
#include "singular_graph.h"

namespace hexnode {

namespace {

const double kPi = std::acos(-1.0);
const double kBound400 = 4.0 / (3.0 * std::sqrt(3.0));
const double kBound0012 = std::sqrt(2.0 * (5.0 + std::sqrt(5.0))) / 5.0;

/// The paper's Table 1, as printed: mesh, original, decomposed, bound.
struct PaperRow {
    const char* name;
    const char* file;  ///< "" for a local mesh of the node `name`
    const char* original;
    const char* decomposed;
    const char* bound;
};
constexpr PaperRow kPaper[] = {
    {"(4,0,0)", "", "0.769", "0.86", "0.866"},    {"(2,2,2)", "", "0.807", "0.862", "0.866"},
    {"(0,4,4)", "", "0.896", "0.943", "0.951"},   {"(1,3,3)", "", "0.822", "0.865", "0.866"},
    {"(0,3,6)", "", "0.863", "0.939", "0.951"},   {"(0,2,8)", "", "0.82", "0.937", "0.951"},
    {"(2,0,6)", "", "0.745", "0.856", "0.866"},   {"(0,0,12)", "", "0.761", "0.926", "0.951"},
    {"Sphere", "hex_sphere.vtk", "0.768", "0.849", "0.866"},
    {"Padded Tet", "tetpadded.vtk", "0.715", "0.812", "0.866"},
    {"G1", "Lpadded.vtk", "0.769", "0.811", "0.866"},
    {"G2", "Cpadded.vtk", "0.757", "0.820", "0.866"},
    {"Ellipsoid", "hex_ellipsoid_coarse.vtk", "0.767", "0.825", "0.866"},
};

std::string fmt(double x, const char* f = "%.4f") {
    char b[32];
    std::snprintf(b, sizeof b, f, x);
    return b;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

HexMesh local_mesh_of(const std::string& sig) {
    const auto types = types_with_signature(parse_signature(sig), 1);
    if (types.size() != 1) throw InputError("table 1: " + std::to_string(types.size()) + " types have signature " + sig);
    return local_mesh(types[0]);
}

/// A row's meshes between the two stages: decomposed, not yet optimised.
struct Pending {
    HexMesh original, decomposed;
    bool inflated = false;
};

void decompose_row(QualityRow& r, Pending& p, CertificateDb* db, const std::function<void(const std::string&)>& progress) {
    if (progress) progress("table 1: " + r.name + ": decompose");
    r.measured = true;
    r.hexes = static_cast<long>(p.original.hexes.size());
    r.original_bound = min_sj_upper_bound(p.original);
    const auto t0 = std::chrono::steady_clock::now();
    // The paper's protocol: the boundary free throughout (Table 1 optimises
    // both meshes with a free boundary), so no shape is kept here.
    DecomposeOptions paper;
    paper.keep_shape = false;
    DecomposeResult d = decompose(p.original, db, paper);
    r.decompose_seconds = seconds_since(t0);
    r.nodes = d.nodes_before;
    r.nodes_left = static_cast<long>(d.nodes_left.size());
    r.inflations = static_cast<int>(d.steps.size());
    r.hexes_decomposed = static_cast<long>(d.mesh.hexes.size());
    r.bound = min_sj_upper_bound(d.mesh, &r.bound_why);
    p.inflated = !d.steps.empty();
    p.decomposed = std::move(d.mesh);
}

/// Why a measured row falls short of the paper's decomposed figure.
std::string shortfall(const QualityRow& r) {
    const double paper_bound = std::stod(r.paper_bound);
    if (r.nodes_left > 0)
        return "the decomposition is incomplete, " + std::to_string(r.nodes_left) + " nodes are left (" + std::to_string(r.nodes) +
               " at the start; decompose's log says why)";
    if (r.bound < paper_bound - 5e-4)
        return "a different decomposition: it leaves " + r.bound_why + " (bound " + fmt(r.bound) + ") where the paper's leaves bound " +
               r.paper_bound;
    return "the same bound: the paper's mesh resolution and optimiser differ (here the mesh as given" +
           std::string(r.source.rfind("local-mesh", 0) == 0 ? ", one hex per link triangle; hexnode refine gives more freedom)" : ")");
}

}  // namespace

double min_sj_upper_bound(const HexMesh& m, std::string* why) {
    const SingularGraph g = singular_graph(m);
    double b = 1;
    std::string w = "none";
    auto take = [&](double x, const std::string& what) {
        if (x < b - 1e-12) {
            b = x;
            w = what;
        }
    };
    for (auto& e : g.edges)
        if (e.singular()) take(std::sin(2 * kPi / e.valence), "valence-" + std::to_string(e.valence) + " edges");
    for (int v : g.nodes) {
        const std::string s = signature_of(vertex_link(m, g, v)).str();
        if (s == "(4,0,0)") take(kBound400, "a (4,0,0) node");
        if (s == "(0,0,12)") take(kBound0012, "a (0,0,12) node");
    }
    if (why) *why = w;
    return b;
}

std::vector<QualityRow> measure_table1(CertificateDb* db, const std::string& meshes_dir,
                                       const std::function<void(const std::string&)>& progress, int threads) {
    if (threads < 1 || threads > 256) throw InputError("table 1: threads must be 1..256, not " + std::to_string(threads));
    std::vector<QualityRow> rows;
    std::vector<Pending> pending;
    // Stage 1, in order (the database is not shared between threads): the
    // meshes and their decompositions.
    for (const PaperRow& p : kPaper) {
        QualityRow r;
        Pending x;
        r.name = p.name;
        r.paper_original = p.original;
        r.paper_decomposed = p.decomposed;
        r.paper_bound = p.bound;
        const std::string file = p.file;
        const std::string path = meshes_dir + "/" + file;
        r.source = file.empty() ? "local-mesh " + r.name : file;
        if (file.empty()) x.original = local_mesh_of(r.name);
        else if (std::filesystem::exists(path)) x.original = read_hex_mesh(path, false);
        else r.missing = path + " is absent";
        if (r.missing.empty()) decompose_row(r, x, db, progress);
        rows.push_back(std::move(r));
        pending.push_back(std::move(x));
    }
    // Stage 2, in parallel: every optimisation is independent (and
    // deterministic), largest first.
    struct Job {
        size_t row;
        bool decomposed;
        size_t hexes;
    };
    std::vector<Job> jobs;
    for (size_t i = 0; i < rows.size(); ++i) {
        if (!rows[i].measured) continue;
        jobs.push_back({i, false, pending[i].original.hexes.size()});
        if (pending[i].inflated) jobs.push_back({i, true, pending[i].decomposed.hexes.size()});
    }
    std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.hexes > b.hexes; });
    std::atomic<size_t> next{0};
    std::mutex say;
    std::exception_ptr error;
    auto worker = [&] {
        for (size_t j; (j = next++) < jobs.size();) {
            const Job& job = jobs[j];
            QualityRow& r = rows[job.row];
            if (progress) {
                std::lock_guard<std::mutex> lock(say);
                progress("table 1: optimise " + r.name + (job.decomposed ? " decomposed" : " original") + " (" + std::to_string(job.hexes) +
                         " hexes; " + std::to_string(j + 1) + " of " + std::to_string(jobs.size()) + ")");
            }
            try {
                HexMesh& m = job.decomposed ? pending[job.row].decomposed : pending[job.row].original;
                (job.decomposed ? r.decomposed : r.original) = optimize_mesh(m, {});
            } catch (...) {
                std::lock_guard<std::mutex> lock(say);
                if (!error) error = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    for (size_t i = 0; i < rows.size(); ++i) {
        QualityRow& r = rows[i];
        if (!r.measured) continue;
        if (!pending[i].inflated) r.decomposed = r.original;  // nothing was inflated: the same mesh
        // The bounds are theorems: a value above one is a bug, not a result.
        if (r.original.after > r.original_bound + 1e-9 || r.decomposed.after > r.bound + 1e-9)
            throw std::logic_error("table 1: " + r.name + ": an optimised minimum exceeds its upper bound");
    }
    return rows;
}

Table table1_scaled_jacobian(const std::vector<QualityRow>& rows, const std::string& meshes_label) {
    Table t;
    t.id = "table1_scaled_jacobian";
    t.title = "Maximised minimum scaled Jacobian before and after singular decomposition (the paper's Table 1, measured)";
    t.columns = {"mesh",     "hexes",      "nodes", "inflations",     "hexes after",      "nodes left",
                 "original", "decomposed", "bound", "paper original", "paper decomposed", "paper bound"};
    std::vector<std::string> notes;
    for (auto& r : rows) {
        if (!r.measured) {
            t.rows.push_back({r.name, "-", "-", "-", "-", "-", "not measured", "not measured", "-", r.paper_original, r.paper_decomposed,
                              r.paper_bound});
            notes.push_back(r.name + ": not measured, " + r.missing + ".");
            continue;
        }
        t.rows.push_back({r.name, std::to_string(r.hexes), std::to_string(r.nodes), std::to_string(r.inflations), std::to_string(r.hexes_decomposed),
                          std::to_string(r.nodes_left), fmt(r.original.after), fmt(r.decomposed.after), fmt(r.bound), r.paper_original,
                          r.paper_decomposed, r.paper_bound});
        // Compared at the paper's printed precision.
        const double paper = std::stod(r.paper_decomposed);
        if (std::round(r.decomposed.after * 1000) < std::round(paper * 1000))
            notes.push_back(r.name + ": decomposed " + fmt(r.decomposed.after, "%.3f") + " < the paper's " + r.paper_decomposed + ": " +
                            shortfall(r) + ".");
        if (std::round(r.original.after * 1000) < std::round(std::stod(r.paper_original) * 1000))
            notes.push_back(r.name + ": original " + fmt(r.original.after, "%.3f") + " < the paper's " + r.paper_original +
                            " (the optimiser stops in a local optimum, or the paper's mesh differs).");
    }
    t.notes = {"original and decomposed: the minimum over all hex corners of the scaled Jacobian (8 corners per hex), maximised by "
               "hexnode optimize (free boundary); decomposed: after hexnode decompose (default options), optimised the same way (the mesh as far as "
               "it got when nodes are left). bound: the upper bound of the decomposed mesh's singular structure (valence-k edges "
               "sin(2 pi/k); a (4,0,0) node 0.7698, a (0,0,12) node 0.7608); no optimised value exceeds it (checked as each row is measured).",
               "local meshes: hexnode local-mesh (one hex per triangle of the node's link); whole meshes from " + meshes_label + "."};
    t.notes.insert(t.notes.end(), notes.begin(), notes.end());
    return t;
}

nlohmann::json to_json(const std::vector<QualityRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    auto opt = [](const OptimizeResult& o) {
        return nlohmann::json{{"before", o.before},         {"after", o.after},   {"evaluations", o.evaluations},
                              {"steps", o.steps},           {"seconds", o.seconds}, {"shortest_edge_ratio", o.shortest_edge_ratio}};
    };
    for (auto& r : rows) {
        nlohmann::json j{{"mesh", r.name},
                         {"source", r.source},
                         {"measured", r.measured},
                         {"paper", {{"original", r.paper_original}, {"decomposed", r.paper_decomposed}, {"bound", r.paper_bound}}}};
        if (!r.measured) {
            j["missing"] = r.missing;
        } else {
            j.update({{"hexes", r.hexes},
                      {"hexes_decomposed", r.hexes_decomposed},
                      {"nodes", r.nodes},
                      {"nodes_left", r.nodes_left},
                      {"inflations", r.inflations},
                      {"original_bound", r.original_bound},
                      {"bound", r.bound},
                      {"bound_from", r.bound_why},
                      {"original", opt(r.original)},
                      {"decomposed", opt(r.decomposed)},
                      {"decompose_seconds", r.decompose_seconds}});
        }
        a.push_back(j);
    }
    return a;
}

}  // namespace hexnode
