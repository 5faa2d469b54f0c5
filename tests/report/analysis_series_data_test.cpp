// The report's block of the in-run series (report/analysis_series_data): a hand-written
// analysis_series.csv and timeseries.csv, the samples of the shear rows joined by step with the
// time series' strain, counts whole, empty cells null; a run without the file gets null; a file
// without a needed column is an error naming it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/timeseries_table.h"
#include "report/analysis_series_data.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gouge_series_report_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// Three compaction rows, then shear; the strain with more digits than the series' 10.
const char* timeseries =
    "step,time_s,stage,shear_strain,friction\n"
    "200,1e-05,compaction,0,0.5\n"
    "400,2e-05,compaction,0,0.4\n"
    "600,3e-05,shear,0.0012345678901234,0.1\n"
    "800,4e-05,shear,0.0024691357802468,0.2\n"
    "1000,5e-05,shear,0.0037037036703702,0.3\n"
    "1100,5.5e-05,shear,0.0043,0.3\n";  // the run's last row: no sample there

const char* series_header =
    "step,time_s,shear_strain,F_mean,F_max,F_c,F_c_rel,K_plus_1,chain_length,backbone,dangling\n";

TEST(AnalysisSeriesData, ShearSamplesJoinedByStep) {
  const fs::path run = fresh("series");
  write(run / "timeseries.csv", timeseries);
  write(run / "analysis_series.csv", std::string(series_header) +
                                          "200,1e-05,0,1,2,,,,,,\n"
                                          "400,2e-05,0,1,2,,,,,,\n"
                                          "600,3e-05,0.00123456789,1.5,4,1.6,0.4,12,9,10,2\n"
                                          "800,4e-05,0.002469135780,1.5,5,1.5,0.3,30,11,20,10\n"
                                          "1000,5e-05,0.00370370367,1.5,4,,,,,,\n"
                                          "1200,6e-05,0.0049,1.5,4,1.6,0.4,12,9,10,2");  // torn: left out
  const TimeseriesTable ts = read_timeseries_csv(run / "timeseries.csv");
  const nlohmann::json b = analysis_series_block(run, &ts, 12);
  ASSERT_TRUE(b.is_object());
  EXPECT_EQ(b["step"], nlohmann::json::array({600, 800, 1000}));
  EXPECT_EQ(b["every_steps"], 200);
  // The time series' strain, not the series' rounded one.
  EXPECT_DOUBLE_EQ(b["shear_strain"][0].get<double>(), 0.00123456789012);
  EXPECT_DOUBLE_EQ(b["shear_strain"][2].get<double>(), 0.00370370367037);
  EXPECT_EQ(b["k_plus_1"], nlohmann::json::array({12, 30, nullptr}));
  EXPECT_TRUE(b["k_plus_1"][0].is_number_integer());
  EXPECT_EQ(b["chain_length"], nlohmann::json::array({9, 11, nullptr}));
  EXPECT_EQ(b["backbone"], nlohmann::json::array({10, 20, nullptr}));
  EXPECT_DOUBLE_EQ(b["f_c_rel"][1].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(b["f_c_n"][0].get<double>(), 1.6);
  EXPECT_DOUBLE_EQ(b["f_max_n"][1].get<double>(), 5.0);
  EXPECT_TRUE(b["f_c_rel"][2].is_null());
  // Rounded to the report's digits.
  const nlohmann::json coarse = analysis_series_block(run, &ts, 3);
  EXPECT_DOUBLE_EQ(coarse["shear_strain"][0].get<double>(), 0.00123);
}

TEST(AnalysisSeriesData, WithoutATimeseriesEverySampleWithItsOwnStrain) {
  const fs::path run = fresh("alone");
  write(run / "analysis_series.csv", std::string(series_header) + "600,3e-05,0.5,1,2,1,0.5,3,3,3,0\n"
                                                                    "1600,8e-05,0.75,1,2,1,0.5,4,3,3,1\n");
  const nlohmann::json b = analysis_series_block(run, nullptr, 6);
  EXPECT_EQ(b["step"], nlohmann::json::array({600, 1600}));
  EXPECT_EQ(b["shear_strain"], nlohmann::json::array({0.5, 0.75}));
  EXPECT_EQ(b["every_steps"], 1000);
}

TEST(AnalysisSeriesData, NoFileIsNullAndAMissingColumnIsNamed) {
  const fs::path run = fresh("none");
  EXPECT_TRUE(analysis_series_block(run, nullptr, 6).is_null());
  write(run / "analysis_series.csv", "step,time_s,shear_strain,F_c\n600,3e-05,0.5,1\n");
  try {
    analysis_series_block(run, nullptr, 6);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("analysis_series.csv:1: no column 'K_plus_1'"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gouge
