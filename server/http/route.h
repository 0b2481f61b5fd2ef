#pragma once
/// One entry of the API's route table and the table itself. The transport
/// (server.h) serves whatever table it is given; the resources' handlers and
/// their table live above it, in server/http/routes/.
#include <vector>

#include "server/http/context.h"
#include "server/http/http_lib.h"

namespace vt {

using Request = httplib::Request;
using Response = httplib::Response;
using HandlerFn = void (*)(ApiContext&, const Request&, Response&);

struct Route {
  const char* method;
  const char* pattern;  ///< as documented in docs/openapi.yaml; the metrics' route label
  const char* regex;    ///< what cpp-httplib matches (whole path); captures are the ids
  HandlerFn handler;
};

struct RouteTable {
  std::vector<Route> routes;  ///< in matching order: the first match wins
  Route fallback;             ///< GET of any other path (the static files)
};

}  // namespace vt
