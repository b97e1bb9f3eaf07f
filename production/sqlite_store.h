#pragma once
// The SQLite backend of ResultsStore: one file, WAL journal, a busy timeout so
// that several run-job processes (GNU parallel) share it. Also the spool of
// the PostgreSQL backend.
#include <string>

#include "production/results_store.h"

struct sqlite3;

namespace wb::production {

class SqliteStore : public ResultsStore {
 public:
  // Creates the file and the schema if needed; InputError naming the path
  // when it cannot be opened or its schema is newer than this build.
  explicit SqliteStore(const std::string& path, Durability durability = Durability::Full);
  ~SqliteStore() override;
  SqliteStore(const SqliteStore&) = delete;
  SqliteStore& operator=(const SqliteStore&) = delete;

  RecordOutcome record(const InspectionRecord& r) override;
  std::optional<std::string> recordedVerdict(const std::string& id) override;
  std::optional<InspectionRecord> inspection(const std::string& id) override;
  std::vector<std::string> inspectionIds() override;
  std::vector<SeriesPoint> series(const SeriesQuery& q) override;
  std::vector<std::string> quantities(const std::string& part_type) override;
  std::vector<std::string> partTypes() override;
  std::vector<std::string> stationsOf(const std::string& part_type) override;
  int schemaVersion() override;
  std::string describe() const override { return "sqlite:" + path_; }

  // Removes an inspection and its rows (the spool, once the server has it).
  void remove(const std::string& id);
  std::size_t inspectionCount();

 private:
  void exec(const std::string& sql);
  void migrate();
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace wb::production
