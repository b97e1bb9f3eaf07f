#include "production/job.h"

#include <algorithm>
#include <filesystem>
#include <regex>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "production/sha256.h"

namespace wb::production {

namespace fs = std::filesystem;

namespace {

// Options that name an input file: resolved against the job's folder and hashed into recipe_hash.
bool isInputFileOption(const std::string& key) {
  static const std::vector<std::string> k = {"recipe", "hand_eye", "ucs", "seam", "robot", "models", "intrinsics"};
  return std::find(k.begin(), k.end(), key) != k.end();
}

// Options that name outputs: the job's "reports" decides them.
bool isOutputOption(const std::string& key) {
  static const std::vector<std::string> k = {"json", "output", "report", "csv", "plan", "truth"};
  return std::find(k.begin(), k.end(), key) != k.end();
}

std::string resolve(const fs::path& dir, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (dir / p).lexically_normal().string();
}

std::string requireString(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key)) throwInput(path, "missing \"" + key + "\"");
  if (!j[key].is_string() || j[key].get<std::string>().empty())
    throwInput(path, "\"" + key + "\" must be a non-empty string");
  return j[key].get<std::string>();
}

}  // namespace

const std::vector<std::string>& jobCommands() {
  static const std::vector<std::string> c = {"tjoint", "mesh", "vgroove", "saddle", "ucs", "info"};
  return c;
}

Job loadJob(const std::string& path) { return parseJob(readFile(path), path); }

Job parseJob(const std::string& text, const std::string& path) {
  const nlohmann::json j = parseJson(text, path);
  if (!j.is_object()) throwInput(path, "a job is a JSON object");
  static const std::vector<std::string> known = {"version",         "command",         "options",  "part_type",
                                                 "station",         "database",        "spool",    "reports",
                                                 "part_id_pattern", "scan_extensions", "settle_s", "durability"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (std::find(known.begin(), known.end(), it.key()) == known.end())
      throwInput(path, "unknown key \"" + it.key() + "\"");
  if (j.contains("version") && !(j["version"].is_number_integer() && j["version"].get<int>() == 1))
    throwInput(path, "\"version\" must be 1");

  Job job;
  job.path = path;
  job.name = fs::path(path).filename().string();
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  job.command = requireString(j, "command", path);
  const auto& cmds = jobCommands();
  if (std::find(cmds.begin(), cmds.end(), job.command) == cmds.end()) {
    std::string list;
    for (const auto& c : cmds) list += (list.empty() ? "" : ", ") + c;
    throwInput(path, "\"command\": '" + job.command + "' is not a command a job runs (" + list + ")");
  }
  job.part_type = requireString(j, "part_type", path);
  job.station = requireString(j, "station", path);

  // The options, and what recipe_hash covers: the command, every option, every input file's bytes.
  nlohmann::json hashed = {{"command", job.command}, {"options", nlohmann::json::object()}};
  if (j.contains("options")) {
    if (!j["options"].is_object()) throwInput(path, "\"options\" must be an object of the command's options");
    for (auto it = j["options"].begin(); it != j["options"].end(); ++it) {
      std::string key = it.key();
      std::replace(key.begin(), key.end(), '-', '_');
      const std::string where = "options." + it.key();
      if (isOutputOption(key))
        throwInput(path, "\"" + where + "\": outputs are set by \"reports\", not by the command's options");
      const nlohmann::json& v = it.value();
      std::string text;
      if (v.is_string())
        text = v.get<std::string>();
      else if (v.is_boolean())
        text = v.get<bool>() ? "true" : "false";
      else if (v.is_number())
        text = v.dump();
      else
        throwInput(path, "\"" + where + "\" must be a string, a number or true/false");
      if (isInputFileOption(key)) {
        text = resolve(dir, text);
        if (!fs::is_regular_file(text)) throwInput(path, "\"" + where + "\": no file " + text);
        hashed["files"][key] = sha256File(text);
      }
      hashed["options"][key] = v;
      job.options.emplace_back(key, text);
    }
  }
  job.recipe_hash = sha256Hex(hashed.dump());

  const std::string db = j.contains("database") ? requireString(j, "database", path) : "results.sqlite";
  const bool pg = db.rfind("postgresql://", 0) == 0 || db.rfind("postgres://", 0) == 0;
  job.database = pg ? db : resolve(dir, db);
  if (j.contains("spool")) {
    if (!pg) throwInput(path, "\"spool\" is for a PostgreSQL \"database\" only");
    job.spool = resolve(dir, requireString(j, "spool", path));
  } else if (pg) {
    job.spool = (dir / (fs::path(path).stem().string() + ".spool.sqlite")).string();
  }

  // "reports": "folder" | {"folder": ..., "formats": [...]} | false
  job.reports = resolve(dir, "reports");
  job.report_formats = {"json"};
  if (job.command == "tjoint") job.report_formats.push_back("html");
  if (j.contains("reports")) {
    const auto& r = j["reports"];
    if (r.is_boolean() && !r.get<bool>()) {
      job.reports.clear();
      job.report_formats.clear();
    } else if (r.is_string() && !r.get<std::string>().empty()) {
      job.reports = resolve(dir, r.get<std::string>());
    } else if (r.is_object()) {
      for (auto it = r.begin(); it != r.end(); ++it)
        if (it.key() != "folder" && it.key() != "formats")
          throwInput(path, "\"reports\": unknown key \"" + it.key() + "\"");
      if (r.contains("folder")) job.reports = resolve(dir, requireString(r, "folder", path + ": \"reports\""));
      if (r.contains("formats")) {
        if (!r["formats"].is_array()) throwInput(path, "\"reports.formats\" must be an array");
        job.report_formats.clear();
        for (const auto& f : r["formats"]) {
          const std::string s = f.is_string() ? f.get<std::string>() : f.dump();
          const bool tj = job.command == "tjoint";
          const bool planner = job.command == "mesh" || job.command == "vgroove" || job.command == "saddle";
          if (!(s == "json" || (tj && (s == "html" || s == "csv")) || (planner && s == "plan")))
            throwInput(path, "\"reports.formats\": '" + s + "' is not a report of " + job.command +
                                 " (json; html and csv for tjoint; plan for mesh, vgroove, saddle)");
          job.report_formats.push_back(s);
        }
      }
    } else {
      throwInput(path, "\"reports\" must be a folder, an object {\"folder\", \"formats\"} or false");
    }
  }

  if (j.contains("part_id_pattern")) {
    job.part_id_pattern = requireString(j, "part_id_pattern", path);
    // std::regex compiles and matches by recursion: a bound keeps a hostile pattern from exhausting the stack.
    if (job.part_id_pattern.size() > 256) throwInput(path, "\"part_id_pattern\" is longer than 256 characters");
    try {
      std::regex re(job.part_id_pattern);
    } catch (const std::regex_error& e) {
      throwInput(path, "\"part_id_pattern\": not a regular expression (" + std::string(e.what()) + ")");
    }
  }
  job.scan_extensions = {".pcd", ".ply", ".xyz", ".asc", ".pts", ".csv", ".txt"};
  if (j.contains("scan_extensions")) {
    const auto& e = j["scan_extensions"];
    if (!e.is_array() || e.empty()) throwInput(path, "\"scan_extensions\" must be a non-empty array like [\".pcd\"]");
    job.scan_extensions.clear();
    for (const auto& x : e) {
      if (!x.is_string() || x.get<std::string>().size() < 2 || x.get<std::string>()[0] != '.')
        throwInput(path, "\"scan_extensions\": " + x.dump() + " is not an extension like \".pcd\"");
      std::string s = x.get<std::string>();
      std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
      job.scan_extensions.push_back(s);
    }
  }
  if (j.contains("durability")) {
    const std::string d = j["durability"].is_string() ? j["durability"].get<std::string>() : "";
    if (d != "full" && d != "normal") throwInput(path, "\"durability\" must be \"full\" or \"normal\"");
    job.durability = d == "full" ? Durability::Full : Durability::Normal;
  }
  if (j.contains("settle_s")) {
    if (!j["settle_s"].is_number() || j["settle_s"].get<double>() < 0 || j["settle_s"].get<double>() > 3600)
      throwInput(path, "\"settle_s\" must be a number of seconds in [0, 3600]");
    job.settle_s = j["settle_s"].get<double>();
  }
  return job;
}

std::string inspectionId(const Job& job, const std::string& scan_sha256) {
  return sha256Hex("weldbench inspection 1\n" + job.recipe_hash + "\n" + job.part_type + "\n" + job.station + "\n" +
                   scan_sha256);
}

std::string partIdOf(const Job& job, const std::string& scan_path, const nlohmann::json& sidecar) {
  if (sidecar.is_object() && sidecar.contains("part_id")) {
    const auto& p = sidecar["part_id"];
    if (p.is_string() && !p.get<std::string>().empty()) return p.get<std::string>();
    if (p.is_number_integer()) return p.dump();
    throwInput(scan_path, "the sidecar's \"part_id\" must be a non-empty string");
  }
  const fs::path file(scan_path);
  if (job.part_id_pattern.empty()) return file.stem().string();
  std::smatch m;
  const std::string name = file.filename().string();
  if (!std::regex_search(name, m, std::regex(job.part_id_pattern)) || m.str(m.size() > 1 ? 1 : 0).empty())
    throwInput(scan_path, "the file name does not match the job's part_id_pattern " + job.part_id_pattern);
  return m.str(m.size() > 1 ? 1 : 0);
}

}  // namespace wb::production
