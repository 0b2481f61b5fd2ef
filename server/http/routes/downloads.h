#pragma once
/// The two responses that can be as large as a run (a 1 M-step run is 328 MB
/// stored): GET /api/runs/{id}.csv and GET /api/runs/{id}/series. Both are
/// streamed from the database in pieces of a few hundred kB (the series
/// kDownloadChunkSamples numbers at a time, the CSV as many rows as make about
/// four times that), so a download holds a few MB whatever the run's size; a slow or
/// vanished reader stops it (each send is bounded by the write timeout).
/// A heavy download (every CSV; a series of more than kHeavySeriesValues
/// numbers) holds a request thread for as long as it lasts: at most
/// --max-downloads run at once, and one more is answered 503 at once.
#include <optional>
#include <string>
#include <vector>

#include "db/run.h"
#include "server/http/context.h"
#include "server/http/route.h"

namespace vt {

inline constexpr size_t kDownloadChunkSamples = 8192;
/// ~20 MB of JSON: a dashboard plot (2,000 points x 41 channels) is far below.
inline constexpr size_t kHeavySeriesValues = 1'000'000;

struct SeriesQuery {
  std::vector<std::string> channels;  ///< empty: every channel
  size_t max_points{0};
  std::optional<db::TimeWindow> window;
};

/// Throws ApiError 404 for a missing run, 503 when no download slot is free.
void StreamRunCsv(ApiContext& ctx, int64_t run_id, Response& res);
void StreamRunSeries(ApiContext& ctx, int64_t run_id, const SeriesQuery& query, Response& res);

}  // namespace vt
