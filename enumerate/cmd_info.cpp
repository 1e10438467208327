// hexnode info: describe each triangulation of a file.
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "atomic_file.h"
#include "canonical.h"
#include "commands.h"
#include "error.h"
#include "mesh_format.h"
#include "reader.h"
#include "signature.h"

namespace hexnode::cli {

std::optional<Triangulation> next_in(TriangulationReader& r, const std::string& file) {
    try {
        return r.next();
    } catch (const InputError& e) {
        throw InputError((file == "-" ? std::string("standard input") : file) + ": " + e.what());
    }
}

std::unique_ptr<std::istream> open_input(const std::string& path) {
    if (path == "-") {
        auto s = std::make_unique<std::stringstream>();
        *s << std::cin.rdbuf();
        return s;
    }
    if (std::filesystem::is_directory(path)) throw InputError(path + " is a directory, not a file");
    auto f = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*f) throw InputError("cannot open " + path + ": " + std::strerror(errno));
    return f;
}

std::pair<int, int> parse_part(const std::string& s) {
    auto slash = s.find('/');
    int i = 0, m = 0;
    try {
        if (slash == std::string::npos) throw 0;
        size_t u1 = 0, u2 = 0;
        i = std::stoi(s.substr(0, slash), &u1);
        m = std::stoi(s.substr(slash + 1), &u2);
        if (u1 != slash || u2 != s.size() - slash - 1) throw 0;
    } catch (...) {
        throw InputError("--part \"" + s + "\": expected i/m with 1 <= i <= m, e.g. 2/7");
    }
    if (m < 1 || i < 1 || i > m) throw InputError("--part \"" + s + "\": expected 1 <= i <= m");
    return {i - 1, m};
}

bool stderr_is_terminal() { return ::isatty(2) == 1; }

Progress::Progress(bool quiet) : tty_(stderr_is_terminal()), quiet_(quiet), start_(std::chrono::steady_clock::now()), last_(start_) {}

std::function<void(const std::string&)> Progress::callback() {
    if (quiet_) return nullptr;
    return [this](const std::string& s) {
        std::lock_guard<std::mutex> lock(mu_);
        if (tty_) {
            std::cerr << "\r\033[K" << s << std::flush;
            return;
        }
        const auto now = std::chrono::steady_clock::now();
        if (printed_ && std::chrono::duration<double>(now - last_).count() < kProgressSeconds) return;
        printed_ = true;
        last_ = now;
        std::cerr << s << " (" << static_cast<long>(std::chrono::duration<double>(now - start_).count()) << " s)\n" << std::flush;
    };
}

void Progress::done() {
    if (tty_ && !quiet_) std::cerr << "\r\033[K" << std::flush;
}

void check_mesh_output(const std::string& out) {
    if (!mesh_format_of(out)) throw InputError("-o " + out + ": unknown mesh format (" + mesh_extensions_text() + ")");
    check_output_path(out);
}

std::string format(const char* fmt, ...) {
    va_list a, b;
    va_start(a, fmt);
    va_copy(b, a);
    const int n = std::vsnprintf(nullptr, 0, fmt, a);
    va_end(a);
    std::string s(n > 0 ? static_cast<size_t>(n) : 0, '\0');
    if (n > 0) std::vsnprintf(s.data(), s.size() + 1, fmt, b);
    va_end(b);
    return s;
}

nlohmann::json describe(const Triangulation& t) {
    auto cf = canonical_form(t);
    auto ms = map_symmetry(t);
    auto cls = classify(t);
    auto deg = t.degrees();
    std::sort(deg.rbegin(), deg.rend());
    nlohmann::json j;
    j["n"] = t.n();
    j["signature"] = signature_of(t).str();
    j["class"] = cls.name();
    if (!cls.valences.empty()) j["valences"] = cls.valences;
    j["key"] = cf.key;
    j["aut"] = cf.aut_order;
    j["chiral"] = ms.chiral;
    j["degrees"] = deg;
    if (cf.aut_order != ms.automorphisms)
        throw std::logic_error("nauty |Aut| = " + std::to_string(cf.aut_order) + " but the map has " +
                               std::to_string(ms.automorphisms) + " automorphisms");
    return j;
}

void add_info(CLI::App& app) {
    auto* cmd = app.add_subcommand("info", "Describe each triangulation: n, signature, class, canonical key, |Aut|, chirality, degrees");
    struct Opt {
        std::string file = "-", format = "auto";
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("file", o->file, "input file, - for standard input")->capture_default_str();
    cmd->add_option("--format", o->format, "planar_code, ascii, graph6, faces or auto")->capture_default_str();
    cmd->add_flag("--json", o->json, "one JSON array of objects");
    cmd->callback([o] {
        auto in = open_input(o->file);
        auto r = [&] {
            try {
                return TriangulationReader(*in, parse_format(o->format));
            } catch (const InputError& e) {
                throw InputError(o->file + ": " + e.what());  // which file is a mesh, or unreadable
            }
        }();
        nlohmann::json all = nlohmann::json::array();
        long count = 0;
        while (auto t = next_in(r, o->file)) {
            ++count;
            auto j = describe(*t);
            if (o->json) {
                all.push_back(j);
                continue;
            }
            std::string degs;
            for (int d : j["degrees"]) degs += (degs.empty() ? "" : ",") + std::to_string(d);
            std::string cls = j["class"];
            if (j.contains("valences")) cls = classify(*t).str();
            std::cout << "#" << count << "  n=" << j["n"].get<int>() << "  signature=" << j["signature"].get<std::string>()
                      << "  class=" << cls << "  key=" << j["key"].get<std::string>() << "  aut=" << j["aut"].get<long>()
                      << "  chiral=" << (j["chiral"].get<bool>() ? "yes" : "no") << "  degrees=" << degs << "\n";
        }
        if (o->json) std::cout << all.dump(2) << "\n";
        if (count == 0) throw InputError("no triangulation in " + o->file);
    });
}

}  // namespace hexnode::cli
