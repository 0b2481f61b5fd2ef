#pragma once
/// The two responses that can be as large as a run (a 1 M-step run is 328 MB
/// stored): GET /api/runs/{id}.csv and GET /api/runs/{id}/series. Both are
/// streamed from the database in pieces of a few hundred kB (the series
/// kDownloadChunkSamples numbers at a time, the CSV as many rows as make about
/// four times that), so a download holds a few MB whatever the run's size; a slow or
/// vanished reader stops it (each send is bounded by the write timeout).
/// A heavy download holds a request thread for as long as it lasts: at most
/// --max-downloads run at once, and one more is answered 503 at once. Every
/// CSV is heavy; a series is charged before any work by what it will send
/// (points x channels, each value with its time stamp) and what it must decode
/// (the stored blocks its window touches, per channel and the time channel),
/// and is heavy beyond kHeavySeriesValues sent or kHeavyDecodedValues decoded.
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
/// 128 MB of float64 (about 0.1 s of decoding): every channel of a 300 s run
/// decimated for a plot is far below, all 41 channels of a 1 M-step run above.
inline constexpr size_t kHeavyDecodedValues = 16'000'000;

/// What a series request costs, known before any work.
struct SeriesCost {
  size_t sent{0};     ///< values in the answer (each with a time stamp)
  size_t decoded{0};  ///< stored values decoded to make it
  bool heavy() const { return sent > kHeavySeriesValues || decoded > kHeavyDecodedValues; }
};
/// Samples [first, last) of `channels` channels, `points` kept of each;
/// `block` samples per stored block.
SeriesCost SeriesRequestCost(size_t first, size_t last, size_t points, size_t channels, size_t block);

struct SeriesQuery {
  std::vector<std::string> channels;  ///< empty: every channel
  size_t max_points{0};
  std::optional<db::TimeWindow> window;
};

/// Throws ApiError 404 for a missing run, 503 when no download slot is free.
void StreamRunCsv(ApiContext& ctx, int64_t run_id, Response& res);
void StreamRunSeries(ApiContext& ctx, int64_t run_id, const SeriesQuery& query, Response& res);

}  // namespace vt
