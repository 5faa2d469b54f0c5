#include "campaign/campaign_tables.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "core/atomic_file.h"
#include "model/psd.h"

namespace gouge::campaign {

namespace {

const char* psd_name(PsdKind k) {
  switch (k) {
    case PsdKind::gaussian: return "gaussian";
    case PsdKind::power_law: return "power_law";
    case PsdKind::file: return "file";
  }
  return "";
}

std::string paper_text(const PaperRow* p, const char* column) { return p ? p->text(column) : ""; }

double paper_number(const PaperRow* p, const char* column) {
  if (!p) return NAN;
  const auto v = p->number(column);
  return v ? *v : NAN;
}

double mean_diameter_m(const RunOutcome& o) { return o.config ? psd_mean_diameter(o.config->psd) : NAN; }

double sigma_pa(const RunOutcome& o) { return o.config ? o.config->loading.normal_stress_pa : NAN; }

std::vector<std::string> table1_row(const RunOutcome& o, const PaperRow* p) {
  std::string psd, std_um, fractal, range;
  double d = NAN, inertial = NAN, lx = NAN, ly = NAN, grains = NAN, target = NAN;
  if (o.config) {
    const auto& c = *o.config;
    psd = psd_name(c.psd.kind);
    d = psd_mean_diameter(c.psd);
    if (c.psd.kind == PsdKind::gaussian) std_um = cell(c.psd.std_diameter_m * 1e6);
    if (c.psd.kind == PsdKind::power_law) fractal = cell(c.psd.fractal_dimension);
    range = fmt::format("{:.4g}-{:.4g}", psd_min_diameter(c.psd) * 1e6, psd_max_diameter(c.psd) * 1e6);
    if (c.loading.shear_velocity_m_per_s <= 0) inertial = c.loading.inertial_number;
    lx = c.cell.length_x_diameters;
    ly = c.cell.width_y_diameters;
    grains = double(c.cell.particles);
    target = c.run.shear_strain;
  }
  const FrictionStatistics f = o.friction.value_or(FrictionStatistics{});
  return {o.run.name, o.run.paper_row, o.state.state, psd, cell(d * 1e6), std_um, fractal, range,
          cell(sigma_pa(o) * 1e-6), cell(inertial), cell(f.inertial_number_mean),
          paper_text(p, "shear_rate"), cell(grains), cell(lx), cell(ly),
          cell(f.thickness_at_shear_start_m / d), cell(target), cell(f.last_strain), cell(f.mean),
          cell(f.std), cell(f.samples), paper_text(p, "friction_mean"), paper_text(p, "friction_std")};
}

std::vector<std::string> table2_row(const RunOutcome& o, const PaperRow* p) {
  const analysis::Table2Row t = o.table2.value_or(analysis::Table2Row{});
  const double d = mean_diameter_m(o);
  const double paper_Fc = paper_number(p, "Fc_abs_mean"), paper_Fmean = paper_number(p, "F_mean");
  const double paper_Fmax = paper_number(p, "F_max");
  return {o.run.name, o.run.paper_row, o.state.state,
          o.table2 ? cell(t.snapshots) : "", cell(t.step_increment), cell(o.strain_increment),
          cell(t.F_mean), cell(t.F_max), cell(t.Fc_abs_mean), cell(t.Fc_abs_std), cell(t.Fc_rel_mean),
          cell(t.Fc_rel_std), cell(t.Kp1_mean), cell(t.Kp1_std),
          o.table2 ? cell(t.non_percolating) : "", cell(t.Fc_abs_mean / t.F_mean),
          cell(t.F_max / t.F_mean), cell(t.F_mean / (sigma_pa(o) * d * d)),
          paper_text(p, "snapshots"), paper_text(p, "t_inc_steps"), paper_text(p, "F_mean"),
          paper_text(p, "F_max"), paper_text(p, "Fc_abs_mean"), paper_text(p, "Fc_abs_std"),
          paper_text(p, "Fc_rel_mean"), paper_text(p, "Fc_rel_std"), paper_text(p, "Kp1_mean"),
          paper_text(p, "Kp1_std"), cell(paper_Fc / paper_Fmean), cell(paper_Fmax / paper_Fmean)};
}

std::vector<std::string> statements_row(const RunOutcome& o) {
  const StatementMeasures m = o.statements.value_or(StatementMeasures{});
  const auto count = [&](std::size_t n) { return o.statements ? std::to_string(n) : std::string(); };
  std::vector<std::string> row{o.run.name, o.run.paper_row, o.state.state,
                               o.config ? psd_name(o.config->psd.kind) : "",
                               cell(mean_diameter_m(o) * 1e6), cell(sigma_pa(o) * 1e-6),
                               o.config && o.config->loading.shear_velocity_m_per_s <= 0
                                   ? cell(o.config->loading.inertial_number)
                                   : "",
                               count(m.snapshots), count(m.percolating), count(m.fc_above_f_mean),
                               cell(m.fc_over_f_mean), cell(m.at_fc.linearity),
                               cell(m.at_fc.planarity), cell(m.below_fc.linearity),
                               cell(m.below_fc.planarity), cell(m.spanning_below_fc_mean),
                               cell(m.several_spanning_below_fc)};
  for (const auto* c : {&m.fc_level, &m.fc_rel_level, &m.kp1_level}) {
    row.push_back(cell(c->r));
    row.push_back(cell(c->p_value));
  }
  for (const char* metric : {"F_c", "F_c_rel", "K_plus_1"}) {
    const analysis::FrictionDropResponse* d = nullptr;
    for (const auto& x : m.drops)
      if (x.metric == metric) d = &x;
    row.push_back(d ? std::to_string(d->drops) : "");
    row.push_back(d ? std::to_string(d->rises) : "");
    row.push_back(d ? std::to_string(d->falls) : "");
    row.push_back(d ? cell(d->sign_test_p) : "");
    row.push_back(d ? cell(d->increments.r) : "");
    row.push_back(d ? cell(d->increments.p_value) : "");
  }
  return row;
}

// Figs S1 / S2: the paper's rows marked figs_s1_s2; without the paper's tables, every
// gaussian run at I = 1e-3.
bool in_figs_s(const RunOutcome& o, const PaperRow* p, bool have_paper) {
  if (have_paper) return p && p->text("figs_s1_s2") == "1";
  return o.config && o.config->psd.kind == PsdKind::gaussian &&
         o.config->loading.shear_velocity_m_per_s <= 0 &&
         std::abs(o.config->loading.inertial_number - 1e-3) < 1e-12;
}

}  // namespace

CampaignTables campaign_tables(const std::vector<RunOutcome>& runs, const PaperTables* paper,
                               double steady_state_strain) {
  (void)steady_state_strain;
  CampaignTables t;
  t.table1.columns = {"run", "paper_row", "state", "psd", "diameter_um", "diameter_std_um",
                      "fractal_dimension", "diameter_range_um", "sigma_n_mpa", "inertial_number",
                      "inertial_number_measured", "paper_shear_rate", "grains", "box_x_d",
                      "box_y_d", "thickness_d", "shear_strain_target", "shear_strain_reached",
                      "friction_mean", "friction_std", "friction_samples", "paper_friction_mean",
                      "paper_friction_std"};
  t.table2.columns = {"run", "paper_row", "state", "snapshots", "step_increment",
                      "strain_increment", "F_mean_n", "F_max_n", "Fc_abs_mean_n", "Fc_abs_std_n",
                      "Fc_rel_mean", "Fc_rel_std", "Kp1_mean", "Kp1_std", "non_percolating",
                      "Fc_over_F_mean", "F_max_over_F_mean", "F_mean_over_sigma_d2",
                      "paper_snapshots", "paper_t_inc_steps", "paper_F_mean", "paper_F_max",
                      "paper_Fc_abs_mean", "paper_Fc_abs_std", "paper_Fc_rel_mean",
                      "paper_Fc_rel_std", "paper_Kp1_mean", "paper_Kp1_std",
                      "paper_Fc_over_F_mean", "paper_F_max_over_F_mean"};
  t.figs_s1_s2.columns = {"diameter_um", "sigma_n_mpa", "run", "paper_row", "Kp1_mean", "Kp1_std",
                          "Fc_abs_mean_n", "Fc_abs_std_n", "F_mean_n", "F_max_n",
                          "paper_Kp1_mean", "paper_Kp1_std", "paper_Fc_abs_mean",
                          "paper_Fc_abs_std", "paper_F_mean", "paper_F_max"};
  t.figs_7_8.columns = {"run", "paper_row", "psd", "shear_strain", "Fc_rel", "Kp1",
                        "paper_Fc_rel_strain1"};
  t.statements.columns = {"run", "paper_row", "state", "psd", "diameter_um", "sigma_n_mpa",
                          "inertial_number", "snapshots", "percolating", "Fc_above_F_mean",
                          "Fc_over_F_mean", "kp1_linearity", "kp1_planarity",
                          "below_fc_linearity", "below_fc_planarity", "spanning_below_fc_mean",
                          "several_spanning_below_fc", "Fc_friction_r", "Fc_friction_p",
                          "Fc_rel_friction_r", "Fc_rel_friction_p", "Kp1_friction_r",
                          "Kp1_friction_p"};
  for (const char* metric : {"Fc", "Fc_rel", "Kp1"})
    for (const char* what : {"drops", "rises", "falls", "sign_p", "increments_r", "increments_p"})
      t.statements.columns.push_back(fmt::format("{}_{}", metric, what));
  std::vector<std::pair<std::pair<double, double>, std::vector<std::string>>> s_rows;
  for (const auto& o : runs) {
    const PaperRow* p = paper ? paper->find(o.run.paper_row) : nullptr;
    t.table1.rows.push_back(table1_row(o, p));
    t.table2.rows.push_back(table2_row(o, p));
    t.statements.rows.push_back(statements_row(o));
    if (in_figs_s(o, p, paper != nullptr)) {
      const analysis::Table2Row r = o.table2.value_or(analysis::Table2Row{});
      const double d_um = mean_diameter_m(o) * 1e6, s_mpa = sigma_pa(o) * 1e-6;
      s_rows.push_back({{d_um, s_mpa},
                        {cell(d_um), cell(s_mpa), o.run.name, o.run.paper_row, cell(r.Kp1_mean),
                         cell(r.Kp1_std), cell(r.Fc_abs_mean), cell(r.Fc_abs_std), cell(r.F_mean),
                         cell(r.F_max), paper_text(p, "Kp1_mean"), paper_text(p, "Kp1_std"),
                         paper_text(p, "Fc_abs_mean"), paper_text(p, "Fc_abs_std"),
                         paper_text(p, "F_mean"), paper_text(p, "F_max")}});
    }
    if (p && !p->text("Fc_rel_strain1").empty()) {
      const LastSnapshot l = o.last_snapshot.value_or(LastSnapshot{});
      std::vector<std::string> row{o.run.name, o.run.paper_row,
                                   o.config ? psd_name(o.config->psd.kind) : "",
                                   cell(l.shear_strain), cell(l.F_c_rel), cell(l.K_plus_1),
                                   p->text("Fc_rel_strain1")};
      for (const auto& [name, count] : l.spanning_clusters) {
        const std::string column = "spanning_clusters_" + name;
        auto it = std::find(t.figs_7_8.columns.begin(), t.figs_7_8.columns.end(), column);
        if (it == t.figs_7_8.columns.end()) {
          t.figs_7_8.columns.push_back(column);
          for (auto& earlier : t.figs_7_8.rows) earlier.push_back("");
          it = t.figs_7_8.columns.end() - 1;
        }
        const std::size_t k = std::size_t(it - t.figs_7_8.columns.begin());
        if (row.size() <= k) row.resize(t.figs_7_8.columns.size());
        row[k] = std::to_string(count);
      }
      row.resize(t.figs_7_8.columns.size());
      t.figs_7_8.rows.push_back(std::move(row));
    }
  }
  std::stable_sort(s_rows.begin(), s_rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& r : s_rows) t.figs_s1_s2.rows.push_back(std::move(r.second));
  return t;
}

void write_campaign_tables(const std::filesystem::path& out, const CampaignTables& t,
                           double steady_state_strain) {
  const std::string forces_note =
      "Forces in N (F_mean, F_max, F_c); the paper's are in its own units (about 1000 times "
      "smaller in number, see docs/physics-check.md): compare the ratios F_c/F_mean, "
      "F_max/F_mean, F_c/F_max and K+1. `paper_*` columns are transcribed from the preprint "
      "(examples/paper_tables.csv).";
  const auto write = [&](const std::string& stem, const TextTable& table, const std::string& title,
                         const std::string& note) {
    write_text_atomically(out / (stem + ".csv"), table.csv());
    write_text_atomically(out / (stem + ".md"), table.markdown(title, note));
  };
  write("table1", t.table1, "Table 1. Simulations and conditions",
        fmt::format("Friction: mean and sample standard deviation of timeseries.csv rows in the "
                    "shear stage at shear strain >= {} (the paper: after 50000 time steps). "
                    "The paper's shear rate 0.0005 is I = 1e-3; its other rates scale I "
                    "(0.00005 -> 1e-4, 0.005 -> 1e-2, 0.05 -> 1e-1). thickness_d: layer "
                    "thickness when shear began, in mean diameters.",
                    steady_state_strain));
  write("table2", t.table2, "Table 2. Percolation measures",
        "Over the run's snapshots (all of its shear-stage snapshots; `gouge analyze`). " + forces_note);
  write("figs_s1_s2", t.figs_s1_s2,
        "Figs S1 and S2: K+1, F_c, F_mean and F_max against normal stress", forces_note);
  write("figs_7_8", t.figs_7_8, "Figs 7 and 8: the gaussian / power-law pair at strain 1",
        "F_c/F_max and K+1 of each run's last snapshot (shear strain 1), and the number of "
        "distinct spanning clusters at each named threshold below F_c.");
  write("statements", t.statements, "The paper's statements, run by run",
        "Over the same snapshots as Table 2. Fc_above_F_mean: percolating snapshots with F_c > "
        "F_mean. kp1_*: shape (gyration tensor, analysis.md) of the K+1 cluster; below_fc_*: of "
        "the largest spanning cluster at 0.9 F_c; spanning_below_fc_mean: distinct spanning "
        "clusters at 0.9 F_c, several_spanning_below_fc: fraction of snapshots with more than "
        "one. *_friction_r, _p: Pearson correlation with friction at lag 0. *_drops, rises, falls, "
        "sign_p: over consecutive snapshots with friction falling, how often the measure rose / "
        "fell, two-sided sign test; *_increments_r, _p: Pearson of the increments "
        "(friction_drops.csv, analysis-files.md).");
}

}  // namespace gouge::campaign
