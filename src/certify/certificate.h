// certificate.h - a decomposition certificate as a value.
//
// The search (certifier.h) produces these; the database (certificate_db.h)
// stores and loads them; the checker (verify/) re-derives every fact in
// them from the stored triangulations. A certificate of type T says:
//
//   type   T's facts: key (nauty graph6 of T's canonical labelling), n,
//          signature, maximum valence, |Aut|, chirality, class, the planar
//          code in canonical labels, status, rule, Proposition 1's outcome,
//          and the size (splits) and depth of its decomposition tree;
//   split  for a certified T: the cycle C (in T's canonical labels), the
//          children's keys, and the vertex maps that carry the children
//          split() computes onto the children's stored labels:
//
//            T --split(C)--> T1', T2'     map1[v'] = label in T1 (child1)
//                                         map2[v'] = label in T2 (child2)
//
// A leaf (curve or octahedron) has tree size 0, depth 0 and no split; an
// open type has tree size and depth -1 and no split.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vocabulary.h"

namespace hexnode {

/// The facts of one node type (a row of the database's `types` table).
struct TypeRow {
    std::string key;
    int n = 0;
    std::string signature;
    int max_valence = 0;
    long aut = 0;
    bool chiral = false;
    TypeClass cls = TypeClass::node;
    std::string planar_code;  ///< binary planar_code (no header), canonical labels
    TypeStatus status = TypeStatus::open;
    Rule rule = Rule::none;   ///< none exactly when open
    Prop1Status prop1 = Prop1Status::not_applicable;
    long tree_size = 0;       ///< splits in the decomposition tree (-1: open)
    int depth = 0;            ///< height of the tree (0 for a leaf, -1: open)
};

/// The chosen split of a certified type (a row of `splits`).
struct SplitRow {
    std::string parent;
    std::vector<int> cycle;  ///< in the parent's canonical labels
    int k = 0;
    std::string child1, child2;     ///< keys of the left and right child
    std::vector<int> map1, map2;    ///< computed child vertex -> stored child label
    long tree_size = 0;
    int depth = 0;
};

/// What an exhaustive search (certify --order best or splits) says about a
/// type's stored tree (a row of `annotations`): claims of the search that
/// the checker does not re-derive, since that would need the search.
struct TreeAnnotation {
    double quality_bound = 0;  ///< min leaf_quality over the stored tree's leaves
    /// The fewest splits of any tree with that quality bound within the
    /// run's universe; the stored tree has tree_size - optimum more (0: the
    /// stored tree is optimal in the order).
    long optimum = 0;
};

/// One certificate: the type's facts, and its split when it is certified.
struct Certificate {
    TypeRow type;
    std::optional<SplitRow> split;
    std::optional<TreeAnnotation> annotation;
};

/// What a resumed search keeps of a type an earlier run settled (a leaf, or
/// a certified type whose split is stored): enough to use it as a child.
struct SettledType {
    std::string key;
    int n = 0;
    int max_valence = 0;
    Rule rule = Rule::leaf;  ///< leaf, prop1, shrinking or fixpoint
    Prop1Status prop1 = Prop1Status::not_applicable;
    long tree_size = 0;
    int depth = 0;
    std::string signature;  ///< only for rule fixpoint (the report lists those), else empty
};

/// "The store holds all `count` types with n vertices (and maximum valence
/// <= max_valence; 0 = unbounded)".
struct CompletenessClaim {
    int n = 0;
    long count = 0;
    int max_valence = 0;
};

/// What a search hands to its store at once: written in one transaction, so
/// that an interruption keeps either all of it or none.
struct CertificateBatch {
    std::vector<Certificate> certificates;
    std::vector<CompletenessClaim> claims;
};

}  // namespace hexnode

namespace hexnode {

/// An in-memory store of certificates (what the database holds, without
/// SQLite): a search can write into it, and tests read it back.
class CertificateSet {
public:
    /// Insert or replace every certificate of the batch (by key) and every
    /// claim (by n). Never throws but for memory.
    void add(const CertificateBatch& batch);
    /// The certificate of `key`, or null.
    const Certificate* find(const std::string& key) const;
    size_t size() const { return by_key_.size(); }
    /// Every certificate, in key order.
    std::vector<Certificate> all() const;
    const std::vector<CompletenessClaim>& claims() const { return claims_; }

private:
    std::vector<std::pair<std::string, Certificate>> by_key_;  // sorted by key
    std::vector<CompletenessClaim> claims_;                    // sorted by n
};

}  // namespace hexnode
