# Applies the error-layer changes to server/http/errors.{h,cpp} and request.cpp.
import sys, re
root = sys.argv[1]
p = root + '/server/http/errors.h'; s = open(p).read()
s = s.replace('''  kUnauthorized,      ///< 401: a write without the configured bearer token
''', '''  kUnauthorized,      ///< 401: a write without the configured bearer token
  kForbidden,         ///< 403: a Host the server does not answer to, a foreign Origin, a CORS preflight
''')
s = s.replace('''  kMethodNotAllowed,  ///< 405
''', '''  kMethodNotAllowed,  ///< 405
  kRequestTimeout,    ///< 408: the request did not arrive within the request timeout
''')
s = s.replace('''  kPayloadTooLarge,   ///< 413: the body is over the limit
''', '''  kLengthRequired,    ///< 411: a chunked request body (Content-Length is required)
  kPayloadTooLarge,   ///< 413: the body is over the limit
  kUriTooLong,        ///< 414: the request line is over 8 KiB
  kUnsupportedMediaType,  ///< 415: a body that is not application/json, or compressed
  kRangeNotSatisfiable,   ///< 416: a Range header that cannot be parsed
''')
s = s.replace('''  kInvalidField,      ///< 422: valid JSON, invalid value (names the field)
''', '''  kInvalidField,      ///< 422: valid JSON, invalid value (names the field)
  kHeaderTooLarge,    ///< 431: too many or too long header lines
''')
s = s.replace('''/// Sets the status and the JSON error body on `res`.''', '''/// `text` fit for an error message or a log line: valid UTF-8 kept, any other
/// byte and every control character written as \\xNN, at most `max_bytes`.
std::string Printable(const std::string& text, size_t max_bytes = 1024);

/// The error code the library's own status `status` is answered with.
ErrorCode CodeForStatus(int status);

/// Sets the status and the JSON error body on `res`. Never throws on any
/// message bytes: message and field go through Printable().''')
open(p, 'w').write(s)

p = root + '/server/http/errors.cpp'; s = open(p).read()
s = s.replace('''    case ErrorCode::kUnauthorized: return 401;
''', '''    case ErrorCode::kUnauthorized: return 401;
    case ErrorCode::kForbidden: return 403;
''').replace('''    case ErrorCode::kMethodNotAllowed: return 405;
''', '''    case ErrorCode::kMethodNotAllowed: return 405;
    case ErrorCode::kRequestTimeout: return 408;
''').replace('''    case ErrorCode::kPayloadTooLarge: return 413;
''', '''    case ErrorCode::kLengthRequired: return 411;
    case ErrorCode::kPayloadTooLarge: return 413;
    case ErrorCode::kUriTooLong: return 414;
    case ErrorCode::kUnsupportedMediaType: return 415;
    case ErrorCode::kRangeNotSatisfiable: return 416;
''').replace('''    case ErrorCode::kInvalidField: return 422;
''', '''    case ErrorCode::kInvalidField: return 422;
    case ErrorCode::kHeaderTooLarge: return 431;
''').replace('''    case ErrorCode::kUnauthorized: return "unauthorized";
''', '''    case ErrorCode::kUnauthorized: return "unauthorized";
    case ErrorCode::kForbidden: return "forbidden";
''').replace('''    case ErrorCode::kMethodNotAllowed: return "method_not_allowed";
''', '''    case ErrorCode::kMethodNotAllowed: return "method_not_allowed";
    case ErrorCode::kRequestTimeout: return "request_timeout";
''').replace('''    case ErrorCode::kPayloadTooLarge: return "payload_too_large";
''', '''    case ErrorCode::kLengthRequired: return "length_required";
    case ErrorCode::kPayloadTooLarge: return "payload_too_large";
    case ErrorCode::kUriTooLong: return "uri_too_long";
    case ErrorCode::kUnsupportedMediaType: return "unsupported_media_type";
    case ErrorCode::kRangeNotSatisfiable: return "range_not_satisfiable";
''').replace('''    case ErrorCode::kInvalidField: return "invalid_field";
''', '''    case ErrorCode::kInvalidField: return "invalid_field";
    case ErrorCode::kHeaderTooLarge: return "header_too_large";
''')
s = s.replace('''void SendError(httplib::Response& res, ErrorCode code, const std::string& message, const std::string& field) {
  res.status = HttpStatus(code);
  res.set_content(ErrorBody(code, message, field).dump(), "application/json");
}''', '''std::string Printable(const std::string& text, size_t max_bytes) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n && out.size() < max_bytes;) {
    // Length of the UTF-8 sequence starting at s[i], 0 when it is not one
    // (overlong forms, surrogates and code points past U+10FFFF included).
    size_t len = 0;
    const unsigned char c = s[i];
    if (c >= 0x20 && c < 0x7F) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c >= 0xE0 && c <= 0xEF) len = 3;
    else if (c >= 0xF0 && c <= 0xF4) len = 4;
    bool ok = len > 0 && i + len <= n;
    for (size_t k = 1; ok && k < len; ++k) ok = (s[i + k] & 0xC0) == 0x80;
    if (ok && len == 3) {
      ok = !(c == 0xE0 && s[i + 1] < 0xA0) && !(c == 0xED && s[i + 1] >= 0xA0);
    }
    if (ok && len == 4) ok = !(c == 0xF0 && s[i + 1] < 0x90) && !(c == 0xF4 && s[i + 1] >= 0x90);
    if (ok) {
      out.append(text, i, len);
      i += len;
    } else {
      out += "\\\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
      i += 1;
    }
  }
  if (out.size() >= max_bytes && text.size() > max_bytes) out += "...";
  return out;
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
}''')
open(p, 'w').write(s)

p = root + '/server/http/request.cpp'; s = open(p).read()
s = s.replace('''  } catch (const json::parse_error& e) {
    throw ApiError(ErrorCode::kMalformedJson, std::string("the body is not valid JSON: ") + e.what());''', '''  } catch (const json::out_of_range&) {
    // 1e400 and the like: JSON allows the text, no double holds the value.
    throw ApiError(ErrorCode::kMalformedJson, "the body holds a number out of the range of a double");
  } catch (const json::exception& e) {
    throw ApiError(ErrorCode::kMalformedJson, std::string("the body is not valid JSON: ") + e.what());''')
open(p, 'w').write(s)
