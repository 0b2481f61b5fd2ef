#include "server/cli/failure.h"

#include <iostream>
#include <string_view>

#include "db/errors.h"
#include "db/integrity.h"
#include "engine/config_error.h"
#include "server/jobs/job_error.h"

namespace vt {
namespace {

ErrorCode CodeOf(JobError::Kind kind) {
  switch (kind) {
    case JobError::Kind::kNotFound: return ErrorCode::kNotFound;
    case JobError::Kind::kConflict: return ErrorCode::kConflict;
    case JobError::Kind::kUnavailable: return ErrorCode::kUnavailable;
  }
  return ErrorCode::kInternal;
}

/// Input the user can correct on the command line (exit 2, as a ConfigError).
bool IsBadInput(ErrorCode code) {
  return code == ErrorCode::kInvalidField || code == ErrorCode::kBadRequest || code == ErrorCode::kMalformedJson;
}

}  // namespace

Failure DescribeCurrentException() {
  try {
    throw;
  } catch (const ConfigError& e) {
    return {ErrorCode::kInvalidField, e.message(), e.field(), 2};
  } catch (const db::FieldError& e) {
    return {ErrorCode::kInvalidField, e.message(), e.field(), 2};
  } catch (const ApiError& e) {
    return {e.code(), e.what(), e.field(), IsBadInput(e.code()) ? 2 : 1};
  } catch (const JobError& e) {
    return {CodeOf(e.kind()), e.what(), e.field(), 1};
  } catch (const db::Error& e) {
    if (db::IsCorruption(e.code())) {
      return {ErrorCode::kDatabaseCorrupt,
              std::string(e.what()) + ": the database file is damaged; restore a backup (docs/deploy.md)", "", 1};
    }
    return {ErrorCode::kInternal, e.what(), "", 1};
  } catch (const std::exception& e) {
    return {ErrorCode::kInternal, e.what(), "", 1};
  } catch (...) {
    return {ErrorCode::kInternal, "unknown error", "", 1};
  }
}

void ReportFailure(const std::string& command, const Failure& f, bool as_json) {
  if (as_json) {
    std::cerr << ErrorBody(f.code, Printable(f.message), Printable(f.field)).dump() << "\n";
    return;
  }
  std::cerr << "vesseltune" << (command.empty() ? "" : " " + command) << ": error: "
            << (f.field.empty() ? "" : f.field + ": ") << f.message << "\n";
}

bool WantsJson(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--json") return true;
  }
  return false;
}

}  // namespace vt
