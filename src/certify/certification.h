// certification.h - a certify run into a certificate database.
//
// certifier.h searches and hands out certificates; certificate_db.h stores
// them. This joins the two as `hexnode certify` and `hexnode run` do: load
// what an earlier run settled (when resuming), store each batch in its own
// transaction, and record the run (a `runs` row with the report, and
// meta.class with the class's bounds).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "certificate_db.h"
#include "certifier.h"

namespace hexnode {

/// Certify o's class into db. With resume, the leaves and certified types
/// db already holds are kept (certifier.h). `command` is recorded in the
/// runs row. Throws InputError for bad bounds and for database failures
/// (every batch stored before a failure stays). Cost: certify()'s, plus one
/// transaction per n.
CertifyReport certify_database(CertificateDb& db, const CertifyOptions& o, bool resume, const std::string& command);

/// The report as JSON (hexnode certify --json, and the runs row):
/// {db, max_vertices, max_valence, slack, minimal, rows: [{n, total, leaf,
/// prop1, shrinking, fixpoint, open, prop1_no_path, prop1_not_shrinking,
/// seconds}], exceptions: [{key, signature, resolved_by, tree_size}],
/// extra_types, splits, open, seconds}.
nlohmann::json certify_report_json(const CertifyReport& rep, const CertifyOptions& o, const std::string& db_path);

/// "fixpoint", or "open" for an exception that stays open.
std::string resolution_name(const CertifyReport::Exception& e);

}  // namespace hexnode
