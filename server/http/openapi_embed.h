#pragma once
/// docs/openapi.yaml as compiled into this build (served at /api/openapi.yaml).

namespace vt {

const char* OpenApiYaml();

/// info.version of that description: what GET /api/health reports as api_version.
const char* ApiVersion();

}  // namespace vt
