// hexnode splits: every split of a type, up to its automorphisms.
#include <iostream>

#include "canonical.h"
#include "commands.h"
#include "error.h"
#include "signature.h"
#include "split_orbits.h"

namespace hexnode::cli {

void add_splits(CLI::App& app) {
    auto* cmd = app.add_subcommand("splits", "Exhaustive: every split of a type, up to its automorphisms, with the children's signatures and keys");
    struct Opt {
        std::string what;
        int max_length = 0;
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file")->required();
    cmd->add_option("--max-length", o->max_length, "longest cycle considered (default: all)");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        auto types = looks_like_signature(o->what) ? types_with_signature(signature_arg(o->what), default_threads()) : read_types(o->what);
        if (types.empty()) throw InputError("no type with signature " + o->what);
        nlohmann::json all = nlohmann::json::array();
        for (auto& t : types) {
            auto list = all_splits(t, o->max_length);
            nlohmann::json j{{"key", canonical_key(t)}, {"signature", signature_of(t).str()}, {"splits", nlohmann::json::array()}};
            for (auto& s : list)
                j["splits"].push_back({{"cycle", s.cycle}, {"k", s.k}, {"left", s.sig1}, {"right", s.sig2}, {"left_key", s.key1},
                                       {"right_key", s.key2}, {"shrinking", s.shrinking}, {"orbit", s.orbit}});
            all.push_back(j);
            if (o->json) continue;
            std::cout << j["signature"].get<std::string>() << "  key=" << j["key"].get<std::string>() << "  " << list.size()
                      << " splits up to automorphism\n";
            for (auto& s : list)
                std::cout << "  +" << s.k << "  " << s.sig1 << " " << s.sig2 << "  cycle " << join_ints(s.cycle) << "  (orbit "
                          << s.orbit << (s.shrinking ? ", shrinking" : "") << ")  " << s.key1 << " " << s.key2 << "\n";
        }
        if (o->json) std::cout << all.dump(2) << "\n";
    });
}

}  // namespace hexnode::cli
