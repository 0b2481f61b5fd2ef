#pragma once
/// cpp-httplib, included through this header only: httplib.h pulls in
/// <resolv.h>, whose `_res` macro breaks Eigen headers included after it
/// (Eigen names parameters `_res`). Nothing here uses the resolver state.
#include <httplib.h>
#undef _res
