#pragma once
/// The driver tests' small shared helpers: a fresh temporary folder (what a previous run left
/// there removed) and a 2D parameter set that validate must refuse with a given message.

#include <filesystem>
#include <string>

#include "params_validate.hpp"
#include "support/catch.hpp"

namespace dem_test {

/// A fresh, empty folder `name` under the system's temporary directory.
inline std::string fresh_temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

/// True if the tiny preset in 2D, writing to `dir`, with `set` applied is refused by validate
/// with a message containing `what`.
inline bool refused_2d(void (*set)(dem::Params&), const std::string& what, const std::string& dir) {
  dem::Params p;
  dem::apply_preset("tiny", p);
  p.dim = 2;
  p.out = dir;
  set(p);
  try {
    dem::validate(p);
  } catch (const dem::ParameterError& e) {
    CAPTURE(e.what(), what);
    return std::string(e.what()).find(what) != std::string::npos;
  }
  return false;
}

}  // namespace dem_test
