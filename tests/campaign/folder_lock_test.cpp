// core/folder_lock: one writer per folder, the holder named in the refusal, released with its
// holder; a locked run folder is "live" to the campaign, never "resumable" (issue 27).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <random>

#include "campaign/run_folder_state.h"
#include "core/error.h"
#include "core/folder_lock.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("gouge-test-" + name + "-" + std::to_string(rd()));
  fs::create_directories(dir);
  return dir;
}

FolderLock lock_run(const fs::path& dir) {
  return FolderLock(dir, kRunFolderLockFile, "another gouge run", "wait");
}

TEST(FolderLock, a_second_holder_is_refused_naming_the_first_and_takes_it_once_released) {
  const fs::path dir = fresh_folder("lock");
  std::optional<FolderLock> first;
  first.emplace(lock_run(dir));
  ASSERT_TRUE(folder_lock_holder(dir, kRunFolderLockFile).has_value());
  EXPECT_EQ(*folder_lock_holder(dir, kRunFolderLockFile).value().begin(), 'P');
  try {
    lock_run(dir);
    FAIL() << "a second lock on the same folder was granted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(dir.string() + " is in use by another gouge run (PID " + std::to_string(::getpid()) + " on host "),
              std::string::npos) << m;
  }
  first.reset();  // released: no holder, and the next one takes it (the file's old text is no obstacle)
  EXPECT_FALSE(folder_lock_holder(dir, kRunFolderLockFile).has_value());
  EXPECT_NO_THROW(lock_run(dir));
  fs::remove_all(dir);
}

TEST(FolderLock, no_lock_file_means_no_holder) {
  const fs::path dir = fresh_folder("nolock");
  EXPECT_FALSE(folder_lock_holder(dir, kRunFolderLockFile).has_value());
  EXPECT_FALSE(fs::exists(dir / kRunFolderLockFile));  // (looking creates nothing)
  fs::remove_all(dir);
}

TEST(RunFolderState, a_locked_run_is_live_not_resumable_and_resumable_once_released) {
  const fs::path dir = fresh_folder("live");
  std::ofstream(dir / "checkpoint.h5") << "x";
  std::ofstream(dir / "run_status.json") << R"({"state":"running","step":10,"shear_strain":0.5,"message":""})";
  {
    const FolderLock lock = lock_run(dir);
    const campaign::RunFolderState s = campaign::inspect_run_folder(dir);
    EXPECT_EQ(s.kind, campaign::RunFolderKind::live);
    EXPECT_STREQ(campaign::kind_name(s.kind), "live");
    EXPECT_NE(s.holder.find("PID " + std::to_string(::getpid())), std::string::npos) << s.holder;
  }
  EXPECT_EQ(campaign::inspect_run_folder(dir).kind, campaign::RunFolderKind::resumable);
  fs::remove_all(dir);
}

TEST(RunFolderState, a_folder_killed_before_its_first_checkpoint_with_its_lock_file_is_removable) {
  const fs::path dir = fresh_folder("incomplete");
  { const FolderLock lock = lock_run(dir); }
  std::ofstream(dir / "config.toml") << "";
  ASSERT_EQ(campaign::inspect_run_folder(dir).kind, campaign::RunFolderKind::incomplete);
  EXPECT_NO_THROW(campaign::remove_incomplete_run(dir));
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace gouge
