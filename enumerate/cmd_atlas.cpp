// hexnode atlas: a static HTML site of node types, drawings and recipe trees.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "atlas.h"
#include "certificate_db.h"
#include "commands.h"
#include "error.h"
#include "mesh_format.h"

namespace hexnode::cli {

std::vector<std::string> mesh_files(const std::vector<std::string>& given) {
    std::vector<std::string> out;
    for (auto& g : given) {
        if (!std::filesystem::exists(g)) throw InputError("mesh " + g + " does not exist");
        if (!std::filesystem::is_directory(g)) {
            out.push_back(g);
            continue;
        }
        std::vector<std::string> in_dir;
        for (auto& f : std::filesystem::directory_iterator(g)) {
            if (f.is_regular_file() && mesh_format_of(f.path().string())) in_dir.push_back(f.path().string());
        }
        std::sort(in_dir.begin(), in_dir.end());
        out.insert(out.end(), in_dir.begin(), in_dir.end());
    }
    return out;
}

nlohmann::json build_atlas(const std::string& db_path, const std::string& out, int max_n, bool paper,
                           const std::vector<std::string>& meshes, bool quiet) {
    if (!database_exists(db_path)) throw InputError("database " + db_path + " does not exist: " + database_advice());
    CertificateDb db(db_path, DbAccess::read_only);
    AtlasOptions a;
    a.max_n = max_n;
    a.paper = paper;
    a.meshes = mesh_files(meshes);
    Progress progress(quiet);
    a.progress = progress.callback();
    auto r = write_atlas(db, out, a);
    progress.done();
    for (auto& w : r.warnings) std::cerr << "hexnode: warning: " << w << "\n";
    return {{"dir", out},
            {"types", r.types},
            {"enumerated", r.enumerated},
            {"paper", r.paper},
            {"from_meshes", r.from_meshes},
            {"from_recipes", r.from_recipes},
            {"trees_on_the_fly", r.on_the_fly},
            {"local_meshes", r.local_meshes},
            {"no_local_mesh", r.no_local_mesh},
            {"meshes", a.meshes},
            {"warnings", r.warnings}};
}

void add_atlas(CLI::App& app) {
    auto* cmd = app.add_subcommand("atlas", "Write a static HTML atlas: every type with n <= N, the paper's and the meshes' types, with drawings, recipe trees and local meshes");
    struct Opt {
        std::string db = default_database(), out;
        int max_n = 9;
        bool no_paper = false, json = false, quiet = false;
        std::vector<std::string> meshes;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--db", o->db, "certificate database")->capture_default_str();
    cmd->add_option("-o,--output", o->out, "output folder (replaced as a whole if it holds an atlas)")->required();
    cmd->add_option("--max-n", o->max_n, "every type with n <= N")->capture_default_str()->check(in_range(kAtlasMaxN));
    cmd->add_option("--meshes", o->meshes, "hex meshes (.vtk, .mesh) or folders of them whose node types are added");
    cmd->add_flag("--no-paper", o->no_paper, "leave out the paper's types");
    cmd->add_flag("--json", o->json, "the report as JSON");
    cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr (elsewhere than on a terminal: one every 10 s)");
    cmd->callback([o] {
        auto j = build_atlas(o->db, o->out, o->max_n, !o->no_paper, o->meshes, o->quiet);
        if (o->json) {
            std::cout << j.dump(2) << "\n";
            return;
        }
        std::cout << "atlas: " << j["types"] << " types (" << j["enumerated"] << " with n <= " << o->max_n << ", " << j["paper"]
                  << " from the paper, " << j["from_meshes"] << " from " << j["meshes"].size() << " meshes, " << j["from_recipes"]
                  << " in their decompositions), " << j["local_meshes"] << " local meshes -> " << o->out << "/index.html\n";
        if (!j["no_local_mesh"].empty()) std::cout << "no local mesh found for: " << j["no_local_mesh"].dump() << "\n";
    });
}

}  // namespace hexnode::cli
