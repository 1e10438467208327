// hexnode run: the whole pipeline on the embedded default bounds.
#include <iostream>

#include "commands.h"

namespace hexnode::cli {

void add_run(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "The main job: enumerate, certify, verify and regenerate the tables (default n <= 10)");
    cmd->callback([] {
        std::cout << "hexnode run: no pipeline stage is built yet\n"
                     "  enumerate  not built yet (issue 3)\n"
                     "  certify    not built yet (issue 4)\n"
                     "  verify     not built yet (issue 5)\n"
                     "  tables     not built yet (issue 7)\n";
    });
}

}  // namespace hexnode::cli
