// certificate_db.h - the SQLite certificate database (schema: results/SCHEMA.md).
//
// One row per node type (keyed by its nauty canonical graph6 key, stored in
// its canonical labelling as binary planar_code), one row per chosen split
// (the certificate), completeness claims per n, and run metadata. All writes
// go through transactions: an interrupted writer leaves the last committed
// state, which is valid.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "triangulation.h"

struct sqlite3;
struct sqlite3_stmt;

namespace hexnode {

struct TypeRow {
    std::string key;
    int n = 0;
    std::string signature;
    int max_valence = 0;
    long aut = 0;
    bool chiral = false;
    std::string cls;          ///< regular | curve | node | anomaly
    std::string planar_code;  ///< binary planar_code (no header), canonical labels
    std::string status;       ///< leaf | certified | open
    std::string rule;         ///< leaf | prop1 | shrinking | fixpoint | "" (open)
    std::string prop1;        ///< not_applicable | no_path | found | found_not_shrinking
    long tree_size = 0;       ///< splits in the decomposition tree
    int depth = 0;            ///< height of the tree (0 for a leaf)
};

struct SplitRow {
    std::string parent;
    std::vector<int> cycle;  ///< in the parent's canonical labels
    int k = 0;
    std::string child1, child2;     ///< keys of the left and right child
    std::vector<int> map1, map2;    ///< computed child vertex -> stored child label
    long tree_size = 0;
    int depth = 0;
};

class CertificateDb {
public:
    /// Open (create = make the file and schema if absent). Throws InputError
    /// naming the file for a file that is not an SQLite database, has another
    /// schema version, or fails the integrity check.
    CertificateDb(const std::string& path, bool create);
    ~CertificateDb();
    CertificateDb(const CertificateDb&) = delete;
    CertificateDb& operator=(const CertificateDb&) = delete;

    void begin();
    void commit();
    void rollback();

    void put_type(const TypeRow& t);          ///< insert or replace
    void put_split(const SplitRow& s);        ///< insert or replace (one per parent)
    std::optional<TypeRow> type(const std::string& key);
    std::optional<SplitRow> split_of(const std::string& parent);
    std::vector<TypeRow> types_with_signature(const std::string& signature);
    std::vector<TypeRow> all_types();
    long count_types();
    long count_splits();

    /// Completeness claim: the database holds all `count` types with n vertices
    /// (and max valence <= max_valence, 0 = unbounded).
    void claim_complete(int n, long count, int max_valence);
    std::vector<std::pair<int, long>> claims();

    void set_meta(const std::string& key, const std::string& value);
    std::optional<std::string> meta(const std::string& key);
    void add_run(const std::string& command, const std::string& bounds, const std::string& started,
                 double seconds, const std::string& summary_json);

    const std::string& path() const { return path_; }

    /// Triangulation stored in a row (decoded planar code, validated).
    static Triangulation decode(const TypeRow& row);

private:
    sqlite3* db_ = nullptr;
    std::string path_;
    void exec(const std::string& sql);
    [[noreturn]] void fail(const std::string& what);
};

/// "0,3,5" <-> {0, 3, 5}. split_ints throws InputError naming the item
/// that is not a non-negative integer.
std::string join_ints(const std::vector<int>& v);
std::vector<int> split_ints(const std::string& s);

}  // namespace hexnode
