#include "app/cli/cli_common.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_output.h"
#include "algorithms/core/param_flags.h"

namespace wb::cli {

std::string Args::get(const std::string& key, const std::string& fallback) const {
  auto it = options.find(key);
  return it == options.end() ? fallback : it->second;
}

std::string Args::requirePositional(std::size_t i, const std::string& what) const {
  if (i >= positional.size()) throwInput(command, "missing " + what + " (see weldbench-cli " + command + " --help)");
  return positional[i];
}

void Args::checkPositionalCount(std::size_t n) const {
  if (positional.size() > n)
    throwInput(command, "unexpected argument '" + positional[n] + "' (see weldbench-cli " + command + " --help)");
}

void Args::checkKnownOptions(const std::vector<std::string>& allowed) const {
  for (const auto& [key, value] : options) {
    if (key == "json") continue;
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throwInput(command, "unknown option " + flagName(key) + " (see weldbench-cli " + command + " --help)");
  }
}

nlohmann::json Args::declaredValues(const StageDecl& decl) const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& p : decl.params) {
    auto it = options.find(p.key);
    if (it != options.end()) out[p.key] = parseParamText(p, it->second, command);
  }
  return out;
}

nlohmann::json Args::validatedValues(const StageDecl& decl, const std::string& source) const {
  return validateFlags(decl, declaredValues(decl), source);
}

std::string flagsNamedIn(const std::string& message, const std::vector<const StageDecl*>& decls) {
  auto wordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
  std::string out = message;
  for (const StageDecl* d : decls)
    for (const auto& p : d->params) {
      if (p.key.find('_') == std::string::npos) continue;
      const std::string flag = flagName(p.key);
      for (std::size_t at = out.find(p.key); at != std::string::npos; at = out.find(p.key, at)) {
        const std::size_t end = at + p.key.size();
        if ((at > 0 && wordChar(out[at - 1])) || (end < out.size() && wordChar(out[end]))) {
          at = end;
          continue;
        }
        out.replace(at, p.key.size(), flag);
        at += flag.size();
      }
    }
  return out;
}

bool isFlagOption(std::string key) {
  std::replace(key.begin(), key.end(), '-', '_');
  static const std::vector<std::string> flags = {"drop_zeros", "keep_organized", "once"};
  return std::find(flags.begin(), flags.end(), key) != flags.end();
}

bool parseBoolOption(const Args& args, const std::string& key, bool fallback) {
  if (!args.has(key)) return fallback;
  std::string v = args.get(key);
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  std::string flag = key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  throwInput(args.command, "--" + flag + " '" + args.get(key) + "' is not true or false");
}

bool Args::flag(const std::string& key) const {
  const auto it = options.find(key);
  if (it == options.end()) return false;
  if (it->second == "true" || it->second == "1" || it->second == "yes") return true;
  if (it->second == "false" || it->second == "0" || it->second == "no") return false;
  throwInput(command, flagName(key) + "=" + it->second + ": expected true or false");
}

Args parseArgs(int argc, char** argv) {
  Args a;
  if (argc >= 2) a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    std::string s = argv[i];
    if (s == "--help" || s == "-h") {
      a.help = true;
      continue;
    }
    if (s == "-o") s = "--output";
    if (s.size() > 2 && s.compare(0, 2, "--") == 0) {
      std::string key = s.substr(2), value;
      const auto eq = key.find('=');
      if (eq != std::string::npos) {
        value = key.substr(eq + 1);
        key = key.substr(0, eq);
      } else if (isFlagOption(key)) {
        value = "true";
      } else {
        if (i + 1 >= argc) throwInput(a.command, "option " + s + " needs a value");
        value = argv[++i];
      }
      std::replace(key.begin(), key.end(), '-', '_');
      if (a.options.count(key)) throwInput(a.command, "option " + s + " given twice");
      a.options[key] = value;
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

void checkOutputs(const Args& args, std::vector<NamedOutput> outputs) {
  if (args.has("json") && args.get("json") != "-") outputs.push_back({args.get("json"), "--json"});
  checkOutputPaths(outputs);
}

void printStdout(const std::string& text) {
  errno = 0;
  std::cout << text << std::flush;
  if (!std::cout)
    throwInput("stdout", std::string("cannot write the result (") + std::strerror(errno ? errno : EIO) + ")");
}

void emitJson(const Args& args, const nlohmann::json& result, AtomicFileSet& outputs) {
  const std::string text = dumpJson(result) + "\n";
  const std::string target = args.get("json", "-");
  if (target == "-")
    printStdout(text);
  else
    outputs.add(target, text);
  outputs.commit();
}

void emitJson(const Args& args, const nlohmann::json& result) {
  AtomicFileSet none;
  emitJson(args, result, none);
}

std::string describeOptions(const StageDecl& decl, KeyStyle style) {
  std::ostringstream o;
  for (const auto& p : decl.params) {
    std::string flag = p.key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    std::string head = style == KeyStyle::Flag ? "  --" + flag + " <" + paramTypeName(p.type) + ">"
                                               : "  \"" + p.key + "\": <" + paramTypeName(p.type) + ">";
    if (head.size() < 30) head.resize(30, ' ');
    o << head << " " << p.label << "; " << p.describeRange() << " (default " << p.default_value.dump() << ")";
    if (p.help && *p.help) o << ". " << p.help;
    o << "\n";
  }
  return o.str();
}

nlohmann::json vec3(double x, double y, double z) { return nlohmann::json::array({x, y, z}); }

}  // namespace wb::cli
