#include "server/http/errors.h"

namespace vt {

int HttpStatus(ErrorCode code) {
  switch (code) {
    case ErrorCode::kMalformedJson: return 400;
    case ErrorCode::kBadRequest: return 400;
    case ErrorCode::kUnauthorized: return 401;
    case ErrorCode::kForbidden: return 403;
    case ErrorCode::kNotFound: return 404;
    case ErrorCode::kMethodNotAllowed: return 405;
    case ErrorCode::kRequestTimeout: return 408;
    case ErrorCode::kConflict: return 409;
    case ErrorCode::kLengthRequired: return 411;
    case ErrorCode::kPayloadTooLarge: return 413;
    case ErrorCode::kUriTooLong: return 414;
    case ErrorCode::kUnsupportedMediaType: return 415;
    case ErrorCode::kRangeNotSatisfiable: return 416;
    case ErrorCode::kInvalidField: return 422;
    case ErrorCode::kHeaderTooLarge: return 431;
    case ErrorCode::kInternal: return 500;
    case ErrorCode::kDatabaseCorrupt: return 500;
    case ErrorCode::kNotImplemented: return 501;
    case ErrorCode::kUnavailable: return 503;
  }
  return 500;
}

ErrorCode CodeForStatus(int status) {
  switch (status) {
    case 400: return ErrorCode::kBadRequest;
    case 401: return ErrorCode::kUnauthorized;
    case 403: return ErrorCode::kForbidden;
    case 404: return ErrorCode::kNotFound;
    case 405: return ErrorCode::kMethodNotAllowed;
    case 408: return ErrorCode::kRequestTimeout;
    case 409: return ErrorCode::kConflict;
    case 411: return ErrorCode::kLengthRequired;
    case 413: return ErrorCode::kPayloadTooLarge;
    case 414: return ErrorCode::kUriTooLong;
    case 415: return ErrorCode::kUnsupportedMediaType;
    case 416: return ErrorCode::kRangeNotSatisfiable;
    case 422: return ErrorCode::kInvalidField;
    case 431: return ErrorCode::kHeaderTooLarge;
    case 501: return ErrorCode::kNotImplemented;
    case 503: return ErrorCode::kUnavailable;
    default: return status < 500 ? ErrorCode::kBadRequest : ErrorCode::kInternal;
  }
}

void SendError(httplib::Response& res, ErrorCode code, const std::string& message, const std::string& field) {
  res.status = HttpStatus(code);
  res.set_content(ErrorBody(code, Printable(message), Printable(field)).dump(), "application/json");
}

}  // namespace vt
