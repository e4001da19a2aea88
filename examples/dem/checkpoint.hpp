#pragma once
// Binary checkpoint streams (same machine/build: raw little-endian doubles), written atomically.
#include "atomic_file.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace dem {

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_standard_layout_v<T>, "plain data only");
    const auto* p = reinterpret_cast<const char*>(&v);
    buf_.insert(buf_.end(), p, p + sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    const auto* p = reinterpret_cast<const char*>(v.data());
    buf_.insert(buf_.end(), p, p + sizeof(T) * v.size());
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    buf_.insert(buf_.end(), s.begin(), s.end());
  }
  /// Write to path atomically.
  void commit(const std::string& path) const {
    write_file_atomic(path, buf_.data(), buf_.size());
  }

 private:
  std::vector<char> buf_;
};

class Reader {
 public:
  explicit Reader(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error("cannot open checkpoint " + path);
    buf_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  template <class T>
  void pod(T& v) {
    need(sizeof(T));
    std::memcpy(reinterpret_cast<char*>(&v), buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    need(n * sizeof(T));
    v.resize(n);
    std::memcpy(reinterpret_cast<char*>(v.data()), buf_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  void str(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    need(n);
    s.assign(buf_.data() + pos_, n);
    pos_ += n;
  }

 private:
  void need(std::size_t n) const {
    if (pos_ + n > buf_.size()) throw std::runtime_error("checkpoint file is truncated");
  }
  std::vector<char> buf_;
  std::size_t pos_ = 0;
};

}  // namespace dem
