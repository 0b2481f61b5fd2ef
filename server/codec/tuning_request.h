#pragma once
/// The body of POST /api/tunings, which `vesseltune tune --spec FILE` reads
/// too: the tuner's spec (server/codec/tuning_json.h) plus the job's own
/// fields. One parser, so that a spec file the server takes the CLI takes.
#include <string>

#include "server/codec/json_io.h"
#include "server/codec/scenario_catalog.h"
#include "tuning/tuner.h"

namespace vt {

struct TuningRequest {
  std::string label;      ///< the job's label ("" when the body has none); GET /api/tunings?label=...
  ResolvedTuning tuning;  ///< the spec, checked and resolved once
};

/// Parses, validates and resolves the body; errors are ConfigError naming the field.
TuningRequest TuningRequestFromJson(json body, const ScenarioCatalog& catalog);

}  // namespace vt
