// certificate_db.h - the SQLite certificate database (schema: results/SCHEMA.md).
//
// One row per node type (keyed by its nauty canonical graph6 key, stored in
// its canonical labelling as binary planar_code), one row per chosen split
// (the certificate, certificate.h), completeness claims per n, and run
// metadata. All writes go through transactions: an interrupted writer leaves
// the last committed state, which is valid. This is the only place where
// the enums of vocabulary.h become stored text and back.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "certificate.h"
#include "triangulation.h"

struct sqlite3;
struct sqlite3_stmt;

namespace hexnode {

/// How a database is opened.
///
///   access      file absent   schema              writes
///   read_only   error         must be complete    never (SQLITE_OPEN_READONLY)
///   read_write  error         must be complete    allowed
///   create      created       created/completed   allowed
///
/// A complete schema has the tables meta, types, splits and complete
/// (annotations and runs are optional: older files lack them).
enum class DbAccess { read_only, read_write, create };

/// How long a command waits for a database another process holds locked
/// (a writer inside a transaction) before it gives up and says so.
constexpr int kDatabaseBusyMilliseconds = 5000;

/// Whether a database file is at `path`: false when nothing is there (a
/// dangling symlink included); true for a regular file (or a symlink to
/// one). Throws InputError naming the path for anything else: a FIFO, a
/// socket, a device or a directory (SQLite would hang on a FIFO or fail
/// obscurely), or a path that cannot be examined (a symlink loop, a folder
/// without search permission). Never throws std::filesystem_error. Cost:
/// one stat.
bool database_exists(const std::string& path);

class CertificateDb {
public:
    /// Open the database at `path`. Throws InputError naming the file for a
    /// file that is absent (unless create), is not an SQLite database, is
    /// not a hexnode database, lacks a table of the complete schema (without
    /// create: "is incomplete"), has another schema version, or fails the
    /// integrity check. A hot journal (`path`-journal, left by a writer that
    /// was killed mid-transaction) is rolled back, which restores the last
    /// committed state, whenever the file can be written (`notice()` and warn() say so);
    /// where it cannot, the message says that the file is not damaged and how
    /// to roll the journal back. A path that is not a regular file is refused
    /// before SQLite opens it (database_exists). A database locked by another
    /// process is waited for kDatabaseBusyMilliseconds, then refused as
    /// locked. Every message names the path. Cost: one quick_check, O(file
    /// size).
    CertificateDb(const std::string& path, DbAccess access);
    ~CertificateDb();
    CertificateDb(const CertificateDb&) = delete;
    CertificateDb& operator=(const CertificateDb&) = delete;

    void begin();
    void commit();
    void rollback();

    void put_type(const TypeRow& t);          ///< insert or replace
    void put_split(const SplitRow& s);        ///< insert or replace (one per parent)
    void put_annotation(const std::string& key, const TreeAnnotation& a);  ///< insert or replace
    /// The search's annotation of a type's tree, or nullopt (none stored, or
    /// a database from before annotations).
    std::optional<TreeAnnotation> annotation(const std::string& key);
    /// The batch's certificates and claims, in one transaction (rolled back
    /// and rethrown on failure).
    void store(const CertificateBatch& batch);
    /// A type row, or nullopt. Throws InputError naming the database, the
    /// key and the column for a stored word that vocabulary.h does not know.
    std::optional<TypeRow> type(const std::string& key);
    std::optional<SplitRow> split_of(const std::string& parent);
    std::vector<TypeRow> types_with_signature(const std::string& signature);
    std::vector<TypeRow> all_types();
    /// Every leaf, and every certified type with its split (what a resumed
    /// search may keep), in (n, key) order, without planar codes and splits:
    /// about 100 bytes per type. Throws InputError for a malformed row.
    std::vector<SettledType> settled_types();
    long count_types();
    long count_splits();

    /// Completeness claim: the database holds all `count` types with n vertices
    /// (and max valence <= max_valence, 0 = unbounded).
    void claim_complete(const CompletenessClaim& c);
    std::vector<CompletenessClaim> claims();

    void set_meta(const std::string& key, const std::string& value);
    std::optional<std::string> meta(const std::string& key);
    void add_run(const std::string& command, const std::string& bounds, const std::string& started,
                 double seconds, const std::string& summary_json);

    const std::string& path() const { return path_; }
    /// What opening did that the user should hear about ("" when nothing):
    /// the rolled-back hot journal. It was also passed to warn() (error.h).
    const std::string& notice() const { return notice_; }

    /// Triangulation stored in a row (decoded planar code, validated).
    static Triangulation decode(const TypeRow& row);

private:
    sqlite3* db_ = nullptr;
    std::string path_, notice_;
    void exec(const std::string& sql);
    [[noreturn]] void fail(const std::string& what);
};

/// "0,3,5" <-> {0, 3, 5}. split_ints throws InputError naming the item
/// that is not a non-negative integer.
std::string join_ints(const std::vector<int>& v);
std::vector<int> split_ints(const std::string& s);

}  // namespace hexnode
