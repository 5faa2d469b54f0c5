#include "core/atomic_file.h"

#include <unistd.h>

#include "core/output_file.h"

namespace gouge {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  auto tmp = target;
  tmp += ".tmp." + std::to_string(::getpid());
  return tmp;
}

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write) {
  const auto tmp = temporary_path_for(target);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  try {
    rename_file(tmp, target);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

void write_text_atomically(const std::filesystem::path& target, const std::string& text) {
  write_atomically(target, [&](const std::filesystem::path& tmp) {
    OutputFile out(tmp, OutputFile::Mode::truncate);
    out.write(text, static_cast<std::int64_t>(text.size()));
    out.close();
  });
}

}  // namespace gouge
