#include "production/postgres_store.h"

#include <libpq-fe.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "algorithms/core/error.h"
#include "production/sqlite_store.h"

namespace wb::production {

namespace {

// libpq's messages on one line ("...failed: Connection refused\n\tIs the server running...").
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\t') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  std::string out;
  for (char c : s)
    if (!(c == ' ' && !out.empty() && out.back() == ' ')) out += c;
  return out;
}

// The server went away (or never answered): the caller spools.
class ConnectionLost : public StoreError {
 public:
  using StoreError::StoreError;
};

// Migration i brings the schema from version i to i + 1: the same tables as SQLite's (production/README.md).
const std::vector<std::string>& migrations() {
  static const std::vector<std::string> m = {
      R"sql(
CREATE TABLE parts (
  part_type TEXT NOT NULL,
  part_id TEXT NOT NULL,
  first_seen TIMESTAMPTZ NOT NULL,
  PRIMARY KEY (part_type, part_id)
);
CREATE TABLE inspections (
  seq BIGSERIAL PRIMARY KEY,
  id TEXT NOT NULL UNIQUE,
  part_type TEXT NOT NULL,
  part_id TEXT NOT NULL,
  inspected_at TIMESTAMPTZ NOT NULL,
  station TEXT NOT NULL,
  job TEXT NOT NULL,
  command TEXT NOT NULL,
  recipe_hash TEXT NOT NULL,
  software_version TEXT NOT NULL,
  scan_path TEXT NOT NULL,
  scan_sha256 TEXT NOT NULL,
  scan_bytes BIGINT NOT NULL,
  report_path TEXT NOT NULL,
  verdict TEXT NOT NULL,
  FOREIGN KEY (part_type, part_id) REFERENCES parts (part_type, part_id)
);
CREATE INDEX inspections_by_time ON inspections (part_type, inspected_at);
CREATE TABLE measurements (
  inspection BIGINT NOT NULL REFERENCES inspections (seq) ON DELETE CASCADE,
  quantity TEXT NOT NULL,
  weld TEXT NOT NULL,
  value DOUBLE PRECISION NOT NULL,
  PRIMARY KEY (inspection, quantity, weld)
);
CREATE TABLE slice_series (
  inspection BIGINT NOT NULL REFERENCES inspections (seq) ON DELETE CASCADE,
  quantity TEXT NOT NULL,
  weld TEXT NOT NULL,
  slice_values DOUBLE PRECISION[] NOT NULL,
  PRIMARY KEY (inspection, quantity, weld)
);
CREATE TABLE verdicts (
  inspection BIGINT NOT NULL REFERENCES inspections (seq) ON DELETE CASCADE,
  seq INTEGER NOT NULL,
  source TEXT NOT NULL,
  standard TEXT NOT NULL,
  level TEXT NOT NULL,
  verdict TEXT NOT NULL,
  reasons TEXT NOT NULL,
  PRIMARY KEY (inspection, seq)
);
)sql",
  };
  return m;
}

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A PostgreSQL array literal: {"a","b"} with " and \ escaped.
std::string textArray(const std::vector<std::string>& v) {
  std::string s = "{";
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += i ? ",\"" : "\"";
    for (char c : v[i]) {
      if (c == '"' || c == '\\') s += '\\';
      s += c;
    }
    s += '"';
  }
  return s + "}";
}

std::string numberArray(const std::vector<double>& v) {
  std::string s = "{";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + number(v[i]);
  return s + "}";
}

std::vector<double> parseNumberArray(const std::string& text) {
  std::vector<double> v;
  std::size_t i = text.find('{');
  if (i == std::string::npos) return v;
  ++i;
  while (i < text.size() && text[i] != '}') {
    const std::size_t end = text.find_first_of(",}", i);
    v.push_back(std::strtod(text.substr(i, end - i).c_str(), nullptr));
    i = end == std::string::npos ? text.size() : end + (text[end] == ',');
  }
  return v;
}

class Result {
 public:
  explicit Result(PGresult* r) : r_(r) {}
  ~Result() { PQclear(r_); }
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;
  int rows() const { return PQntuples(r_); }
  std::string at(int row, int col) const { return PQgetvalue(r_, row, col); }
  PGresult* get() const { return r_; }

 private:
  PGresult* r_;
};

// The server without a spool: throws ConnectionLost when it cannot be reached.
class PostgresConnection {
 public:
  PostgresConnection(std::string conninfo, Durability durability)
      : conninfo_(std::move(conninfo)), durability_(durability) {}
  ~PostgresConnection() {
    if (conn_) PQfinish(conn_);
  }

  void connect() {
    if (conn_ && PQstatus(conn_) == CONNECTION_OK) return;
    if (conn_) PQfinish(conn_);
    conn_ = nullptr;
    // A server that did not answer for seconds (a host gone from the network, not a refusal) is not asked again
    // for a while, unless a flush insists: a station does not wait connect_timeout for every scan.
    const auto started = std::chrono::steady_clock::now();
    if (!insist_ && started < quiet_until_) throw ConnectionLost(withoutPassword(conninfo_) + ": " + problem_);
    // connect_timeout first, so that one in the URI wins.
    const char* keys[] = {"connect_timeout", "application_name", "dbname", nullptr};
    const char* values[] = {"5", "weldbench", conninfo_.c_str(), nullptr};
    conn_ = PQconnectdbParams(keys, values, 1);
    if (PQstatus(conn_) != CONNECTION_OK) {
      problem_ = oneLine(PQerrorMessage(conn_));
      PQfinish(conn_);
      conn_ = nullptr;
      const auto now = std::chrono::steady_clock::now();
      if (now - started > std::chrono::seconds(1)) quiet_until_ = now + std::chrono::seconds(30);
      throw ConnectionLost(withoutPassword(conninfo_) + ": " + problem_);
    }
    quiet_until_ = {};
    problem_.clear();
    PQsetNoticeProcessor(
        conn_, [](void*, const char*) {}, nullptr);  // "relation ... already exists, skipping"
    exec("SET TimeZone = 'UTC'");
    if (durability_ == Durability::Normal) exec("SET synchronous_commit = off");
    migrate();
  }

  const std::string& problem() const { return problem_; }
  // While set, connect() tries even within the quiet time (an explicit flush of the spool).
  bool insist_ = false;

  // Runs sql with text parameters; throws ConnectionLost or StoreError.
  std::unique_ptr<Result> exec(const std::string& sql, const std::vector<std::string>& params = {}) {
    connect();
    std::vector<const char*> p;
    for (const auto& s : params) p.push_back(s.c_str());
    // Without parameters PQexec, which also runs a script of several statements (the migrations).
    auto r = std::make_unique<Result>(
        p.empty() ? PQexec(conn_, sql.c_str())
                  : PQexecParams(conn_, sql.c_str(), int(p.size()), nullptr, p.data(), nullptr, nullptr, 0));
    const auto status = PQresultStatus(r->get());
    if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return r;
    const std::string msg = oneLine(PQerrorMessage(conn_));
    const char* state = PQresultErrorField(r->get(), PG_DIAG_SQLSTATE);
    const std::string code = state ? state : "";
    // Class 08 (connection exception), 57P01-57P03 (the server shutting down or starting), or a dead socket.
    if (PQstatus(conn_) != CONNECTION_OK || code.rfind("08", 0) == 0 || code.rfind("57P0", 0) == 0) {
      problem_ = msg;
      PQfinish(conn_);
      conn_ = nullptr;
      throw ConnectionLost(withoutPassword(conninfo_) + ": " + msg);
    }
    throw StoreError(withoutPassword(conninfo_) + ": " + msg);
  }

  // Runs `work` between BEGIN and COMMIT (ROLLBACK when it throws).
  template <class Work>
  auto transaction(Work&& work) -> decltype(work()) {
    exec("BEGIN");
    try {
      auto out = work();
      exec("COMMIT");
      return out;
    } catch (const ConnectionLost&) {
      throw;  // the server rolls back the transaction of a lost connection
    } catch (...) {
      if (conn_) PQclear(PQexec(conn_, "ROLLBACK"));
      throw;
    }
  }

  int schemaVersion() {
    auto r = exec("SELECT COALESCE(MAX(version), 0) FROM schema_version");
    return std::atoi(r->at(0, 0).c_str());
  }

  std::string conninfo_;

 private:
  void migrate() {
    transaction([&] {
      // Two stations starting at once: one migrates, the other waits and finds it done.
      exec("SELECT pg_advisory_xact_lock(2202202202)");
      exec("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER PRIMARY KEY, applied_at TIMESTAMPTZ NOT NULL)");
      const int have = schemaVersion();
      if (have > kSchemaVersion)
        throw StoreError(withoutPassword(conninfo_) + ": the results database has schema version " +
                         std::to_string(have) + ", newer than this weldbench-cli's " + std::to_string(kSchemaVersion));
      for (int v = have; v < kSchemaVersion; ++v) {
        exec(migrations()[std::size_t(v)]);
        exec("INSERT INTO schema_version (version, applied_at) VALUES ($1, now())", {std::to_string(v + 1)});
      }
      return 0;
    });
  }

  Durability durability_;
  std::chrono::steady_clock::time_point quiet_until_{};
  PGconn* conn_ = nullptr;
  std::string problem_;
};

const char* kTime = "to_char(inspected_at AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')";

// One statement, so one round trip and one transaction (a statement is atomic): the part, the inspection (nothing
// more when its id is there), its measurements, slice series and verdicts. The foreign keys are checked at the
// statement's end, when the part is in.
RecordOutcome recordIn(PostgresConnection& pg, const InspectionRecord& r) {
  std::vector<std::string> q, w, arrays, sq, sw, src, stdd, lvl, vd, rs;
  std::vector<double> v;
  for (const auto& m : r.measurements) {
    q.push_back(m.quantity);
    w.push_back(m.weld);
    v.push_back(m.value);
  }
  for (const auto& s : r.slices) {
    sq.push_back(s.quantity);
    sw.push_back(s.weld);
    arrays.push_back(numberArray(s.values));
  }
  for (const auto& x : r.verdicts) {
    src.push_back(x.source);
    stdd.push_back(x.standard);
    lvl.push_back(x.level);
    vd.push_back(x.verdict);
    rs.push_back(nlohmann::json(x.reasons).dump());
  }
  auto res = pg.exec(
      "WITH p AS (INSERT INTO parts (part_type, part_id, first_seen) VALUES ($2, $3, $4) ON CONFLICT DO NOTHING), "
      "i AS (INSERT INTO inspections (id, part_type, part_id, inspected_at, station, job, command, recipe_hash, "
      "software_version, scan_path, scan_sha256, scan_bytes, report_path, verdict) VALUES ($1, $2, $3, $4, $5, $6, $7, "
      "$8, $9, $10, $11, $12, $13, $14) ON CONFLICT (id) DO NOTHING RETURNING seq), "
      "m AS (INSERT INTO measurements (inspection, quantity, weld, value) SELECT i.seq, t.q, t.w, t.v FROM i, "
      "unnest($15::text[], $16::text[], $17::float8[]) AS t(q, w, v)), "
      "s AS (INSERT INTO slice_series (inspection, quantity, weld, slice_values) SELECT i.seq, t.q, t.w, "
      "t.v::float8[] FROM i, unnest($18::text[], $19::text[], $20::text[]) AS t(q, w, v)), "
      "v AS (INSERT INTO verdicts (inspection, seq, source, standard, level, verdict, reasons) SELECT i.seq, "
      "t.n - 1, t.a, t.b, t.c, t.d, t.e FROM i, unnest($21::text[], $22::text[], $23::text[], $24::text[], "
      "$25::text[]) WITH ORDINALITY AS t(a, b, c, d, e, n)) "
      "SELECT seq FROM i",
      {r.id,
       r.part_type,
       r.part_id,
       r.inspected_at,
       r.station,
       r.job,
       r.command,
       r.recipe_hash,
       r.software_version,
       r.scan_path,
       r.scan_sha256,
       std::to_string(r.scan_bytes),
       r.report_path,
       r.verdict,
       textArray(q),
       textArray(w),
       numberArray(v),
       textArray(sq),
       textArray(sw),
       textArray(arrays),
       textArray(src),
       textArray(stdd),
       textArray(lvl),
       textArray(vd),
       textArray(rs)});
  return res->rows() ? RecordOutcome::Recorded : RecordOutcome::AlreadyRecorded;
}

std::optional<InspectionRecord> inspectionIn(PostgresConnection& pg, const std::string& id) {
  return pg.transaction([&]() -> std::optional<InspectionRecord> {
    auto h = pg.exec(std::string("SELECT id, part_type, part_id, ") + kTime +
                         ", station, job, command, recipe_hash, software_version, scan_path, scan_sha256, "
                         "scan_bytes, report_path, verdict, seq FROM inspections WHERE id = $1",
                     {id});
    if (h->rows() == 0) return std::nullopt;
    InspectionRecord r;
    r.id = h->at(0, 0);
    r.part_type = h->at(0, 1);
    r.part_id = h->at(0, 2);
    r.inspected_at = h->at(0, 3);
    r.station = h->at(0, 4);
    r.job = h->at(0, 5);
    r.command = h->at(0, 6);
    r.recipe_hash = h->at(0, 7);
    r.software_version = h->at(0, 8);
    r.scan_path = h->at(0, 9);
    r.scan_sha256 = h->at(0, 10);
    r.scan_bytes = std::atoll(h->at(0, 11).c_str());
    r.report_path = h->at(0, 12);
    r.verdict = h->at(0, 13);
    const std::string seq = h->at(0, 14);
    // COLLATE "C": the order SQLite's binary comparison gives.
    auto m = pg.exec(
        "SELECT quantity, weld, value FROM measurements WHERE inspection = $1 ORDER BY quantity COLLATE \"C\", "
        "weld COLLATE \"C\"",
        {seq});
    for (int i = 0; i < m->rows(); ++i)
      r.measurements.push_back({m->at(i, 0), m->at(i, 1), std::strtod(m->at(i, 2).c_str(), nullptr)});
    auto s = pg.exec(
        "SELECT quantity, weld, slice_values FROM slice_series WHERE inspection = $1 ORDER BY quantity COLLATE "
        "\"C\", weld COLLATE \"C\"",
        {seq});
    for (int i = 0; i < s->rows(); ++i) r.slices.push_back({s->at(i, 0), s->at(i, 1), parseNumberArray(s->at(i, 2))});
    auto v = pg.exec(
        "SELECT source, standard, level, verdict, reasons FROM verdicts WHERE inspection = $1 ORDER BY seq", {seq});
    for (int i = 0; i < v->rows(); ++i)
      r.verdicts.push_back({v->at(i, 0), v->at(i, 1), v->at(i, 2), v->at(i, 3),
                            nlohmann::json::parse(v->at(i, 4)).get<std::vector<std::string>>()});
    return r;
  });
}

class SpooledPostgresStore : public ResultsStore {
 public:
  SpooledPostgresStore(const std::string& conninfo, const std::string& spool_path, Durability durability)
      : pg_(conninfo, durability), spool_path_(spool_path) {
    try {
      pg_.connect();
    } catch (const ConnectionLost&) {
      // Unreachable now: records go to the spool until it answers.
    }
    if (std::filesystem::exists(spool_path_)) flushSpool();
  }

  RecordOutcome record(const InspectionRecord& r) override {
    if (spool_ && spool_->inspectionCount() && flush(false)) return spoolRecord(r);  // keep the order
    try {
      return recordIn(pg_, r);
    } catch (const ConnectionLost&) {
      return spoolRecord(r);
    }
  }

  std::optional<std::string> recordedVerdict(const std::string& id) override {
    if (spool_)
      if (auto v = spool_->recordedVerdict(id)) return v;
    try {
      auto r = pg_.exec("SELECT verdict FROM inspections WHERE id = $1", {id});
      if (r->rows()) return r->at(0, 0);
    } catch (const ConnectionLost&) {
    }
    return std::nullopt;
  }

  std::optional<InspectionRecord> inspection(const std::string& id) override {
    if (spool_)
      if (auto r = spool_->inspection(id)) return r;
    return inspectionIn(pg_, id);
  }

  std::vector<std::string> inspectionIds() override {
    auto r = pg_.exec("SELECT id FROM inspections ORDER BY inspected_at, id COLLATE \"C\"");
    std::vector<std::string> ids;
    for (int i = 0; i < r->rows(); ++i) ids.push_back(r->at(i, 0));
    return ids;
  }

  std::vector<SeriesPoint> series(const SeriesQuery& q) override {
    const bool slices = isSliceQuantity(q.quantity);
    std::vector<std::string> p = {q.part_type, q.quantity};
    std::string sql = std::string(
                          "SELECT i.id, i.part_id, to_char(i.inspected_at AT TIME ZONE 'UTC', "
                          "'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"'), i.station, m.weld, ") +
                      (slices ? "m.slice_values FROM slice_series m" : "m.value FROM measurements m") +
                      " JOIN inspections i ON i.seq = m.inspection WHERE i.part_type = $1 AND m.quantity = $2";
    auto add = [&](const std::optional<std::string>& v, const std::string& cond) {
      if (!v) return;
      p.push_back(*v);
      sql += " AND " + cond + " $" + std::to_string(p.size());
    };
    add(q.weld, "m.weld =");
    add(q.station, "i.station =");
    if (q.from) {
      p.push_back(*q.from);
      sql += " AND i.inspected_at >= $" + std::to_string(p.size()) + "::timestamptz";
    }
    if (q.to) {
      p.push_back(*q.to);
      sql += " AND i.inspected_at < $" + std::to_string(p.size()) + "::timestamptz";
    }
    add(q.verdict, "i.verdict =");
    sql += " ORDER BY i.inspected_at, i.id COLLATE \"C\", m.weld COLLATE \"C\"";
    auto r = pg_.exec(sql, p);
    std::vector<SeriesPoint> out;
    for (int i = 0; i < r->rows(); ++i) {
      SeriesPoint pt{r->at(i, 0), r->at(i, 1), r->at(i, 2), r->at(i, 3), r->at(i, 4), -1, 0};
      if (!slices) {
        pt.value = std::strtod(r->at(i, 5).c_str(), nullptr);
        out.push_back(pt);
        continue;
      }
      const auto v = parseNumberArray(r->at(i, 5));
      for (std::size_t k = 0; k < v.size(); ++k)
        if (v[k] == v[k]) {
          pt.slice = int(k);
          pt.value = v[k];
          out.push_back(pt);
        }
    }
    return out;
  }

  std::vector<std::string> quantities(const std::string& part_type) override {
    std::vector<std::string> out;
    for (const char* table : {"measurements", "slice_series"}) {
      auto r = pg_.exec(std::string("SELECT DISTINCT quantity COLLATE \"C\" AS q FROM ") + table +
                            " WHERE inspection = (SELECT seq FROM inspections WHERE part_type = $1 ORDER BY "
                            "inspected_at DESC, seq DESC LIMIT 1) ORDER BY q",
                        {part_type});
      for (int i = 0; i < r->rows(); ++i) out.push_back(r->at(i, 0));
    }
    return out;
  }

  int schemaVersion() override { return pg_.schemaVersion(); }

  std::size_t flushSpool() override { return flush(true); }

  std::string describe() const override { return withoutPassword(pg_.conninfo_); }
  std::string problem() const override { return pg_.problem(); }

 private:
  // Sends the spool, oldest first; `insist`: also when the server was slow to refuse a moment ago.
  std::size_t flush(bool insist) {
    if (!spool_ && std::filesystem::exists(spool_path_)) spool_ = std::make_unique<SqliteStore>(spool_path_);
    if (!spool_) return 0;
    struct Insist {
      PostgresConnection& pg;
      ~Insist() { pg.insist_ = false; }
    } reset{pg_};
    pg_.insist_ = insist;
    try {
      for (const auto& id : spool_->inspectionIds()) {
        const auto r = spool_->inspection(id);
        if (r) recordIn(pg_, *r);  // Recorded, or AlreadyRecorded when a flush died before its removal
        spool_->remove(id);
      }
    } catch (const ConnectionLost&) {
    }
    return spool_->inspectionCount();
  }

  RecordOutcome spoolRecord(const InspectionRecord& r) {
    if (!spool_) spool_ = std::make_unique<SqliteStore>(spool_path_);
    return spool_->record(r) == RecordOutcome::Recorded ? RecordOutcome::Spooled : RecordOutcome::AlreadyRecorded;
  }

  PostgresConnection pg_;
  std::string spool_path_;
  std::unique_ptr<SqliteStore> spool_;
};

}  // namespace

std::string withoutPassword(const std::string& conninfo) {
  return std::regex_replace(conninfo, std::regex("(://[^:@/]*):[^@/]*@"), "$1@");
}

std::unique_ptr<ResultsStore> openPostgresStore(const std::string& conninfo, const std::string& spool_path,
                                                Durability durability) {
  if (spool_path.empty()) throwInput(withoutPassword(conninfo), "a PostgreSQL database needs a spool file");
  try {
    return std::make_unique<SpooledPostgresStore>(conninfo, spool_path, durability);
  } catch (const StoreError& e) {
    throwInput(withoutPassword(conninfo), e.what());
  }
}

}  // namespace wb::production
