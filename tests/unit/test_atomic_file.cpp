// writeFileAtomically and AtomicFileSet (issue 20): what a write does to the
// path it is given (a symlink, a mode, a device, a FIFO), all-or-nothing sets,
// the checks before the work, and temporaries removed on SIGTERM/SIGINT.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"

namespace fs = std::filesystem;

namespace wb {
namespace {

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wb_atomic_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::umask(022);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  static std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : fs::directory_iterator(dir_)) n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
  }
  static mode_t modeOf(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 ? st.st_mode & 07777 : 0;
  }
  static std::string errorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
};

TEST_F(AtomicFile, NewFileGetsTheUmaskMode) {
  writeFileAtomically(p("new.txt"), "hello");
  EXPECT_EQ(slurp(p("new.txt")), "hello");
  EXPECT_EQ(modeOf(p("new.txt")), 0644u);  // 0666 & ~022
  EXPECT_EQ(names(), std::vector<std::string>{"new.txt"});
}

TEST_F(AtomicFile, ReplacedFileKeepsItsMode) {
  for (const mode_t mode : {0600u, 0640u, 0444u}) {
    std::ofstream(p("f.txt")) << "old";
    ASSERT_EQ(::chmod(p("f.txt").c_str(), mode), 0);
    writeFileAtomically(p("f.txt"), "new");
    EXPECT_EQ(slurp(p("f.txt")), "new");
    EXPECT_EQ(modeOf(p("f.txt")), mode);
    fs::remove(p("f.txt"));
  }
}

TEST_F(AtomicFile, SymlinkIsFollowedAndKept) {
  fs::create_directories(dir_ / "a");
  fs::create_directories(dir_ / "b");
  std::ofstream(p("b/target.txt")) << "old";
  ASSERT_EQ(::chmod(p("b/target.txt").c_str(), 0600), 0);
  fs::create_symlink("../b/target.txt", dir_ / "a/link");  // relative to the link's folder
  fs::create_symlink("a/link", dir_ / "chain");            // a link to a link
  writeFileAtomically(p("chain"), "new");
  EXPECT_TRUE(fs::is_symlink(dir_ / "chain"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "a/link"));
  EXPECT_EQ(fs::read_symlink(dir_ / "a/link"), "../b/target.txt");
  EXPECT_EQ(slurp(p("b/target.txt")), "new");
  EXPECT_EQ(modeOf(p("b/target.txt")), 0600u);
  // A dangling link: the file it names is made.
  fs::create_symlink("b/made.txt", dir_ / "dangling");
  writeFileAtomically(p("dangling"), "made");
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling"));
  EXPECT_EQ(slurp(p("b/made.txt")), "made");
  EXPECT_EQ(resolveOutputPath(p("chain")), p("a/../b/target.txt"));
}

TEST_F(AtomicFile, SymlinkLoopIsAnInputError) {
  fs::create_symlink("two", dir_ / "one");
  fs::create_symlink("one", dir_ / "two");
  EXPECT_NE(errorOf([&] { writeFileAtomically(p("one"), "x"); }).find("too many levels of symbolic links"),
            std::string::npos);
}

TEST_F(AtomicFile, CharacterDeviceIsWrittenInPlace) {
  if (::mknod(p("null").c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) GTEST_SKIP() << "mknod needs root";
  writeFileAtomically(p("null"), "swallowed");
  struct stat st;
  ASSERT_EQ(::lstat(p("null").c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
  EXPECT_EQ(names(), std::vector<std::string>{"null"});
}

TEST_F(AtomicFile, FullDeviceFailsNamingThePath) {
  // As root our own copy of /dev/full, so that a regression replaces the copy.
  std::string full = "/dev/full";
  if (::mknod(p("full").c_str(), S_IFCHR | 0666, makedev(1, 7)) == 0) full = p("full");
  const std::string e = errorOf([&] { writeFileAtomically(full, "x"); });
  EXPECT_EQ(e, full + ": write failed (No space left on device)");
  struct stat st;
  ASSERT_EQ(::stat(full.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(AtomicFile, FifoIsWrittenInPlace) {
  ASSERT_EQ(::mkfifo(p("pipe").c_str(), 0644), 0);
  std::string got;
  std::thread reader([&] { got = slurp(p("pipe")); });  // opening blocks until the writer opens
  writeFileAtomically(p("pipe"), "through the pipe");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  struct stat st;
  ASSERT_EQ(::lstat(p("pipe").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST_F(AtomicFile, SetIsAllOrNothing) {
  {
    AtomicFileSet set;
    set.add(p("a.txt"), "a");
    set.add(p("b.txt"), "b");
    EXPECT_FALSE(fs::exists(p("a.txt")));  // staged, not yet in place
    EXPECT_EQ(names().size(), 2u);         // the two temporaries
  }                                        // destroyed without commit
  EXPECT_EQ(names(), std::vector<std::string>{});
  {
    AtomicFileSet set;
    set.add(p("a.txt"), "a");
    EXPECT_THROW(set.add(p("nowhere/b.txt"), "b"), InputError);
  }
  EXPECT_EQ(names(), std::vector<std::string>{});
  AtomicFileSet set;
  set.add(p("a.txt"), "a");
  set.add(p("b.txt"), "b");
  set.commit();
  EXPECT_EQ(names(), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(slurp(p("b.txt")), "b");
}

TEST_F(AtomicFile, WriterExceptionLeavesNothing) {
  std::ofstream(p("keep.txt")) << "old";
  EXPECT_THROW(writeFileAtomically(p("keep.txt"),
                                   [](std::ostream& o) {
                                     o << "half";
                                     throw InputError("stopped");
                                   }),
               InputError);
  EXPECT_EQ(slurp(p("keep.txt")), "old");
  EXPECT_EQ(names(), std::vector<std::string>{"keep.txt"});
}

TEST_F(AtomicFile, CheckOutputPathsRefusesCollisionsAndMissingFolders) {
  EXPECT_NE(errorOf([&] {
              checkOutputPaths({{p("x"), "-o"}, {p("x"), "--json"}});
            }).find("named by both -o and --json"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              checkOutputPaths({{p("x"), "-o"}, {dir_.string() + "/./x", "--json"}});
            }).find("named by"),
            std::string::npos);
  std::ofstream(p("real")) << "";
  fs::create_symlink("real", dir_ / "alias");
  EXPECT_NE(errorOf([&] {
              checkOutputPaths({{p("real"), "-o"}, {p("alias"), "--truth"}});
            }).find("named by"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              checkOutputPaths({{p("none/x"), "--csv"}});
            }).find("folder " + p("none") + " does not exist"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { checkOutputPaths({{dir_.string(), "-o"}}); }).find("is a folder"), std::string::npos);
  // Distinct files, and a device named twice, are fine.
  EXPECT_EQ(errorOf([&] {
              checkOutputPaths({{p("x"), "-o"}, {p("y"), "--json"}, {"/dev/null", "--a"}, {"/dev/null", "--b"}});
            }),
            "no error");
  EXPECT_EQ(names(), (std::vector<std::string>{"alias", "real"}));  // checking writes nothing
}

// A signal while a set is staged removes its temporaries, then the process
// dies of the signal as it would have.
void stageAndRaise(const std::string& path, int sig) {
  installTempFileCleanup();
  AtomicFileSet set;
  set.add(path, std::string(1 << 20, 'x'));
  std::raise(sig);
  std::_Exit(0);  // not reached
}

TEST_F(AtomicFile, SignalRemovesTemporaries) {
  // The default ("fast") death test forks: the child stages in this test's folder.
  EXPECT_EXIT(stageAndRaise(p("big.pcd"), SIGTERM), ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_EQ(names(), std::vector<std::string>{});
  EXPECT_EXIT(stageAndRaise(p("big.pcd"), SIGINT), ::testing::KilledBySignal(SIGINT), "");
  EXPECT_EQ(names(), std::vector<std::string>{});
}

}  // namespace
}  // namespace wb
