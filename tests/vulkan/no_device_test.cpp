// With no Vulkan driver to be found, Context::create returns null and one line of error. The
// loader reads VK_ICD_FILENAMES once per process, so the check runs in a child process.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

extern char** environ;

namespace {

struct ChildResult {
  int exitCode = -1;
  std::string output;
};

// Runs this executable in child mode with VK_ICD_FILENAMES=/nonexistent (and the newer
// VK_DRIVER_FILES names removed, since they take precedence over it).
ChildResult runChild(const char* mode) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    std::string entry = *e;
    if (entry.rfind("VK_ICD_FILENAMES=", 0) == 0 || entry.rfind("VK_DRIVER_FILES=", 0) == 0 ||
        entry.rfind("VK_ADD_DRIVER_FILES=", 0) == 0)
      continue;
    env.push_back(entry);
  }
  env.push_back("VK_ICD_FILENAMES=/nonexistent");
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  int pipeFds[2];
  if (pipe(pipeFds) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  posix_spawn_file_actions_addclose(&actions, pipeFds[1]);
  std::string self = "/proc/self/exe", flag = "--fenyx-create-child", modeArg = mode;
  char* argv[] = {self.data(), flag.data(), modeArg.data(), nullptr};
  pid_t pid = -1;
  int spawned = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv, envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(pipeFds[1]);
  ChildResult result;
  if (spawned == 0) {
    char buffer[4096];
    ssize_t n;
    while ((n = read(pipeFds[0], buffer, sizeof buffer)) > 0) result.output.append(buffer, size_t(n));
    int status = 0;
    if (waitpid(pid, &status, 0) == pid && WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  }
  close(pipeFds[0]);
  return result;
}

void expectCleanFailure(const char* mode) {
  ChildResult child = runChild(mode);
  ASSERT_EQ(child.exitCode, 0) << "child output: " << child.output;
  ASSERT_EQ(child.output.rfind("null ", 0), 0u) << child.output;
  std::string error = child.output.substr(5);
  ASSERT_FALSE(error.empty());
  EXPECT_EQ(error.find('\n'), error.size() - 1) << "the error is one line: " << error;
  EXPECT_NE(error.find("vkCreateInstance"), std::string::npos) << error;
  EXPECT_NE(error.find("VK_ERROR_INCOMPATIBLE_DRIVER"), std::string::npos) << error;
}

TEST(NoDevice, CreateReturnsNullWithOneLineError) {
  expectCleanFailure("plain");
}

TEST(NoDevice, CreateWithValidationReturnsNullWithOneLineError) {
  expectCleanFailure("validation");
}

}  // namespace
