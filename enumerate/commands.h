// commands.h - the subcommands of build/hexnode, and what they share.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "certificate_db.h"
#include "hex_mesh.h"
#include "generator.h"
#include "option_range.h"
#include "reader.h"
#include "shape_comparison.h"
#include "signature.h"
#include "triangulation.h"

namespace hexnode::cli {

/// The committed certificate database, relative to a clone's root.
inline constexpr const char* kDefaultDb = "results/certificates-n12.sqlite";

/// The default --db of every command that reads a database: $HEXNODE_DB
/// when it is set; else the first of kDefaultDb under the working folder
/// and kDefaultDb under the program's folder's parent (build/hexnode sits
/// in the clone, so the committed database is found from anywhere) that
/// exists; else kDefaultDb, which the command then reports missing with
/// database_advice(). Cost: two stat calls.
std::string default_database();
/// "pass --db PATH or set HEXNODE_DB (looked for ... in ... and ...)":
/// advice for a missing database that works from any folder.
std::string database_advice();

/// An option's range (option_range.h) as a CLI11 check: the command line
/// refuses a value outside it before the library sees it, naming the flag,
/// and --help shows the range.
template <class T>
CLI::Validator in_range(const OptionRange<T>& r) {
    return CLI::Range(r.lo, r.hi);
}
/// The same, where 0 means "none" (a valence bound).
template <class T>
CLI::Validator in_range_or_zero(const OptionRange<T>& r) {
    CLI::Validator v = CLI::Range(r.lo, r.hi) | CLI::Range(T{0}, T{0});
    v.description("0 or in [" + std::to_string(r.lo) + " - " + std::to_string(r.hi) + "]");
    return v;
}

void add_info(CLI::App& app);
void add_split(CLI::App& app);
void add_run(CLI::App& app);
void add_enumerate(CLI::App& app);
void add_certify(CLI::App& app);
void add_query(CLI::App& app);
void add_splits(CLI::App& app);
void add_check_recipe(CLI::App& app);
void add_minimal(CLI::App& app);
void add_prove(CLI::App& app);
void add_tables(CLI::App& app);
void add_scan(CLI::App& app);
void add_local_mesh(CLI::App& app);
void add_draw(CLI::App& app);
void add_draw_recipe(CLI::App& app);
void add_atlas(CLI::App& app);
void add_decompose(CLI::App& app);
void add_quality(CLI::App& app);
void add_compare(CLI::App& app);
void add_optimize(CLI::App& app);
void add_untangle(CLI::App& app);
void add_refine(CLI::App& app);
void add_convert(CLI::App& app);
/// The atlas (atlas.h) from a database path and mesh files or folders; the report as JSON.
/// Progress lines as Progress prints them, none when quiet.
nlohmann::json build_atlas(const std::string& db_path, const std::string& out, int max_n, bool paper, const std::vector<std::string>& meshes,
                           bool quiet = false);
/// What write_tables wrote: the files, and Table 1's measurements (seconds
/// included; null when it was not regenerated).
struct TablesWritten {
    std::vector<std::string> files;
    nlohmann::json table1;
};
/// Write every table (.md, .tex, .csv) into out_dir. Table 1
/// (quality_table.h) takes its whole meshes from `meshes`; without a value
/// it is not regenerated (the committed files stay). Progress lines while
/// Table 1 is measured, none when quiet.
TablesWritten write_tables(const std::string& db, const std::string& prove, const std::string& out_dir,
                           const std::optional<std::string>& meshes, bool quiet = false);

/// The exit codes of build/hexnode (docs/architecture.md, "Exit codes"); main() alone
/// returns them.
///
///   code  meaning                                   who
///   0     done, or a check answered yes             every command
///   1     a check answered no                       check-recipe; run (the database did not verify)
///   2     bad input or usage                        every command (InputError, CLI11's parse errors)
///   3     the search ended with open types          certify, minimal, prove, run
///         (or the work with a part left undone)     decompose (nodes left), optimize --onto (off the surface)
///   4     internal error (a bug: please report it)  any
constexpr int kExitOk = 0, kExitNo = 1, kExitBadInput = 2, kExitOpen = 3, kExitInternal = 4;

/// Thrown by a subcommand that finished its report and wants this exit code.
struct ExitCode {
    int code;
};

/// r.next(), with the file's name put before an InputError's message
/// ("in.txt: line 3: ..."), so that every reading error names its file.
std::optional<Triangulation> next_in(TriangulationReader& r, const std::string& file);

/// An input stream for a path, "-" meaning standard input (read whole, so
/// that the format can be detected). Throws InputError if it cannot be opened.
std::unique_ptr<std::istream> open_input(const std::string& path);

/// "(0,0,12)", or "0,0,12" when no file has that name: a signature.
/// Defined with the others of this group in type_arguments.cpp.
bool looks_like_signature(const std::string& s);
/// parse_signature, also without the parentheses. InputError as it.
Signature signature_arg(const std::string& s);
/// The triangulations of a file ("-": standard input), each in its
/// canonical labelling. InputError naming the file when it holds none or a
/// record is bad.
std::vector<Triangulation> read_types(const std::string& file);
/// The hardware's thread count, at least 1.
int default_threads();

/// The one type named by a signature (with --key when several share it) or
/// by a file holding one triangulation, in its canonical labelling. Throws
/// InputError listing the keys when the choice is ambiguous.
/// A signature's types are generated (generator.h). local-mesh, draw and
/// draw-recipe take it.
Triangulation resolve_one_type(const std::string& what, const std::string& key);

/// n, signature, class, key, |Aut|, chirality, degrees of t, as JSON.
nlohmann::json describe(const Triangulation& t);

/// True when standard error is a terminal (progress lines go there then).
bool stderr_is_terminal();

/// Progress on stderr for the library's one-line status callbacks: on a
/// terminal one line rewritten in place; elsewhere (a log file, a batch
/// job) plain lines, the first at once and then at most one every
/// kProgressSeconds, with the seconds since the start; none when quiet.
class Progress {
public:
    static constexpr double kProgressSeconds = 10;
    explicit Progress(bool quiet);
    /// The callback to hand to the library (empty when quiet).
    std::function<void(const std::string&)> callback();
    /// Clear a terminal's line (before the report is printed).
    void done();

private:
    bool tty_, quiet_, printed_ = false;
    std::chrono::steady_clock::time_point start_, last_;
    std::mutex mu_;  // the library may report from worker threads (prove)
};

/// A mesh output given with -o, checked before any work: a known format
/// (by extension) at a path that can be written (check_output_path).
/// InputError otherwise.
void check_mesh_output(const std::string& out);

/// The boundary of a command's result measured against a reference mesh
/// (the command's input, or the original part given with --reference):
/// both ways and the reference's feature edges (shape_comparison.h). Issue
/// 44: every report measures from the original, both ways.
struct ShapeFigures {
    std::string reference;  ///< the reference's path, as given
    ShapeComparison c;      ///< compare_shapes(reference, result)
};
/// Measures `result` against `reference` (read from reference_path when
/// that is not empty, else `input`, whose path is input_path). Throws
/// InputError for a reference that cannot be read or has no boundary.
ShapeFigures shape_figures(const std::string& input_path, const HexMesh& input, const std::string& reference_path, const HexMesh& result,
                           double feature_angle, bool strict, bool drop_cells);
/// "boundary 0.426% / 0.359% off (to / from bone.mesh), features 162 of 173 kept".
std::string shape_text(const ShapeFigures& f);
/// Adds "reference", "boundary_to_input", "input_to_boundary",
/// "input_features" and "input_features_kept" ("input": the reference).
void add_shape_json(nlohmann::json& j, const ShapeFigures& f);

/// printf into a std::string of whatever length it needs (a report line
/// holding a long path or long coordinates is never cut).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

/// "--part i/m" as (i - 1, m), 1 <= i <= m; anything else ("3", "1/2/3",
/// "0/4", "2/x") throws InputError with the accepted form.
std::pair<int, int> parse_part(const std::string& s);

/// Before an enumeration: the expected count (OEIS A000109 for n <= 20,
/// extrapolated beyond by the last ratio; an upper bound under a valence
/// bound; divided among --part's parts) and time (a calibration run at
/// n = 13, one thread, measured now). Prints the estimate on standard error
/// when it exceeds a minute; beyond a day of work it throws InputError
/// (exit 2) unless `yes`. Cost: about 0.05 s of calibration, only when the
/// run is not obviously small (N >= 15).
void check_enumeration_size(const GeneratorOptions& g, bool yes, const std::string& command);

}  // namespace hexnode::cli
