// The MpiJob of a binary built without Open MPI: --mpi is refused up front.
#include "engine/config_error.h"
#include "server/mpi/mpi_job.h"

namespace vt {

struct MpiJob::State {};

MpiJob::MpiJob() { throw ConfigError("--mpi", "this vesseltune was built without Open MPI (libopenmpi-dev)"); }
MpiJob::~MpiJob() = default;
bool MpiJob::coordinator() const { return true; }
int MpiJob::Serve() { return 1; }
TaskEvaluator& MpiJob::Coordinate(const TuningSpec&) { throw ConfigError("--mpi", "built without Open MPI"); }

}  // namespace vt
