#pragma once
// SHA-256 (FIPS 180-4) of bytes and of files, as lower-case hex: the scan's
// checksum and the inspection id (no OpenSSL dependency for 100 lines).
#include <cstddef>
#include <cstdint>
#include <string>

namespace wb::production {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t n);
  void update(const std::string& s) { update(s.data(), s.size()); }
  // The digest as 64 hex digits; the object is spent afterwards.
  std::string hexDigest();

 private:
  void block(const std::uint8_t* p);
  std::uint32_t h_[8];
  std::uint8_t buf_[64];
  std::size_t used_ = 0;
  std::uint64_t bytes_ = 0;
};

std::string sha256Hex(const std::string& bytes);
// The file's digest and size; InputError naming the path when it cannot be read.
std::string sha256File(const std::string& path, std::uint64_t* size = nullptr);

}  // namespace wb::production
