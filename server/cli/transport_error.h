#pragma once
/// Why a request to the server got no answer, in words: the library's own
/// names ("Connection", "Read") do not tell a user what went wrong.
#include <string>

#include "server/http/http_lib.h"

namespace vt {

std::string TransportErrorReason(httplib::Error error);

}  // namespace vt
