#include "output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace fenyx::cli {

namespace {

bool writeAll(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += size_t(n);
  }
  return true;
}

}  // namespace

bool writeFilesAtomically(const std::vector<OutputFile>& files, std::string& error) {
  std::vector<std::string> temporaries;
  auto cleanup = [&] {
    for (const std::string& t : temporaries) std::remove(t.c_str());
  };
  for (const OutputFile& f : files) {
    const std::filesystem::path target(f.path);
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) {
      error = "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
      cleanup();
      return false;
    }
    temporaries.push_back(tmpl);
    const bool ok = writeAll(fd, f.contents) && ::fchmod(fd, 0644) == 0;
    const int savedErrno = errno;
    if (::close(fd) != 0 || !ok) {
      error = "cannot write '" + f.path + "': " + std::strerror(ok ? errno : savedErrno);
      cleanup();
      return false;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
      error = "cannot rename into '" + files[i].path + "': " + std::strerror(errno);
      cleanup();  // the files renamed so far are complete; the rest are removed
      return false;
    }
  }
  return true;
}

}  // namespace fenyx::cli
