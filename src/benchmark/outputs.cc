#include "benchmark/outputs.h"

#include "benchmark/csv_writer.h"
#include "benchmark/ompl_log.h"
#include "benchmark/summary.h"
#include "common/check.h"

namespace jist::bench {

void WriteOutputs(const BenchRecords& records, const std::filesystem::path& dir,
                  const OutputOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(StrCat("--out '", dir.string(), "': cannot create the folder"));
  }
  WriteRecords(records, dir);
  WriteCsv(records, dir);
  WriteSummary(records, dir);
  WriteOmplLogs(records, dir);
  if (options.plots) MakePlots(dir, options.plot);
}

}  // namespace jist::bench
