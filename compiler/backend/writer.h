// The printers' line builder: text line by line, remembering which graph node each line came from
// (PrintedSource::lineOrigins), so a glslang error can be mapped back to the node.
#pragma once

#include <string>
#include <vector>

#include "backend/printer.h"

namespace fenyx {

class Writer {
 public:
  void line(const std::string& s = {}, int origin = -1) {
    if (!s.empty()) text_.append(size_t(indent_) * 2, ' ');
    text_ += s;
    text_ += '\n';
    origins_.push_back(origin);
  }
  void indent() { ++indent_; }
  void dedent() { --indent_; }
  PrintedSource take() { return {std::move(text_), std::move(origins_)}; }

 private:
  std::string text_;
  std::vector<int> origins_;
  int indent_ = 0;
};

}  // namespace fenyx
