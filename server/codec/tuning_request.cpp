#include "server/codec/tuning_request.h"

#include "engine/config_error.h"
#include "server/codec/run_request.h"
#include "server/codec/tuning_json.h"

namespace vt {

TuningRequest TuningRequestFromJson(json body, const ScenarioCatalog& catalog) {
  if (!body.is_object()) throw ConfigError("", std::string("must be a JSON object, got ") + body.type_name());
  TuningRequest request;
  // "label" belongs to the job, the rest is the tuner's spec.
  request.label = LabelFromJson(body.value("label", json()), "label");
  body.erase("label");
  request.tuning = ResolvedTuningFromJson(body, catalog);
  return request;
}

}  // namespace vt
