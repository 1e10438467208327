#include "certificate_db.h"

#include <sqlite3.h>

#include <filesystem>
#include <sstream>

#include <unistd.h>

#include "error.h"
#include "git_commit.h"  // generated at build time: HEXNODE_GIT_COMMIT
#include "planar_code.h"

namespace hexnode {

namespace {
const char* kSchemaVersion = "1";

const char* kSchema = R"SQL(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS types(
  key TEXT PRIMARY KEY,
  n INTEGER NOT NULL,
  signature TEXT NOT NULL,
  max_valence INTEGER NOT NULL,
  aut INTEGER NOT NULL,
  chiral INTEGER NOT NULL,
  class TEXT NOT NULL,
  planar_code BLOB NOT NULL,
  status TEXT NOT NULL,
  rule TEXT NOT NULL,
  prop1 TEXT NOT NULL,
  tree_size INTEGER NOT NULL,
  depth INTEGER NOT NULL);
CREATE INDEX IF NOT EXISTS types_signature ON types(signature);
CREATE INDEX IF NOT EXISTS types_n ON types(n);
CREATE TABLE IF NOT EXISTS splits(
  parent TEXT PRIMARY KEY REFERENCES types(key),
  cycle TEXT NOT NULL,
  k INTEGER NOT NULL,
  child1 TEXT NOT NULL REFERENCES types(key),
  child2 TEXT NOT NULL REFERENCES types(key),
  map1 TEXT NOT NULL,
  map2 TEXT NOT NULL,
  tree_size INTEGER NOT NULL,
  depth INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS complete(
  n INTEGER PRIMARY KEY,
  count INTEGER NOT NULL,
  max_valence INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS annotations(
  key TEXT PRIMARY KEY REFERENCES types(key),
  quality_bound REAL NOT NULL,
  optimum INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS runs(
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  tool_version TEXT NOT NULL,
  git_commit TEXT NOT NULL,
  command TEXT NOT NULL,
  bounds TEXT NOT NULL,
  started TEXT NOT NULL,
  seconds REAL NOT NULL,
  summary TEXT NOT NULL);
)SQL";

/// SQLite's last error on `db`, said for a user: a lock held by another
/// process is named as such (SQLite's own words, "database is locked",
/// read as if the file were at fault).
std::string sqlite_reason(sqlite3* db) {
    const int code = sqlite3_errcode(db) & 0xff;
    if (code == SQLITE_BUSY || code == SQLITE_LOCKED)
        return "locked by another process (waited " + std::to_string(kDatabaseBusyMilliseconds / 1000) +
               " s for it; try again when that process has finished)";
    return sqlite3_errmsg(db);
}

/// An InputError naming the database file of `db` and what went wrong.
InputError sqlite_failure(sqlite3* db) {
    const char* file = sqlite3_db_filename(db, "main");
    return InputError("database " + std::string(file && *file ? file : "(unnamed)") + ": " + sqlite_reason(db));
}

struct Stmt {
    sqlite3_stmt* s = nullptr;
    Stmt(sqlite3* db, const char* sql) {
        if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) throw sqlite_failure(db);
    }
    ~Stmt() { sqlite3_finalize(s); }
    Stmt& text(int i, const std::string& v) {
        sqlite3_bind_text(s, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
        return *this;
    }
    Stmt& blob(int i, const std::string& v) {
        sqlite3_bind_blob(s, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
        return *this;
    }
    Stmt& integer(int i, long v) {
        sqlite3_bind_int64(s, i, v);
        return *this;
    }
    Stmt& real(int i, double v) {
        sqlite3_bind_double(s, i, v);
        return *this;
    }
    bool step() {
        int rc = sqlite3_step(s);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        throw sqlite_failure(sqlite3_db_handle(s));
    }
    std::string col_text(int i) {
        auto p = reinterpret_cast<const char*>(sqlite3_column_text(s, i));
        return p ? std::string(p, sqlite3_column_bytes(s, i)) : std::string();
    }
    std::string col_blob(int i) {
        auto p = static_cast<const char*>(sqlite3_column_blob(s, i));
        return p ? std::string(p, sqlite3_column_bytes(s, i)) : std::string();
    }
    long col_int(int i) { return sqlite3_column_int64(s, i); }
    double col_real(int i) { return sqlite3_column_double(s, i); }
    /// Ready for the next row (the bindings are all set again by the caller).
    void reset() { sqlite3_reset(s); }
};

/// The enum whose stored word is `text`; throws naming the column.
template <class E>
E word(const std::string& path, const std::string& key, const char* column, const std::string& text) {
    if (auto v = parse<E>(text)) return *v;
    throw InputError("database " + path + ": type " + key + ": " + column + " \"" + text + "\" is not a word hexnode knows");
}

/// An integer column of a type row, range-checked before it is narrowed
/// (a stored 4294967301 is not 5).
long in_range(Stmt& q, int col, long lo, long hi, const std::string& path, const std::string& who, const char* column) {
    const long v = q.col_int(col);
    if (v < lo || v > hi)
        throw InputError("database " + path + ": " + who + ": " + column + " " + std::to_string(v) + " outside " + std::to_string(lo) +
                         ".." + std::to_string(hi));
    return v;
}

TypeRow read_type(Stmt& q, const std::string& path) {
    TypeRow t;
    t.key = q.col_text(0);
    t.n = static_cast<int>(in_range(q, 1, 4, 100000, path, "type " + t.key, "n"));
    t.signature = q.col_text(2);
    t.max_valence = static_cast<int>(in_range(q, 3, 3, 100000, path, "type " + t.key, "max_valence"));
    t.aut = q.col_int(4);
    t.chiral = q.col_int(5) != 0;
    t.cls = word<TypeClass>(path, t.key, "class", q.col_text(6));
    t.planar_code = q.col_blob(7);
    t.status = word<TypeStatus>(path, t.key, "status", q.col_text(8));
    t.rule = word<Rule>(path, t.key, "rule", q.col_text(9));
    t.prop1 = word<Prop1Status>(path, t.key, "prop1", q.col_text(10));
    t.tree_size = q.col_int(11);
    t.depth = static_cast<int>(in_range(q, 12, -1, 100000, path, "type " + t.key, "depth"));
    if (t.status == TypeStatus::leaf && t.cls != TypeClass::curve && t.cls != TypeClass::regular)
        throw InputError("database " + path + ": type " + t.key + " " + t.signature + " has status leaf but class " + name(t.cls) +
                         ": only curves and the octahedron are leaves");
    return t;
}
const char* kTypeCols = "key, n, signature, max_valence, aut, chiral, class, planar_code, status, rule, prop1, tree_size, depth";
}  // namespace

std::string join_ints(const std::vector<int>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) {
        if (i) s += ',';
        s += std::to_string(v[i]);
    }
    return s;
}

std::vector<int> split_ints(const std::string& s) {
    std::vector<int> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) {
        size_t used = 0;
        int v = -1;
        try {
            v = std::stoi(item, &used);
        } catch (...) {
            used = 0;
        }
        if (used == 0 || used != item.size() || v < 0)
            throw InputError("\"" + item + "\" is not a non-negative integer (in the list \"" + s + "\")");
        out.push_back(v);
    }
    return out;
}

void CertificateDb::fail(const std::string& what) {
    throw InputError("database " + path_ + ": " + what);
}

void CertificateDb::exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        sqlite3_free(err);
        fail(sqlite_reason(db_));
    }
}

namespace {
/// The tables every reader needs (DbAccess's "complete schema").
constexpr const char* kRequiredTables[] = {"meta", "types", "splits", "complete"};
}  // namespace

bool database_exists(const std::string& path) {
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    if (st.type() == std::filesystem::file_type::not_found) return false;
    if (ec) throw InputError("database " + path + ": cannot be examined: " + ec.message());
    switch (st.type()) {
    case std::filesystem::file_type::regular: return true;
    case std::filesystem::file_type::directory: throw InputError("database " + path + ": is a folder, not a database file");
    case std::filesystem::file_type::fifo: throw InputError("database " + path + ": is a FIFO (a named pipe), not a database file");
    case std::filesystem::file_type::socket: throw InputError("database " + path + ": is a socket, not a database file");
    case std::filesystem::file_type::block:
    case std::filesystem::file_type::character: throw InputError("database " + path + ": is a device, not a database file");
    default: throw InputError("database " + path + ": is not a regular file");
    }
}

CertificateDb::CertificateDb(const std::string& path, DbAccess access) : path_(path) {
    const bool create = access == DbAccess::create;
    if (!database_exists(path) && !create) fail("does not exist");
    auto open = [&](int flags) {
        if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
            std::string m = db_ ? sqlite_reason(db_) : "cannot open";
            sqlite3_close(db_);
            db_ = nullptr;
            throw InputError("database " + path + ": " + m);
        }
        sqlite3_extended_result_codes(db_, 1);
        sqlite3_busy_timeout(db_, kDatabaseBusyMilliseconds);
    };
    const int ro = SQLITE_OPEN_READONLY, rw = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0);
    open(access == DbAccess::read_only ? ro : rw);
    try {
        // A hot journal: a writer died inside a transaction. The database
        // file still holds its last committed state plus the dead writer's
        // partial pages, and the journal holds what undoes them; a read-only
        // connection cannot apply it (SQLITE_READONLY_ROLLBACK). Apply it
        // with a short read-write open where the file can be written.
        if (access == DbAccess::read_only) {
            sqlite3_stmt* probe = nullptr;
            const int rc = sqlite3_prepare_v2(db_, "SELECT count(*) FROM sqlite_master", -1, &probe, nullptr);
            sqlite3_finalize(probe);
            if ((rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED) throw sqlite_failure(db_);  // waited once, not twice
            if (rc == SQLITE_READONLY_ROLLBACK) {
                sqlite3_close(db_);
                db_ = nullptr;
                const std::string journal = path + "-journal";
                const auto dir = std::filesystem::path(path).parent_path();
                if (::access(path.c_str(), W_OK) != 0 || ::access(dir.empty() ? "." : dir.c_str(), W_OK) != 0)
                    throw InputError("database " + path + " has a hot journal, " + journal +
                                     ", left by a writer that was interrupted mid-transaction; the file is not damaged, but "
                                     "its last committed state can only be restored with write access: run  sqlite3 '" + path +
                                     "' 'PRAGMA quick_check'  as a user who may write it and its folder, then try again");
                open(SQLITE_OPEN_READWRITE);
                exec("PRAGMA quick_check");  // any read rolls the journal back
                sqlite3_close(db_);
                db_ = nullptr;
                open(ro);
                notice_ = "database " + path + ": rolled back the hot journal " + journal +
                          " of a writer that was interrupted mid-transaction; the database is its last committed state";
                warn(notice_);
            }
        }
        exec("PRAGMA foreign_keys = OFF");
        // Is it a database at all, and intact?
        {
            Stmt q(db_, "PRAGMA quick_check");
            while (q.step()) {
                std::string r = q.col_text(0);
                if (r != "ok") fail("integrity check failed: " + r);
            }
        }
        bool has_meta = false;
        {
            Stmt q(db_, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name='meta'");
            if (q.step()) has_meta = q.col_int(0) > 0;
        }
        if (!has_meta) {
            Stmt q(db_, "SELECT count(*) FROM sqlite_master");
            q.step();
            if (q.col_int(0) > 0) fail("not a hexnode certificate database (no meta table)");
            if (!create) fail("empty database (no hexnode schema)");
            exec(kSchema);
            set_meta("schema_version", kSchemaVersion);
        } else {
            auto v = meta("schema_version");
            if (!v) fail("no schema_version in meta");
            if (*v != kSchemaVersion) fail("schema version " + *v + ", this hexnode reads version " + kSchemaVersion);
            if (create) exec(kSchema);  // IF NOT EXISTS: adds tables a file of an older hexnode lacks
        }
        // A reader never writes: a table missing is named, not re-created.
        std::string missing;
        for (const char* t : kRequiredTables) {
            Stmt q(db_, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name=?1");
            q.text(1, t);
            if (q.step() && q.col_int(0) == 0) missing += std::string(missing.empty() ? "" : ", ") + t;
        }
        if (!missing.empty())
            fail("the schema is incomplete: no " + missing + " table (a certificate database has meta, types, splits and complete); "
                 "regenerate it with hexnode certify");
    } catch (const InputError& e) {
        // Name the file as the caller did (SQLite's errors name its full path).
        const char* file = db_ ? sqlite3_db_filename(db_, "main") : nullptr;
        const std::string full = "database " + std::string(file ? file : "") + ": ", own = "database " + path + ": ";
        sqlite3_close(db_);
        db_ = nullptr;
        std::string m = e.what();
        if (m.rfind(own, 0) == 0) throw;
        if (file && *file && m.rfind(full, 0) == 0) m = m.substr(full.size());
        throw InputError(own + m);
    }
}

CertificateDb::~CertificateDb() {
    if (db_) sqlite3_close(db_);
}

void CertificateDb::begin() { exec("BEGIN IMMEDIATE"); }
void CertificateDb::commit() { exec("COMMIT"); }
void CertificateDb::rollback() { exec("ROLLBACK"); }

namespace {

// The three inserts, each prepared once per batch by store().
constexpr const char* kPutType =
    "INSERT OR REPLACE INTO types(key, n, signature, max_valence, aut, chiral, class, planar_code, status, rule, "
    "prop1, tree_size, depth) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?)";
constexpr const char* kPutSplit =
    "INSERT OR REPLACE INTO splits(parent, cycle, k, child1, child2, map1, map2, tree_size, depth) "
    "VALUES(?,?,?,?,?,?,?,?,?)";
constexpr const char* kPutAnnotation = "INSERT OR REPLACE INTO annotations(key, quality_bound, optimum) VALUES(?,?,?)";

void put(Stmt& q, const TypeRow& t) {
    q.text(1, t.key).integer(2, t.n).text(3, t.signature).integer(4, t.max_valence).integer(5, t.aut);
    q.integer(6, t.chiral).text(7, name(t.cls)).blob(8, t.planar_code).text(9, name(t.status)).text(10, name(t.rule));
    q.text(11, name(t.prop1)).integer(12, t.tree_size).integer(13, t.depth);
    q.step();
    q.reset();
}

void put(Stmt& q, const SplitRow& s) {
    q.text(1, s.parent).text(2, join_ints(s.cycle)).integer(3, s.k).text(4, s.child1).text(5, s.child2);
    q.text(6, join_ints(s.map1)).text(7, join_ints(s.map2)).integer(8, s.tree_size).integer(9, s.depth);
    q.step();
    q.reset();
}

void put(Stmt& q, const std::string& key, const TreeAnnotation& a) {
    q.text(1, key).real(2, a.quality_bound).integer(3, a.optimum);
    q.step();
    q.reset();
}

}  // namespace

void CertificateDb::put_type(const TypeRow& t) {
    Stmt q(db_, kPutType);
    put(q, t);
}

void CertificateDb::put_split(const SplitRow& s) {
    Stmt q(db_, kPutSplit);
    put(q, s);
}

void CertificateDb::put_annotation(const std::string& key, const TreeAnnotation& a) {
    Stmt q(db_, kPutAnnotation);
    put(q, key, a);
}

std::optional<TreeAnnotation> CertificateDb::annotation(const std::string& key) {
    {
        Stmt t(db_, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name='annotations'");
        if (!t.step() || t.col_int(0) == 0) return std::nullopt;
    }
    Stmt q(db_, "SELECT quality_bound, optimum FROM annotations WHERE key = ?");
    q.text(1, key);
    if (!q.step()) return std::nullopt;
    return TreeAnnotation{q.col_real(0), q.col_int(1)};
}

std::optional<TypeRow> CertificateDb::type(const std::string& key) {
    Stmt q(db_, (std::string("SELECT ") + kTypeCols + " FROM types WHERE key = ?").c_str());
    q.text(1, key);
    if (!q.step()) return std::nullopt;
    return read_type(q, path_);
}

std::optional<SplitRow> CertificateDb::split_of(const std::string& parent) {
    Stmt q(db_, "SELECT parent, cycle, k, child1, child2, map1, map2, tree_size, depth FROM splits WHERE parent = ?");
    q.text(1, parent);
    if (!q.step()) return std::nullopt;
    SplitRow s;
    s.parent = q.col_text(0);
    try {
        s.cycle = split_ints(q.col_text(1));
        s.map1 = split_ints(q.col_text(5));
        s.map2 = split_ints(q.col_text(6));
    } catch (const InputError& e) {
        fail("split of " + parent + ": " + e.what());
    }
    s.k = static_cast<int>(in_range(q, 2, 3, 100000, path_, "split of " + parent, "k"));
    s.child1 = q.col_text(3);
    s.child2 = q.col_text(4);
    s.tree_size = q.col_int(7);
    s.depth = static_cast<int>(in_range(q, 8, 0, 100000, path_, "split of " + parent, "depth"));
    return s;
}

std::vector<TypeRow> CertificateDb::types_with_signature(const std::string& signature) {
    Stmt q(db_, (std::string("SELECT ") + kTypeCols + " FROM types WHERE signature = ? ORDER BY n, key").c_str());
    q.text(1, signature);
    std::vector<TypeRow> out;
    while (q.step()) out.push_back(read_type(q, path_));
    return out;
}

std::vector<TypeRow> CertificateDb::all_types() {
    Stmt q(db_, (std::string("SELECT ") + kTypeCols + " FROM types ORDER BY n, key").c_str());
    std::vector<TypeRow> out;
    while (q.step()) out.push_back(read_type(q, path_));
    return out;
}

long CertificateDb::count_types() {
    Stmt q(db_, "SELECT count(*) FROM types");
    q.step();
    return q.col_int(0);
}

long CertificateDb::count_splits() {
    Stmt q(db_, "SELECT count(*) FROM splits");
    q.step();
    return q.col_int(0);
}

void CertificateDb::claim_complete(const CompletenessClaim& c) {
    Stmt q(db_, "INSERT OR REPLACE INTO complete(n, count, max_valence) VALUES(?,?,?)");
    q.integer(1, c.n).integer(2, c.count).integer(3, c.max_valence);
    q.step();
}

std::vector<CompletenessClaim> CertificateDb::claims() {
    Stmt q(db_, "SELECT n, count, max_valence FROM complete ORDER BY n");
    std::vector<CompletenessClaim> out;
    while (q.step())
        out.push_back({static_cast<int>(in_range(q, 0, 0, 100000, path_, "completeness claim", "n")), q.col_int(1),
                       static_cast<int>(in_range(q, 2, 0, 100000, path_, "completeness claim", "max_valence"))});
    return out;
}

void CertificateDb::store(const CertificateBatch& batch) {
    begin();
    try {
        Stmt types(db_, kPutType), splits(db_, kPutSplit), annotations(db_, kPutAnnotation);
        for (const auto& c : batch.certificates) {
            put(types, c.type);
            if (c.split) put(splits, *c.split);
            if (c.annotation) put(annotations, c.type.key, *c.annotation);
        }
        for (const auto& c : batch.claims) claim_complete(c);
        commit();
    } catch (...) {
        sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

std::vector<SettledType> CertificateDb::settled_types() {
    Stmt q(db_, (std::string("SELECT ") + kTypeCols +
                 ", EXISTS(SELECT 1 FROM splits WHERE splits.parent = types.key) FROM types ORDER BY n, key")
                    .c_str());
    std::vector<SettledType> out;
    while (q.step()) {
        const TypeRow row = read_type(q, path_);
        if (row.status == TypeStatus::open) continue;
        if (row.status == TypeStatus::certified && q.col_int(13) == 0) continue;  // no split stored: search again
        out.push_back({row.key, row.n, row.max_valence, row.rule, row.prop1, row.tree_size, row.depth,
                       row.rule == Rule::fixpoint ? row.signature : std::string()});
    }
    return out;
}

void CertificateDb::set_meta(const std::string& key, const std::string& value) {
    Stmt q(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?,?)");
    q.text(1, key).text(2, value);
    q.step();
}

std::optional<std::string> CertificateDb::meta(const std::string& key) {
    Stmt q(db_, "SELECT value FROM meta WHERE key = ?");
    q.text(1, key);
    if (!q.step()) return std::nullopt;
    return q.col_text(0);
}

void CertificateDb::add_run(const std::string& command, const std::string& bounds, const std::string& started,
                            double seconds, const std::string& summary_json) {
    Stmt q(db_, "INSERT INTO runs(tool_version, git_commit, command, bounds, started, seconds, summary) VALUES(?,?,?,?,?,?,?)");
    q.text(1, HEXNODE_VERSION).text(2, HEXNODE_GIT_COMMIT).text(3, command).text(4, bounds).text(5, started);
    sqlite3_bind_double(q.s, 6, seconds);
    q.text(7, summary_json);
    q.step();
}

Triangulation CertificateDb::decode(const TypeRow& row) {
    // The header makes a first byte of '>' (n = 62) unambiguous.
    std::istringstream in(std::string(planar_code_header()) + row.planar_code);
    PlanarCodeReader r(in);
    try {
        auto t = r.next();
        if (!t) throw InputError("empty planar code");
        return *t;
    } catch (const InputError& e) {
        throw InputError("type " + row.key + ": stored planar code: " + e.what());
    }
}

}  // namespace hexnode
