#pragma once
// Binary checkpoint streams of the driver (same machine/build: raw little-endian records),
// written atomically and checked on reading.
//
// File layout: the 8 bytes "RKDEMCKP", the payload size (uint64), the zlib CRC-32 of the
// payload (uint32), then the payload (the Writer's records). A Reader refuses a file that is
// not a checkpoint, is shorter than its header says (truncated), or whose payload does not
// match its checksum (damaged), before any record is read; it never modifies the file.
#include "atomic_file.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace dem {

namespace detail {
constexpr char kCheckpointMagic[8] = {'R', 'K', 'D', 'E', 'M', 'C', 'K', 'P'};
constexpr std::size_t kCheckpointHeader = 8 + 8 + 4;  ///< magic, payload size, CRC-32

/// zlib's CRC-32 of n bytes (in pieces: zlib takes 32-bit lengths).
inline std::uint32_t crc32_of(const char* data, std::size_t n) {
  uLong crc = crc32(0L, Z_NULL, 0);
  while (n > 0) {
    const auto piece = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data), piece);
    data += piece;
    n -= piece;
  }
  return static_cast<std::uint32_t>(crc);
}
}  // namespace detail

/// Collects the records of a checkpoint in memory; commit() writes the file.
class Writer {
 public:
  Writer() : buf_(detail::kCheckpointHeader, '\0') {}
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
  /// Like vec, for records with padding: each element is written as sizeof(T) bytes, zero but
  /// for the fields that fields(put, element) passes to put(field), each at its place, so that
  /// the same state always gives the same bytes (padding would carry whatever memory held).
  template <class T, class F>
  void vec_fields(const std::vector<T>& v, F fields) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const T& e : v) {
      const std::size_t at = buf_.size();
      buf_.resize(at + sizeof(T), '\0');
      const auto* base = reinterpret_cast<const char*>(&e);
      auto put = [&](const auto& field) {
        const auto* p = reinterpret_cast<const char*>(&field);
        std::memcpy(buf_.data() + at + static_cast<std::size_t>(p - base), p, sizeof field);
      };
      fields(put, e);
    }
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    buf_.insert(buf_.end(), s.begin(), s.end());
  }
  /// Fills in the header (size and checksum of the records) and writes the file atomically.
  void commit(const std::string& path) {
    const std::size_t h = detail::kCheckpointHeader;
    const auto size = static_cast<std::uint64_t>(buf_.size() - h);
    const std::uint32_t crc = detail::crc32_of(buf_.data() + h, buf_.size() - h);
    std::memcpy(buf_.data(), detail::kCheckpointMagic, 8);
    std::memcpy(buf_.data() + 8, &size, 8);
    std::memcpy(buf_.data() + 16, &crc, 4);
    write_file_atomic(path, buf_.data(), buf_.size());
  }

 private:
  std::vector<char> buf_;
};

/// Reads the records of a checkpoint file, after checking that it is whole and undamaged.
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error("cannot open checkpoint " + path);
    buf_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    const std::size_t h = detail::kCheckpointHeader;
    if (buf_.size() < 8 || std::memcmp(buf_.data(), detail::kCheckpointMagic, 8) != 0)
      throw std::runtime_error("not a checkpoint of this build of the driver: " + path);
    std::uint64_t size = 0;
    std::uint32_t crc = 0;
    if (buf_.size() >= h) {
      std::memcpy(&size, buf_.data() + 8, 8);
      std::memcpy(&crc, buf_.data() + 16, 4);
    }
    if (buf_.size() < h || buf_.size() - h < size)
      throw std::runtime_error("checkpoint " + path + " is truncated (" +
                               std::to_string(buf_.size()) + " bytes, its header says " +
                               std::to_string(h + size) + ")");
    if (buf_.size() - h != size || detail::crc32_of(buf_.data() + h, buf_.size() - h) != crc)
      throw std::runtime_error("checkpoint " + path +
                               " is damaged (checksum mismatch); it was left as it is: delete "
                               "it, or choose another output folder, to start anew");
    pos_ = h;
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
    if (pos_ + n > buf_.size())
      throw std::runtime_error("checkpoint " + path_ +
                               " is truncated (a record runs past its end)");
  }
  std::string path_;
  std::vector<char> buf_;
  std::size_t pos_ = 0;
};

}  // namespace dem
