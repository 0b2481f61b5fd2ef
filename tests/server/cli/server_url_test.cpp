#include "server/cli/server_url.h"

#include <gtest/gtest.h>

#include "engine/config_error.h"

namespace vt {
namespace {

TEST(ServerUrl, KeepsTheOriginApartFromThePath) {
  for (const char* url : {"http://server:8080", "http://server:8080/", "http://server:8080//"}) {
    const ServerUrl u = ParseServerUrl(url, "--server");
    EXPECT_EQ(u.origin, "http://server:8080") << url;
    EXPECT_EQ(u.prefix, "") << url;
    EXPECT_EQ(HealthPath(u), "/api/health") << url;
  }
  const ServerUrl p = ParseServerUrl("https://example.org/vesseltune/", "--server");
  EXPECT_EQ(p.origin, "https://example.org");
  EXPECT_EQ(p.Path("/api/tunings"), "/vesseltune/api/tunings");
  EXPECT_EQ(HealthPath(p), "/vesseltune/api/health");
}

TEST(ServerUrl, AHealthUrlIsProbedAsWritten) {
  EXPECT_EQ(HealthPath(ParseServerUrl("http://127.0.0.1:8080/api/health", "--url")), "/api/health");
  EXPECT_EQ(HealthPath(ParseServerUrl("http://127.0.0.1:8080/vt/api/health/", "--url")), "/vt/api/health");
}

TEST(ServerUrl, RejectsWhatIsNotAnHttpUrlNamingTheField) {
  for (const char* bad : {"", "server:8080", "ftp://server/", "http://", "http:///x", "http://a b", "http://h/?q=1"}) {
    try {
      ParseServerUrl(bad, "--server");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), "--server");
    }
  }
}

}  // namespace
}  // namespace vt
