#include "server/http/header_block.h"

namespace vt {

HeaderBlock CheckHeaderBlock(std::string_view pending) {
  size_t start = 0;
  for (bool first = true;; first = false) {
    const size_t newline = pending.find('\n', start);
    const size_t line_end = newline == std::string_view::npos ? pending.size() : newline + 1;
    const size_t length = line_end - start;
    if (first && length > kMaxRequestLineBytes) return HeaderBlock::kUriTooLong;
    if (line_end > kMaxHeaderBlockBytes) return HeaderBlock::kTooLarge;
    if (!first && length > kMaxHeaderLineBytes) return HeaderBlock::kTooLarge;
    if (newline == std::string_view::npos) return HeaderBlock::kIncomplete;
    // A line of only "\r\n" or "\n" after the request line ends the block.
    const std::string_view line = pending.substr(start, length);
    if (!first && (line == "\r\n" || line == "\n")) return HeaderBlock::kComplete;
    start = line_end;
  }
}

}  // namespace vt
