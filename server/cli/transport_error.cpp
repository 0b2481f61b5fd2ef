#include "server/cli/transport_error.h"

namespace vt {

std::string TransportErrorReason(httplib::Error error) {
  switch (error) {
    case httplib::Error::Connection:
      return "the connection failed: nothing accepted it at that address and port (refused, or the host is "
             "unreachable); is the server running and listening there?";
    case httplib::Error::ConnectionTimeout:
      return "the connection timed out: no answer from that address (a firewall, or the wrong host?)";
    case httplib::Error::BindIPAddress: return "the local address to connect from could not be bound";
    case httplib::Error::Read: return "the connection closed or broke while reading the answer";
    case httplib::Error::Write: return "the connection closed or broke while sending the request";
    case httplib::Error::Canceled: return "the request was cancelled";
    case httplib::Error::SSLConnection:
    case httplib::Error::SSLLoadingCerts:
    case httplib::Error::SSLServerVerification: return "the TLS connection failed (use http://, or a TLS proxy)";
    case httplib::Error::Compression: return "the answer's compression could not be read";
    default: return "the request failed (" + httplib::to_string(error) + ")";
  }
}

}  // namespace vt
