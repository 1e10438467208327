// The type arguments that several subcommands share (commands.h): a
// signature or a file of triangulations, and the default thread count.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include "canonical.h"
#include "commands.h"
#include "error.h"
#include "generator.h"
#include "reader.h"
#include "signature.h"

namespace hexnode::cli {

namespace {

/// kDefaultDb beside the program: its folder's parent (the clone's root for
/// build/hexnode), or "" when /proc/self/exe cannot be read.
std::string database_beside_program() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec || exe.empty()) return "";
    return (exe.parent_path().parent_path() / kDefaultDb).string();
}

}  // namespace

std::string default_database() {
    if (const char* env = std::getenv("HEXNODE_DB"); env && *env) return env;
    std::error_code ec;
    if (std::filesystem::exists(kDefaultDb, ec)) return kDefaultDb;
    if (const std::string beside = database_beside_program(); !beside.empty() && std::filesystem::exists(beside, ec)) return beside;
    return kDefaultDb;
}

std::string database_advice() {
    if (const char* env = std::getenv("HEXNODE_DB"); env && *env) return "HEXNODE_DB names " + std::string(env) + ", which is not there: fix it or pass --db PATH";
    const std::string beside = database_beside_program();
    return "pass --db PATH or set HEXNODE_DB (looked for " + std::string(kDefaultDb) + " in the working folder" +
           (beside.empty() ? std::string() : " and at " + beside) + "; the repository commits it)";
}

/// "(0,0,12)", or "0,0,12" when no file has that name: a signature.
bool looks_like_signature(const std::string& s) {
    auto p = s.find_first_not_of(" \t");
    if (p != std::string::npos && s[p] == '(') return true;
    return s.find(',') != std::string::npos && s.find_first_not_of("0123456789, \t") == std::string::npos &&
           !std::filesystem::exists(s);
}

/// parse_signature, also without the parentheses.
Signature signature_arg(const std::string& s) {
    auto p = s.find_first_not_of(" \t");
    return parse_signature(p != std::string::npos && s[p] == '(' ? s : "(" + s + ")");
}

std::vector<Triangulation> read_types(const std::string& file) {
    auto in = open_input(file);
    TriangulationReader r(*in);
    std::vector<Triangulation> out;
    while (auto t = next_in(r, file)) out.push_back(t->relabelled(canonical_form(*t).canon));
    if (out.empty()) throw InputError("no triangulation in " + file);
    return out;
}

int default_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

Triangulation resolve_one_type(const std::string& what, const std::string& key) {
    std::vector<Triangulation> types;
    if (!what.empty() && what[0] == '(') {
        types = types_with_signature(parse_signature(what), 1);
    } else {
        auto in = open_input(what);
        TriangulationReader r(*in);
        while (auto t = r.next()) types.push_back(t->relabelled(canonical_form(*t).canon));
    }
    if (!key.empty()) {
        std::vector<Triangulation> k;
        for (auto& t : types)
            if (canonical_key(t) == key) k.push_back(t);
        types = k;
    }
    if (types.empty()) throw InputError("no such type: " + what + (key.empty() ? "" : " with key " + key));
    if (types.size() > 1) {
        std::string keys;
        for (auto& t : types) {
            keys += ' ';
            keys += canonical_key(t);
        }
        throw InputError(std::to_string(types.size()) + " types have signature " + what + "; choose one with --key:" + keys);
    }
    return types[0];
}

}  // namespace hexnode::cli
