#pragma once
/// The limits of a request's header block, checked by the waiting room on the
/// bytes received so far, so that a block over them is answered at once (414
/// or 431) instead of reaching a worker that would wait for its end.
/// cpp-httplib 0.11.4 caps the request line at 8 KiB (414) and each header
/// line at 8 KiB (400), but not the number of lines: the room caps the block.
#include <cstddef>
#include <string_view>

namespace vt {

inline constexpr size_t kMaxRequestLineBytes = 8 * 1024;  ///< with its line end, as the library counts it
inline constexpr size_t kMaxHeaderLineBytes = 8 * 1024;
inline constexpr size_t kMaxHeaderBlockBytes = 16 * 1024;  ///< request line, header lines and the blank line

enum class HeaderBlock {
  kIncomplete,  ///< no blank line yet, within the limits
  kComplete,    ///< a blank line ends it, within the limits
  kUriTooLong,  ///< the request line is over its limit (414)
  kTooLarge,    ///< a header line or the whole block is over its limit (431)
};

/// Judges `pending`, the bytes of a request from its first one on.
HeaderBlock CheckHeaderBlock(std::string_view pending);

}  // namespace vt
