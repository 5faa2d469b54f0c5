// `gouge analyze`: force networks of a run folder, of single snapshot files, or of another
// code's dumps read as a stream (--format, the options of `gouge convert`).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/analysis_json.h"
#include "analysis/run_analysis.h"
#include "analysis/streamed_run_analysis.h"
#include "cli/commands.h"
#include "cli/foreign_input_options.h"
#include "cli/input_rows_ledger.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "io/readers/plate_force_file.h"
#include "io/snapshot_hdf5.h"

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using namespace gouge::analysis;

struct AnalyzeArgs {
  std::vector<std::string> paths;
  std::vector<std::string> thresholds;
  std::string force = "total";
  std::vector<std::string> network_levels;  // --network-level
  bool json = false;
  bool quiet = false;
  int threads = 0;
  std::string lags = "-3:3";
  double min_strain = 0.0;
  int network_every = 1;
  std::size_t network_max_contacts = 200000;
  FractureEventOptions fracture_events;  // --event-gap-steps, --event-distance
  ForeignInputOptions foreign;  // --format and the rest: another code's dumps
  std::string output_dir;       // -o with --format
};

std::vector<int> parse_lags(const std::string& text) {
  const auto fail = [&]() -> std::vector<int> {
    throw UsageError("--lags '" + text + "': expected a range such as -3:3 or a list such as -2,0,2");
  };
  std::vector<int> out;
  try {
    const auto colon = text.find(':', 1);
    if (colon != std::string::npos) {
      std::size_t used = 0;
      const int lo = std::stoi(text.substr(0, colon), &used);
      if (used != colon) return fail();
      const std::string rest = text.substr(colon + 1);
      const int hi = std::stoi(rest, &used);
      if (used != rest.size() || hi < lo || hi - lo > 1000) return fail();
      for (int l = lo; l <= hi; ++l) out.push_back(l);
      return out;
    }
    std::size_t start = 0;
    while (start <= text.size()) {
      const auto comma = text.find(',', start);
      const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      std::size_t used = 0;
      out.push_back(std::stoi(item, &used));
      if (used != item.size()) return fail();
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  } catch (const std::logic_error&) {
    return fail();
  }
  return out;
}

std::string num(double x, const char* f = "{:.4g}") {
  return std::isfinite(x) ? fmt::format(fmt::runtime(f), x) : std::string("-");
}

void print_snapshot_line(const SnapshotAnalysis& a, double friction) {
  const auto& sw = a.sweep;
  const SpanningPaths* paths = kp1_spanning_paths(a);  // inside the K+1 cluster
  fmt::print("{:>12} {:>8} {:>8} {:>10} {:>10} {:>10} {:>7} {:>6} {:>5} {:>8} {:>8} {:>7}\n", a.step,
             num(a.shear_strain), num(friction), num(a.forces.F_mean), num(a.forces.F_max),
             num(sw.F_c), num(a.forces.F_max > 0 ? sw.F_c / a.forces.F_max : NAN, "{:.3f}"),
             sw.percolates() ? std::to_string(sw.K_plus_1()) : "-",
             paths ? std::to_string(paths->chain_length) : "-",
             paths ? std::to_string(paths->backbone) : "-", sw.spanning_sizes_at_F_c.size(),
             num(a.orientation.fabric_strong.angle_deg, "{:.1f}"));
}

void print_header() {
  fmt::print("{:>12} {:>8} {:>8} {:>10} {:>10} {:>10} {:>7} {:>6} {:>5} {:>8} {:>8} {:>7}\n", "step",
             "strain", "friction", "F_mean(N)", "F_max(N)", "F_c(N)", "F_c/max", "K+1", "chain",
             "backbone", "spanning", "fabric");
}

void analyze_files(const AnalyzeArgs& args, const AnalysisOptions& options) {
  bool header_printed = false;  // only once there is a line under it, not before an error
  for (const auto& path : args.paths) {
    const Snapshot s = read_snapshot_hdf5(path);
    SnapshotAnalysis a;
    try {
      a = analyze_snapshot(s, options);
    } catch (const Error& e) {
      throw Error(path + ": " + e.what());
    }
    if (args.json) std::cout << snapshot_json(a, std::nullopt, path).dump() << "\n";
    else {
      if (!header_printed) print_header();
      header_printed = true;
      print_snapshot_line(a, NAN);
    }
  }
}

RunOptions run_options(const AnalyzeArgs& args, const AnalysisOptions& analysis) {
  RunOptions options;
  options.analysis = analysis;
  options.threads = args.threads;
  options.lags = parse_lags(args.lags);
  options.min_strain = args.min_strain;
  options.network_every = args.network_every;
  options.network_max_contacts = args.network_max_contacts;
  options.fracture_events = args.fracture_events;
  for (const auto& text : args.network_levels) {
    NetworkLevel level;
    try {
      level = parse_network_level(text);
    } catch (const Error& e) {
      throw UsageError(std::string("--network-level: ") + e.what());
    }
    if (std::find(options.network_levels.begin(), options.network_levels.end(), level) ==
        options.network_levels.end())
      options.network_levels.push_back(level);
  }
  // The contacts' row first, for comparison: what every other file holds.
  if (!options.network_levels.empty() && options.network_levels.front() != NetworkLevel::contacts) {
    std::erase(options.network_levels, NetworkLevel::contacts);
    options.network_levels.insert(options.network_levels.begin(), NetworkLevel::contacts);
  }
  // On a terminal the count is rewritten in place; in a log only the last count is written.
  if (!args.quiet && !args.json)
    options.progress = [tty = ::isatty(STDERR_FILENO) != 0](std::size_t done, std::size_t total) {
      const bool last = total != 0 && done == total;
      if (!tty && !last) return;
      if (total == 0) std::cerr << fmt::format("\ranalysed {} snapshots", done) << std::flush;
      else std::cerr << fmt::format("{}analysed {}/{} snapshots", tty ? "\r" : "", done, total)
                     << (last ? "\n" : "") << std::flush;
    };
  return options;
}

// The --json lines, or the table, Table 2 and the lag-0 correlations; `written`: the folder
// whose analysis/ was written.
void print_run(const RunAnalysis& run, const AnalyzeArgs& args, const std::optional<fs::path>& written) {
  if (args.json) {
    for (const auto& line : run.json_lines) std::cout << line << "\n";
    return;
  }
  if (args.quiet) return;
  print_header();
  for (const auto& r : run.snapshots)
    print_snapshot_line(r.analysis, r.timeseries ? r.timeseries->friction : NAN);
  const auto& t = run.table2;
  fmt::print("\nTable 2 ({} snapshots in the summary, {} without a spanning cluster):\n", t.snapshots,
             t.non_percolating);
  fmt::print("  F_mean {} N   F_max {} N   F_c {} +- {} N   F_c/F_max {} +- {}   K+1 {} +- {}\n",
             num(t.F_mean), num(t.F_max), num(t.Fc_abs_mean), num(t.Fc_abs_std), num(t.Fc_rel_mean, "{:.3f}"),
             num(t.Fc_rel_std, "{:.3f}"), num(t.Kp1_mean, "{:.1f}"), num(t.Kp1_std, "{:.1f}"));
  fmt::print("  inside the K+1 cluster: chain length {} +- {}   backbone {} +- {}   dangling {} +- {}\n",
             num(t.chain_length_mean, "{:.1f}"), num(t.chain_length_std, "{:.1f}"),
             num(t.backbone_mean, "{:.1f}"), num(t.backbone_std, "{:.1f}"), num(t.dangling_mean, "{:.1f}"),
             num(t.dangling_std, "{:.1f}"));
  fmt::print("Correlation with friction at lag 0 (Pearson r, p):\n");
  for (const auto& c : run.correlations)
    if (c.lag == 0 && c.method == "pearson")
      fmt::print("  {:<26} r = {:>7}  p = {:<9}  n = {}\n", c.metric, num(c.value.r, "{:.3f}"),
                 num(c.value.p_value, "{:.2g}"), c.value.n);
  fmt::print("At friction drops (consecutive snapshots; sign test p; increments r with d friction):\n");
  for (const auto& d : run.friction_drops)
    fmt::print("  {:<26} rises {:>3}  falls {:>3} of {:>3} drops  p = {:<9}  increments r = {:>7}  p = {}\n",
               d.metric, d.rises, d.falls, d.drops, num(d.sign_test_p, "{:.2g}"),
               num(d.increments.r, "{:.3f}"), num(d.increments.p_value, "{:.2g}"));
  // Breakable grains only (other runs print what they did before).
  const auto bonded = std::find_if(run.snapshots.rbegin(), run.snapshots.rend(),
                                   [](const auto& r) { return r.fragments.has_value(); });
  if (bonded != run.snapshots.rend()) {
    const auto& f = *bonded->fragments;
    fmt::print("Fragments at the last snapshot (strain {}): {} fragments, D = {} +- {} above {} m "
               "({} fragments; least squares {}), power law vs log-normal R = {} (p = {}), "
               "{} of {} grains broken, splitting share {}\n",
               num(bonded->analysis.shear_strain, "{:.4g}"), f.fragments, num(f.fit.power_law.D, "{:.3f}"),
               num(f.fit.power_law.D_error, "{:.3f}"), num(f.fit.power_law.x_min, "{:.3g}"),
               f.fit.power_law.n_tail, num(f.fit.D_lsq, "{:.3f}"),
               num(f.fit.lognormal.log_likelihood_ratio, "{:.3g}"), num(f.fit.lognormal.p_value, "{:.2g}"),
               f.breakage.broken_grains, f.breakage.grains, num(f.breakage.splitting_share, "{:.3f}"));
  }
  // --network-level: each level's means over the summary's snapshots (F_c and K+1 over those
  // that percolate at that level).
  const std::size_t levels = run.snapshots.empty() ? 0 : run.snapshots.front().levels.size();
  if (levels > 0)
    fmt::print("Force network by level (means over the summary's snapshots; K+1 in nodes / particles):\n");
  for (std::size_t k = 0; k < levels; ++k) {
    double F_mean = 0, F_c = 0, F_c_rel = 0, kp1 = 0, kp1_particles = 0;
    std::size_t n = 0, spanning = 0;
    for (const auto& r : run.snapshots) {
      if (!r.selected || k >= r.levels.size()) continue;
      const auto& l = r.levels[k];
      ++n;
      F_mean += l.analysis.forces.F_mean;
      if (!l.analysis.sweep.percolates()) continue;
      ++spanning;
      F_c += l.analysis.sweep.F_c;
      F_c_rel += l.analysis.sweep.F_c / l.analysis.forces.F_max;
      kp1 += double(l.analysis.sweep.K_plus_1());
      kp1_particles += double(l.K_plus_1_particles);
    }
    const double s = spanning > 0 ? double(spanning) : NAN;
    fmt::print("  {:<10} F_mean {} N   F_c {} N   F_c/F_max {}   K+1 {} / {}   ({} of {} percolate)\n",
               network_level_name(run.snapshots.front().levels[k].level), num(n ? F_mean / double(n) : NAN),
               num(F_c / s), num(F_c_rel / s, "{:.3f}"), num(kp1 / s, "{:.1f}"), num(kp1_particles / s, "{:.1f}"),
               spanning, n);
  }
  if (const auto& f = run.fracture_events) {
    fmt::print("Fracture events: {} breaks in {} events (within {} steps and {} m), {} of them split a "
               "fragment{}", f->breaks, f->events, f->max_gap_steps, num(f->max_distance_m, "{:.3g}"),
               f->splitting_events,
               f->unplaced_events ? fmt::format(" ({} after the last snapshot: not known)", f->unplaced_events) : "");
    if (f->friction.events > 0)
      fmt::print("; {} of {} in shear during falling friction against {} of the intervals by chance "
                 "(binomial p = {})", f->friction.in_drops, f->friction.events,
                 num(f->friction.drop_share, "{:.3f}"), num(f->friction.binomial_p, "{:.2g}"));
    fmt::print("\n");
    if (f->has_series) {
      fmt::print("The network around each split (analysis_series.csv: the sample before -> after; sign test p):\n");
      for (const auto& c : f->network_changes)
        fmt::print("  {:<26} rises {:>4}  falls {:>4} of {:>4} events  p = {:<9}  mean {} -> {}\n", c.metric,
                   c.rises, c.falls, c.events, num(c.sign_test_p, "{:.2g}"), num(c.mean_before),
                   num(c.mean_after));
    }
  }
  if (written)
    fmt::print("Wrote {}/analysis/ (per_snapshot.csv, snapshots.jsonl, network/, summary_table2.csv/.md, "
               "correlations.csv, friction_drops.csv{}{}{})\n", written->string(),
               bonded != run.snapshots.rend() ? ", fragments.csv, fragments/" : "",
               !run.fracture_events             ? ""
               : run.fracture_events->has_series ? ", fracture_events.csv, fracture_summary.csv, "
                                                    "fracture_networks.csv, fracture_network_change.csv"
                                                  : ", fracture_events.csv, fracture_summary.csv",
               levels > 0 ? ", network_levels.csv" : "");
  else
    fmt::print("No files written (-o DIR writes DIR/snapshots/ and DIR/analysis/).\n");
}

void analyze_run_folder(const AnalyzeArgs& args, const AnalysisOptions& analysis) {
  const fs::path run_dir = args.paths.front();
  print_run(analyze_run(run_dir, run_options(args, analysis)), args, run_dir);
}

// The "run" of Table 2: the -o folder's name, as analyze_run names a run folder; else the format.
std::string run_name_of(const ForeignInput& in, const std::optional<fs::path>& out) {
  if (!out) return foreign_format_name(in.format);
  const fs::path absolute = fs::absolute(*out).lexically_normal();
  return (absolute.has_filename() ? absolute : absolute.parent_path()).filename().string();
}

// Another code's dumps: each snapshot is analysed as it is read (a batch per thread in
// memory), joined with the friction of --plate-forces; with -o the run folder that
// `gouge convert` would write is written as well, and its analysis/.
void analyze_foreign(const AnalyzeArgs& args, const AnalysisOptions& analysis) {
  if (!args.paths.empty())
    throw UsageError(fmt::format("'{}': with --format the files come from --contacts and --particles; "
                                 "give no run folder or snapshot path", args.paths.front()));
  ForeignInput in = foreign_input_of_command_line(args.foreign);
  RunOptions options = run_options(args, analysis);
  // Breakable grains: the breaks arrive before the first snapshot (ForeignInput::on_bond_breaks)
  // and give the grain of particles whose bonds all broke, as bond_breaks.h5 does for a gouge run.
  auto break_grains = std::make_shared<analysis::BreakGrains>();
  options.fragments.breaks = break_grains;
  bool progress_shown = false;  // the progress line is ended before the summary or an error
  if (options.progress)
    options.progress = [&progress_shown, show = options.progress](std::size_t done, std::size_t total) {
      progress_shown = true;
      show(done, total);
    };
  const auto end_progress_line = [&] {
    if (progress_shown) std::cerr << "\n";
    progress_shown = false;
  };
  const std::vector<gouge::TimeseriesRow> series = read_plate_forces(args.foreign);
  // The friction is joined through the very timeseries.csv text `gouge convert` writes, so
  // that the two ways give the same numbers.
  const std::string timeseries_csv = series.empty() ? "" : readers::timeseries_csv_text(series);
  std::optional<analysis::FrictionSeries> timeseries;
  if (!series.empty()) {
    std::istringstream text(timeseries_csv);
    timeseries = analysis::FrictionSeries::read(text, args.foreign.plate_forces);
  }
  std::optional<fs::path> out, network_dir;
  if (!args.output_dir.empty()) {
    out = args.output_dir;
    fs::create_directories(*out / "snapshots");
    network_dir = *out / "analysis" / "network";
    fs::create_directories(*network_dir);
    if (!series.empty()) write_text_atomically(*out / "timeseries.csv", timeseries_csv);
  }
  in.on_bond_breaks = [&](const std::vector<BondBreakRecord>& breaks) {
    *break_grains = analysis::BreakGrains(breaks);
    if (out) write_foreign_bond_breaks(*out, breaks, in);
  };
  StreamedRunAnalysis stream(timeseries, options, network_dir);
  std::map<std::int64_t, std::string> files_by_step;  // a step twice is two runs mixed up
  InputRowsLedger ledger;
  const auto read_and_analyze = [&](Snapshot&& s, const ForeignSnapshotInfo& info) {
    const fs::path& contact_file = info.contact_file;
    const auto [seen, fresh] = files_by_step.emplace(s.step, contact_file.string());
    if (!fresh)
      throw Error(fmt::format("--contacts: step {} is in both {} and {}: give the contact files of "
                              "one run", s.step, seen->second, contact_file.string()));
    ledger.add(s.step, info);
    join_plate_strain(s, series);
    std::string name = contact_file.string();
    if (out) {
      name = (fs::path("snapshots") / snapshot_file_name(s.step)).string();
      write_snapshot_hdf5(*out / name, s);
    }
    stream.add(std::move(name), std::move(s));
  };
  std::optional<RunAnalysis> analysed;
  try {
    for_each_foreign_snapshot(in, read_and_analyze);
    analysed = stream.finish(run_name_of(in, out));
  } catch (...) {
    end_progress_line();
    throw;
  }
  end_progress_line();
  RunAnalysis& run = *analysed;
  if (run.snapshots.empty()) throw Error("--contacts: the contact files hold no snapshot");
  if (out) {
    write_run_files(*out / "analysis", run, options);
    run.fracture_events = write_fracture_events(*out, options.fracture_events);
    ledger.write(*out);
  }
  if (!args.quiet) ledger.print_summary();
  print_run(run, args, out);
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto args = std::make_shared<AnalyzeArgs>();
  auto* cmd = app.add_subcommand(
      "analyze",
      "Find and measure the strong force networks of snapshots by percolation.\n"
      "  gouge analyze RUN_DIR          analyse RUN_DIR/snapshots/*.h5 joined with timeseries.csv;\n"
      "                                 writes RUN_DIR/analysis/ (docs/analysis-files.md) and prints\n"
      "                                 a summary\n"
      "  gouge analyze SNAPSHOT.h5 ...  analyse single snapshot files and print one line (or --json\n"
      "                                 object) each\n"
      "  gouge analyze --format liggghts --contacts 'dump/contacts_*.dump'\n"
      "                --columns 'id force contactPoint' --particles atoms.dump --plate-types 2\n"
      "                [--plate-forces FILE] [-o DIR]\n"
      "                                 analyse another code's dumps as they are read (the options of\n"
      "                                 gouge convert, docs/readers.md) and print the same summary;\n"
      "                                 with -o DIR also write DIR/snapshots/*.h5 and\n"
      "                                 DIR/timeseries.csv (as gouge convert does) and DIR/analysis/,\n"
      "                                 so that `gouge report DIR` works later");
  // Required, so that `-t 0.9Fc RUN_DIR` leaves RUN_DIR to the paths (CLI11 keeps arguments for
  // required positionals only), unless --format, -o or another single-valued foreign-input option
  // is given: then the files come from --contacts and --particles, or the callback says why not.
  // (Not on --contacts/--particles: trigger_on_parse would keep only their last occurrence.)
  auto* paths = cmd->add_option("paths", args->paths, "a run folder, or one or more snapshot files (.h5)")->required();
  cmd->add_option("--threshold,-t", args->thresholds,
                  "a force threshold at which to label clusters and measure every spanning cluster; "
                  "repeatable. Forms: 0.9Fc (times the percolation threshold F_c), 0.3Fmax (times the "
                  "largest force), 2Fmean (times the mean force), 1.5e-3 or 1.5e-3N (newtons). "
                  "1Fc is always included first. Default: 1Fc 0.95Fc 0.9Fc 0.8Fc 0.7Fc 0.6Fc 0.5Fc");
  cmd->add_option("--force", args->force,
                  "what a contact's force F is: total = |f_n + f_t| (default; the paper's), normal = "
                  "|f_n| (the normal force alone, as in much of the force-chain literature)")
      ->check(CLI::IsMember({"total", "normal"}));
  cmd->add_option("--network-level", args->network_levels,
                  "breakable grains: also measure the force network at this level, repeatable or a "
                  "list: particles (every contact and every intact bond an edge), fragments (each "
                  "fragment a node, the resultant contact force between two fragments an edge), "
                  "contacts (the particles with their contacts only, what the other files hold); "
                  "one row a level and snapshot in analysis/network_levels.csv (docs/analysis.md)")
      ->delimiter(',');
  cmd->add_option("--event-gap-steps", args->fracture_events.max_gap_steps,
                  "breakable grains: two bond breaks at most this many steps apart (and at most "
                  "--event-distance apart) are one fracture event (default 100; docs/analysis.md)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--event-distance", args->fracture_events.max_distance_m,
                  "breakable grains: the largest distance in metres between the midpoints of two "
                  "breaks of one fracture event (default 0: twice the median bond length)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", args->json,
                "print one JSON object per snapshot (the snapshots.jsonl object: F_mean, F_max, F_c, "
                "F_c_rel, K_plus_1, spanning_clusters_at_F_c, n_contacts, n_particles, ...) instead of the table");
  cmd->add_option("--threads", args->threads, "snapshots analysed in parallel (default: all cores; "
                  "the output is the same for any number)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--lags", args->lags,
                  "lags, in snapshots, of the correlations with friction: a range -3:3 (default) or a "
                  "list -2,0,2; lag L pairs the metric of snapshot k with the friction of snapshot k+L");
  cmd->add_option("--min-strain", args->min_strain,
                  "leave snapshots below this shear strain out of the Table-2 summary and the "
                  "correlations (e.g. 0.2 to skip the initial transient; default 0)");
  cmd->add_option("--network-every", args->network_every,
                  "write the 3D-view network file analysis/network/snapshot_<step>.json for every k-th "
                  "snapshot (default 1; 0 writes none)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--network-max-contacts", args->network_max_contacts,
                  "at most this many contacts (the strongest) per network file (default 200000)");
  cmd->add_flag("--quiet,-q", args->quiet, "print nothing but errors (run folders, --format)");
  auto* output = cmd->add_option("-o,--output", args->output_dir,
                  "with --format: the run folder to write: DIR/snapshots/*.h5 (the converted snapshots, "
                  "as gouge convert writes them), DIR/timeseries.csv (with --plate-forces) and "
                  "DIR/analysis/ (docs/analysis-files.md), so that `gouge report DIR` works later. "
                  "Without -o nothing is written");
  const ForeignInputOptionSet foreign = add_foreign_input_options(cmd, args->foreign);
  std::vector<CLI::Option*> without_paths{output};
  for (CLI::Option* o : foreign.all)
    if (o != foreign.contacts && o != foreign.particles) without_paths.push_back(o);
  for (CLI::Option* o : without_paths)
    o->trigger_on_parse()->each([paths](const std::string&) { paths->required(false); });
  cmd->callback([args, foreign] {
    AnalysisOptions options;
    options.force = args->force == "normal" ? ForceMeasure::normal : ForceMeasure::total;
    if (!args->thresholds.empty()) {
      std::vector<ThresholdSpec> specs;
      for (const auto& t : args->thresholds) {
        try {
          specs.push_back(parse_threshold(t));
        } catch (const Error& e) {
          throw UsageError(std::string("--threshold: ") + e.what());
        }
      }
      options.thresholds = with_F_c_first(specs);
    }
    if (foreign.format->count() > 0) {
      analyze_foreign(*args, options);
      return;
    }
    for (const CLI::Option* o : foreign.all)
      if (o->count() > 0)
        throw UsageError(fmt::format("{}: only with --format (which code wrote the files: {}); without "
                                     "--format gouge analyze reads a gouge run folder or snapshot files",
                                     o->get_name(), foreign_format_names()));
    if (!args->output_dir.empty())
      throw UsageError("-o: only with --format; a run folder's analysis goes to RUN_DIR/analysis/");
    if (args->paths.empty())
      throw UsageError("give a run folder, snapshot files (.h5), or another code's dumps with --format "
                       "FORMAT --contacts FILES --particles FILES");
    for (const auto& p : args->paths)  // (here, not a CLI11 check: the options' mistakes come first)
      if (!fs::exists(p)) throw UsageError(p + ": no such run folder or snapshot file");
    if (args->paths.size() == 1 && fs::is_directory(args->paths.front())) {
      analyze_run_folder(*args, options);
    } else {
      for (const auto& p : args->paths)
        if (fs::is_directory(p))
          throw UsageError(p + ": a run folder must be the only path given to gouge analyze");
      parse_lags(args->lags);
      if (!args->network_levels.empty())
        throw UsageError("--network-level: only for a run folder or --format (its numbers go to "
                         "analysis/network_levels.csv), not for single snapshot files");
      analyze_files(*args, options);
    }
  });
}

}  // namespace gouge::cli
