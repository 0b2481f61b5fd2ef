#pragma once
/// How a failed command is reported: one line on stderr
///   vesseltune NAME: error: FIELD: MESSAGE
/// or, when the command line has --json, the API's error body on one line
/// of stderr ({"error":{"code","message","field"}}, server/codec/error_json.h);
/// stdout stays empty either way. Exit status 2 for bad input, 1 otherwise.
#include <exception>
#include <string>

#include "server/codec/error_json.h"

namespace vt {

struct Failure {
  ErrorCode code{ErrorCode::kInternal};
  std::string message;
  std::string field;  ///< "" when no single option or field is at fault
  int exit_status{1};
};

/// What the current exception (call inside a catch block) means.
Failure DescribeCurrentException();

/// Writes the failure of `command` ("" before one is known) to stderr.
void ReportFailure(const std::string& command, const Failure& failure, bool as_json);

/// True when argv holds --json: errors are reported as JSON even when the
/// rest of the line did not parse.
bool WantsJson(int argc, char** argv);

}  // namespace vt
