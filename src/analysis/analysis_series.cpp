#include "analysis/analysis_series.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "analysis/csv_cell.h"
#include "analysis/snapshot_measures.h"
#include "core/atomic_file.h"
#include "core/crc32.h"
#include "core/error.h"

namespace gouge::analysis {

namespace fs = std::filesystem;

std::string analysis_series_header(const AnalysisOptions& options) {
  std::string h = "step,time_s,shear_strain";
  for (const auto& name : snapshot_measure_names(options)) h += "," + name;
  return h + "\n";
}

AnalysisSeriesWriter::AnalysisSeriesWriter(const fs::path& path, const TimeseriesMark& mark)
    : m_out(path, OutputFile::Mode::append), m_mark(mark) {}

namespace {

TimeseriesMark mark_of(const std::string& text, std::int64_t last_row_at) {
  return {static_cast<std::int64_t>(text.size()), crc32_of(text.data(), text.size()), last_row_at};
}

}  // namespace

AnalysisSeriesWriter AnalysisSeriesWriter::create(const fs::path& path, const AnalysisOptions& options) {
  const std::string header = analysis_series_header(options);
  write_text_atomically(path, header);
  return AnalysisSeriesWriter(path, mark_of(header, -1));
}

AnalysisSeriesWriter AnalysisSeriesWriter::resume(const fs::path& path, const TimeseriesMark& mark,
                                                  std::int64_t keep_up_to_step, const AnalysisOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (mark.bytes < 0) return create(path, options);
    throw Error(path.string() + ": missing, but the run had written it up to its checkpoint: restore it, or "
                "start the run again");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (mark.bytes >= 0) {
    const auto marked = static_cast<std::size_t>(mark.bytes);
    if (text.size() < marked)
      throw Error(fmt::format("{}: {} bytes, but the run had written {} by its checkpoint: rows are missing (the "
                              "file was cut or edited). Restore it, or start the run again",
                              path.string(), text.size(), marked));
    if (crc32_of(text.data(), marked) != mark.crc32)
      throw Error(fmt::format("{}: its rows up to the checkpoint differ from those the run wrote (the file was "
                              "edited or damaged). Restore it, or start the run again",
                              path.string()));
    write_text_atomically(path, text.substr(0, marked));
    return AnalysisSeriesWriter(path, mark);
  }
  const std::string header = analysis_series_header(options);
  if (!text.starts_with(header))
    throw Error(path.string() + ":1: not the header this version writes (" +
                header.substr(0, header.size() - 1) + "): move the file away to start the series again");
  std::string kept = header;
  std::int64_t last_row_at = -1;
  std::size_t at = header.size();
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) break;  // a torn last line
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    std::int64_t step = 0;
    try {
      step = std::stoll(line.substr(0, line.find(',')));
    } catch (const std::exception&) {
      throw Error(fmt::format("{}: a row whose step is not a number: '{}'", path.string(), line));
    }
    if (step > keep_up_to_step) break;
    last_row_at = static_cast<std::int64_t>(kept.size());
    kept += line + "\n";
  }
  write_text_atomically(path, kept);
  return AnalysisSeriesWriter(path, mark_of(kept, last_row_at));
}

void AnalysisSeriesWriter::append(const SnapshotAnalysis& a) {
  std::string text = fmt::format("{},{},{}", a.step, csv_cell(a.time_s), csv_cell(a.shear_strain));
  for (const auto& m : snapshot_measures(a)) text += "," + m.text;
  text += "\n";
  const std::int64_t before = m_out.size();
  try {
    m_out.write(text);
  } catch (const StorageError&) {
    m_out.truncate_to(before);  // (a resume then finds the file as it was before this row)
    throw;
  }
  m_mark.last_row_at = m_mark.bytes;
  m_mark.bytes += static_cast<std::int64_t>(text.size());
  m_mark.crc32 = crc32_of(text.data(), text.size(), m_mark.crc32);
}

}  // namespace gouge::analysis
