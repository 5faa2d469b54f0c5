// RunControl::on_progress: called every 200 steps with where the run is; returning false stops
// that run with a checkpoint, without the process-wide stop of request_stop().
#include <gtest/gtest.h>

#include <vector>

#include "engine/shear_cell_run.h"
#include "small_run.h"

namespace gouge {
namespace {

TEST(ProgressCallback, is_called_every_200_steps_and_stops_the_run_when_it_returns_false) {
  const SimulationConfig config = testing::small_cell_config(0.01);
  const auto dir = testing::fresh_folder("progress");
  std::vector<RunProgressReport> reports;
  RunControl control;
  control.progress = false;
  control.on_progress = [&](const RunProgressReport& r) {
    reports.push_back(r);
    return r.step < 1000;
  };
  const RunSummary stopped = start_run(config, dir, control);
  EXPECT_EQ(stopped.state, "stopped");
  EXPECT_EQ(stopped.steps, 1000);  // the state after the step of the report that said stop
  ASSERT_EQ(reports.size(), 5u);
  for (std::size_t k = 0; k < reports.size(); ++k) {
    EXPECT_EQ(reports[k].step, std::int64_t(200 * (k + 1)));
    EXPECT_TRUE(reports[k].stage == "approach" || reports[k].stage == "compaction") << reports[k].stage;
    EXPECT_FALSE(reports[k].text.empty());
  }
  EXPECT_FALSE(stop_was_requested());
  // The checkpoint is there and a later run of the same process goes on to the end.
  RunControl quiet;
  quiet.progress = false;
  EXPECT_EQ(resume_run(config, dir, quiet).state, "finished");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gouge
