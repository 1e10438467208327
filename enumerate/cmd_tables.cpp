// hexnode tables: regenerate paper_tables/ from the database and the theorem run.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "atomic_file.h"
#include "certificate_db.h"
#include "commands.h"
#include "error.h"
#include "paper_tables.h"
#include "quality_table.h"

namespace hexnode::cli {

TablesWritten write_tables(const std::string& db_path, const std::string& prove_path, const std::string& out_dir,
                           const std::optional<std::string>& meshes, bool quiet) {
    if (!database_exists(db_path)) throw InputError("database " + db_path + " does not exist: " + database_advice());
    CertificateDb db(db_path, DbAccess::read_only);
    nlohmann::json prove;
    bool have_prove = false;
    if (!prove_path.empty()) {
        std::ifstream in(prove_path);
        if (!in) throw InputError("cannot open the theorem run " + prove_path);
        try {
            prove = nlohmann::json::parse(in);
            prove.at("rows");
            prove.at("exceptions");
        } catch (const std::exception& e) {
            throw InputError("theorem run " + prove_path + " is not a prove report: " + e.what());
        }
        have_prove = true;
    }
    auto tables = paper_tables(db, db_path, have_prove ? &prove : nullptr, prove_path,
                               std::max(1u, std::thread::hardware_concurrency()));
    TablesWritten w;
    if (meshes) {
        Progress progress(quiet);
        auto rows = measure_table1(&db, *meshes, progress.callback(), static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 256u)));
        progress.done();
        Table t = table1_scaled_jacobian(rows, *meshes);
        t.notes.push_back("source: database " + db_path + ", meshes " + *meshes + "; regenerate with: hexnode tables --db " + db_path +
                          " --meshes " + *meshes + " --out paper_tables");
        tables.insert(tables.begin(), t);
        w.table1 = to_json(rows);
    }
    std::filesystem::create_directories(out_dir);
    std::vector<std::string>& files = w.files;
    for (auto& t : tables)
        for (auto [ext, text] : {std::pair{".md", to_markdown(t)}, std::pair{".tex", to_latex(t)}, std::pair{".csv", to_csv(t)}}) {
            std::string p = out_dir + "/" + t.id + ext;
            AtomicFile f(p);
            f.stream() << text;
            f.commit();
            files.push_back(p);
        }
    return w;
}

void add_tables(CLI::App& app) {
    auto* cmd = app.add_subcommand("tables", "Regenerate the paper's tables (Markdown, LaTeX, CSV) from the database and the theorem run");
    struct Opt {
        std::string db = default_database(), prove = "results/prove-n18.json", out = "paper_tables";
        std::string meshes = "../shared/meshes";
        bool json = false, no_table1 = false, quiet = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--db", o->db, "certificate database")->capture_default_str();
    cmd->add_option("--prove", o->prove, "theorem run report (\"\" for none)")->capture_default_str();
    cmd->add_option("--out", o->out, "output folder")->capture_default_str();
    cmd->add_option("--meshes", o->meshes, "folder of Table 1's whole meshes (hex_sphere.vtk, tetpadded.vtk, Lpadded.vtk, Cpadded.vtk, "
                                           "hex_ellipsoid_coarse.vtk; rows of absent files say so)")
        ->capture_default_str();
    cmd->add_flag("--no-table1", o->no_table1, "skip table1_scaled_jacobian (about a minute of optimisation)");
    cmd->add_flag("--json", o->json, "list the files written as JSON");
    cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr (elsewhere than on a terminal: one every 10 s)");
    cmd->callback([o] {
        auto w = write_tables(o->db, o->prove, o->out, o->no_table1 ? std::nullopt : std::optional<std::string>(o->meshes), o->quiet);
        if (o->json) {
            std::cout << nlohmann::json{{"files", w.files}, {"table1_scaled_jacobian", w.table1}}.dump(2) << "\n";
            return;
        }
        std::cout << "tables: " << w.files.size() << " files in " << o->out << "\n";
    });
}

}  // namespace hexnode::cli
