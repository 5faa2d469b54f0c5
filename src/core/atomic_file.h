#pragma once
// Output files are written to a temporary name beside the target and renamed when complete,
// so that a crash or an error never leaves a half-written file under the real name.
#include <filesystem>
#include <functional>
#include <string>

namespace gouge {

// The temporary name used while `target` is being written.
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// Calls write(temp_path), then renames temp_path to target. If write throws, the temporary
// file is removed and the exception passes on; target is untouched. A failed rename throws
// StorageError (core/output_file.h), as every failed write does.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// Convenience: the whole text content at once.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace gouge
