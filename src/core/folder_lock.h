#pragma once
// One writer per folder: an advisory lock (flock(2)) on a lock file in it, held while the
// FolderLock lives. Used for a run folder (RUN_DIR/.lock, by rank 0 for the run's whole life)
// and a campaign folder (OUT/campaign.lock). The file holds the holder's "PID HOST" for the
// message that refuses a second writer. The kernel releases the lock when its holder dies, so a
// lock is never stale (only the file's text may be, and it is rewritten by the next holder).
// File systems (docs/run-folder.md): NFS (Linux emulates flock by fcntl locks over NLM or
// NFSv4), Lustre only with the `flock` mount option: where locks are not supported (ENOSYS,
// ENOLCK, EOPNOTSUPP) the lock warns once on stderr and goes on without one.
#include <filesystem>
#include <optional>
#include <string>

namespace gouge {

class FolderLock {
 public:
  // Inherit::yes: child processes inherit the descriptor, so the lock is held while any of
  // them lives even if this process was killed (a campaign and its runs).
  enum class Inherit { no, yes };
  // Takes DIR/FILE_NAME's lock (creating the file), or throws gouge::Error:
  // "DIR is in use by WHO (PID 123 on host h): ADVICE".
  FolderLock(const std::filesystem::path& dir, const std::string& file_name, const std::string& who,
             const std::string& advice, Inherit inherit = Inherit::no);
  FolderLock(FolderLock&& o) noexcept : m_fd(o.m_fd) { o.m_fd = -1; }
  FolderLock& operator=(FolderLock&&) = delete;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();  // releases it

 private:
  int m_fd = -1;
};

// Who holds DIR/FILE_NAME's lock ("PID 123 on host h", or "a process that recorded no PID"),
// or nullopt when no one does (or there is no such file, or locks are not supported). Looks
// without taking it (a shared lock for a moment at most: a writer taking it then retries).
std::optional<std::string> folder_lock_holder(const std::filesystem::path& dir, const std::string& file_name);

// A run folder's lock file (docs/run-folder.md), held by the process that runs it.
inline constexpr const char* kRunFolderLockFile = ".lock";

}  // namespace gouge
