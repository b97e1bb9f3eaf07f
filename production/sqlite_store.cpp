#include "production/sqlite_store.h"

#include <sqlite3.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"

namespace wb::production {

namespace {

// Migration i brings the schema from version i to i + 1 (production/README.md).
const std::vector<std::string>& migrations() {
  static const std::vector<std::string> m = {
      R"sql(
CREATE TABLE parts (
  part_type TEXT NOT NULL,
  part_id TEXT NOT NULL,
  first_seen TEXT NOT NULL,
  PRIMARY KEY (part_type, part_id)
);
CREATE TABLE inspections (
  seq INTEGER PRIMARY KEY,
  id TEXT NOT NULL UNIQUE,
  part_type TEXT NOT NULL,
  part_id TEXT NOT NULL,
  inspected_at TEXT NOT NULL,
  station TEXT NOT NULL,
  job TEXT NOT NULL,
  command TEXT NOT NULL,
  recipe_hash TEXT NOT NULL,
  software_version TEXT NOT NULL,
  scan_path TEXT NOT NULL,
  scan_sha256 TEXT NOT NULL,
  scan_bytes INTEGER NOT NULL,
  report_path TEXT NOT NULL,
  verdict TEXT NOT NULL,
  FOREIGN KEY (part_type, part_id) REFERENCES parts (part_type, part_id)
);
CREATE INDEX inspections_by_time ON inspections (part_type, inspected_at);
CREATE TABLE measurements (
  inspection INTEGER NOT NULL REFERENCES inspections (seq) ON DELETE CASCADE,
  quantity TEXT NOT NULL,
  weld TEXT NOT NULL,
  value REAL NOT NULL,
  PRIMARY KEY (inspection, quantity, weld)
) WITHOUT ROWID;
CREATE TABLE slice_series (
  inspection INTEGER NOT NULL REFERENCES inspections (seq) ON DELETE CASCADE,
  quantity TEXT NOT NULL,
  weld TEXT NOT NULL,
  slice_values BLOB NOT NULL,
  PRIMARY KEY (inspection, quantity, weld)
) WITHOUT ROWID;
CREATE TABLE verdicts (
  inspection INTEGER NOT NULL REFERENCES inspections (seq) ON DELETE CASCADE,
  seq INTEGER NOT NULL,
  source TEXT NOT NULL,
  standard TEXT NOT NULL,
  level TEXT NOT NULL,
  verdict TEXT NOT NULL,
  reasons TEXT NOT NULL,
  PRIMARY KEY (inspection, seq)
) WITHOUT ROWID;
)sql",
  };
  return m;
}

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& where) : db_(db), where_(where) {
    if (sqlite3_prepare_v2(db, sql.c_str(), int(sql.size()), &s_, nullptr) != SQLITE_OK)
      throw StoreError(where + ": " + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& text(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& real(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  Statement& integer(int i, std::int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& blob(int i, const void* p, std::size_t n) {
    sqlite3_bind_blob(s_, i, p, int(n), SQLITE_TRANSIENT);
    return *this;
  }
  // true while there is a row; throws on an error.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw StoreError(where_ + ": " + sqlite3_errmsg(db_));
  }
  void run() {
    step();
    reset();
  }
  void reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::string col(int i) const {
    const auto* t = sqlite3_column_text(s_, i);
    return t ? std::string(reinterpret_cast<const char*>(t), std::size_t(sqlite3_column_bytes(s_, i))) : "";
  }
  double colReal(int i) const { return sqlite3_column_double(s_, i); }
  std::int64_t colInt(int i) const { return sqlite3_column_int64(s_, i); }
  std::vector<double> colDoubles(int i) const {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(s_, i));
    const std::size_t n = std::size_t(sqlite3_column_bytes(s_, i)) / sizeof(double);
    std::vector<double> v(n);
    if (n) std::memcpy(v.data(), p, n * sizeof(double));
    return v;
  }
  int changes() const { return sqlite3_changes(db_); }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
  std::string where_;
};

}  // namespace

SqliteStore::SqliteStore(const std::string& path, Durability durability) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throwInput(path, "cannot open the results database (" + why + ")");
  }
  sqlite3_busy_timeout(db_, 60000);
  try {
    // WAL: readers never block the writer; FULL: a committed inspection survives a power cut, so that a scan
    // moved to done/ after its commit is never one the database lost (see Durability).
    exec("PRAGMA journal_mode=WAL");
    exec(durability == Durability::Full ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
    exec("PRAGMA foreign_keys=ON");
    exec("PRAGMA cache_size=-16384");  // 16 MiB: an inspection's pages stay cached between commits
    migrate();
  } catch (const StoreError& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throwInput(path, std::string("not a WeldBench results database (") + e.what() + ")");
  } catch (...) {  // a newer schema: the destructor of a half-made store does not run
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

SqliteStore::~SqliteStore() { sqlite3_close(db_); }

void SqliteStore::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw StoreError(path_ + ": " + msg);
  }
}

void SqliteStore::migrate() {
  exec("BEGIN IMMEDIATE");
  try {
    exec("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER PRIMARY KEY, applied_at TEXT NOT NULL)");
    int have = 0;
    {
      Statement s(db_, "SELECT COALESCE(MAX(version), 0) FROM schema_version", path_);
      if (s.step()) have = int(s.colInt(0));
    }
    if (have > kSchemaVersion) {
      throwInput(path_, "the results database has schema version " + std::to_string(have) + ", newer than this " +
                            "weldbench-cli's " + std::to_string(kSchemaVersion));
    }
    for (int v = have; v < kSchemaVersion; ++v) {
      exec(migrations()[std::size_t(v)]);
      Statement s(db_, "INSERT INTO schema_version (version, applied_at) VALUES (?, ?)", path_);
      s.integer(1, v + 1).text(2, utcNow()).run();
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

int SqliteStore::schemaVersion() {
  Statement s(db_, "SELECT COALESCE(MAX(version), 0) FROM schema_version", path_);
  return s.step() ? int(s.colInt(0)) : 0;
}

RecordOutcome SqliteStore::record(const InspectionRecord& r) {
  exec("BEGIN IMMEDIATE");
  try {
    Statement ins(db_,
                  "INSERT INTO inspections (id, part_type, part_id, inspected_at, station, job, command, recipe_hash, "
                  "software_version, scan_path, scan_sha256, scan_bytes, report_path, verdict) VALUES (?, ?, ?, ?, ?, "
                  "?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT (id) DO NOTHING",
                  path_);
    {
      Statement part(db_, "INSERT INTO parts (part_type, part_id, first_seen) VALUES (?, ?, ?) ON CONFLICT DO NOTHING",
                     path_);
      part.text(1, r.part_type).text(2, r.part_id).text(3, r.inspected_at).run();
    }
    ins.text(1, r.id).text(2, r.part_type).text(3, r.part_id).text(4, r.inspected_at).text(5, r.station);
    ins.text(6, r.job).text(7, r.command).text(8, r.recipe_hash).text(9, r.software_version).text(10, r.scan_path);
    ins.text(11, r.scan_sha256).integer(12, r.scan_bytes).text(13, r.report_path).text(14, r.verdict);
    ins.step();
    if (ins.changes() == 0) {
      exec("ROLLBACK");  // the part row too, if it was new (it cannot be: the inspection names it)
      return RecordOutcome::AlreadyRecorded;
    }
    const std::int64_t seq = sqlite3_last_insert_rowid(db_);
    Statement m(db_, "INSERT INTO measurements (inspection, quantity, weld, value) VALUES (?, ?, ?, ?)", path_);
    for (const auto& x : r.measurements) m.integer(1, seq).text(2, x.quantity).text(3, x.weld).real(4, x.value).run();
    Statement s(db_, "INSERT INTO slice_series (inspection, quantity, weld, slice_values) VALUES (?, ?, ?, ?)", path_);
    for (const auto& x : r.slices)
      s.integer(1, seq)
          .text(2, x.quantity)
          .text(3, x.weld)
          .blob(4, x.values.data(), x.values.size() * sizeof(double))
          .run();
    Statement v(db_,
                "INSERT INTO verdicts (inspection, seq, source, standard, level, verdict, reasons) VALUES (?, ?, ?, "
                "?, ?, ?, ?)",
                path_);
    for (std::size_t i = 0; i < r.verdicts.size(); ++i) {
      const auto& x = r.verdicts[i];
      v.integer(1, seq).integer(2, std::int64_t(i)).text(3, x.source).text(4, x.standard).text(5, x.level);
      v.text(6, x.verdict).text(7, nlohmann::json(x.reasons).dump()).run();
    }
    exec("COMMIT");
    return RecordOutcome::Recorded;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::optional<std::string> SqliteStore::recordedVerdict(const std::string& id) {
  Statement s(db_, "SELECT verdict FROM inspections WHERE id = ?", path_);
  s.text(1, id);
  if (s.step()) return s.col(0);
  return std::nullopt;
}

std::optional<InspectionRecord> SqliteStore::inspection(const std::string& id) {
  // One read transaction, so that the rows belong together.
  exec("BEGIN");
  try {
    InspectionRecord r;
    std::int64_t seq = 0;
    {
      Statement s(db_,
                  "SELECT id, part_type, part_id, inspected_at, station, job, command, recipe_hash, software_version, "
                  "scan_path, scan_sha256, scan_bytes, report_path, verdict, seq FROM inspections WHERE id = ?",
                  path_);
      s.text(1, id);
      if (!s.step()) {
        exec("COMMIT");
        return std::nullopt;
      }
      r.id = s.col(0);
      r.part_type = s.col(1);
      r.part_id = s.col(2);
      r.inspected_at = s.col(3);
      r.station = s.col(4);
      r.job = s.col(5);
      r.command = s.col(6);
      r.recipe_hash = s.col(7);
      r.software_version = s.col(8);
      r.scan_path = s.col(9);
      r.scan_sha256 = s.col(10);
      r.scan_bytes = s.colInt(11);
      r.report_path = s.col(12);
      r.verdict = s.col(13);
      seq = s.colInt(14);
    }
    {
      Statement s(db_, "SELECT quantity, weld, value FROM measurements WHERE inspection = ? ORDER BY quantity, weld",
                  path_);
      s.integer(1, seq);
      while (s.step()) r.measurements.push_back({s.col(0), s.col(1), s.colReal(2)});
    }
    {
      Statement s(db_,
                  "SELECT quantity, weld, slice_values FROM slice_series WHERE inspection = ? ORDER BY quantity, weld",
                  path_);
      s.integer(1, seq);
      while (s.step()) r.slices.push_back({s.col(0), s.col(1), s.colDoubles(2)});
    }
    {
      Statement s(db_,
                  "SELECT source, standard, level, verdict, reasons FROM verdicts WHERE inspection = ? ORDER BY seq",
                  path_);
      s.integer(1, seq);
      while (s.step())
        r.verdicts.push_back(
            {s.col(0), s.col(1), s.col(2), s.col(3), nlohmann::json::parse(s.col(4)).get<std::vector<std::string>>()});
    }
    exec("COMMIT");
    return r;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<std::string> SqliteStore::inspectionIds() {
  Statement s(db_, "SELECT id FROM inspections ORDER BY inspected_at, id", path_);
  std::vector<std::string> ids;
  while (s.step()) ids.push_back(s.col(0));
  return ids;
}

std::size_t SqliteStore::inspectionCount() {
  Statement s(db_, "SELECT COUNT(*) FROM inspections", path_);
  return s.step() ? std::size_t(s.colInt(0)) : 0;
}

std::vector<SeriesPoint> SqliteStore::series(const SeriesQuery& q) {
  const bool slices = isSliceQuantity(q.quantity);
  std::string sql = std::string("SELECT i.id, i.part_id, i.inspected_at, i.station, m.weld, ") +
                    (slices ? "m.slice_values FROM slice_series m" : "m.value FROM measurements m") +
                    " JOIN inspections i ON i.seq = m.inspection WHERE i.part_type = ?1 AND m.quantity = ?2";
  if (q.weld) sql += " AND m.weld = ?3";
  if (q.station) sql += " AND i.station = ?4";
  if (q.from) sql += " AND i.inspected_at >= ?5";
  if (q.to) sql += " AND i.inspected_at < ?6";
  if (q.verdict) sql += " AND i.verdict = ?7";
  sql += " ORDER BY i.inspected_at, i.id, m.weld";
  Statement s(db_, sql, path_);
  s.text(1, q.part_type).text(2, q.quantity);
  if (q.weld) s.text(3, *q.weld);
  if (q.station) s.text(4, *q.station);
  if (q.from) s.text(5, *q.from);
  if (q.to) s.text(6, *q.to);
  if (q.verdict) s.text(7, *q.verdict);
  std::vector<SeriesPoint> out;
  while (s.step()) {
    SeriesPoint p{s.col(0), s.col(1), s.col(2), s.col(3), s.col(4), -1, 0};
    if (!slices) {
      p.value = s.colReal(5);
      out.push_back(p);
      continue;
    }
    const std::vector<double> v = s.colDoubles(5);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i] == v[i]) {  // a slice that did not report the quantity is no point
        p.slice = int(i);
        p.value = v[i];
        out.push_back(p);
      }
  }
  return out;
}

std::vector<std::string> SqliteStore::quantities(const std::string& part_type) {
  std::vector<std::string> out;
  for (const char* table : {"measurements", "slice_series"}) {
    Statement s(db_,
                std::string("SELECT DISTINCT quantity FROM ") + table +
                    " WHERE inspection = (SELECT seq FROM inspections WHERE part_type = ? ORDER BY inspected_at DESC, "
                    "seq DESC LIMIT 1) ORDER BY quantity",
                path_);
    s.text(1, part_type);
    while (s.step()) out.push_back(s.col(0));
  }
  return out;
}

void SqliteStore::remove(const std::string& id) {
  Statement s(db_, "DELETE FROM inspections WHERE id = ?", path_);
  s.text(1, id).run();
}

std::vector<std::string> SqliteStore::partTypes() {
  Statement s(db_, "SELECT DISTINCT part_type FROM inspections ORDER BY part_type", path_);
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.col(0));
  return out;
}

std::vector<std::string> SqliteStore::stationsOf(const std::string& part_type) {
  Statement s(db_, "SELECT DISTINCT station FROM inspections WHERE part_type = ?1 ORDER BY station", path_);
  s.text(1, part_type);
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.col(0));
  return out;
}

}  // namespace wb::production
