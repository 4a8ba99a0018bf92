// The one reader of NAME.layout.json: the text back into the model the compiler wrote it from
// (layout/model.h), checked so that no consumer meets a malformed value. It stops at the first
// problem; the error is one line, "layout /json/pointer: message", like fenyx's other diagnostics.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "layout/model.h"

namespace fenyx {

struct LayoutReadResult {
  std::optional<Layout> layout;  // empty on failure
  std::string fileBase;          // NAME, what the stage files are called after ("" when unread)
  std::string error;             // empty on success
};

// What layoutJson wrote reads back equal, except for what layout.json does not hold (a texture's
// parameter index, TessellationConfig::displacementReadsUv): layoutJson(*r.layout, r.fileBase)
// gives the same bytes.
LayoutReadResult readLayoutJson(std::string_view text);

}  // namespace fenyx
