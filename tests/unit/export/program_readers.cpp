#include "program_readers.h"

#include <cmath>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "algorithms/core/math_constants.h"

namespace wbtest {
namespace {

using wb::kPi;

[[noreturn]] void bad(const std::string& format, const std::string& line) {
  throw std::runtime_error(format + " reader: cannot read line '" + line + "'");
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

bool startsWith(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

Eigen::Isometry3d fromQuaternion(const std::vector<double>& v, std::size_t at) {
  const Eigen::Quaterniond q(v[at + 3], v[at + 4], v[at + 5], v[at + 6]);
  if (std::abs(q.norm() - 1) > 1e-5) throw std::runtime_error("quaternion not normalised");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(v[at], v[at + 1], v[at + 2]);
  return t;
}

Eigen::Isometry3d fromXyzZyx(double x, double y, double z, double rz, double ry, double rx) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rzyxDeg(rz, ry, rx);
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

// UR p[x, y, z, rx, ry, rz] in m and rad.
Eigen::Isometry3d fromUr(const std::vector<double>& v) {
  if (v.size() != 6) throw std::runtime_error("UR pose without 6 values");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d r(v[3], v[4], v[5]);
  if (r.norm() > 0) t.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]) * 1000.0;
  return t;
}

std::vector<std::string> splitArgs(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : s) {
    if (c == '[' || c == '(') ++depth;
    if (c == ']' || c == ')') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

}  // namespace

Eigen::Matrix3d rzyxDeg(double z, double y, double x) {
  const double d = kPi / 180;
  return (Eigen::AngleAxisd(z * d, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(y * d, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(x * d, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      if (!cur.empty() && cur.back() == '\r') cur.pop_back();
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::vector<double> numbersIn(const std::string& text) {
  static const std::regex number(R"([-+]?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
  std::vector<double> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod(it->str()));
  return out;
}

// ---- ABB RAPID ------------------------------------------------------------
ParsedProgram readRapid(const std::string& mod) {
  ParsedProgram p;
  std::map<std::string, Eigen::Isometry3d> targets;
  std::map<std::string, double> speeds, weldSpeeds;
  static const std::regex decl(R"(^(CONST|PERS|VAR) (\w+) (\w+):=(.*);$)");
  bool inMain = false;
  int modules = 0, endmodules = 0, procs = 0, endprocs = 0;
  const std::string toolArgs = "wbTool\\WObj:=wbWobj";
  for (const std::string& raw : lines(mod)) {
    const std::string l = trim(raw);
    if (l.empty() || l[0] == '!') continue;
    std::smatch m;
    if (startsWith(l, "MODULE ")) {
      p.name = l.substr(7);
      ++modules;
    } else if (l == "ENDMODULE") {
      ++endmodules;
    } else if (l == "PROC main()") {
      inMain = true;
      ++procs;
    } else if (l == "ENDPROC") {
      inMain = false;
      ++endprocs;
    } else if (!inMain && std::regex_match(l, m, decl)) {
      const std::string type = m[2], name = m[3], value = m[4];
      const auto v = numbersIn(value);
      if (type == "robtarget") {
        if (v.size() != 17) bad("rapid", l);  // 3 + 4 + 4 configuration + 6 external axes
        targets[name] = fromQuaternion(v, 0);
      } else if (type == "tooldata") {
        if (value.rfind("[TRUE,", 0) != 0) bad("rapid", l);
        p.tool = fromQuaternion(v, 0);
        p.has_tool = true;
        if (v.at(7) <= 0) throw std::runtime_error("tool mass <= 0");
      } else if (type == "wobjdata") {
        if (value.rfind("[FALSE,TRUE,\"\",", 0) != 0) bad("rapid", l);
        p.frame = fromQuaternion(v, 0);
        p.has_frame = true;
      } else if (type == "speeddata") {
        speeds[name] = v.at(0);
      } else if (type == "welddata") {
        weldSpeeds[name] = v.at(0);
      } else if (type != "seamdata" && type != "zonedata") {
        bad("rapid", l);
      }
    } else if (inMain) {
      if (l == "ConfJ\\Off;" || l == "ConfL\\Off;") continue;
      if (startsWith(l, "WaitTime ")) {
        p.steps.push_back({Step::Dwell, Eigen::Isometry3d::Identity(), std::stod(l.substr(9)), ""});
        continue;
      }
      const auto sp = l.find(' ');
      if (sp == std::string::npos || l.back() != ';') bad("rapid", l);
      const std::string ins = l.substr(0, sp);
      const auto args = splitArgs(l.substr(sp + 1, l.size() - sp - 2));
      if (args.back() != toolArgs) bad("rapid", l);
      const std::string& target = args.at(0);
      if (!targets.count(target) || !speeds.count(args.at(1))) bad("rapid", l);
      const Eigen::Isometry3d& pose = targets[target];
      const double v = speeds[args[1]];
      if (ins == "MoveJ" || ins == "MoveL") {
        if (args.size() != 4) bad("rapid", l);
        p.steps.push_back({ins == "MoveJ" ? Step::Joint : Step::Linear, pose, v, target});
      } else if (ins == "ArcLStart" || ins == "ArcL" || ins == "ArcLEnd") {
        if (args.size() != 6 || !weldSpeeds.count(args[3])) bad("rapid", l);
        // While welding, welddata's weld_speed is the speed: it must agree with the speeddata.
        if (ins != "ArcLStart" && std::abs(weldSpeeds[args[3]] - v) > 1e-9)
          throw std::runtime_error("welddata speed differs from speeddata: " + l);
        std::string lastTarget;  // of the last move, skipping arc and dwell steps
        for (auto it = p.steps.rbegin(); it != p.steps.rend() && lastTarget.empty(); ++it) lastTarget = it->target;
        const bool sameAsLast = lastTarget == target;
        if (ins == "ArcLEnd" && sameAsLast) {  // a spot ends where it started: no move
        } else {
          p.steps.push_back({Step::Linear, pose, v, target});
        }
        if (ins == "ArcLStart") p.steps.push_back({Step::ArcOn, {}, 0, ""});
        if (ins == "ArcLEnd") p.steps.push_back({Step::ArcOff, {}, 0, ""});
      } else {
        bad("rapid", l);
      }
    }
  }
  p.header["modules"] = std::to_string(modules) + "/" + std::to_string(endmodules);
  p.header["procs"] = std::to_string(procs) + "/" + std::to_string(endprocs);
  return p;
}

// ---- KUKA KRL -------------------------------------------------------------
namespace {
std::map<std::string, double> krlFields(const std::string& aggregate) {
  static const std::regex field(R"(([A-Z][0-9]?) ([-+]?[0-9]+(\.[0-9]+)?))");
  std::map<std::string, double> f;
  for (auto it = std::sregex_iterator(aggregate.begin(), aggregate.end(), field); it != std::sregex_iterator(); ++it)
    f[(*it)[1]] = std::stod((*it)[2]);
  return f;
}
Eigen::Isometry3d krlPose(const std::map<std::string, double>& f) {
  for (const char* k : {"X", "Y", "Z", "A", "B", "C"})
    if (!f.count(k)) throw std::runtime_error(std::string("KRL aggregate without ") + k);
  return fromXyzZyx(f.at("X"), f.at("Y"), f.at("Z"), f.at("A"), f.at("B"), f.at("C"));
}
}  // namespace

ParsedProgram readKrl(const std::string& src, const std::string& dat) {
  ParsedProgram p;
  std::map<std::string, Eigen::Isometry3d> poses;
  static const std::regex declRe(R"(^DECL (FRAME|E6POS) (\w+)=\{(.*)\}$)");
  int defdats = 0, enddats = 0;
  for (const std::string& raw : lines(dat)) {
    const std::string l = trim(raw);
    std::smatch m;
    if (l.empty() || l[0] == ';' || l[0] == '&') continue;
    if (startsWith(l, "DEFDAT ")) {
      p.header["defdat"] = l.substr(7);
      ++defdats;
    } else if (l == "ENDDAT") {
      ++enddats;
    } else if (std::regex_match(l, m, declRe)) {
      const auto f = krlFields(m[3]);
      poses[m[2]] = krlPose(f);
      if (m[1] == "E6POS") {
        if (!f.count("S") || !f.count("T")) bad("krl", l);
        p.header["S"] = std::to_string(int(f.at("S")));
        p.header["T"] = std::to_string(int(f.at("T")));
      }
    } else {
      bad("krl dat", l);
    }
  }
  p.header["defdat_count"] = std::to_string(defdats) + "/" + std::to_string(enddats);
  double velCp = -1, velAxis = -1;
  int defs = 0, ends = 0;
  bool inMain = false, mainDone = false;
  for (const std::string& raw : lines(src)) {
    std::string l = trim(raw);
    const auto semi = l.find(';');
    if (semi != std::string::npos) l = trim(l.substr(0, semi));
    if (l.empty() || l[0] == '&') continue;
    if (startsWith(l, "DEF ")) {
      ++defs;
      if (!mainDone && !inMain) {
        inMain = true;
        p.name = l.substr(4, l.find('(') - 4);
      }
      continue;
    }
    if (l == "END") {
      ++ends;
      if (inMain) inMain = false, mainDone = true;
      continue;
    }
    if (!inMain) continue;
    std::smatch m;
    if (l == "BAS(#INITMOV,0)" || l == "$IPO_MODE=#BASE" || startsWith(l, "$APO.CDIS=")) continue;
    if (l == "$BASE=WB_BASE") {
      p.frame = poses.at("WB_BASE");
      p.has_frame = true;
    } else if (l == "$TOOL=WB_TOOL") {
      p.tool = poses.at("WB_TOOL");
      p.has_tool = true;
    } else if (startsWith(l, "$VEL.CP=")) {
      velCp = std::stod(l.substr(8)) * 1000.0;  // m/s -> mm/s
    } else if (std::regex_match(l, m, std::regex(R"(\$VEL_AXIS\[([1-6])\]=([0-9.]+))"))) {
      velAxis = std::stod(m[2]);
    } else if (std::regex_match(l, m, std::regex(R"((PTP|LIN) (\w+)( C_DIS)?)"))) {
      if (!poses.count(m[2])) bad("krl", l);
      const bool ptp = m[1] == "PTP";
      if ((ptp ? velAxis : velCp) <= 0) throw std::runtime_error("KRL motion before its velocity: " + l);
      p.steps.push_back({ptp ? Step::Joint : Step::Linear, poses.at(m[2]), ptp ? velAxis : velCp, m[2]});
    } else if (l == "WB_ARC_ON()") {
      p.steps.push_back({Step::ArcOn, {}, 0, ""});
    } else if (l == "WB_ARC_OFF()") {
      p.steps.push_back({Step::ArcOff, {}, 0, ""});
    } else if (std::regex_match(l, m, std::regex(R"(WB_SPOT\(([0-9.]+)\))"))) {
      p.steps.push_back({Step::ArcOn, {}, 0, ""});
      p.steps.push_back({Step::Dwell, {}, std::stod(m[1]), ""});
      p.steps.push_back({Step::ArcOff, {}, 0, ""});
    } else {
      bad("krl", l);
    }
  }
  p.header["def_count"] = std::to_string(defs) + "/" + std::to_string(ends);
  return p;
}

// ---- Yaskawa JBI ----------------------------------------------------------
ParsedProgram readJbi(const std::string& jbi) {
  ParsedProgram p;
  std::map<std::string, Eigen::Isometry3d> c;
  std::map<std::string, int> used;
  static const std::regex cRe(R"(^(C[0-9]{5})=(.*)$)");
  static const std::regex movj(R"(^MOVJ (C[0-9]{5}) VJ=([0-9]+\.[0-9]{2})$)");
  static const std::regex movl(R"(^MOVL (C[0-9]{5}) V=([0-9]+\.[0-9])( PL=[0-8])?$)");
  static const std::regex timer(R"(^TIMER T=([0-9]+\.[0-9]{2})$)");
  bool inst = false, nop = false, end = false;
  for (const std::string& l : lines(jbi)) {
    std::smatch m;
    if (end) bad("jbi (after END)", l);
    if (!inst) {
      if (std::regex_match(l, m, cRe)) {
        const auto v = numbersIn(m[2]);
        if (v.size() != 6) bad("jbi", l);
        c[m[1]] = fromXyzZyx(v[0], v[1], v[2], v[5], v[4], v[3]);  // Rx, Ry, Rz: R = Rz·Ry·Rx
        used[m[1]] = 0;
      } else if (l == "//INST") {
        inst = true;
      } else if (l == "/JOB" || l == "//POS" || l == "///RECTAN") {
        p.header[l] = "1";
      } else if (startsWith(l, "//NAME ")) {
        p.name = l.substr(7);
      } else if (startsWith(l, "///")) {
        const auto sp = l.find(' ');
        p.header[l.substr(3, sp - 3)] = sp == std::string::npos ? "" : l.substr(sp + 1);
      } else {
        bad("jbi", l);
      }
      continue;
    }
    if (startsWith(l, "///")) {
      const auto sp = l.find(' ');
      p.header[l.substr(3, sp - 3)] = l.substr(sp + 1);
    } else if (l == "NOP") {
      nop = true;
    } else if (!nop) {
      bad("jbi (before NOP)", l);
    } else if (l == "END") {
      end = true;
    } else if (l[0] == '\'') {
      if (l.size() > 33) bad("jbi (comment longer than 32)", l);
    } else if (std::regex_match(l, m, movj) || std::regex_match(l, m, movl)) {
      if (!c.count(m[1])) bad("jbi (undefined position)", l);
      ++used[m[1]];
      p.steps.push_back({l[3] == 'J' ? Step::Joint : Step::Linear, c[m[1]], std::stod(m[2]), m[1]});
    } else if (startsWith(l, "ARCON")) {
      p.steps.push_back({Step::ArcOn, {}, 0, ""});
    } else if (startsWith(l, "ARCOF")) {
      p.steps.push_back({Step::ArcOff, {}, 0, ""});
    } else if (std::regex_match(l, m, timer)) {
      p.steps.push_back({Step::Dwell, {}, std::stod(m[1]), ""});
    } else {
      bad("jbi", l);
    }
  }
  std::size_t once = 0;
  for (const auto& [name, n] : used) once += n == 1;
  p.header["c_lines"] = std::to_string(c.size());
  p.header["c_used_once"] = std::to_string(once);
  p.header["end"] = end ? "1" : "0";
  return p;
}

// ---- Fanuc LS -------------------------------------------------------------
ParsedProgram readFanuc(const std::string& ls) {
  ParsedProgram p;
  enum { Head, Attr, Mn, Pos, Done } part = Head;
  std::vector<std::pair<int, std::string>> mn;
  std::map<int, Eigen::Isometry3d> pos;
  std::map<int, int> posCount;
  std::string block;
  int blockIndex = -1;
  static const std::regex mnRe(R"(^ *([0-9]+):(.*) ;$)");
  for (const std::string& l : lines(ls)) {
    if (part == Done) bad("fanuc (after /END)", l);
    if (startsWith(l, "/PROG  ")) {
      p.name = l.substr(7);
      part = Attr;
    } else if (l == "/MN") {
      part = Mn;
    } else if (l == "/POS") {
      part = Pos;
    } else if (l == "/END") {
      part = Done;
    } else if (part == Attr) {
      const auto eq = l.find('=');
      if (eq != std::string::npos) {
        std::string key = trim(l.substr(0, eq)), value = trim(l.substr(eq + 1));
        if (!value.empty() && (value.back() == ';' || value.back() == ',')) value.pop_back();
        p.header[key] = trim(value);
      }
    } else if (part == Mn) {
      std::smatch m;
      if (!std::regex_match(l, m, mnRe)) bad("fanuc", l);
      mn.push_back({std::stoi(m[1]), m[2]});
    } else if (part == Pos) {
      std::smatch m;
      if (std::regex_match(l, m, std::regex(R"(^P\[([0-9]+)\]\{$)"))) {
        blockIndex = std::stoi(m[1]);
        block.clear();
      } else if (l == "};") {
        const auto f = [&](const char* key, const char* unit) {
          std::smatch v;
          if (!std::regex_search(block, v, std::regex(std::string(key) + R"( = +([-0-9.]+) +)" + unit)))
            throw std::runtime_error(std::string("fanuc P[] without ") + key);
          return std::stod(v[1]);
        };
        if (!std::regex_search(
                block,
                std::regex(R"(UF : [0-9], UT : [0-9]+,\s+CONFIG : '[NF] [UD] [TB], -?[0-9], -?[0-9], -?[0-9]',)")))
          throw std::runtime_error("fanuc P[] without UF/UT/CONFIG");
        pos[blockIndex] =
            fromXyzZyx(f("X", "mm"), f("Y", "mm"), f("Z", "mm"), f("R", "deg"), f("P", "deg"), f("W", "deg"));
        ++posCount[blockIndex];
        blockIndex = -1;
      } else {
        block += l + "\n";
      }
    } else {
      bad("fanuc", l);
    }
  }
  p.header["mn_lines"] = std::to_string(mn.size());
  bool numbered = true;
  for (std::size_t i = 0; i < mn.size(); ++i) numbered = numbered && mn[i].first == int(i + 1);
  p.header["mn_numbered"] = numbered ? "1" : "0";
  p.header["end"] = part == Done ? "1" : "0";
  static const std::regex jRe(R"(^J P\[([0-9]+)\] ([0-9]+)% FINE$)");
  static const std::regex lRe(R"(^L P\[([0-9]+)\] ([0-9]+)(mm/sec|cm/min) (FINE|CNT[0-9]+)$)");
  std::map<int, int> referenced;
  for (const auto& [n, text] : mn) {
    std::smatch m;
    if (std::regex_match(text, m, jRe) || std::regex_match(text, m, lRe)) {
      const int i = std::stoi(m[1]);
      if (!pos.count(i)) bad("fanuc (P without /POS)", text);
      ++referenced[i];
      double v = std::stod(m[2]);
      if (text[0] == 'L' && m[3] == "cm/min") v /= 6.0;  // 1 cm/min = 1/6 mm/s
      p.steps.push_back({text[0] == 'J' ? Step::Joint : Step::Linear, pos[i], v, "P[" + std::string(m[1]) + "]"});
    } else if (std::regex_match(text, std::regex(R"(^  Arc Start\[[0-9]+\]$)"))) {
      p.steps.push_back({Step::ArcOn, {}, 0, ""});
    } else if (std::regex_match(text, std::regex(R"(^  Arc End\[[0-9]+\]$)"))) {
      p.steps.push_back({Step::ArcOff, {}, 0, ""});
    } else if (std::regex_match(text, m, std::regex(R"(^  WAIT ([0-9]+\.[0-9]+)\(sec\)$)"))) {
      p.steps.push_back({Step::Dwell, {}, std::stod(m[1]), ""});
    } else if (startsWith(text, "  ! ")) {
      if (text.size() - 4 > 32) bad("fanuc (remark longer than 32)", text);
    } else if (!std::regex_match(text, std::regex(R"(^  (UFRAME_NUM|UTOOL_NUM)=[0-9]+$)"))) {
      bad("fanuc", text);
    }
  }
  bool once = referenced.size() == pos.size();
  for (const auto& [i, n] : posCount) once = once && n == 1 && referenced[i] == 1;
  p.header["pos_referenced_once"] = once ? "1" : "0";
  return p;
}

// ---- URScript -------------------------------------------------------------
ParsedProgram readUrScript(const std::string& script) {
  ParsedProgram p;
  int defs = 0, ends = 0, depth = 0;
  static const std::regex move(
      R"(^(movej|movel|movep)\(pose_trans\(wb_frame, p\[([^\]]*)\]\), a=([0-9.]+), v=([0-9.]+)(, r=([0-9.]+))?\)$)");
  for (const std::string& raw : lines(script)) {
    const std::string l = trim(raw);
    std::smatch m;
    if (l.empty() || l[0] == '#') continue;
    if (startsWith(l, "def ")) {
      ++defs;
      ++depth;
      if (defs == 1) p.name = l.substr(4, l.find('(') - 4);
      continue;
    }
    if (l == "end") {
      ++ends;
      --depth;
      continue;
    }
    if (depth != 1) continue;  // the bodies of wb_arc_on/wb_arc_off
    if (std::regex_match(l, m, std::regex(R"(^set_tcp\(p\[(.*)\]\)$)"))) {
      p.tool = fromUr(numbersIn(m[1]));
      p.has_tool = true;
    } else if (std::regex_match(l, m, std::regex(R"(^wb_frame = p\[(.*)\]$)"))) {
      p.frame = fromUr(numbersIn(m[1]));
      p.has_frame = true;
    } else if (std::regex_match(l, m, move)) {
      const bool joint = m[1] == "movej";
      p.steps.push_back({joint ? Step::Joint : Step::Linear, fromUr(numbersIn(m[2])),
                         joint ? std::stod(m[4]) : std::stod(m[4]) * 1000.0, m[1]});
    } else if (l == "wb_arc_on()") {
      p.steps.push_back({Step::ArcOn, {}, 0, ""});
    } else if (l == "wb_arc_off()") {
      p.steps.push_back({Step::ArcOff, {}, 0, ""});
    } else if (std::regex_match(l, m, std::regex(R"(^sleep\(([0-9.]+)\)$)"))) {
      p.steps.push_back({Step::Dwell, {}, std::stod(m[1]), ""});
    } else {
      bad("urscript", l);
    }
  }
  p.header["def_count"] = std::to_string(defs) + "/" + std::to_string(ends);
  return p;
}

}  // namespace wbtest
