// What weldbench-cli does to the paths it writes and to its command line
// (issue 20): devices, FIFOs and symlinks survive, modes are kept, outputs are
// all or nothing and never collide, a lost result is exit 2, deep JSON and
// stray arguments get one line. Some of these need root (mknod), as CI runs.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_fixture.h"

namespace fs = std::filesystem;

namespace {

using wb::test::CliRun;
using wb::test::slurp;

class CliOutputs : public wb::test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    ::umask(022);  // a new file is 0644: what a kept 0600 must differ from
    const CliRun r = cli("simulate tjoint --seed 7 --spacing-mm 1 -o " + p("scan.pcd") + " --truth " + p("truth.json"));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // Runs a shell command line (for redirections runCli does not do) and returns its exit status.
  int shell(const std::string& cmd) {
    const int status = std::system(("cd " + dir_.string() + " || exit 99; " + cmd).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string cliPath() const { return WB_CLI; }
  // Names in the test folder other than the scan and truth SetUp made.
  std::vector<std::string> newFiles() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) {
      const std::string n = e.path().filename().string();
      if (n != "scan.pcd" && n != "truth.json" && n != "stdout.txt" && n != "stderr.txt") names.push_back(n);
    }
    return names;
  }
  void expectPoints(const std::string& text) {
    const auto j = nlohmann::json::parse(text);
    EXPECT_EQ(j.at("file"), p("scan.pcd"));
    EXPECT_GT(j.at("points").get<long>(), 1000);
  }
};

// The issue: `info c.pcd --json /dev/null` as root replaced /dev/null by a file.
TEST_F(CliOutputs, CharacterDeviceOutputStaysADevice) {
  if (::mknod(p("null").c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) GTEST_SKIP() << "mknod needs root";
  const CliRun r = cli("info " + p("scan.pcd") + " --json " + p("null"));
  EXPECT_EQ(r.code, 0) << r.err;
  struct stat st;
  ASSERT_EQ(::lstat(p("null").c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "replaced by a file of " << st.st_size << " bytes";
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
  EXPECT_EQ(newFiles(), std::vector<std::string>{"null"});
}

TEST_F(CliOutputs, SymlinkOutputIsFollowed) {
  fs::create_directories(dir_ / "real");
  fs::create_symlink("real/result.json", dir_ / "link.json");  // relative, and its target does not exist yet
  CliRun r = cli("info " + p("scan.pcd") + " --json " + p("link.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_EQ(fs::read_symlink(dir_ / "link.json"), "real/result.json");
  expectPoints(slurp(p("real/result.json")));
  // Once more, now that the target exists: replaced through the link.
  fs::remove(dir_ / "real/result.json");
  std::ofstream(dir_ / "real/result.json") << "old";
  r = cli("info " + p("scan.pcd") + " --json " + p("link.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  expectPoints(slurp(p("real/result.json")));
}

// A Linux file name is bytes; JSON is Unicode. Before, `filter` wrote its cloud and then failed in the JSON
// writer with exit 1 (issue 20 §3).
TEST_F(CliOutputs, FileNameThatIsNotUtf8IsEscapedInTheJson) {
  const std::string name = "bad\xFF\xFEname";
  fs::copy_file(p("scan.pcd"), p(name + ".pcd"));
  write("voxel.json", R"({"version": 1, "stages": [{"type": "voxel_grid", "leaf_mm": 2}]})");
  const CliRun r = cli("filter '" + p(name + ".pcd") + "' --recipe " + p("voxel.json") + " -o '" +
                       p(name + ".out.pcd") + "' --json " + p("filter.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(p(name + ".out.pcd")));
  const nlohmann::json j = nlohmann::json::parse(slurp(p("filter.json")));
  EXPECT_EQ(j["output"].get<std::string>(), p("bad\\xFF\\xFEname.out.pcd"));
}

TEST_F(CliOutputs, ExistingFileKeepsItsMode) {
  std::ofstream(p("private.json")) << "old";
  fs::permissions(p("private.json"), fs::perms::owner_read | fs::perms::owner_write);  // 0600
  const CliRun r = cli("info " + p("scan.pcd") + " --json " + p("private.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  struct stat st;
  ASSERT_EQ(::stat(p("private.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  expectPoints(slurp(p("private.json")));
}

TEST_F(CliOutputs, FifoOutputIsWrittenDirectly) {
  ASSERT_EQ(::mkfifo(p("pipe").c_str(), 0644), 0);
  // A reader in the background; `timeout` only ends the test if the FIFO was
  // replaced by a file and the reader would wait for ever.
  const int rc = shell("timeout 60 cat pipe > got.json & reader=$!; " + cliPath() +
                       " info scan.pcd --json pipe; rc=$?; wait $reader; exit $rc");
  EXPECT_EQ(rc, 0);
  struct stat st;
  ASSERT_EQ(::lstat(p("pipe").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  const auto j = nlohmann::json::parse(slurp(p("got.json")));
  EXPECT_EQ(j.at("file"), "scan.pcd");
}

TEST_F(CliOutputs, CollidingOutputsAreRefused) {
  std::ofstream(p("r.json")) << R"({"version": 1, "stages": [{"type": "voxel_grid", "leaf_mm": 2}]})";
  CliRun r =
      cli("filter " + p("scan.pcd") + " --recipe " + p("r.json") + " -o " + p("x.pcd") + " --json " + p("x.pcd"));
  expectBadInput(r, "named by both -o and --json", p("x.pcd"));
  r = cli("simulate tjoint --seed 7 --spacing-mm 1 -o " + p("s.pcd") + " --truth " + p("s.pcd"));
  expectBadInput(r, "named by both -o and --truth", p("s.pcd"));
  // The same file under two spellings, and through a symlink.
  r = cli("simulate tjoint --seed 7 --spacing-mm 1 -o " + p("s.pcd") + " --truth " + dir_.string() + "/./s.pcd");
  expectBadInput(r, "named by both", p("s.pcd"));
  fs::create_symlink("truth.json", dir_ / "alias.json");
  r = cli("simulate tjoint --seed 7 --spacing-mm 1 -o " + p("s.pcd") + " --truth " + p("truth.json") + " --json " +
          p("alias.json"));
  expectBadInput(r, "named by both --truth and --json", p("s.pcd"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "alias.json"));
}

TEST_F(CliOutputs, FullOrClosedStdoutIsExitTwo) {
  EXPECT_EQ(shell(cliPath() + " info scan.pcd > /dev/full 2> err.txt"), 2);
  EXPECT_NE(slurp(p("err.txt")).find("stdout"), std::string::npos) << slurp(p("err.txt"));
  EXPECT_EQ(shell(cliPath() + " info scan.pcd >&- 2> err.txt"), 2);
  EXPECT_NE(slurp(p("err.txt")).find("stdout"), std::string::npos) << slurp(p("err.txt"));
  // The JSON is the proof of the other outputs: without it, none of them.
  EXPECT_EQ(
      shell(cliPath() + " simulate tjoint --seed 7 --spacing-mm 1 -o s.pcd --truth t.json > /dev/full 2> err.txt"), 2);
  const std::string err = slurp(p("err.txt"));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  fs::remove(p("err.txt"));
  EXPECT_EQ(newFiles(), std::vector<std::string>{});
  EXPECT_EQ(shell(cliPath() + " --help > /dev/full 2> err.txt"), 2);
}

TEST_F(CliOutputs, SimulateWritesAllOutputsOrNone) {
  // Refused before the work: a folder that does not exist.
  CliRun r = cli("simulate tjoint --seed 7 --spacing-mm 1 -o " + p("s.pcd") + " --truth " + p("nowhere/t.json"));
  expectBadInput(r, "does not exist", p("s.pcd"));
  // Failing while writing: the truth on a full device, then the JSON.
  const std::string full = fullDevice();
  r = cli("simulate tjoint --seed 7 --spacing-mm 1 -o " + p("s.pcd") + " --truth " + full);
  expectBadInput(r, full + ": write failed (No space left on device)", p("s.pcd"));
  r = cli("simulate tjoint --seed 7 --spacing-mm 1 -o " + p("s.pcd") + " --truth " + p("t.json") + " --json " + full);
  expectBadInput(r, full + ": write failed", p("s.pcd"));
  EXPECT_FALSE(fs::exists(p("t.json")));
  for (const auto& name : newFiles()) EXPECT_EQ(name, "full");
}

// SIGTERM while writing left OUT.tmp-PID-RAND. Made deterministic with a FIFO
// as the truth: the scan is staged first, then opening the FIFO waits for a
// reader, and the signal comes while the scan's temporary exists.
TEST_F(CliOutputs, SigtermRemovesTemporaries) {
  ASSERT_EQ(::mkfifo(p("pipe").c_str(), 0644), 0);
  const int rc =
      shell(cliPath() + " simulate tjoint --seed 7 --spacing-mm 1 -o s.pcd --truth pipe 2> err.txt & cli=$!; " +
            "n=0; while ! ls s.pcd.tmp-* >/dev/null 2>&1 && [ $n -lt 600 ]; do sleep 0.1; n=$((n+1)); done; " +
            "kill -TERM $cli; wait $cli 2>/dev/null");
  EXPECT_EQ(rc, 128 + SIGTERM);  // died of the signal, as before the handler
  fs::remove(p("err.txt"));
  EXPECT_EQ(newFiles(), std::vector<std::string>{"pipe"});  // no scan, no temporary
}

TEST_F(CliOutputs, ExtraPositionalArgumentsAreRefused) {
  std::ofstream(p("r.json")) << R"({"version": 1, "stages": [{"type": "voxel_grid", "leaf_mm": 2}]})";
  expectBadInput(cli("info " + p("scan.pcd") + " extra --json " + p("i.json")), "unexpected argument 'extra'",
                 p("i.json"));
  expectBadInput(cli("filter " + p("scan.pcd") + " extra --recipe " + p("r.json") + " -o " + p("o.pcd")),
                 "unexpected argument 'extra'", p("o.pcd"));
  expectBadInput(cli("simulate tjoint extra --seed 7 -o " + p("s.pcd") + " --truth " + p("t.json")),
                 "unexpected argument 'extra'", p("s.pcd"));
  expectBadInput(cli("mesh " + p("scan.pcd") + " extra --json " + p("m.json")), "unexpected argument 'extra'",
                 p("m.json"));
  expectBadInput(cli("export " + p("plan.json") + " extra --format krl -o " + p("W.src")),
                 "unexpected argument 'extra'", p("W.src"));
}

TEST_F(CliOutputs, UnknownOrMissingCommandIsOneLine) {
  CliRun r = cli("frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  r = cli("");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.out, "");
  r = cli("--help");  // usage on request, on stdout
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("usage: weldbench-cli COMMAND", 0), 0u) << r.out;
  EXPECT_EQ(r.err, "");
}

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST_F(CliOutputs, DeeplyNestedJsonIsOneLine) {
  std::ofstream(p("deep_recipe.json")) << R"({"version": 1, "stages": [{"type": "voxel_grid", "leaf_mm": )"
                                       << nested(100000) << "}]}";
  expectBadInput(cli("filter " + p("scan.pcd") + " --recipe " + p("deep_recipe.json") + " -o " + p("o.pcd")),
                 p("deep_recipe.json") + ": JSON nested deeper than 64 levels", p("o.pcd"));
  const std::string I = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
  std::ofstream(p("deep_plan.json")) << R"({"units": "mm", "frame": {"name": "f", "base_T_frame": )" << I
                                     << R"(}, "tool": {"name": "t", "flange_T_tcp": )" << I
                                     << R"(}, "welds": [{"id": 1, "process": "spot", "poses": [{"p": )"
                                     << nested(100000) << R"(, "q": [1, 0, 0, 0]}]}]})";
  expectBadInput(cli("export " + p("deep_plan.json") + " --format krl -o " + p("W.src")),
                 p("deep_plan.json") + ": JSON nested deeper than 64 levels", p("W.src"));
}

}  // namespace
