#include "core/folder_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <thread>

#include "core/error.h"

namespace gouge {

namespace {

bool locks_unsupported(int err) { return err == ENOSYS || err == ENOLCK || err == EOPNOTSUPP; }

// flock without blocking, retried for a moment when it is busy: folder_lock_holder() holds a
// shared lock for microseconds while it looks. Returns 0 or the errno.
int try_flock(int fd, int operation) {
  for (int tries = 0;; ++tries) {
    if (::flock(fd, operation | LOCK_NB) == 0) return 0;
    const int err = errno;
    if (err == EINTR) continue;
    if (err != EWOULDBLOCK || tries >= 4) return err;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::string this_host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

// "PID 123 on host h" from the lock file's "123 h".
std::string holder_text(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf, 0);
  std::istringstream in(std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0));
  long long pid = 0;
  std::string host;
  if (in >> pid >> host && pid > 0) return fmt::format("PID {} on host {}", pid, host);
  return "a process that recorded no PID";
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir, const std::string& file_name,
                       const std::string& who, const std::string& advice, Inherit inherit) {
  const std::filesystem::path file = dir / file_name;
  m_fd = ::open(file.c_str(), O_RDWR | O_CREAT | (inherit == Inherit::yes ? 0 : O_CLOEXEC), 0644);
  if (m_fd < 0)
    throw Error(fmt::format("{}: cannot create the lock file: {}", file.string(), std::strerror(errno)));
  const int err = try_flock(m_fd, LOCK_EX);
  if (err == 0) {
    // Who holds it, for the message that refuses the next writer. Informational only (the lock
    // is the flock): on a full disk the text may be missing, never the lock.
    const std::string text = fmt::format("{} {}\n", ::getpid(), this_host());
    if (::ftruncate(m_fd, 0) == 0) {
      [[maybe_unused]] const ssize_t written = ::pwrite(m_fd, text.data(), text.size(), 0);
    }
    return;
  }
  if (locks_unsupported(err)) {
    static std::atomic<bool> warned{false};
    if (!warned.exchange(true))
      fmt::print(stderr,
                 "gouge: warning: {}: this file system does not support file locks ({}; Lustre: "
                 "mount it with -o flock): a second process writing in {} is not refused\n",
                 file.string(), std::strerror(err), dir.string());
    ::close(m_fd);
    m_fd = -1;
    return;
  }
  const std::string holder = err == EWOULDBLOCK ? holder_text(m_fd) : "";
  ::close(m_fd);
  m_fd = -1;
  if (err == EWOULDBLOCK) throw Error(fmt::format("{} is in use by {} ({}): {}", dir.string(), who, holder, advice));
  throw Error(fmt::format("{}: cannot lock it: {}", file.string(), std::strerror(err)));
}

FolderLock::~FolderLock() {
  if (m_fd >= 0) ::close(m_fd);
}

std::optional<std::string> folder_lock_holder(const std::filesystem::path& dir, const std::string& file_name) {
  const std::filesystem::path file = dir / file_name;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> holder;
  if (::flock(fd, LOCK_SH | LOCK_NB) == 0) ::flock(fd, LOCK_UN);
  else if (errno == EWOULDBLOCK) holder = holder_text(fd);
  ::close(fd);
  return holder;
}

}  // namespace gouge
