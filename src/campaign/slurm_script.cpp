#include "campaign/slurm_script.h"

#include <fmt/format.h>

namespace gouge::campaign {

namespace {

std::string quoted_words(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) {
    if (!s.empty()) s += ' ';
    s += shell_quoted(w);
  }
  return s;
}

// The #SBATCH lines both scripts share: where, how long, who pays, and what the user added.
std::string common_directives(const SlurmOptions& o) {
  std::string s;
  if (!o.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", o.partition);
  if (!o.time_limit.empty()) s += fmt::format("#SBATCH --time={}\n", o.time_limit);
  if (!o.account.empty()) s += fmt::format("#SBATCH --account={}\n", o.account);
  for (const auto& a : o.sbatch_args) s += fmt::format("#SBATCH {}\n", a);
  return s;
}

}  // namespace

std::string shell_quoted(const std::string& text) {
  // Words of only these characters read back as themselves (paths, names, key=value).
  static const std::string plain =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+./=:,@%";
  if (!text.empty() && text.find_first_not_of(plain) == std::string::npos) return text;
  std::string s = "'";
  for (char c : text) {
    if (c == '\'') s += "'\\''";
    else s += c;
  }
  s += '\'';
  return s;
}

std::string array_indices_text(const std::vector<int>& indices) {
  std::string s;
  for (std::size_t k = 0; k < indices.size();) {
    std::size_t end = k;
    while (end + 1 < indices.size() && indices[end + 1] == indices[end] + 1) ++end;
    if (!s.empty()) s += ',';
    s += end == k ? std::to_string(indices[k]) : fmt::format("{}-{}", indices[k], indices[end]);
    k = end + 1;
  }
  return s;
}

std::string array_script_text(const ArrayScript& a) {
  std::vector<int> indices;
  for (const auto& t : a.tasks) indices.push_back(t.index);
  const std::string out = a.folder.string();
  std::string s = "#!/bin/bash\n";
  s += "# Written by `gouge campaign --scheduler slurm` (docs/campaign.md): one array task per run,\n"
       "# the task's index is the run's place in the campaign file. Each task runs its gouge run;\n"
       "# Slurm's warning before the time limit and scancel's SIGTERM make it checkpoint and stop,\n"
       "# and the next submission (the same gouge campaign command) resumes it.\n";
  s += fmt::format("#SBATCH --job-name={}\n", a.job_name);
  s += fmt::format("#SBATCH --array={}{}\n", array_indices_text(indices),
                   a.max_running ? fmt::format("%{}", *a.max_running) : "");
  s += fmt::format("#SBATCH --output={}/slurm/task_%A_%a.out\n", out);
  s += fmt::format("#SBATCH --ntasks={}\n", a.slurm.ranks);
  s += fmt::format("#SBATCH --cpus-per-task={}\n", a.threads);
  s += fmt::format("#SBATCH --signal=B:USR1@{}\n", a.slurm.signal_before_limit_s);
  s += common_directives(a.slurm);
  s += "set -u\n";
  s += fmt::format("gouge={}\nout={}\n", shell_quoted(a.program.string()), shell_quoted(out));
  s += "case \"${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\" in\n";
  for (const auto& t : a.tasks)
    s += fmt::format("  {}) run={} args=({}) ;;\n", t.index, t.run_name, quoted_words(t.run_args));
  s += "  *) echo \"gouge campaign: no run for array task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\n"
       "esac\n";
  s += "log=\"$out/logs/$run.log\"\n"
       "record=\"$out/slurm/tasks/$run.json\"\n"
       "task=\"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n"
       "# How this task ended, for `gouge campaign --status` once Slurm has forgotten the task.\n"
       "write_record() {\n"
       "  printf '{\"task\": \"%s\", \"host\": \"%s\", \"state\": \"%s\", \"exit_code\": %s, \"time\": \"%s\"}\\n' \\\n"
       "    \"$task\" \"$(hostname)\" \"$1\" \"$2\" \"$(date -u +%Y-%m-%dT%H:%M:%SZ)\" > \"$record.tmp\" &&\n"
       "    mv -f \"$record.tmp\" \"$record\"\n"
       "}\n"
       "mkdir -p \"$out/logs\" \"$out/slurm/tasks\"\n"
       "write_record running null\n"
       "echo \"gouge campaign: Slurm task $task on $(hostname) at $(date -u +%Y-%m-%dT%H:%M:%SZ)\" >> \"$log\"\n";
  s += fmt::format("export OMP_NUM_THREADS={}\n", a.threads);
  s += "# gouge run checkpoints and stops (exit status 130) on either signal; bash runs a trap only\n"
       "# between commands, hence gouge in the background and wait.\n"
       "warned=0 terminated=0\n"
       "trap 'warned=1; kill -USR1 \"$pid\" 2>/dev/null' USR1\n"
       "trap 'terminated=1; kill -TERM \"$pid\" 2>/dev/null' TERM\n";
  // srun, not mpirun: it takes the ranks and CPUs from the allocation, passes signals on to
  // every rank, and Slurm accounts the run as a step of the task.
  const std::string launcher =
      a.slurm.ranks > 1 ? fmt::format("srun --mpi=pmix -n {} --cpus-per-task={} ", a.slurm.ranks, a.threads) : "";
  s += launcher + "\"$gouge\" \"${args[@]}\" >> \"$log\" 2>&1 &\n";
  s += "pid=$!\n"
       "while kill -0 \"$pid\" 2>/dev/null; do wait \"$pid\"; done\n"
       "wait \"$pid\"\n"
       "status=$?\n"
       "if [ \"$warned\" = 1 ] && [ \"$status\" = 130 ]; then\n"
       "  write_record \"stopped before the time limit\" 0\n"
       "  exit 0\n"
       "fi\n"
       "if [ \"$terminated\" = 1 ]; then write_record terminated \"$status\"; else write_record ended \"$status\"; fi\n"
       "exit \"$status\"\n";
  return s;
}

std::string follow_up_script_text(const ArrayScript& a, const std::string& after_job,
                                  const std::vector<std::string>& campaign_args) {
  std::string s = "#!/bin/bash\n";
  s += fmt::format("# Written by `gouge campaign --scheduler slurm --chain` (docs/campaign.md): once job\n"
                   "# {} has ended, the same gouge campaign command again: it resubmits what is\n"
                   "# unfinished, or analyses the runs when all are done.\n", after_job);
  s += fmt::format("#SBATCH --job-name={}-chain\n", a.job_name);
  s += fmt::format("#SBATCH --dependency=afterany:{}\n", after_job);
  s += "#SBATCH --kill-on-invalid-dep=yes\n";
  s += fmt::format("#SBATCH --output={}/slurm/chain_%j.out\n", a.folder.string());
  s += "#SBATCH --ntasks=1\n";
  s += fmt::format("#SBATCH --cpus-per-task={}\n", a.threads);
  s += common_directives(a.slurm);
  s += fmt::format("exec {} {}\n", shell_quoted(a.program.string()), quoted_words(campaign_args));
  return s;
}

}  // namespace gouge::campaign
