// hexnode check-recipe: whether a recipe "T = T1 +k T2" exists.
#include <iostream>

#include "commands.h"
#include "error.h"
#include "recipe.h"

namespace hexnode::cli {

int check_recipe_main(const std::string& text, bool json) {
    auto r = parse_recipe(text);
    auto c = check_recipe(r, default_threads());
    const int n = r.parent.n(), n1 = r.left.n(), n2 = r.right.n();
    nlohmann::json j{{"recipe", r.str()}};
    auto say = [&](bool ok, const std::string& msg) {
        j["exists"] = ok;
        j["message"] = msg;
        if (json) std::cout << j.dump(2) << "\n";
        else std::cout << msg << "\n";
        return ok ? kExitOk : kExitNo;
    };
    if (c.k_mismatch)
        return say(false, "no such split: " + r.str() + " needs k = |T1| + |T2| - |T| - 2 = " + std::to_string(c.k) + " (sizes " +
                              std::to_string(n1) + " + " + std::to_string(n2) + " - " + std::to_string(n) + " - 2)");
    if (c.k < 3) return say(false, "no such split: the sizes give join valence " + std::to_string(c.k) + " < 3");
    r.k = c.k;
    if (c.exists) {
        j["parent_key"] = c.parent_key;
        j["cycle"] = c.cycle;
        return say(true, r.str() + ": yes, split type " + c.parent_key + " along the " + std::to_string(c.k) + "-cycle " +
                             join_ints(c.cycle) + " (vertex labels of the key)");
    }
    j["types"] = c.types;
    j["cycles_checked"] = c.cycles;
    return say(false, "no such split: " + r.str() + " (exhaustive: all " + std::to_string(c.cycles) + " simple " + std::to_string(c.k) +
                          "-cycles of the " + std::to_string(c.types) + " types with signature " + r.parent.str() + ")");
}

void add_check_recipe(CLI::App& app) {
    auto* cmd = app.add_subcommand("check-recipe", "Is there a split PARENT = LEFT +k RIGHT? Exhaustive; exit 0 yes, 1 no");
    struct Opt {
        std::string recipe;
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("recipe", o->recipe, "e.g. \"(0,3,6)=(0,4,4)+5(0,4,4)\"; +n for any join valence")->required();
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        int rc = check_recipe_main(o->recipe, o->json);
        if (rc != 0) throw ExitCode{rc};
    });
}

}  // namespace hexnode::cli
