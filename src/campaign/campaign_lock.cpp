#include "campaign/campaign_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/error.h"

namespace gouge::campaign {

CampaignLock::CampaignLock(const std::filesystem::path& out) {
  const std::filesystem::path file = out / "campaign.lock";
  m_fd = ::open(file.c_str(), O_RDWR | O_CREAT, 0644);
  if (m_fd < 0) throw Error(file.string() + ": cannot create the campaign lock");
  if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(m_fd);
    throw Error(fmt::format("{}: another gouge campaign is running in this folder (or runs it "
                            "started are still finishing): wait for it, or stop it",
                            out.string()));
  }
}

CampaignLock::~CampaignLock() { ::close(m_fd); }

}  // namespace gouge::campaign
