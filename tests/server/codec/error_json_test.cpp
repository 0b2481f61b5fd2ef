// The error body the API and the CLI share.
#include "server/codec/error_json.h"

#include <gtest/gtest.h>

namespace vt {
namespace {

TEST(ErrorJson, EveryCodeReadsBackFromItsName) {
  for (int i = 0; i <= static_cast<int>(ErrorCode::kUnavailable); ++i) {
    const auto code = static_cast<ErrorCode>(i);
    ASSERT_EQ(ErrorCodeFromName(ErrorCodeName(code)), code) << ErrorCodeName(code);
  }
  EXPECT_FALSE(ErrorCodeFromName("no_such_code").has_value());
  EXPECT_FALSE(ErrorCodeFromName("").has_value());
}

TEST(ErrorJson, BodyAlwaysHasTheThreeKeys) {
  const auto with_field = ErrorBody(ErrorCode::kInvalidField, "bad", "--db");
  EXPECT_EQ(with_field.dump(), R"({"error":{"code":"invalid_field","field":"--db","message":"bad"}})");
  const auto without = ErrorBody(ErrorCode::kNotFound, "no run 3");
  EXPECT_TRUE(without["error"]["field"].is_null());
  EXPECT_EQ(without["error"].size(), 3u);
}

}  // namespace
}  // namespace vt
