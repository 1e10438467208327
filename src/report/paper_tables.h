// paper_tables.h - the paper's tables, regenerated from the certificate
// database and the theorem run, as Markdown, LaTeX (booktabs) and CSV.
//
// Deterministic: the same inputs give byte-identical text (no dates, no
// timings; every number comes from the inputs or an exact computation).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "certificate_db.h"

namespace hexnode {

struct Table {
    std::string id;     ///< file stem, e.g. "table1_valence5"
    std::string title;
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> notes;  ///< below the table; the last names the sources
};

/// The six tables. `db_label` and `prove_label` are how the inputs are named
/// in the tables (the paths as given); `prove` may be null (table 4 then
/// says so). Cost: a few exact searches (fewest splits of the types with
/// n <= 10, about 20 s in all), the rest is database reads.
std::vector<Table> paper_tables(CertificateDb& db, const std::string& db_label, const nlohmann::json* prove,
                                const std::string& prove_label, int threads);

/// A signature the paper names, and where: its eight nodes, and every
/// signature in their recipes.
struct PaperSignature {
    std::string signature;  ///< "(0,3,6)"
    std::string where;      ///< "node (Sec. 3)", "in the recipe of (0,0,12)"
};
/// In the paper's order, each signature once (a node's entry first).
std::vector<PaperSignature> paper_signatures();

std::string to_markdown(const Table& t);
std::string to_latex(const Table& t);  ///< a booktabs tabular inside a table environment
std::string to_csv(const Table& t);    ///< RFC 4180 quoting; notes are not included

}  // namespace hexnode
