// FNV-1a, 64 bit: a deterministic fingerprint (same value in every run and on every platform, unlike
// GiNaC's hashes). Used to order expression nodes canonically and to fingerprint spec files in the
// banners of generated code. Not a cryptographic hash.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace lawgen {

class Fnv1a {
 public:
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) {
      h_ ^= c[i];
      h_ *= 1099511628211ull;
    }
  }
  // A string and a terminator, so that ("ab","c") and ("a","bc") differ.
  void field(const std::string& s) {
    bytes(s.data(), s.size());
    bytes("", 1);
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      const unsigned char b = static_cast<unsigned char>(v >> (8 * i));
      bytes(&b, 1);
    }
  }
  std::uint64_t value() const { return h_; }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace lawgen
