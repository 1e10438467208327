// hexnode split: split one triangulation along a cycle.
#include <iostream>

#include "canonical.h"
#include "certificate_db.h"
#include "commands.h"
#include "error.h"
#include "planar_code.h"
#include "reader.h"
#include "signature.h"
#include "split.h"

namespace hexnode::cli {

namespace {
std::vector<int> parse_cycle(const std::string& s) {
    try {
        return split_ints(s);
    } catch (const InputError& e) {
        throw InputError(std::string("--cycle: ") + e.what() + " (expected vertex indices, e.g. 0,3,5)");
    }
}

std::string code_text(const Triangulation& t) {
    if (t.n() <= 26) return to_planar_ascii(t);
    return serialise(t, Format::graph6);
}
}  // namespace

void add_split(CLI::App& app) {
    auto* cmd = app.add_subcommand("split", "Split a triangulation along a simple cycle into T1 (left side) and T2 (right side)");
    struct Opt {
        std::string file, cycle, format = "auto";
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("file", o->file, "input file (its first triangulation is split), - for standard input")->required();
    cmd->add_option("--cycle", o->cycle, "the cycle, comma-separated vertex indices (0-based)")->required();
    cmd->add_option("--format", o->format, "input format")->capture_default_str();
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        auto in = open_input(o->file);
        TriangulationReader r(*in, parse_format(o->format));
        auto t = r.next();
        if (!t) throw InputError("no triangulation in " + o->file);
        auto cyc = parse_cycle(o->cycle);
        auto res = split(*t, cyc);
        res.t1.validate();
        res.t2.validate();
        auto child = [&](const Triangulation& c, int apex, const std::vector<int>& map) {
            auto j = describe(c);
            j["apex"] = apex;
            j["planar_code"] = code_text(c);
            j["map"] = map;
            return j;
        };
        nlohmann::json j;
        j["parent"] = describe(*t);
        j["cycle"] = cyc;
        j["k"] = res.k;
        j["vertex_link"] = is_vertex_link(*t, cyc);
        j["t1"] = child(res.t1, res.apex1, res.map1);
        j["t2"] = child(res.t2, res.apex2, res.map2);
        if (o->json) {
            std::cout << j.dump(2) << "\n";
            return;
        }
        std::cout << j["parent"]["signature"].get<std::string>() << " = " << j["t1"]["signature"].get<std::string>() << " +"
                  << res.k << " " << j["t2"]["signature"].get<std::string>() << "\n";
        if (j["vertex_link"].get<bool>())
            std::cout << "note: the cycle is the link of one vertex; T2 is T itself\n";
        for (const char* side : {"t1", "t2"}) {
            const auto& c = j[side];
            std::cout << side << ": n=" << c["n"].get<int>() << "  signature=" << c["signature"].get<std::string>()
                      << "  class=" << c["class"].get<std::string>() << "  key=" << c["key"].get<std::string>()
                      << "  apex=" << c["apex"].get<int>() << "\n    " << c["planar_code"].get<std::string>() << "\n";
        }
    });
}

}  // namespace hexnode::cli
