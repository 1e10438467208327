// type_query.h - what `hexnode query` says of a stored type: its facts, its
// decomposition tree and how good the tree is, as JSON and as text. The
// command line and the Python module (hexnode/) print the same.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "certificate.h"
#include "signature.h"

namespace hexnode {

class CertificateDb;

/// The stored types with signature `sig`. Throws InputError saying why there
/// are none: Euler's formula rules the signature out, the database's class
/// holds every type of that size and none has it, or the signature is
/// outside the class (with the commands that decompose it on the fly).
/// Cost: one indexed read.
std::vector<TypeRow> query_rows(CertificateDb& db, const Signature& sig);

struct TypeQuery {
    /// {key, signature, n, class, status, tree_size, depth} and, for a leaf,
    /// {leaf}, else {split: {k, cycle, rule, left, right}} (the children in
    /// the same form), quality_bound, class (the database's), order
    /// ("best", "splits" or "first"), exact and, when ordered, optimum and gap.
    nlohmann::json json;
    /// The lines `hexnode query` prints for the type: "(0,0,12)  key=...
    /// n=12  aut=120  class=node  splits=...", what the tree is (its order
    /// and quality bound), then the tree, a split or leaf per line,
    /// indented by depth.
    std::vector<std::string> lines;
};

/// The query of stored type r. Throws InputError naming the database for a
/// damaged tree (database_tree). Cost: O(tree size) reads.
TypeQuery query_type(CertificateDb& db, const TypeRow& r);

/// N of a database class text "n<=12 ..." (0 when it has none).
int class_max_n(const std::string& cls);

}  // namespace hexnode
