#include "production/results_store.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "production/postgres_store.h"
#include "production/sqlite_store.h"

namespace wb::production {

namespace {
bool sameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
}  // namespace

bool Measurement::operator==(const Measurement& o) const {
  return quantity == o.quantity && weld == o.weld && sameValue(value, o.value);
}

bool SliceSeries::operator==(const SliceSeries& o) const {
  if (quantity != o.quantity || weld != o.weld || values.size() != o.values.size()) return false;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!sameValue(values[i], o.values[i])) return false;
  return true;
}

bool Verdict::operator==(const Verdict& o) const {
  return source == o.source && standard == o.standard && level == o.level && verdict == o.verdict &&
         reasons == o.reasons;
}

bool InspectionRecord::operator==(const InspectionRecord& o) const {
  return id == o.id && part_type == o.part_type && part_id == o.part_id && inspected_at == o.inspected_at &&
         station == o.station && job == o.job && command == o.command && recipe_hash == o.recipe_hash &&
         software_version == o.software_version && scan_path == o.scan_path && scan_sha256 == o.scan_sha256 &&
         scan_bytes == o.scan_bytes && report_path == o.report_path && verdict == o.verdict &&
         measurements == o.measurements && slices == o.slices && verdicts == o.verdicts;
}

bool SeriesPoint::operator==(const SeriesPoint& o) const {
  return inspection_id == o.inspection_id && part_id == o.part_id && inspected_at == o.inspected_at &&
         station == o.station && weld == o.weld && slice == o.slice && sameValue(value, o.value);
}

bool isPostgresTarget(const std::string& target) {
  return target.rfind("postgresql://", 0) == 0 || target.rfind("postgres://", 0) == 0;
}

std::unique_ptr<ResultsStore> openResultsStore(const std::string& target, const std::string& spool_path,
                                               Durability durability) {
  if (isPostgresTarget(target)) return openPostgresStore(target, spool_path, durability);
  return std::make_unique<SqliteStore>(target, durability);
}

std::string utcNow() {
  using namespace std::chrono;
  const auto now = system_clock::now();
  const std::time_t t = system_clock::to_time_t(now);
  const long ms = long(duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buf;
}

bool isSliceQuantity(const std::string& quantity) {
  return quantity.find("slices[]") != std::string::npos || quantity.find("sections[]") != std::string::npos;
}

namespace {
std::vector<std::string> sortedUnique(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}
}  // namespace

std::vector<std::string> ResultsStore::partTypes() {
  std::vector<std::string> out;
  for (const auto& id : inspectionIds())
    if (const auto r = inspection(id)) out.push_back(r->part_type);
  return sortedUnique(out);
}

std::vector<std::string> ResultsStore::stationsOf(const std::string& part_type) {
  std::vector<std::string> out;
  for (const auto& id : inspectionIds())
    if (const auto r = inspection(id); r && r->part_type == part_type) out.push_back(r->station);
  return sortedUnique(out);
}

}  // namespace wb::production
