// The one reader of the generated header (cmake/version.cmake): rewritten at
// a build whose version changed, so only this file recompiles then.
#include "vesseltune_version.h"

#include "server/store/run_storage.h"

namespace vt {

const char* EngineVersion() { return VESSELTUNE_VERSION; }

}  // namespace vt
