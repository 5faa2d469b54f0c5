#pragma once
// A fresh folder NAME under one folder per test process, removed when the process ends.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace gouge::testing {

inline std::filesystem::path scratch_folder(const std::string& prefix, const std::string& name) {
  struct Root {
    std::filesystem::path dir;
    ~Root() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  };
  static const Root root{std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()))};
  const std::filesystem::path dir = root.dir / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace gouge::testing
