// weldbench-cli spc: a control chart, run rules and capability of one recorded
// quantity from the results database (issue 22 §3).
#include <filesystem>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"
#include "algorithms/inspection/weld_standards.h"
#include "app/cli/commands.h"
#include "production/results_store.h"
#include "production/spc_report.h"

namespace wb::cli {

namespace {

const std::vector<const StageDecl*>& spcDecls() {
  static const std::vector<const StageDecl*> d = {&production::spcDecl(), &gradingDecl()};
  return d;
}

}  // namespace

std::string helpSpc() {
  std::string h =
      "usage: weldbench-cli spc DB --part-type T --quantity Q [--weld W] [--station S] [--from T0] [--to T1]\n"
      "                         [--verdict V] [--chart individuals|xbar_r] [--lsl X] [--usl Y]\n"
      "                         [--spec-standard iso5817|aws_d1_1 --level C --nominal-throat-mm A]\n"
      "                         [--csv POINTS.csv] [--json FILE|-]\n\n"
      "Statistical process control of one recorded quantity: the inspections of a part type in time order\n"
      "(DB is the SQLite file or postgresql://... connection string a job records into), a Shewhart chart\n"
      "(individuals and moving range, or X-bar and R over consecutive subgroups) with limits from a baseline,\n"
      "the Nelson or Western Electric run rules, and Cp, Cpk, Pp, Ppk against the specification limits given\n"
      "or read from ISO 5817 at the level (throat about the nominal throat) or AWS D1.1.\n"
      "JSON keys: database, part_type, quantity, points, chart_type, control_limits, moving_range_limits or\n"
      "range_limits (center, lower, upper), sigma_within, baseline_points, rules, violations (rule,\n"
      "description, point, from_point, inspection_id, part_id, inspected_at), specification (lower, upper,\n"
      "sources, notes), capability (n, mean, sigma_within, sigma_overall, cp, cpk, cpu, cpl, pp, ppk).\n\n"
      "options:\n"
      "  --part-type <name>             the part type the job records (required)\n"
      "  --quantity <path>              a measurement (throat_mm, iso5817.checks[0]...) or a slice series\n"
      "                                 (slices[].throat_mm: one point per slice) (required)\n"
      "  --weld <id>                    only this weld (mesh crossings, several welds per part)\n"
      "  --station <name>               only inspections of this station\n"
      "  --from <time>, --to <time>     UTC ISO 8601 (2026-12-25T06:00:00Z), from inclusive, to exclusive\n"
      "  --verdict <pass|fail|...>      only inspections with this verdict\n"
      "  --csv <file>                   the chart's points: point, value, inspection_id, part_id, inspected_at,\n"
      "                                 station, rules\n"
      "  --json <file|->                the JSON result (default: stdout)\n\n";
  for (const auto* d : spcDecls()) h += describeOptions(*d);
  return h;
}

int runSpc(const Args& args) {
  std::vector<std::string> allowed = {"part_type", "quantity", "weld", "station", "from", "to", "verdict", "csv"};
  for (const auto* d : spcDecls())
    for (const auto& p : d->params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string db = args.requirePositional(0, "DB");
  args.checkPositionalCount(1);
  if (!args.has("part_type")) throwInput("spc", "missing --part-type T");
  if (!args.has("quantity")) throwInput("spc", "missing --quantity Q");
  const production::SpcOptions options = production::spcOptionsFrom(args.validatedValues(production::spcDecl(), "spc"),
                                                                    args.validatedValues(gradingDecl(), "spc"), "spc");
  std::vector<NamedOutput> outs;
  if (args.has("csv")) outs.push_back({args.get("csv"), "--csv"});
  checkOutputs(args, outs);

  production::SeriesQuery q;
  q.part_type = args.get("part_type");
  q.quantity = args.get("quantity");
  for (auto [key, field] :
       {std::pair{"weld", &q.weld}, {"station", &q.station}, {"from", &q.from}, {"to", &q.to}, {"verdict", &q.verdict}})
    if (args.has(key)) *field = args.get(key);
  if (!production::isPostgresTarget(db) && !std::filesystem::exists(db))
    throwInput(db, "no such results database (a job's \"database\" creates it on its first record)");
  const auto store = production::openResultsStore(db);
  const std::vector<production::SeriesPoint> series = store->series(q);
  if (series.empty())
    throwInput(db, "no recorded values of " + q.quantity + " for part type " + q.part_type +
                       (q.station ? " at station " + *q.station : std::string()) + " with these filters");
  std::vector<double> values;
  values.reserve(series.size());
  for (const auto& p : series) values.push_back(p.value);
  production::SpcReport report;
  try {
    report = production::evaluateSpc(q.quantity, values, options);
  } catch (const InputError& e) {
    throwInput(db, e.what());
  }

  // A chart point's last inspection: the point itself, or the last of its subgroup.
  nlohmann::json j = production::spcReportJson(report, options);
  j["database"] = store->describe();
  j["part_type"] = q.part_type;
  for (auto& v : j["violations"]) {
    const auto& p = series[production::lastValueOf(v["point"].get<std::size_t>() - 1, options, series.size())];
    v["inspection_id"] = p.inspection_id;
    v["part_id"] = p.part_id;
    v["inspected_at"] = p.inspected_at;
  }
  AtomicFileSet files;
  if (args.has("csv")) files.add(args.get("csv"), production::spcPointsCsv(report, series, options));
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
