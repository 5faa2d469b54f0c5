// The report's block of a run of breakable grains (report/breakage_data): a hand-made analysis
// folder's fragments.csv, fragment tables and network levels come through as written; a run
// without them gets null.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "report/breakage_data.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gouge_breakage_report_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "analysis" / "fragments");
  return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* fragments_header =
    "step,time_s,shear_strain,gouge_particles,intact_bonds,fragments,largest_fragment_particles,"
    "largest_fragment_mass_fraction,D,D_error,x_min_m,n_tail,ks_distance,D_lsq,lognormal_mu,"
    "lognormal_sigma,loglik_ratio,vuong_z,vuong_p,grains,broken_grains,splitting_grains,"
    "abrasion_grains,splitting_share,splitting_area_share,file\n";

std::string fragments_row(int step, double strain, int fragments, const std::string& D) {
  return std::to_string(step) + ",0," + std::to_string(strain) + ",100,50," + std::to_string(fragments) +
         ",20,0.2," + D + ",0.1,6e-05,12,0.05,2.2,0,0,0,0,0,10,3,2,1,0.6667,,snapshots/snapshot_" +
         std::string(12 - std::to_string(step).size(), '0') + std::to_string(step) + ".h5\n";
}

TEST(BreakageData, FragmentsSizesAndLevelsAsWritten) {
  const fs::path run = fresh("bonded");
  std::string fr = fragments_header;
  for (int k = 0; k < 6; ++k) fr += fragments_row(1000 * (k + 1), 0.02 * k, 10 + k, k == 0 ? "" : "2.5");
  write(run / "analysis" / "fragments.csv", fr);
  // Tables for all but the fifth snapshot.
  for (int k = 0; k < 6; ++k) {
    if (k == 4) continue;
    std::string t = "rank,particles,volume_m3,diameter_m,mass_fraction_finer\n";
    for (int r = 0; r < 3; ++r) t += std::to_string(r + 1) + ",1,1,0.000" + std::to_string(3 - r) + "5,0\n";
    const std::string step = std::to_string(1000 * (k + 1));
    write(run / "analysis" / "fragments" / ("snapshot_" + std::string(12 - step.size(), '0') + step + ".csv"), t);
  }
  AnalysisResults analysis;
  analysis.snapshots.push_back({{"step", 1000}, {"shear_strain", 0.0},
                                {"network_levels", {{{"level", "contacts"}, {"F_c", 2.0}, {"F_c_rel", 0.5},
                                                     {"K_plus_1", 7}, {"K_plus_1_particles", 7}},
                                                    {{"level", "fragments"}, {"F_c", nullptr}, {"F_c_rel", nullptr},
                                                     {"K_plus_1", nullptr}, {"K_plus_1_particles", nullptr}}}}});
  const nlohmann::json b = breakage_block(run, analysis, 6);
  ASSERT_TRUE(b.is_object());
  const auto& f = b.at("fragments");
  ASSERT_EQ(f.at("shear_strain").size(), 6u);
  EXPECT_EQ(f["fragments"][3], 13);
  EXPECT_TRUE(f["D"][0].is_null());  // an empty cell
  EXPECT_DOUBLE_EQ(f["D"][1].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(f["splitting_share"][2].get<double>(), 0.6667);
  // Four of the five snapshots with a table, spread from the first to the last: 1, 2, 4, 6.
  const auto& sizes = b.at("sizes");
  ASSERT_EQ(sizes.size(), 4u);
  EXPECT_EQ(sizes[0]["step"], 1000);
  EXPECT_EQ(sizes[1]["step"], 2000);
  EXPECT_EQ(sizes[2]["step"], 4000);
  EXPECT_EQ(sizes[3]["step"], 6000);
  ASSERT_EQ(sizes[1]["diameter_um"].size(), 3u);
  EXPECT_DOUBLE_EQ(sizes[1]["diameter_um"][0].get<double>(), 350.0);
  EXPECT_DOUBLE_EQ(sizes[1]["x_min_um"].get<double>(), 60.0);
  EXPECT_EQ(sizes[1]["n_tail"], 12);
  const auto& levels = b.at("levels");
  EXPECT_DOUBLE_EQ(levels["contacts"]["F_c_rel"][0].get<double>(), 0.5);
  EXPECT_EQ(levels["contacts"]["K_plus_1_particles"][0], 7);
  EXPECT_TRUE(levels["fragments"]["F_c"][0].is_null());
}

TEST(BreakageData, RunWithoutBondsGetsNull) {
  const fs::path run = fresh("plain");
  EXPECT_TRUE(breakage_block(run, AnalysisResults{}, 6).is_null());
}

TEST(BreakageData, AFragmentsCsvWithoutItsColumnsIsAnError) {
  const fs::path run = fresh("bad");
  write(run / "analysis" / "fragments.csv", "step,shear_strain\n1000,0\n");
  try {
    breakage_block(run, AnalysisResults{}, 6);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fragments.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gouge
