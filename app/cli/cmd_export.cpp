#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/export/exporter.h"
#include "algorithms/planning/plan.h"
#include "app/cli/commands.h"

namespace wb::cli {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string helpExport() {
  std::string h =
      "usage: weldbench-cli export PLAN.json --format FORMAT -o FILE [options] [--json FILE|-]\n\n"
      "Writes a plan ({\"frame\", \"tool\", \"welds\": [{\"process\": \"spot\"|\"arc\", \"poses\": [{\"p\", \"q\"}], "
      "...}]})\nas a robot program: a joint move to an approach point above the first pose of each weld, arc on,\n"
      "linear moves through every pose, arc off, a linear retreat above the last pose; arc spots at spot welds.\n"
      "JSON keys: plan, format, name, files, welds, poses, moves, warnings.\n\nformats:\n";
  for (const Exporter* e : exporters()) {
    std::string f = e->format();
    f.resize(12, ' ');
    h += "  " + f + e->label() + "\n";
  }
  h += "\noptions:\n"
       "  --format <name>                one of " +
       knownExportFormats() +
       " (required)\n"
       "  --output, -o <file>            the program, with the format's extension (required); krl also writes\n"
       "                                 FILE.dat beside FILE.src, and FILE's name must be a KRL name\n" +
       describeOptions(exportOptionsDecl());
  return h;
}

int runExport(const Args& args) {
  const StageDecl& decl = exportOptionsDecl();
  std::vector<std::string> allowed = {"format", "output"};
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string planPath = args.requirePositional(0, "PLAN.json");
  args.checkPositionalCount(1);
  if (!args.has("format")) throwInput("export", "missing --format (" + knownExportFormats() + ")");
  if (!args.has("output")) throwInput("export", "missing -o FILE");
  const Exporter& exporter = findExporter(args.get("format"), "export --format");
  const std::string out = args.get("output");

  // Everything about the output is checked before the plan is read, so a bad
  // call never leaves a file behind.
  const std::size_t slash = out.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : out.substr(0, slash + 1);
  const std::string file = out.substr(dir.size());
  const std::size_t dot = file.find_last_of('.');
  const std::string stem = dot == std::string::npos ? file : file.substr(0, dot);
  const std::string ext = dot == std::string::npos ? "" : file.substr(dot);
  const std::string mainExt = exporter.extensions().front();
  if (lower(ext) != mainExt || stem.empty())
    throwInput(out, std::string("a ") + exporter.format() + " file must end in " + mainExt);
  nlohmann::json params = args.validatedValues(decl, "export");
  ExportOptions options = exportOptionsFromJson(params);
  if (options.name.empty()) options.name = stem;
  if (exporter.fileNameIsProgramName()) {
    const std::string name = exporter.programName(stem);
    if (name != stem)
      throwInput(out, std::string("the controller requires the file name to be the program name, and '") + stem +
                          "' is not a valid one (try " + dir + name + ext + ")");
    if (options.name != stem) throwInput(out, "--name '" + options.name + "' must equal the file name '" + stem + "'");
  }
  // The main file and its companions (the KRL .dat), in the case of the given extension.
  const bool upper = ext != lower(ext);
  std::vector<std::string> paths;
  std::vector<NamedOutput> outputs;
  for (std::string e : exporter.extensions()) {
    if (upper)
      for (char& c : e) c = char(std::toupper(static_cast<unsigned char>(c)));
    paths.push_back(paths.empty() ? out : dir + stem + e);
    outputs.push_back({paths.back(), paths.size() == 1 ? "-o" : "the program's " + e + " file"});
  }
  checkOutputs(args, outputs);

  const Plan plan = loadPlan(planPath);
  const ExportedProgram program = exporter.write(plan, options);

  if (program.files.size() != paths.size())
    throw std::logic_error(std::string(exporter.format()) + " wrote other files than its extensions() say");
  // Never half a program: all its files with the JSON, or none.
  AtomicFileSet files;
  for (std::size_t i = 0; i < program.files.size(); ++i) files.add(paths[i], program.files[i].text);

  std::size_t poses = 0;
  for (const auto& w : plan.welds) poses += w.poses.size();
  for (const auto& w : program.warnings) std::fprintf(stderr, "weldbench-cli export: warning: %s\n", w.c_str());
  nlohmann::json j = {{"plan", planPath},       {"format", exporter.format()}, {"name", program.name},
                      {"files", paths},         {"welds", plan.welds.size()},  {"poses", poses},
                      {"moves", program.moves}, {"warnings", program.warnings}};
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
