#pragma once
// Shared pieces of weldbench-cli: argument parsing, JSON output, help text
// built from parameter declarations. Exit codes (DESIGN §4): 0 success,
// 2 bad input (one line naming the file and the problem), 1 internal error.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/params.h"

namespace wb::cli {

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;

struct Args {
  std::string command;
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  // "--leaf-mm 2" -> options["leaf_mm"] = "2"
  bool help = false;

  bool has(const std::string& key) const { return options.count(key) != 0; }
  // A flag option (see isFlagOption): "--drop-zeros" or "--drop-zeros=false".
  bool flag(const std::string& key) const;
  std::string get(const std::string& key, const std::string& fallback = "") const;
  // The one required positional argument (e.g. SCAN); InputError naming `what` when missing.
  std::string requirePositional(std::size_t i, const std::string& what) const;
  // InputError naming the first positional argument beyond the `n` the command takes.
  void checkPositionalCount(std::size_t n) const;
  // InputError when an option is not in `allowed` (plus the common ones).
  void checkKnownOptions(const std::vector<std::string>& allowed) const;
  // The options that belong to a declaration, parsed into JSON of the declared types.
  nlohmann::json declaredValues(const StageDecl& decl) const;
  // Those options validated against the declaration (defaults filled in), every
  // message naming the flag as typed (--slice-step-mm): InputError naming `source`.
  nlohmann::json validatedValues(const StageDecl& decl, const std::string& source) const;
};

// An option that takes true/false (also 1/0, yes/no, on/off): `fallback` when
// absent, InputError "--skip-undetected 'x' is not true or false" otherwise.
bool parseBoolOption(const Args& args, const std::string& key, bool fallback);

// Options that take no value ("--drop-zeros"); "--key=false" still works.
bool isFlagOption(std::string key);

// Parses argv[2..]. Options are "--key value" or "--key=value"; dashes in
// keys become underscores. "-o" is "--output". "--help"/"-h" set help.
Args parseArgs(int argc, char** argv);

// Checks before the work that the command's outputs and --json (when a file)
// can be written and that no two name the same file.
void checkOutputs(const Args& args, std::vector<NamedOutput> outputs = {});

// Writes `result` where --json says (a file, or stdout for "-" and without
// --json) together with the command's other `outputs`: the JSON file joins the
// set, or the JSON is printed before the set is committed, so that a failed
// print (a full or closed stdout) leaves no output either. InputError on failure.
void emitJson(const Args& args, const nlohmann::json& result, AtomicFileSet& outputs);
void emitJson(const Args& args, const nlohmann::json& result);

// Prints `text` on stdout; InputError "stdout: ..." when it cannot be written.
void printStdout(const std::string& text);

// How a declaration's keys are given: as command-line flags or as keys of a
// recipe stage's JSON object.
enum class KeyStyle { Flag, RecipeKey };
// "  --leaf-mm <number>   Leaf size, (0, 100] mm (default 1). Help text."
// With KeyStyle::RecipeKey: "  \"leaf_mm\": <number>   ..." (filter reads them from the recipe only).
std::string describeOptions(const StageDecl& decl, KeyStyle style = KeyStyle::Flag);

// `message` with every key of `decls` that has an underscore (cone_depth_mm), standing as a word, spelled as the
// flag that gives it (--cone-depth-mm).
std::string flagsNamedIn(const std::string& message, const std::vector<const StageDecl*>& decls);

// Runs `work` (the simulator) whose messages name the keys it reads ("cone_depth_mm = 12 must be ..."), its
// InputError naming the flags instead (flagsNamedIn). Only for work whose messages hold no file name, which
// could hold a key's letters.
template <class Work>
auto namingFlags(const std::vector<const StageDecl*>& decls, Work&& work) -> decltype(work()) {
  try {
    return work();
  } catch (const InputError& e) {
    throw InputError(flagsNamedIn(e.what(), decls));
  }
}

// Eigen-free JSON helpers.
nlohmann::json vec3(double x, double y, double z);

}  // namespace wb::cli
