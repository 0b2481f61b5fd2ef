#pragma once
/// docs/openapi.yaml as compiled into this build (served at /api/openapi.yaml).

namespace vt {

const char* OpenApiYaml();

}  // namespace vt
