#pragma once
// Numbers written as text, read one way everywhere: the cloud readers (PCD,
// PLY and text clouds) and the command line's numbers use parseNumberText.
#include <charconv>
#include <string>
#include <string_view>
#include <system_error>

namespace wb {

// strtod in the C locale (the GUI's locale may use a decimal comma).
double strtodC(const std::string& s);

// A number in the C locale, the whole token only: decimal with an optional
// exponent, a leading '-' or '+', and "nan" and "inf" (the caller decides what
// non-finite values mean). No hexadecimal ("0x10"), no spaces, no unit. A value
// beyond double's range is read as strtod reads it: an overflow as +-inf, an
// underflow ("1e-400") as 0 or the denormal. False when `s` is not a number.
inline bool parseNumberText(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return false;
  }
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  if (r.ec == std::errc::result_out_of_range) {
    // from_chars refuses values beyond double's range ("1e400", "1e-400"); strtod's answer (inf, 0 or the
    // denormal) is what was meant.
    if (r.ptr != s.data() + s.size()) return false;
    out = strtodC(std::string(s));
    return true;
  }
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace wb
