#include "writer.h"

#include "database.h"

namespace db {

void Writer::Write(const std::function<void(Database&)>& job, size_t bytes, bool alone) const {
  if (pool_) {
    pool_->Write(job, bytes, alone);
    return;
  }
  if (alone) {
    job(*direct_);
    return;
  }
  Transaction tx(direct_->connection());
  job(*direct_);
  tx.Commit();
}

Database& Writer::Read() const { return pool_ ? pool_->Get() : *direct_; }

}  // namespace db
