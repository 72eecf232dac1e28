// The benchmark records reader (records.json of `jist bench`, read by bench-merge, bench-plots
// and the Python package), then what bench-merge does with the records: any bytes give
// records or an InputError. Merging the file with itself exercises the duplicate check.
#include "benchmark/records.h"
#include "common/check.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = jist::fuzz::WriteInput("records.json", data, size);
  try {
    const jist::bench::BenchRecords records = jist::bench::ReadRecords(path);
    (void)jist::bench::MergeRecords({records}, {"a"}, /*allow_partial=*/true);
    (void)jist::bench::MergeRecords({records, records}, {"a", "b"}, /*allow_partial=*/false);
  } catch (const jist::InputError&) {
  }
  return 0;
}
