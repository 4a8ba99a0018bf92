// vulkan_tests' own main: the usual GoogleTest run, plus a child mode that no_device_test.cpp starts
// in a fresh process with a modified environment (the Vulkan loader reads it only once).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "test_support.h"
#include "vulkan/renderer.h"

namespace {

// Destroys the shared Context before static destructors run (and before LeakSanitizer looks).
class ContextEnvironment : public ::testing::Environment {
 public:
  void TearDown() override { fenyx::vk::test::destroySharedContext(); }
};

// Prints "null <error>" when create fails as it should, "created <device>" when it does not.
int runCreateChild(bool validation) {
  fenyx::vk::ContextOptions options;
  options.validation = validation;
  std::string error;
  std::unique_ptr<fenyx::vk::Context> context = fenyx::vk::Context::create(options, &error);
  if (context) {
    std::printf("created %s\n", context->deviceName().c_str());
    return 1;
  }
  std::printf("null %s\n", error.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--fenyx-create-child") == 0)
    return runCreateChild(std::strcmp(argv[2], "validation") == 0);
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new ContextEnvironment);
  return RUN_ALL_TESTS();
}
