#include "core/output_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace gouge {

namespace {

// GOUGE_FAIL_WRITE_AFTER_BYTES (output_file.h): the threshold, or -1 when unset.
std::int64_t fail_after_bytes() {
  static const std::int64_t limit = [] {
    const char* v = std::getenv("GOUGE_FAIL_WRITE_AFTER_BYTES");
    if (!v || !*v) return std::int64_t{-1};
    char* end = nullptr;
    const long long n = std::strtoll(v, &end, 10);
    return (end && *end == '\0' && n >= 0) ? std::int64_t{n} : std::int64_t{-1};
  }();
  return limit;
}

// GOUGE_FAIL_WRITE_FILE: whether the hook counts the writes to `file`.
bool counted_by_hook(const std::filesystem::path& file) {
  static const std::string only = [] {
    const char* v = std::getenv("GOUGE_FAIL_WRITE_FILE");
    return std::string(v ? v : "");
  }();
  return only.empty() || file.filename().string().find(only) != std::string::npos;
}

std::atomic<std::int64_t> g_bytes_written{0};
std::atomic<bool> g_injected{false};

// ::write, or the hook's one failure.
ssize_t write_some(int fd, const char* data, std::size_t n, const std::filesystem::path& file) {
  const std::int64_t limit = fail_after_bytes();
  const bool counted = limit >= 0 && counted_by_hook(file);
  if (counted && !g_injected.load() && g_bytes_written.load() + static_cast<std::int64_t>(n) > limit &&
      !g_injected.exchange(true)) {
    errno = ENOSPC;
    return -1;
  }
  const ssize_t w = ::write(fd, data, n);
  if (w > 0 && counted) g_bytes_written += w;
  return w;
}

std::string byte_count(std::int64_t n) {
  if (n < 10'000) return fmt::format("{} bytes", n);
  if (n < 1'000'000) return fmt::format("{} bytes ({:.1f} kB)", n, n * 1e-3);
  if (n < 1'000'000'000) return fmt::format("{} bytes ({:.1f} MB)", n, n * 1e-6);
  return fmt::format("{} bytes ({:.1f} GB)", n, n * 1e-9);
}

}  // namespace

bool StorageError::no_space() const { return m_errno == ENOSPC || m_errno == EDQUOT; }

std::string describe_write_failure(const std::filesystem::path& file, const std::string& what,
                                   int error_number, std::int64_t needed, std::int64_t whole_size) {
  if (error_number != ENOSPC && error_number != EDQUOT)
    return fmt::format("{}: {}: {}", file.string(), what, std::strerror(error_number));
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  std::string free_text;
  struct statvfs fs {};
  if (::statvfs(dir.c_str(), &fs) == 0)
    free_text = fmt::format("{} free on the file system of {}",
                            byte_count(static_cast<std::int64_t>(fs.f_bavail) * fs.f_frsize),
                            dir.string());
  else
    free_text = "free space unknown";
  std::string need_text;
  if (needed >= 0)
    need_text = whole_size > needed ? fmt::format(", {} more needed for its {}", byte_count(needed), byte_count(whole_size))
                                    : fmt::format(", {} needed", byte_count(needed));
  return fmt::format("{}: {}: {} ({}{})", file.string(), what,
                     error_number == EDQUOT ? "disk quota exceeded" : "no space left on device",
                     free_text, need_text);
}

OutputFile::OutputFile(const std::filesystem::path& path, Mode mode) : m_path(path) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::append ? O_APPEND : O_TRUNC);
  do m_fd = ::open(path.c_str(), flags, 0644);
  while (m_fd < 0 && errno == EINTR);
  if (m_fd < 0) {
    const int err = errno;
    throw StorageError(describe_write_failure(path, "cannot open for writing", err), err);
  }
  if (mode == Mode::append) {
    const off_t end = ::lseek(m_fd, 0, SEEK_END);
    m_size = end < 0 ? 0 : end;
  }
}

OutputFile::OutputFile(OutputFile&& o) noexcept
    : m_path(std::move(o.m_path)), m_fd(o.m_fd), m_size(o.m_size) {
  o.m_fd = -1;
}

OutputFile& OutputFile::operator=(OutputFile&& o) noexcept {
  if (this != &o) {
    if (m_fd >= 0) ::close(m_fd);
    m_path = std::move(o.m_path);
    m_fd = o.m_fd;
    m_size = o.m_size;
    o.m_fd = -1;
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (m_fd >= 0) ::close(m_fd);
}

void OutputFile::write(std::string_view bytes, std::int64_t whole_size) {
  if (m_fd < 0) throw StorageError(m_path.string() + ": written after it was closed", EBADF);
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t w = write_some(m_fd, p, left, m_path);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int err = w == 0 ? ENOSPC : errno;  // (a write of 0 bytes: no room)
      const std::int64_t needed =
          whole_size >= 0 ? whole_size - m_size : static_cast<std::int64_t>(left);
      throw StorageError(describe_write_failure(m_path, "cannot write", err, needed, whole_size), err);
    }
    p += w;
    left -= static_cast<std::size_t>(w);
    m_size += w;
  }
}

void OutputFile::truncate_to(std::int64_t size) noexcept {
  if (m_fd < 0) return;
  if (::ftruncate(m_fd, size) == 0) m_size = size;
}

void OutputFile::close() {
  if (m_fd < 0) return;
  const int fd = m_fd;
  m_fd = -1;
  if (::close(fd) != 0 && errno != EINTR) {
    const int err = errno;
    throw StorageError(describe_write_failure(m_path, "cannot close after writing", err), err);
  }
}

void rename_file(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) {
    const int err = errno;
    throw StorageError(describe_write_failure(to, "cannot rename " + from.filename().string() + " to it", err),
                       err);
  }
}

}  // namespace gouge
