// What gouge reads from Slurm, on output written as Slurm 22.05 writes it (scontrol show job -o
// lines taken from a real one-node cluster, shortened to the keys read; sacct -P lines as its
// manual gives them), and the time limits and options it checks.
#include <gtest/gtest.h>

#include "campaign/slurm_options.h"
#include "campaign/slurm_queue.h"
#include "core/error.h"

using namespace gouge::campaign;

TEST(SlurmQueue, ArrayIndicesOfEveryForm) {
  EXPECT_EQ(expand_array_indices("7"), (std::vector<int>{7}));
  EXPECT_EQ(expand_array_indices("2-3,5%2"), (std::vector<int>{2, 3, 5}));
  EXPECT_EQ(expand_array_indices("0-6:2"), (std::vector<int>{0, 2, 4, 6}));
  EXPECT_EQ(expand_array_indices("1,4-5"), (std::vector<int>{1, 4, 5}));
  EXPECT_TRUE(expand_array_indices("").empty());
  EXPECT_TRUE(expand_array_indices("N/A").empty());
}

TEST(SlurmQueue, ScontrolLinesGiveOneTaskPerIndex) {
  const std::string text =
      "JobId=1 ArrayJobId=1 ArrayTaskId=2-3 JobName=exp UserId=root(0) JobState=PENDING Reason=Resources "
      "Dependency=(null) ExitCode=0:0 RunTime=00:00:00\n"
      "JobId=4 ArrayJobId=1 ArrayTaskId=4 JobName=exp JobState=RUNNING Reason=None ExitCode=0:0\n"
      "JobId=3 ArrayJobId=1 ArrayTaskId=1 JobName=exp JobState=CANCELLED Reason=None ExitCode=0:15\n"
      "JobId=2 ArrayJobId=1 ArrayTaskId=0 JobName=exp JobState=FAILED Reason=NonZeroExitCode ExitCode=130:0\n"
      "JobId=9 JobName=not_an_array JobState=RUNNING Reason=None ExitCode=0:0\n";
  const auto tasks = parse_scontrol_jobs(text);
  ASSERT_EQ(tasks.size(), 5u);
  EXPECT_EQ(tasks.at("1_2").state, "PENDING");
  EXPECT_EQ(tasks.at("1_3").reason, "Resources");
  EXPECT_EQ(tasks.at("1_4").state, "RUNNING");
  EXPECT_EQ(tasks.at("1_1").state, "CANCELLED");
  EXPECT_EQ(tasks.at("1_1").exit_code, "0:15");
  EXPECT_EQ(tasks.at("1_0").reason, "NonZeroExitCode");
  EXPECT_EQ(tasks.at("1_0").exit_code, "130:0");
}

TEST(SlurmQueue, SacctLines) {
  const auto tasks = parse_sacct_jobs(
      "12_0|COMPLETED|0:0|None\n12_1|CANCELLED by 0|0:15|None\n12_[2-3]|PENDING|0:0|Resources\n"
      "13|COMPLETED|0:0|None\n");
  ASSERT_EQ(tasks.size(), 4u);
  EXPECT_EQ(tasks.at("12_0").state, "COMPLETED");
  EXPECT_EQ(tasks.at("12_1").state, "CANCELLED");
  EXPECT_EQ(tasks.at("12_1").exit_code, "0:15");
  EXPECT_EQ(tasks.at("12_3").state, "PENDING");
}

TEST(SlurmQueue, ActiveStates) {
  for (const char* s : {"PENDING", "RUNNING", "COMPLETING", "CONFIGURING", "SUSPENDED", "REQUEUED"})
    EXPECT_TRUE(is_active_state(s)) << s;
  for (const char* s : {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "PREEMPTED"})
    EXPECT_FALSE(is_active_state(s)) << s;
  EXPECT_TRUE(is_pending_state("PENDING"));
  EXPECT_FALSE(is_pending_state("RUNNING"));
}

TEST(SlurmOptions, TimeLimitsInSlurmsForms) {
  EXPECT_EQ(slurm_time_limit_seconds("30"), 1800);
  EXPECT_EQ(slurm_time_limit_seconds("1:30"), 90);
  EXPECT_EQ(slurm_time_limit_seconds("02:00:00"), 7200);
  EXPECT_EQ(slurm_time_limit_seconds("1-00"), 86400);
  EXPECT_EQ(slurm_time_limit_seconds("1-02:03"), 93780);
  EXPECT_EQ(slurm_time_limit_seconds("1-02:03:04"), 93784);
  EXPECT_FALSE(slurm_time_limit_seconds("1h"));
  EXPECT_FALSE(slurm_time_limit_seconds(""));
  EXPECT_FALSE(slurm_time_limit_seconds("1:2:3:4"));
}

TEST(SlurmOptions, BadValuesNameTheOption) {
  const auto message = [](const SlurmOptions& o) {
    try {
      check_slurm_options(o);
    } catch (const gouge::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SlurmOptions o;
  o.time_limit = "2h";
  EXPECT_NE(message(o).find("--time 2h: expected a Slurm time limit"), std::string::npos) << message(o);
  o.time_limit = "00:01:00";  // shorter than the default warning of 300 s
  EXPECT_NE(message(o).find("--signal-before-limit 300 s is not shorter than --time 00:01:00 (60 s)"),
            std::string::npos) << message(o);
  o.signal_before_limit_s = 30;
  EXPECT_EQ(message(o), "");
  o.ranks = 0;
  EXPECT_NE(message(o).find("--ranks 0"), std::string::npos);
}
