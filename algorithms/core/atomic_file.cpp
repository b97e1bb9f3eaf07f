#include "algorithms/core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <streambuf>

#include "algorithms/core/error.h"

namespace wb {
namespace {

std::string errorText(int err) { return std::strerror(err); }

// An output stream buffer on a file descriptor that keeps the first write
// error, so that the message says "No space left on device".
class FdStreamBuf : public std::streambuf {
 public:
  explicit FdStreamBuf(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n < std::streamsize(sizeof buf_)) return std::streambuf::xsputn(s, n);
    // A large block (a whole cloud) goes straight to the file.
    return drain() && writeAll(s, std::size_t(n)) ? n : 0;
  }

 private:
  bool drain() {
    const std::size_t n = std::size_t(pptr() - pbase());
    setp(buf_, buf_ + sizeof buf_);
    return writeAll(buf_, n);
  }
  bool writeAll(const char* p, std::size_t n) {
    while (n > 0 && error_ == 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) error_ = w < 0 ? errno : EIO;
      if (w > 0) p += w, n -= std::size_t(w);
    }
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  char buf_[1 << 16];
};

// Runs `write` on `fd` and closes it; throws InputError naming `path` (after
// closing) when the writer throws or a write or the close fails.
void writeToFd(int fd, const std::string& path, const std::function<void(std::ostream&)>& write) {
  FdStreamBuf buf(fd);
  std::ostream out(&buf);
  try {
    write(out);
  } catch (...) {
    ::close(fd);
    throw;
  }
  out.flush();
  const int err = buf.error() ? buf.error() : (out ? 0 : EIO);
  const int closed = ::close(fd) == 0 ? 0 : errno;
  if (err || closed) throwInput(path, "write failed (" + errorText(err ? err : closed) + ")");
}

// Temporaries that exist now, for the signal handler: fixed slots of plain
// characters and lock-free flags, which a handler may read.
constexpr int kLiveTempSlots = 64;
constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
struct LiveTemp {
  std::atomic<bool> live{false};
  char path[PATH_MAX];
};
LiveTemp liveTemps[kLiveTempSlots];
std::mutex liveTempsMutex;  // between threads taking slots; the handler does not lock

int registerTemp(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  const std::lock_guard<std::mutex> lock(liveTempsMutex);
  for (int i = 0; i < kLiveTempSlots; ++i) {
    if (liveTemps[i].live.load()) continue;
    std::memcpy(liveTemps[i].path, path.c_str(), path.size() + 1);
    liveTemps[i].live.store(true);
    return i;
  }
  return -1;  // more than 64 at once: still written correctly, only not cleaned up on a signal
}

void unregisterTemp(int slot) {
  if (slot >= 0) liveTemps[slot].live.store(false);
}

extern "C" void removeTempsAndRaise(int sig) {
  for (auto& t : liveTemps)
    if (t.live.load()) ::unlink(t.path);
  // SA_RESETHAND restored the default action: die of the signal as before.
  ::raise(sig);
}

std::string folderOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

std::string resolveOutputPath(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops <= 40; ++hops) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::string link(PATH_MAX, '\0');
    const ssize_t n = ::readlink(p.c_str(), link.data(), link.size());
    if (n < 0) throwInput(path, "cannot read the symbolic link " + p + " (" + errorText(errno) + ")");
    link.resize(std::size_t(n));
    // A relative link is relative to the link's own folder.
    if (link.empty() || link[0] != '/') link = (p.find('/') == std::string::npos ? "" : folderOf(p) + "/") + link;
    p = link;
  }
  throwInput(path, "too many levels of symbolic links");
}

AtomicFileSet::~AtomicFileSet() {
  for (auto& s : staged_) discard(s);
}

void AtomicFileSet::discard(Staged& s) {
  ::unlink(s.tmp.c_str());
  unregisterTemp(s.slot);
}

void AtomicFileSet::add(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (path.empty()) throwInput("output", "empty file name");
  struct stat st;
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throwInput(path, "is a folder, not a file");
  std::string target = resolveOutputPath(path);
  struct stat tst;
  // Not a regular file (a device, a FIFO), or a link the kernel resolves
  // itself (/proc/self/fd/N): written in place.
  const bool direct = exists && (!S_ISREG(st.st_mode) || ::stat(target.c_str(), &tst) != 0 || tst.st_dev != st.st_dev ||
                                 tst.st_ino != st.st_ino);
  if (direct) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | (S_ISREG(st.st_mode) ? O_TRUNC : 0));
    if (fd < 0) throwInput(path, "cannot open for writing (" + errorText(errno) + ")");
    writeToFd(fd, path, write);
    return;
  }

  static thread_local std::mt19937_64 rng{std::random_device{}()};
  std::string tmp;
  int fd = -1, slot = -1, err = 0;
  for (int attempt = 0; attempt < 10; ++attempt) {
    tmp = target + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(rng() % 1000000000);
    // Signals held while the file is made and registered: one in between would leave it behind.
    sigset_t held, before;
    sigemptyset(&held);
    for (const int sig : kCleanupSignals) sigaddset(&held, sig);
    pthread_sigmask(SIG_BLOCK, &held, &before);
    // O_EXCL: never write through a name someone else made.
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    err = errno;
    if (fd >= 0) slot = registerTemp(tmp);
    pthread_sigmask(SIG_SETMASK, &before, nullptr);
    if (fd >= 0 || err != EEXIST) break;
  }
  if (fd < 0) throwInput(path, "cannot create a file in " + folderOf(target) + " (" + errorText(err) + ")");
  staged_.push_back({path, target, tmp, slot});
  if (exists) {
    // The replacement keeps the file's owner (root writing a user's file) and mode (0600 stays 0600).
    if (::geteuid() == 0 && ::fchown(fd, st.st_uid, st.st_gid) != 0) {
      // Not fatal: the file is still written, owned by root.
    }
    if (::fchmod(fd, st.st_mode & 07777) != 0) {
      err = errno;
      ::close(fd);
      throwInput(path, "cannot keep the file's permissions (" + errorText(err) + ")");
    }
  }
  writeToFd(fd, path, write);
}

void AtomicFileSet::add(const std::string& path, const std::string& contents) {
  add(path, [&](std::ostream& o) { o.write(contents.data(), std::streamsize(contents.size())); });
}

void AtomicFileSet::commit() {
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    if (::rename(staged_[i].tmp.c_str(), staged_[i].target.c_str()) == 0) {
      unregisterTemp(staged_[i].slot);
      continue;
    }
    const std::string why = errorText(errno), path = staged_[i].path;
    for (std::size_t k = 0; k < i; ++k) ::unlink(staged_[k].target.c_str());
    for (std::size_t k = i; k < staged_.size(); ++k) discard(staged_[k]);
    staged_.clear();
    throwInput(path, "cannot replace file (" + why + ")");
  }
  staged_.clear();
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  AtomicFileSet set;
  set.add(path, write);
  set.commit();
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFileSet set;
  set.add(path, contents);
  set.commit();
}

void checkOutputPaths(const std::vector<NamedOutput>& outputs) {
  struct Seen {
    std::string what;
    bool exists;
    dev_t dev;
    ino_t ino;
    std::string name;  // resolved folder + file name, for a file not made yet
  };
  std::vector<Seen> seen;
  for (const auto& o : outputs) {
    const std::string& path = o.path;
    const std::string tag = " (" + o.what + ")";
    if (path.empty()) throwInput(o.what, "needs a file name");
    struct stat st;
    Seen s{o.what, ::stat(path.c_str(), &st) == 0, 0, 0, ""};
    if (!s.exists && errno != ENOENT) throwInput(path, "cannot write: " + errorText(errno) + tag);
    if (s.exists && S_ISDIR(st.st_mode)) throwInput(path, "is a folder, not a file" + tag);
    if (s.exists && !S_ISREG(st.st_mode)) {
      if (::access(path.c_str(), W_OK) != 0) throwInput(path, "cannot write: " + errorText(errno) + tag);
      continue;  // a device or FIFO may take several outputs
    }
    const std::string target = resolveOutputPath(path), folder = folderOf(target);
    struct stat fst;
    if (::stat(folder.c_str(), &fst) != 0) throwInput(path, "folder " + folder + " does not exist" + tag);
    if (!S_ISDIR(fst.st_mode)) throwInput(path, folder + " is not a folder" + tag);
    // The temporary is made in the folder, even when the file itself exists.
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
      throwInput(path, "cannot write in folder " + folder + ": " + errorText(errno) + tag);
    if (s.exists) {
      s.dev = st.st_dev;
      s.ino = st.st_ino;
    } else {
      char real[PATH_MAX];
      s.name = std::string(::realpath(folder.c_str(), real) ? real : folder.c_str()) + "/" +
               target.substr(target.find_last_of('/') + 1);
    }
    for (const auto& prev : seen)
      if (prev.exists == s.exists && (s.exists ? prev.dev == s.dev && prev.ino == s.ino : prev.name == s.name))
        throwInput(path, "named by both " + prev.what + " and " + o.what + "; each output needs its own file");
    seen.push_back(s);
  }
}

void installTempFileCleanup() {
  for (const int sig : kCleanupSignals) {
    struct sigaction old;
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;  // nohup's choice stands
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = removeTempsAndRaise;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &sa, nullptr);
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, std::string("cannot open file (") + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throwInput(path, "read error");
  return ss.str();
}

}  // namespace wb
