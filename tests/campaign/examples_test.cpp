// The example configurations and campaign files (examples/) parse with the real parsers, say
// what they scale, fit the time budget, have the paper's snapshot schedule, and together cover
// every simulation of the paper's tables (examples/paper_tables.csv).
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "io/config_toml.h"
#include "model/psd.h"
#include "physics/material.h"

namespace fs = std::filesystem;

namespace {

const fs::path examples = fs::path(GOUGE_SOURCE_DIR) / "examples";

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> run_configs() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(examples))
    if (e.path().extension() == ".toml" && e.path().stem().string().rfind("campaign", 0) != 0)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Shear steps per unit strain, as the engine derives them: H / (V dt) with V from I.
double shear_steps_per_strain(const gouge::SimulationConfig& c) {
  const double d = gouge::psd_mean_diameter(c.psd);
  const double r_min = 0.5 * gouge::psd_min_diameter(c.psd);
  const double dt = c.run.timestep_s > 0
                        ? c.run.timestep_s
                        : c.run.timestep_safety * gouge::physics::rayleigh_time_s(
                                                      r_min, c.material.density_kg_m3,
                                                      c.material.shear_modulus_pa, c.material.poisson_ratio);
  return d * std::sqrt(c.material.density_kg_m3 / c.loading.normal_stress_pa) / (c.loading.inertial_number * dt);
}

// Snapshots the engine writes in shear: every k-th step (k = snapshot_every_steps) or every
// snapshot_every_strain of strain, at strain >= snapshot_from_strain before the end, plus one
// at the end.
int snapshot_count(const gouge::SimulationConfig& c) {
  const double strain_per_snapshot =
      c.output.snapshot_every_strain > 0
          ? c.output.snapshot_every_strain
          : double(c.output.snapshot_every_steps) / shear_steps_per_strain(c);
  int n = 1;
  for (int k = 1; k * strain_per_snapshot < c.run.shear_strain; ++k)
    if (k * strain_per_snapshot >= c.output.snapshot_from_strain) ++n;
  return n;
}

struct CampaignEntry {
  std::string name, paper;
  fs::path config;
  std::vector<std::string> overrides;
};

std::vector<CampaignEntry> campaign_entries(const fs::path& file) {
  const toml::table root = toml::parse_file(file.string());
  std::vector<CampaignEntry> out;
  for (const auto& node : *root["run"].as_array()) {
    const auto& t = *node.as_table();
    CampaignEntry e;
    e.name = t["name"].value_or(std::string());
    e.paper = t["paper"].value_or(e.name);
    e.config = file.parent_path() / t["config"].value_or(std::string());
    if (const auto* set = t["set"].as_array())
      for (const auto& s : *set) e.overrides.push_back(s.value_or(std::string()));
    out.push_back(e);
  }
  return out;
}

}  // namespace

TEST(Examples, EveryConfigurationParsesAndSaysWhatItScales) {
  const auto files = run_configs();
  ASSERT_GE(files.size(), 16u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    EXPECT_NO_THROW((void)gouge::parse_config_toml(f));
    const std::string text = text_of(f);
    EXPECT_NE(text.find("what is scaled and why"), std::string::npos);
    EXPECT_NE(text.find("snapshots:"), std::string::npos);
    EXPECT_NE(text.find("cost:"), std::string::npos);
  }
}

TEST(Examples, TheTablesMicroParameters) {
  for (const auto& f : run_configs()) {
    SCOPED_TRACE(f.string());
    const auto c = gouge::parse_config_toml(f);
    EXPECT_EQ(c.material.friction, 0.5);
    EXPECT_EQ(c.material.poisson_ratio, 0.25);
    EXPECT_EQ(c.material.shear_modulus_pa, 22e9);
    const double s = c.loading.normal_stress_pa;
    EXPECT_TRUE(s == 5e6 || s == 15e6 || s == 30e6) << s;
    if (c.psd.kind == gouge::PsdKind::power_law) {
      EXPECT_EQ(c.psd.fractal_dimension, 2.6);
    }
  }
}

// About 10 minutes on one quiet core at 1e7 particle-steps/s, shear stage only (compaction adds
// 10-30 %): particles (with the plates' roughly 2 Lx Ly / d^2) x shear steps.
TEST(Examples, EachFitsTheTimeBudgetToStrainOne) {
  for (const auto& f : run_configs()) {
    SCOPED_TRACE(f.string());
    const auto c = gouge::parse_config_toml(f);
    const double plates = 2.0 * c.cell.length_x_diameters * c.cell.width_y_diameters;
    const double shear_steps = shear_steps_per_strain(c) * std::min(1.0, c.run.shear_strain);
    const double per_strain_one = (double(c.cell.particles) + plates) * shear_steps;
    EXPECT_LT(per_strain_one, 6.0e9) << "particle-steps to strain 1";
    // The L runs go further; at most 4 strain, still within 10 minutes at base rate.
    EXPECT_LE(c.run.shear_strain, 4.0);
    EXPECT_LT((double(c.cell.particles) + plates) * shear_steps_per_strain(c) * c.run.shear_strain, 6.0e9);
  }
}

// The paper's schedule: 10 snapshots (every 50K steps), 13 (om015L, every 100K), 40 (the other L
// runs), 50 or 30 (the c* rows, every 1K steps over strain 0.66-0.8).
TEST(Examples, SnapshotSchedulesOfThePaper) {
  std::map<std::string, int> expected{{"om015L", 13}, {"om016L", 40}, {"om017L", 40}};
  for (const auto& f : run_configs()) {
    SCOPED_TRACE(f.string());
    const auto c = gouge::parse_config_toml(f);
    const std::string name = f.stem().string();
    EXPECT_EQ(snapshot_count(c), expected.count(name) ? expected[name] : 10);
    // The breakable-grain examples are no run of the paper's: they keep the intact layer at the
    // end of compaction, the state their fragments and breaks are measured from.
    if (name.rfind("breakable_", 0) != 0) EXPECT_FALSE(c.output.snapshot_after_compaction);
  }
  for (const auto& e : campaign_entries(examples / "campaign.toml")) {
    if (e.paper.find('*') == std::string::npos) continue;
    SCOPED_TRACE(e.name);
    const auto c = gouge::parse_config_toml(e.config, e.overrides);
    const int n = snapshot_count(c);
    const int want = e.paper == "om017c_0.00005*" ? 30 : 50;
    EXPECT_NEAR(n, want, 1);
  }
}

TEST(Examples, CampaignFilesReferToParsableConfigurations) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(examples))
    if (e.path().extension() == ".toml" && e.path().stem().string().rfind("campaign", 0) == 0)
      files.push_back(e.path());
  EXPECT_GE(files.size(), 4u);  // campaign, campaign_quick, campaign_contact_law, campaign_rate
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const auto entries = campaign_entries(file);
    EXPECT_FALSE(entries.empty());
    std::set<std::string> names;
    for (const auto& e : entries) {
      SCOPED_TRACE(e.name);
      EXPECT_TRUE(names.insert(e.name).second);
      EXPECT_NO_THROW((void)gouge::parse_config_toml(e.config, e.overrides));
    }
  }
}

TEST(Examples, CampaignCoversEveryRowOfThePapersTables) {
  std::ifstream in(examples / "paper_tables.csv");
  std::string line;
  std::getline(in, line);
  std::set<std::string> rows;
  while (std::getline(in, line))
    if (!line.empty()) rows.insert(line.substr(0, line.find(',')));
  ASSERT_GE(rows.size(), 20u);
  std::set<std::string> covered;
  for (const auto& e : campaign_entries(examples / "campaign.toml")) {
    EXPECT_TRUE(rows.count(e.paper)) << e.name << " stands for " << e.paper << ", not in paper_tables.csv";
    covered.insert(e.paper);
  }
  for (const auto& r : rows) EXPECT_TRUE(covered.count(r)) << r << " has no run in campaign.toml";
}

// examples/comparisons/: cells made to match another code's run (not rows of the paper's
// tables). They parse, and the ESyS-Particle one has exactly that run's 4125 grain diameters.
TEST(Examples, ComparisonConfigurationsParse) {
  std::size_t count = 0;
  for (const auto& e : fs::directory_iterator(examples / "comparisons")) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().string());
    ++count;
    const gouge::SimulationConfig c = gouge::parse_config_toml(e.path());
    if (e.path().stem() == "esys_om015_like") {
      EXPECT_EQ(c.cell.particles, 4125);
      EXPECT_EQ(c.contact.model, gouge::ContactModel::linear);
      // Lx = 12 mm and Ly = 5 mm in mean diameters of the file (504.14 um).
      EXPECT_NEAR(c.cell.length_x_diameters * gouge::psd_mean_diameter(c.psd), 0.012, 1e-7);
      EXPECT_NEAR(c.cell.width_y_diameters * gouge::psd_mean_diameter(c.psd), 0.005, 1e-7);
    }
  }
  EXPECT_GE(count, 1u);
}
