#pragma once
// OUT/campaign.lock: one `gouge campaign` at a time in a campaign folder.
#include <filesystem>

namespace gouge::campaign {

// flock on OUT/campaign.lock. The descriptor is inherited by the runs (no O_CLOEXEC), so the
// lock is held while any of them lives, even if the campaign itself was killed. Throws
// gouge::Error when another campaign holds it.
class CampaignLock {
 public:
  explicit CampaignLock(const std::filesystem::path& out);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int m_fd = -1;
};

}  // namespace gouge::campaign
