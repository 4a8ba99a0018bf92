// Facts about a document's bytes that both JSON readers (graphs: base/json, scenes:
// runtime/scene/json_read) state in their messages.
#pragma once

#include <string_view>

namespace fenyx {

// True when the text starts with a UTF-16 byte order mark (FF FE or FE FF), for a clearer message.
inline bool utf16ByteOrderMark(std::string_view text) {
  return text.size() >= 2 &&
         ((text[0] == '\xff' && text[1] == '\xfe') || (text[0] == '\xfe' && text[1] == '\xff'));
}

}  // namespace fenyx
