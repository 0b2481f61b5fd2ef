#pragma once
/// A stored comparison as the API answers it (POST /api/compare, GET
/// /api/comparisons/ID): its runs read back and each metric's ratio to the
/// best of them (the study's ratios, so the CLI's `compare` and the API agree),
/// shaped by server/codec/compare_json.h.
#include "db/database.h"
#include "server/codec/json_io.h"

namespace vt {

json ComparisonAnswerJson(db::Database& database, const db::ComparisonRow& row);

}  // namespace vt
