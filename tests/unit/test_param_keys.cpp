// The GUI and the CLI bind to parameter declarations (their roles, their
// named ParamDecl handles), never to a key spelled a second time: this test
// reads every declaration's key from the sources of algorithms/,
// calibration/ and production/ and fails when one appears as a string literal in app/ or
// widgets/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> sources(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".cpp" || ext == ".h")) out.push_back(e.path());
  }
  return out;
}

// Keys as the declarations spell them: Param::real("leaf_mm"), and the outer
// key of a group member, pass.take("min", "paper_pass_min").
std::set<std::string> declaredKeys(const std::string& text) {
  std::set<std::string> keys;
  static const std::regex decl(R"(Param::(?:real|integer|boolean|choice|text|vector3|matrix4)\("([a-z0-9_]+)\")");
  static const std::regex take(R"(\.take\("[a-z0-9_]+",\s*"([a-z0-9_]+)\")");
  for (const std::regex* re : {&decl, &take})
    for (std::sregex_iterator it(text.begin(), text.end(), *re), end; it != end; ++it) keys.insert((*it)[1]);
  return keys;
}

// The string literals of C++ source text, comments removed.
std::vector<std::string> literals(std::string text) {
  text = std::regex_replace(text, std::regex(R"(//[^\n]*)"), "");
  std::vector<std::string> out;
  static const std::regex lit(R"re("([a-z0-9_]+)")re");
  for (std::sregex_iterator it(text.begin(), text.end(), lit), end; it != end; ++it) out.push_back((*it)[1]);
  return out;
}

struct Allowed {
  const char* file;  // relative to the source tree
  const char* key;
  const char* why;
};

// Literals that are spelled like a declared key but are not parameters: keys
// of result JSON (the CLI contract's output, a model's or a summary's
// fields) and CLI options of commands that have no declaration. A key of a
// declaration the page or command uses is never allowed here.
const std::vector<Allowed> kAllowed = {
    {"app/cli/cmd_export.cpp", "name", "the output JSON's program name"},
    {"app/cli/cmd_handeye.cpp", "method", "hand-eye's --method option and its output JSON"},
    {"app/cli/cmd_info.cpp", "baseline_mm", "info's output JSON for a stereo pair"},
    {"app/cli/cmd_info.cpp", "spacing_mm", "info's output JSON"},
    {"app/cli/cmd_stereo_calibrate.cpp", "baseline_mm", "stereo-calibrate's output JSON (issue 14 item 3)"},
    {"app/cli/plan_frame_options.cpp", "pose", "the planners' --pose option (the shooting pose)"},
    {"app/cli/cmd_transform.cpp", "pose", "transform's --pose option"},
    {"app/cli/cmd_seam.cpp", "method", "seam's output JSON"},
    {"app/cli/cmd_seam.cpp", "degree", "seam's output JSON (the curve)"},
    {"app/cli/cmd_seam.cpp", "closed", "seam's output JSON (the curve)"},
    {"app/cli/cmd_seam.cpp", "control_points", "seam's output JSON (the curve)"},
    {"app/cli/cmd_tjoint.cpp", "method", "tjoint's output JSON"},
    {"app/gui/session.cpp", "name", "a session layer's name"},
    {"app/gui/workbench.cpp", "count", "a stage result's diagnostics"},
    {"app/gui/tools/inspection/inspection_page.cpp", "leg_height_mm", "the inspection summary's fields"},
    {"app/gui/tools/inspection/inspection_page.cpp", "leg_width_mm", "the inspection summary's fields"},
    {"widgets/view/model_overlay.cpp", "radius_mm", "a fitted model's fields"},
    {"widgets/view/model_overlay.cpp", "half_angle_deg", "a fitted model's fields"},
    {"app/gui/tools/inspection/tjoint_pdf.cpp", "leg_height_mm", "the inspection summary's fields"},
    {"app/gui/tools/inspection/tjoint_pdf.cpp", "leg_width_mm", "the inspection summary's fields"},
    {"app/gui/tools/inspection/tjoint_pdf.cpp", "convexity_mm", "the inspection summary's fields"},
    {"app/gui/tools/inspection/tjoint_pdf.cpp", "min", "a summary statistic's fields"},
    {"app/gui/tools/inspection/tjoint_pdf.cpp", "max", "a summary statistic's fields"},
    {"widgets/params/stage_presets.cpp", "name", "a preset's name"},
};

// file -> the declared keys it spells (allowed ones left out).
std::map<std::string, std::set<std::string>> spelledKeys(const fs::path& root, const std::set<std::string>& keys,
                                                         std::set<std::string>* usedAllowances) {
  std::map<std::string, std::set<std::string>> out;
  for (const char* dir : {"app", "widgets"})
    for (const auto& path : sources(root / dir)) {
      const std::string rel = fs::relative(path, root).generic_string();
      for (const std::string& l : literals(readText(path))) {
        if (!keys.count(l)) continue;
        bool allowed = false;
        for (const auto& a : kAllowed)
          if (rel == a.file && l == a.key) {
            allowed = true;
            if (usedAllowances) usedAllowances->insert(rel + ":" + l);
          }
        if (!allowed) out[rel].insert(l);
      }
    }
  return out;
}

const fs::path kRoot = WB_SOURCE_DIR;

std::set<std::string> allDeclaredKeys() {
  std::set<std::string> keys;
  for (const char* dir : {"algorithms", "calibration", "production"})
    for (const auto& path : sources(kRoot / dir)) {
      const auto k = declaredKeys(readText(path));
      keys.insert(k.begin(), k.end());
    }
  return keys;
}

}  // namespace

TEST(ParamKeys, TheScannerFindsDeclarationsAndSpelledKeys) {
  // Hand-written snippets: what a declaration and a page would look like.
  const auto keys = declaredKeys(R"(Param::real("distance_mm").unit("mm"), Param::choice("keep", {"a"}),
                                     pass.take("min", "paper_pass_min"))");
  EXPECT_EQ(keys, (std::set<std::string>{"distance_mm", "keep", "paper_pass_min"}));
  const auto l = literals("panel->setValue(\"distance_mm\", 1); // \"leaf_mm\" in a comment\n");
  EXPECT_EQ(l, (std::vector<std::string>{"distance_mm"}));
}

TEST(ParamKeys, EveryStageDeclarationIsSeen) {
  const auto keys = allDeclaredKeys();
  // Keys of stages in several folders, so that a scanner that sees nothing fails.
  for (const char* k : {"distance_mm", "leaf_mm", "min_neighbors", "tolerance_mm", "slice_step_mm", "z_rule",
                        "half_angle_deg", "spot_max_gap_mm", "paper_pass_min", "nominal_throat_mm"})
    EXPECT_TRUE(keys.count(k)) << k;
  EXPECT_GT(keys.size(), 100u);
}

TEST(ParamKeys, NoDeclaredKeyIsSpelledInAppOrWidgets) {
  std::set<std::string> used;
  const auto spelled = spelledKeys(kRoot, allDeclaredKeys(), &used);
  for (const auto& [file, keys] : spelled)
    for (const auto& k : keys)
      ADD_FAILURE() << file << " spells the parameter key \"" << k
                    << "\": bind to the declaration (a ParamRole, a named ParamDecl) instead";
  // An allowance nobody needs any more goes, so that the list stays short and true.
  for (const auto& a : kAllowed)
    EXPECT_TRUE(used.count(std::string(a.file) + ":" + a.key))
        << a.file << " no longer spells \"" << a.key << "\": remove it from kAllowed";
}
