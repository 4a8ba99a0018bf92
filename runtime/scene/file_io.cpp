#include "scene/file_io.h"

#include "base/input_file.h"

namespace fenyx {

std::string describeSize(uint64_t bytes) {
  return describeByteCount(bytes);
}

bool readFileCapped(const std::string& path, uint64_t maxBytes, std::string& out, std::string& error) {
  const InputFileResult read = readInputFile(path, maxBytes, out);
  if (!read) error = read.message;
  return bool(read);
}

}  // namespace fenyx
