#include "algorithms/io/io_detail.h"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <vector>

namespace wb::io_detail {

namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

[[noreturn]] void throwErrno(const std::string& path, const char* what) {
  throwInput(path, std::string(what) + " (" + std::strerror(errno) + ")");
}

}  // namespace

FileBytes::FileBytes(const std::string& path) {
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) throwErrno(path, "cannot open file");
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throwErrno(path, "cannot read file");
  if (S_ISDIR(st.st_mode)) throwInput(path, "is a directory, not a cloud file");

  if (S_ISREG(st.st_mode)) {
    const std::size_t expected = std::size_t(st.st_size);
    if (expected == 0) throwInput(path, "file is empty");
    // One read() into a huge-page buffer. Measured on a 31 MB PCD: faster
    // than mmap (whose 4 KiB page-cache pages the parser then walks), and a
    // file that shrinks while we read cannot kill us with SIGBUS.
    try {
      allocate(expected);
    } catch (const std::bad_alloc&) {
      throwInput(path, "the file is " + std::to_string(expected >> 20) + " MiB, more than this machine can hold");
    }
    std::size_t got = 0;
    while (got < expected) {
      const ssize_t r = ::read(f.fd, buffer_.get() + got, expected - got);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) throwErrno(path, "read error");
      if (r == 0) break;  // shrank while reading: parse what is there
      got += std::size_t(r);
    }
    if (got == 0) throwInput(path, "file is empty");
    data_ = buffer_.get();
    size_ = got;
    return;
  }

  // Pipes and devices: read until the end, up to a bound, because a device
  // such as /dev/zero never ends and would take all memory first.
  constexpr std::size_t kMaxStreamBytes = std::size_t(1) << 30;
  std::vector<char> acc;
  char chunk[1 << 16];
  while (true) {
    const ssize_t r = ::read(f.fd, chunk, sizeof chunk);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throwErrno(path, "read error");
    if (r == 0) break;
    if (acc.size() + std::size_t(r) > kMaxStreamBytes)
      throwInput(path,
                 "not a regular file and still sending data after 1 GiB (a device that never ends?): "
                 "save the cloud to a file first");
    acc.insert(acc.end(), chunk, chunk + r);
  }
  if (acc.empty()) throwInput(path, "file is empty");
  allocate(acc.size());
  std::memcpy(buffer_.get(), acc.data(), acc.size());
  data_ = buffer_.get();
  size_ = acc.size();
}

void FileBytes::allocate(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t(2) << 20;
  if (bytes >= 2 * kHuge) {
    // 2 MiB aligned so that the whole buffer can be backed by huge pages.
    const std::size_t rounded = (bytes + kHuge - 1) & ~(kHuge - 1);
    void* p = std::aligned_alloc(kHuge, rounded);
    if (!p) throw std::bad_alloc();
    buffer_.reset(static_cast<char*>(p));
    adviseHugePages(p, rounded);
  } else {
    buffer_.reset(static_cast<char*>(std::malloc(std::max<std::size_t>(bytes, 1))));
    if (!buffer_) throw std::bad_alloc();
  }
}

void adviseHugePages(const void* data, std::size_t bytes) {
#if defined(MADV_HUGEPAGE) || defined(__linux__)
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  if (data == nullptr || bytes < 2 * kHuge) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  // Only a hint: on kernels without transparent huge pages it fails harmlessly.
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

std::string quote(std::string_view s, std::size_t max) {
  std::string out = "'";
  std::size_t n = 0;
  for (const char ch : s) {
    if (n++ == max) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u < 0x7f) {
      out += ch;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    }
  }
  return out + "'";
}

std::string toLower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return out;
}

std::string lowerExtension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return toLower(std::string_view(path).substr(dot));
}

void finishCloud(Cloud& cloud) {
  auto& pc = *cloud.points;
  pc.width = static_cast<std::uint32_t>(pc.points.size());
  pc.height = 1;
  pc.is_dense = true;
  cloud.checkConsistent();
}

void checkWritable(const Cloud& cloud) {
  if (!cloud.points) throw std::logic_error("Cloud without a point array");
  cloud.checkConsistent();
}

}  // namespace wb::io_detail
