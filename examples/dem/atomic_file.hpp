#pragma once
// Writing a file atomically: to `<path>.tmp` in the same folder, then renamed over `path`, so a
// reader (or a resumed run) never sees a half-written file.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace dem {

/// Writes `size` bytes at `data` to `path` atomically; throws std::runtime_error on failure.
inline void write_file_atomic(const std::string& path, const char* data, std::size_t size) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot open '" + tmp + "' for writing");
    f.write(data, static_cast<std::streamsize>(size));
    f.flush();
    if (!f) throw std::runtime_error("write to '" + tmp + "' failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

/// Writes `content` to `path` atomically.
inline void write_file_atomic(const std::string& path, const std::string& content) {
  write_file_atomic(path, content.data(), content.size());
}

}  // namespace dem
