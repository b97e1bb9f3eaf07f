#pragma once
// The fixture of the command-line tests: a fresh folder per test, the real
// binary (WB_CLI from CMake), and the check every bad input must pass.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.h"

namespace wb::test {

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("wb_cli_" + std::to_string(::getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs weldbench-cli with `args` (already shell-quoted where needed).
  CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir_, args); }
  nlohmann::json json(const CliRun& r) {
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  // A bad-input run: exit 2, one line on stderr naming `mention`, no output file.
  void expectBadInput(const CliRun& r, const std::string& mention, const std::string& noFile) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    if (!noFile.empty()) {
      EXPECT_FALSE(std::filesystem::exists(noFile)) << noFile;
    }
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "temporary file left: " << e.path();
  }

  // A device that refuses every write (ENOSPC): as root a copy of /dev/full
  // in the test folder, so that a writer that renames over devices (the bug
  // of issue 20) replaces the copy, not the machine's.
  std::string fullDevice() {
    const std::string own = p("full");
    if (std::filesystem::exists(own) || ::mknod(own.c_str(), S_IFCHR | 0666, makedev(1, 7)) == 0) return own;
    return "/dev/full";  // not root: a rename in /dev is refused anyway
  }

  std::filesystem::path dir_;
};

}  // namespace wb::test
