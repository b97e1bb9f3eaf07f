#pragma once
// Writing user-visible files so that a failure never leaves a half-written
// file behind, and so that writing never destroys what the path names:
// - a regular file (or a new one) is written to "<target>.tmp-PID-RAND" in
//   the target's folder, then renamed over it (atomic on POSIX file systems);
//   an existing file keeps its permission bits (and, when we are root, its
//   owner);
// - a symlink is followed: its target is replaced, the link stays a link;
// - a path that exists and is not a regular file (a device such as /dev/null,
//   a FIFO) is opened and written directly: a rename would replace the device
//   with a file.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace wb {

// Several outputs written together. add() writes a regular file to its
// temporary (a special file directly: it cannot be staged, and it is written
// before any regular file is replaced); commit() renames every temporary over
// its target. A set destroyed without commit() removes its temporaries, so a
// failure before commit() changes no regular file. Any failure throws
// InputError naming the path.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();

  void add(const std::string& path, const std::function<void(std::ostream&)>& write);
  void add(const std::string& path, const std::string& contents);
  // Renames the temporaries in the order added; if a rename fails, the files
  // this set already renamed are removed too (never part of a set).
  void commit();

 private:
  struct Staged {
    std::string path, target, tmp;
    int slot;  // in the registry the signal handler cleans up
  };
  void discard(Staged& s);
  std::vector<Staged> staged_;
};

// A set of one.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);
void writeFileAtomically(const std::string& path, const std::string& contents);

// Where a write to `path` lands: symlinks followed (at most 40) to the name
// they point at, which need not exist yet. Throws InputError on a loop.
std::string resolveOutputPath(const std::string& path);

// One output of a command: its path and what it is, for messages ("--truth").
struct NamedOutput {
  std::string path;
  std::string what;
};

// Checks before the work that each path can be written (its folder exists,
// it is not a folder, it may be written) and that no two of them name the same
// file: the second write would silently replace the first. Special files
// (/dev/null) may be named more than once. Throws InputError naming the path.
void checkOutputPaths(const std::vector<NamedOutput>& outputs);

// Installs handlers for SIGINT, SIGTERM and SIGHUP (those not ignored) that
// remove the temporaries of every live AtomicFileSet, then die of the signal
// as before. For programs that write files until they are stopped (the CLI).
void installTempFileCleanup();

// Reads a whole file; throws InputError "<path>: cannot open ..." when missing.
std::string readFile(const std::string& path);

}  // namespace wb
