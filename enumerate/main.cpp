// build/hexnode: the command-line front end. Only this file turns library
// exceptions into exit codes (the table is in commands.h and docs/architecture.md):
// 0 done, 1 a check answered no, 2 bad input (the message names the problem
// and where), 3 the search ended with open types, 4 internal error.
#include <iostream>

#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "git_commit.h"  // generated at build time: HEXNODE_GIT_COMMIT

int main(int argc, char** argv) {
    CLI::App app{"hexnode: singular nodes of hex meshes as sphere triangulations, and their\n"
                 "decomposition into singular curves (Zhang et al., \"Local Decomposition of\n"
                 "Hexahedral Singular Nodes into Singular Curves\")."};
    app.set_version_flag("--version", std::string(HEXNODE_VERSION) + " (" + HEXNODE_GIT_COMMIT + ")");
    app.require_subcommand(1);
    hexnode::set_warning_handler([](const std::string& w) { std::cerr << "hexnode: warning: " << w << "\n"; });
    hexnode::remove_temporaries_on_signals();  // an interrupted run leaves no PATH.tmp-PID behind
    hexnode::cli::add_info(app);
    hexnode::cli::add_enumerate(app);
    hexnode::cli::add_split(app);
    hexnode::cli::add_certify(app);
    hexnode::cli::add_query(app);
    hexnode::cli::add_splits(app);
    hexnode::cli::add_check_recipe(app);
    hexnode::cli::add_minimal(app);
    hexnode::cli::add_prove(app);
    hexnode::cli::add_tables(app);
    hexnode::cli::add_scan(app);
    hexnode::cli::add_local_mesh(app);
    hexnode::cli::add_decompose(app);
    hexnode::cli::add_quality(app);
    hexnode::cli::add_compare(app);
    hexnode::cli::add_optimize(app);
    hexnode::cli::add_untangle(app);
    hexnode::cli::add_refine(app);
    hexnode::cli::add_convert(app);
    hexnode::cli::add_draw(app);
    hexnode::cli::add_draw_recipe(app);
    hexnode::cli::add_atlas(app);
    hexnode::cli::add_run(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? hexnode::cli::kExitOk : hexnode::cli::kExitBadInput;
    } catch (const hexnode::cli::ExitCode& e) {
        return e.code;
    } catch (const hexnode::InputError& e) {
        std::cerr << "hexnode: error: " << e.what() << "\n";
        return hexnode::cli::kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "hexnode: internal error: " << e.what() << "\n";
        return hexnode::cli::kExitInternal;
    }
    return hexnode::cli::kExitOk;
}
