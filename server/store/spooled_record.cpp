#include "server/store/spooled_record.h"

#include <cstdlib>
#include <filesystem>

#include "db/series_codec.h"
#include "engine/step_recorder.h"

namespace vt {
namespace {

static_assert(kRecordChunkSamples == db::kBlockSamples, "a record chunk is encoded as one stored block");

std::vector<std::string> RecordChannelNames() {
  return {ChannelNames().begin(), ChannelNames().end()};
}

// The database's folder; for an in-memory database, $TMPDIR or /tmp.
std::string SpoolDirectory(const std::string& db_path) {
  if (db_path.empty() || db_path == ":memory:" || db_path.rfind("file:", 0) == 0) {
    const char* tmp = std::getenv("TMPDIR");
    return tmp != nullptr && *tmp != '\0' ? tmp : "/tmp";
  }
  const std::filesystem::path parent = std::filesystem::path(db_path).parent_path();
  return parent.empty() ? "." : parent.string();
}

/// The controller, zstd's compression context and block scratch, the
/// request's JSON and the row texts. Generous: four concurrent 1 M-step runs
/// rise about 11 MB above idle in all, their chunks included
/// (tests/hardening/memory_test.py, bench/memory_attacks.py).
constexpr size_t kSimulationAllowanceBytes = size_t{4} << 20;

}  // namespace

size_t PredictedSimulationBytes(const Scenario& scenario, const SimOptions& options, bool spooled) {
  const long steps = StepCount(scenario);
  const size_t samples = static_cast<size_t>(steps) / static_cast<size_t>(options.record_every) + 1;
  const size_t blocks = options.record ? (samples + db::kBlockSamples - 1) / db::kBlockSamples : 0;
  return RecordBytes(steps, options.record, options.record_every, spooled) + blocks * kChannelCount * 16 +
         kSimulationAllowanceBytes;
}

SpooledRecord::SpooledRecord(const std::string& db_path, db::SeriesEncoding encoding)
    : spool_(RecordChannelNames(), encoding, SpoolDirectory(db_path)) {}

void SpooledRecord::Write(const Record& chunk, size_t samples) {
  for (int c = 0; c < kChannelCount; ++c) columns_[c] = chunk[static_cast<Channel>(c)].first(samples);
  spool_.Append(columns_);
}

}  // namespace vt
