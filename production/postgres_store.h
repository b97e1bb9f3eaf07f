#pragma once
// The PostgreSQL backend of ResultsStore (plain libpq): several stations
// write one record. Every record goes through a local SQLite spool when the
// server cannot be reached, and is sent when it can be (ON CONFLICT DO
// NOTHING by inspection id: a record sent twice is kept once).
#include <memory>
#include <string>

#include "production/results_store.h"

namespace wb::production {

// `conninfo` is a libpq URI (postgresql://user@host:port/db?...); `spool_path`
// the SQLite file of records waiting for the server (required). An
// unreachable server is not an error: records are spooled.
std::unique_ptr<ResultsStore> openPostgresStore(const std::string& conninfo, const std::string& spool_path,
                                                Durability durability = Durability::Full);

// The connection string without its password, for messages and JSON.
std::string withoutPassword(const std::string& conninfo);

}  // namespace wb::production
