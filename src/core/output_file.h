#pragma once
// The one way gouge writes bytes to a file: every write, the close and the rename are checked,
// a short write is retried until it is whole or fails, and a failure throws StorageError naming
// the file (on a full disk: "no space left on device", the bytes free there and the bytes it
// needed). Nothing is ever skipped silently.
//
// Test hook (compiled in always): GOUGE_FAIL_WRITE_AFTER_BYTES=N makes the one write that takes
// this process's total of written bytes past N fail as a full disk does (ENOSPC, nothing
// written); the writes before and after it succeed, as on a disk that was full for a moment.
// With GOUGE_FAIL_WRITE_FILE=TEXT, only the bytes written to files whose name holds TEXT count
// (and only such a write fails).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"

namespace gouge {

// A write to storage failed (a full disk, a quota, an I/O error): the data is intact where it
// was, the output is not. A run stops on it (resumable from its last checkpoint) rather than
// failing.
class StorageError : public Error {
 public:
  StorageError(const std::string& message, int error_number)
      : Error(message), m_errno(error_number) {}
  int error_number() const { return m_errno; }
  bool no_space() const;  // ENOSPC or EDQUOT

 private:
  int m_errno;
};

// "FILE: WHAT: no space left on device (N bytes free on the file system of DIR, M more bytes
// needed for its S)", or "FILE: WHAT: strerror" for other errors. `needed`, `whole_size` < 0:
// not known.
std::string describe_write_failure(const std::filesystem::path& file, const std::string& what,
                                   int error_number, std::int64_t needed = -1,
                                   std::int64_t whole_size = -1);

class OutputFile {
 public:
  enum class Mode { truncate, append };
  // Opens (creates) `path` for writing; throws StorageError when it cannot.
  OutputFile(const std::filesystem::path& path, Mode mode);
  OutputFile(OutputFile&& o) noexcept;
  OutputFile& operator=(OutputFile&& o) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // closes, unchecked: call close() where the outcome matters

  // Writes all of `bytes` or throws StorageError. `whole_size` (for the message): the size of
  // the whole output this write belongs to, when known.
  void write(std::string_view bytes, std::int64_t whole_size = -1);
  // Where the file ends now (after the last whole write).
  std::int64_t size() const { return m_size; }
  // Cuts the file back to `size` bytes (a failed append's partial bytes), best effort.
  void truncate_to(std::int64_t size) noexcept;
  // Closes the file, checking the result (NFS reports some write errors only at close).
  void close();
  const std::filesystem::path& path() const { return m_path; }

 private:
  std::filesystem::path m_path;
  int m_fd = -1;
  std::int64_t m_size = 0;
};

// Renames `from` to `to` (same folder), throwing StorageError when it fails.
void rename_file(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace gouge
