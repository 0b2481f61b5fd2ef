#pragma once
/// A run's record streamed into the database's spool as it is simulated: the
/// simulator's RecordSink (engine/record_sink.h) over a db::SeriesSpool, so
/// a run holds one chunk of samples and stores its series in the run's one
/// transaction (NewRun::spooled). Used by POST /api/runs and POST /api/compare.
#include <array>
#include <span>
#include <string>

#include "db/run.h"
#include "db/series_spool.h"
#include "engine/record_sink.h"
#include "engine/scenario.h"
#include "engine/simulator.h"

namespace vt {

/// What a simulation with a SpooledRecord (sink set) or without one holds
/// while it runs, for the memory budget: its record (a chunk when spooled),
/// the spool's block table, and a fixed allowance for the controller, the
/// compression contexts and their scratch.
size_t PredictedSimulationBytes(const Scenario& scenario, const SimOptions& options, bool spooled = true);

class SpooledRecord : public RecordSink {
 public:
  /// The spill file goes beside the database file at `db_path`.
  SpooledRecord(const std::string& db_path, db::SeriesEncoding encoding);
  void Write(const Record& chunk, size_t samples) override;
  const db::SeriesSpool& spool() const { return spool_; }

 private:
  db::SeriesSpool spool_;
  std::array<std::span<const double>, kChannelCount> columns_;
};

}  // namespace vt
