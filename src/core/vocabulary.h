// vocabulary.h - the words of a decomposition: one enum per idea, and the
// one table from each enum to its text.
//
// The certifier, the prover, the database and the tables all speak of a
// type's class, its status, the rule that settled it and what Proposition
// 1's construction did. They use these enums; text appears only where a
// value is stored or printed, and always through name() / parse() below,
// whose tables (vocabulary.cpp) are the only place the words are spelled.
//
//   enum          value                text                  meaning
//   TypeClass     regular              "regular"             every degree 4: the octahedron
//                 curve                "curve"               two vertices of equal degree != 4 (a bipyramid)
//                 node                 "node"                three or more vertices of degree != 4
//                 anomaly              "anomaly"             one, or two unequal, degrees != 4 (never seen)
//   TypeStatus    leaf                 "leaf"                a leaf of every decomposition
//                 certified            "certified"           a stored split decomposes it
//                 open                 "open"                no decomposition found
//   Rule          none                 ""                    not settled (open)
//                 leaf                 "leaf"                a curve or the octahedron
//                 base                 "base"                prove: degrees <= 5, certified in a database
//                 prop1                "prop1"               Proposition 1's split, both children smaller
//                 shrinking            "shrinking"           another split, both children smaller
//                 fixpoint             "fixpoint"            certify: a split found by the least fixpoint
//                 exception            "exception"           prove: no shrinking split; the exact search
//   Prop1Status   not_applicable       "not_applicable"      no vertex of degree >= 6
//                 no_path              "no_path"             degree >= 6, but no a, b and path
//                 found                "found"               a cycle, and its split is shrinking
//                 found_not_shrinking  "found_not_shrinking" a cycle, but a child is not smaller
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hexnode {

enum class TypeClass { regular, curve, node, anomaly };
enum class TypeStatus { leaf, certified, open };
enum class Rule { none, leaf, base, prop1, shrinking, fixpoint, exception };
enum class Prop1Status { not_applicable, no_path, found, found_not_shrinking };

/// The text of a value (table above). Never fails; cost O(1).
const char* name(TypeClass v);
const char* name(TypeStatus v);
const char* name(Rule v);
const char* name(Prop1Status v);

/// The value whose text is exactly `text`, or nullopt (no trimming, case
/// sensitive). Cost O(number of values).
template <class E>
std::optional<E> parse(std::string_view text);

}  // namespace hexnode
