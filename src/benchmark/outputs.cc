#include "benchmark/outputs.h"

#include <string>
#include <system_error>

#include "benchmark/csv_writer.h"
#include "benchmark/ompl_log.h"
#include "benchmark/summary.h"
#include "common/check.h"

namespace jist::bench {

namespace {

namespace fs = std::filesystem;

// The folder named as given, without a trailing separator ("out/" is "out").
fs::path FolderPath(const fs::path& dir) {
  fs::path p = dir.lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

// A file jist bench writes, by its path inside the output folder.
bool IsOutputFile(const fs::path& relative) {
  const std::string top = relative.begin()->string();
  const std::string ext = relative.extension().string();
  if (relative == "records.json" || relative == "trials.csv" || relative == "summary.json") {
    return true;
  }
  if (top == "ompl") return relative == "ompl" || ext == ".log";
  if (top == "plots") return relative == "plots" || ext == ".png" || ext == ".pdf";
  return false;
}

}  // namespace

void CheckOutputFolder(const fs::path& given) {
  const fs::path dir = FolderPath(given);
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) {
      throw InputError(StrCat("--out '", given.string(), "' is a file; the benchmark's outputs "
                              "go in a folder (give a new one)"));
    }
    for (auto it = fs::recursive_directory_iterator(dir, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::path relative = it->path().lexically_relative(dir);
      if (!IsOutputFile(relative)) {
        throw InputError(StrCat("--out '", given.string(), "' holds '", relative.string(),
                                "', which jist bench did not write; give a new or empty folder "
                                "(an earlier run's outputs alone are replaced)"));
      }
    }
    if (ec) throw InputError(StrCat("--out '", given.string(), "': cannot list it: ", ec.message()));
    return;
  }
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) {
    throw InputError(StrCat("--out '", given.string(), "': the folder '", parent.string(),
                            "' it would be made in does not exist"));
  }
}

void WriteOutputs(const BenchRecords& records, const fs::path& given,
                  const OutputOptions& options) {
  CheckOutputFolder(given);
  const fs::path dir = FolderPath(given);
  const fs::path fresh = dir.string() + ".partial";
  const fs::path replaced = dir.string() + ".replaced";
  std::error_code ec;
  fs::remove_all(fresh, ec);
  fs::create_directories(fresh, ec);
  if (!fs::is_directory(fresh)) {
    throw InputError(StrCat("--out '", given.string(), "': cannot create the folder '",
                            fresh.string(), "'"));
  }
  try {
    WriteRecords(records, fresh);
    WriteCsv(records, fresh);
    WriteSummary(records, fresh);
    WriteOmplLogs(records, fresh);
  } catch (...) {
    fs::remove_all(fresh, ec);
    throw;
  }
  fs::remove_all(replaced, ec);
  const bool had = fs::exists(dir);
  if (had) fs::rename(dir, replaced, ec);
  if (!ec) fs::rename(fresh, dir, ec);
  if (ec) {
    std::error_code undo;
    if (had && !fs::exists(dir)) fs::rename(replaced, dir, undo);
    fs::remove_all(fresh, undo);
    throw InputError(StrCat("--out '", given.string(), "': cannot put the outputs in place: ",
                            ec.message()));
  }
  fs::remove_all(replaced, ec);
  if (options.plots) MakePlots(dir, options.plot);
}

}  // namespace jist::bench
