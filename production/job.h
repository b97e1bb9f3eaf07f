#pragma once
// A production job (issue 22): which command a station runs on each scan,
// with which options, for which part type, and where the records and the
// reports go. The file format is in README.md ("Jobs").
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "production/results_store.h"

namespace wb::production {

struct Job {
  std::string path;     // the job file as given
  std::string name;     // its file name, recorded with each inspection
  std::string command;  // "tjoint", "mesh", "vgroove", ...
  // The command's options, key as in its flags with '_' (level, recipe,
  // bead_area_mm2), value as text; input files resolved against the job's folder.
  std::vector<std::pair<std::string, std::string>> options;
  std::string part_type;
  std::string station;
  std::string database;  // an SQLite file (resolved against the job's folder) or postgresql://...
  std::string spool;     // PostgreSQL only: the local SQLite file that holds records while the server is away
  std::string reports;   // the reports' folder ("" for none)
  std::vector<std::string> report_formats;   // "json", "html", "csv", "plan"
  std::string part_id_pattern;               // ECMAScript regex on the file name; "" = the name without extension
  std::vector<std::string> scan_extensions;  // for watch, lower case with the dot
  Durability durability = Durability::Full;  // "durability": "full" | "normal"
  double settle_s = 2.0;                     // watch: unchanged size and mtime for this long = complete
  // sha256 of the command, its options and the bytes of every input file they name (the recipe).
  std::string recipe_hash;
};

// Reads and checks the job; InputError "<path>: <key>: <problem>" for the first problem.
Job loadJob(const std::string& path);
// The same from the file's text (`path` names it and places its relative paths).
Job parseJob(const std::string& text, const std::string& path);

// The inspection's idempotency key: the same job (command, options, recipe
// bytes, part type, station) on the same scan bytes gives the same id.
std::string inspectionId(const Job& job, const std::string& scan_sha256);

// The part id of a scan: `part_id` of its sidecar JSON when given, else the
// job's part_id_pattern (first capture group, or the whole match) on the file
// name, else the file name without its extension. InputError naming the scan
// when the pattern does not match.
std::string partIdOf(const Job& job, const std::string& scan_path, const nlohmann::json& sidecar);

// The commands a job may run: those that take one SCAN.
const std::vector<std::string>& jobCommands();

}  // namespace wb::production
