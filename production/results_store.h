#pragma once
// The production record (issue 22): one small interface over the results
// database, with an SQLite backend (the embedded default: a file next to the
// job) and a PostgreSQL backend (several stations, one record) that keeps a
// local SQLite spool while the server cannot be reached. The schema is in
// production/README.md.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wb::production {

// A number of the command's JSON outside its slices: `quantity` is its path
// ("throat_mm", "iso5817.checks[0].levels.B.worst", "crossings[].gap_mm"),
// `weld` the weld it belongs to ("" for a command that measures one weld;
// the index or id in a weld array such as mesh's crossings).
struct Measurement {
  std::string quantity;
  std::string weld;
  double value = 0;
  bool operator==(const Measurement& o) const;
};

// One quantity along the weld: `values[i]` belongs to slice i ("slices[i]" of
// tjoint, "sections[i]" of vgroove); NaN where that slice did not report it.
struct SliceSeries {
  std::string quantity;  // "slices[].throat_mm", "slices[].root[0]"
  std::string weld;
  std::vector<double> values;
  bool operator==(const SliceSeries& o) const;
};

// A grading the command reported (iso5817, aws_d1_1) or the reason a scan
// could not be inspected (source "error").
struct Verdict {
  std::string source;    // the JSON key: "iso5817", "aws_d1_1", "error"
  std::string standard;  // "ISO 5817:2014"
  std::string level;     // "C"
  std::string verdict;   // "pass", "fail", "error", ...
  std::vector<std::string> reasons;
  bool operator==(const Verdict& o) const;
};

struct InspectionRecord {
  std::string id;  // idempotency key: sha256 of the job's identity and the scan's checksum
  std::string part_type;
  std::string part_id;
  std::string inspected_at;  // UTC, "2026-12-25T13:45:07.123Z"
  std::string station;
  std::string job;          // the job file's name
  std::string command;      // "tjoint"
  std::string recipe_hash;  // sha256 of the command, its options and the recipe's bytes
  std::string software_version;
  std::string scan_path;
  std::string scan_sha256;
  std::int64_t scan_bytes = 0;
  std::string report_path;  // "" without a report
  std::string verdict;      // "pass", "fail", "measured" (nothing graded) or "error"
  std::vector<Measurement> measurements;
  std::vector<SliceSeries> slices;
  std::vector<Verdict> verdicts;
  bool operator==(const InspectionRecord& o) const;
};

// What spc needs: one quantity's values in inspection-time order. `quantity`
// names a measurement ("throat_mm") or a slice series ("slices[].throat_mm",
// then one point per slice). Empty optional fields do not filter; `from`
// (inclusive) and `to` (exclusive) are UTC ISO 8601 like inspected_at.
struct SeriesQuery {
  std::string part_type;
  std::string quantity;
  std::optional<std::string> weld;
  std::optional<std::string> station;
  std::optional<std::string> from, to;
  std::optional<std::string> verdict;
};

struct SeriesPoint {
  std::string inspection_id;
  std::string part_id;
  std::string inspected_at;
  std::string station;
  std::string weld;
  int slice = -1;  // -1 for a measurement, the slice index for a slice series
  double value = 0;
  bool operator==(const SeriesPoint& o) const;
};

enum class RecordOutcome {
  Recorded,         // written now
  AlreadyRecorded,  // an inspection with this id was there: nothing written
  Spooled,          // the server could not be reached: kept in the local spool
};

// A database problem that is not the user's input (a lost connection, a full
// disk, a locked file beyond the busy timeout).
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ResultsStore {
 public:
  virtual ~ResultsStore() = default;
  // The inspection, its part, measurements, slices and verdicts in one
  // transaction; nothing when an inspection with this id exists.
  virtual RecordOutcome record(const InspectionRecord& r) = 0;
  // The verdict of the inspection with this id, if it is recorded (or spooled).
  virtual std::optional<std::string> recordedVerdict(const std::string& id) = 0;
  virtual std::optional<InspectionRecord> inspection(const std::string& id) = 0;
  // Every inspection id, by inspection time then id.
  virtual std::vector<std::string> inspectionIds() = 0;
  virtual std::vector<SeriesPoint> series(const SeriesQuery& q) = 0;
  // The quantities (measurements, then slice series, each sorted) that the latest inspection of `part_type`
  // recorded: what a series query may ask for (for a message naming the known ones). Empty for an unknown type.
  virtual std::vector<std::string> quantities(const std::string& part_type) = 0;
  // What there is to chart (Tools > Production records' choices), sorted: the part types and a part type's
  // stations. The defaults read every inspection; a backend answers them with one query.
  virtual std::vector<std::string> partTypes();
  virtual std::vector<std::string> stationsOf(const std::string& part_type);
  virtual int schemaVersion() = 0;
  // Sends what a spool holds (PostgreSQL); the number of inspections still
  // waiting in it afterwards. 0 for a store without a spool.
  virtual std::size_t flushSpool() { return 0; }
  // Why the server could not be reached the last time it was tried ("" when it answered, or for SQLite).
  virtual std::string problem() const { return ""; }
  // "sqlite:/path/results.sqlite", "postgresql://host:port/db" (no password).
  virtual std::string describe() const = 0;
};

// When a recorded inspection is safe. Full (the default): on disk when record()
// returns (SQLite synchronous=FULL; PostgreSQL synchronous_commit=on), so that
// a scan moved to done/ after its record survives a power cut. Normal: safe
// from a crash of the program at once and from a power cut within a moment
// (SQLite WAL with synchronous=NORMAL; PostgreSQL synchronous_commit=off): no
// wait for the disk per inspection, for re-inspecting an archive, where a
// record lost to a power cut is written again by running the job again.
enum class Durability { Full, Normal };

// The schema version this build writes and reads (migrations up to it are applied on open).
constexpr int kSchemaVersion = 1;

// A PostgreSQL connection string (postgresql://... or postgres://...) or else an SQLite file path.
bool isPostgresTarget(const std::string& target);
// Opens (and creates or migrates) the database. For PostgreSQL, `spool_path`
// is the SQLite file that holds the records while the server is unreachable;
// an unreachable server is not an error then. InputError naming the target
// for a path that cannot be opened or a database newer than this build.
std::unique_ptr<ResultsStore> openResultsStore(const std::string& target, const std::string& spool_path = "",
                                               Durability durability = Durability::Full);

// Now as inspected_at text.
std::string utcNow();

}  // namespace wb::production

namespace wb::production {
// Whether a series query's quantity names a slice series ("slices[].throat_mm").
bool isSliceQuantity(const std::string& quantity);
}  // namespace wb::production
