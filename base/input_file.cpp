#include "base/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace fenyx {
namespace {

const char* kindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a fifo";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a plain file";
}

InputFileResult fail(InputFileError error, std::string message) {
  return {error, std::move(message)};
}

InputFileResult openError(int err) {
  switch (err) {
    case ENOENT:
    case ENOTDIR:
      return fail(InputFileError::NotFound, "file not found");
    case ELOOP:
      return fail(InputFileError::SymlinkLoop, "too many levels of symbolic links (a symlink loop)");
    case EISDIR:
      return fail(InputFileError::Directory, "is a directory, not a file");
    default:
      return fail(InputFileError::Unreadable, "cannot open file: " + errnoText(err));
  }
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

// strerror's text, lower-cased so that it reads as part of a diagnostic message.
std::string errnoText(int err) {
  std::string s = std::strerror(err);
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = char(s[0] - 'A' + 'a');
  return s;
}

std::string describeByteCount(uint64_t bytes) {
  constexpr uint64_t kMiB = 1024 * 1024;
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

namespace {

// Opens `path` and checks the descriptor: a regular file of at most maxBytes (its size in *size).
InputFileResult openChecked(const std::string& path, uint64_t maxBytes, Fd& file, uint64_t& size) {
  // O_NONBLOCK: opening a FIFO for reading otherwise waits for a writer, forever. Regular files
  // ignore the flag, and nothing but a regular file is read below.
  file.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (file.fd < 0) return openError(errno);
  struct stat st {};
  if (::fstat(file.fd, &st) != 0)
    return fail(InputFileError::Unreadable, "cannot read file: " + errnoText(errno));
  if (S_ISDIR(st.st_mode)) return fail(InputFileError::Directory, "is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    return fail(InputFileError::NotRegular, std::string("not a regular file (") + kindOf(st.st_mode) + ")");
  size = uint64_t(st.st_size);
  if (size > maxBytes)
    return fail(InputFileError::TooLarge, "file is larger than " + describeByteCount(maxBytes));
  return {};
}

// Reads into all of `data` or up to the end of the file, retrying after signals; `done` bytes read.
InputFileResult readUpTo(const Fd& file, std::string& data, size_t& done) {
  while (done < data.size()) {
    const ssize_t n = ::read(file.fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(InputFileError::Unreadable, "cannot read file: " + errnoText(errno));
    if (n == 0) break;
    done += size_t(n);
  }
  return {};
}

}  // namespace

InputFileResult readInputFileHead(const std::string& path, uint64_t maxBytes, size_t headBytes,
                                  std::string& out) {
  Fd file{-1};
  uint64_t size = 0;
  if (InputFileResult opened = openChecked(path, maxBytes, file, size); !opened) return opened;
  std::string data(size_t(std::min<uint64_t>(size, headBytes)), '\0');
  size_t done = 0;
  if (InputFileResult read = readUpTo(file, data, done); !read) return read;
  data.resize(done);
  out = std::move(data);
  return {};
}

InputFileResult readInputFile(const std::string& path, uint64_t maxBytes, std::string& out) {
  Fd file{-1};
  uint64_t size = 0;
  if (InputFileResult opened = openChecked(path, maxBytes, file, size); !opened) return opened;
  // Read what fstat said and one byte more: a file that grew in between is refused rather than
  // read without end (a file that shrank is read as it is now).
  std::string data(size_t(size) + 1, '\0');
  size_t done = 0;
  if (InputFileResult read = readUpTo(file, data, done); !read) return read;
  if (done > size) return fail(InputFileError::Changed, "the file grew while it was read");
  data.resize(done);
  out = std::move(data);
  return {};
}

}  // namespace fenyx
