#include "scene/gltf_files.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "base/input_file.h"
#include "base/json.h"
#include "base/path_policy.h"

namespace fenyx::gltfio {
namespace {

namespace fs = std::filesystem;

// tinygltf looks for a file in the glTF's folder first and then in ".": answering yes to the first
// candidate keeps it from ever searching the working directory; whether the file is really there
// is for the read to say, with the reason.
bool fileExists(const std::string&, void*) {
  return true;
}

// tinygltf releases before 2.6 expanded paths with wordexp (`~`, `$HOME`, even command
// substitution); 2.7's is a no-op. Either way, here a URI is a path as written, nothing more.
std::string expandFilePath(const std::string& path, void*) {
  return path;
}

// The URI as the glTF wrote it (what tinygltf joined to the base folder), for messages.
std::string asWritten(const std::string& path, const FileReads& reads) {
  const std::string base = baseDirOf(reads.gltfPath) + "/";
  return path.starts_with(base) ? path.substr(base.size()) : path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  FileReads& reads = *static_cast<FileReads*>(user);
  const std::string written = asWritten(path, reads);
  auto fail = [&](std::string message) {
    if (err) *err = message;
    reads.failures.push_back({path, std::move(message)});
    return false;
  };
  const std::string resolved = fs::path(path).lexically_normal().string();
  const std::string& document =
      reads.policy.documentPath.empty() ? reads.gltfPath : reads.policy.documentPath;
  if (std::string outside = checkNamedPath(resolved, document, reads.policy.paths, written); !outside.empty())
    return fail(outside);
  std::string bytes;
  const uint64_t cap = std::min(kMaxGltfFileBytes, reads.bytesLeft);
  const InputFileResult read = readInputFile(resolved, cap, bytes);
  if (!read) {
    if (read.error == InputFileError::TooLarge && cap < kMaxGltfFileBytes)
      return fail("the files of the gltf together exceed " + describeByteCount(kMaxGltfTotalBytes));
    return fail(read.message);
  }
  reads.bytesLeft -= bytes.size();
  out->assign(bytes.begin(), bytes.end());
  return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "fenyx never writes through tinygltf";
  return false;
}

std::string firstLine(std::string s) {
  s = s.substr(0, s.find('\n'));
  while (!s.empty() && (s.back() == '.' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = char(s[0] - 'A' + 'a');
  // tinygltf quotes names and URIs from the file as they are: no control character may reach the
  // one-line diagnostic.
  for (char& c : s)
    if ((unsigned char)c < 0x20 || c == 0x7f) c = '?';
  // It also quotes a whole data URI it cannot decode: megabytes of base64 are no diagnostic.
  constexpr size_t kMaxQuoted = 160;
  if (s.size() > kMaxQuoted) s = s.substr(0, kMaxQuoted) + "...";
  return s;
}

}  // namespace

std::string checkJsonText(std::string_view json) {
  if (json.size() > kMaxGltfJsonBytes)
    return "the gltf's JSON is " + describeByteCount(json.size()) + ", more than the limit of " +
           describeByteCount(kMaxGltfJsonBytes);
  // Brackets outside strings; whether the text is valid JSON is for the parser to say.
  size_t depth = 0;
  bool inString = false;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxGltfJsonDepth)
        return "the gltf's JSON is nested deeper than " + std::to_string(kMaxGltfJsonDepth) + " levels";
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return "";
}

std::string_view glbJsonChunk(std::string_view glb) {
  if (glb.size() < 20) return {};
  uint32_t length;
  std::memcpy(&length, glb.data() + 12, 4);  // little-endian, as x86 and ARM Linux are
  return glb.substr(20, length);
}

tinygltf::FsCallbacks fileCallbacks(FileReads& reads) {
  return tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &reads};
}

std::string baseDirOf(const std::string& gltfPath) {
  const std::string dir = fs::path(gltfPath).parent_path().string();
  return dir.empty() ? "." : dir;
}

std::string describeLoadError(const std::string& tinygltfError, const FileReads& reads) {
  // A buffer tinygltf could not read: "File read error : PATH : reason". Images it could not read
  // are only warnings, so the failure named in the error is the one that counts.
  for (const FileReads::Failure& f : reads.failures)
    if (tinygltfError.find("File read error : " + f.path + " ") != std::string::npos)
      return "cannot read buffer " + quoteJsonText(asWritten(f.path, reads)) + ": " + f.message;
  std::string line = firstLine(tinygltfError);
  return line.empty() ? "invalid gltf file" : "invalid gltf file: " + line;
}

}  // namespace fenyx::gltfio
