#include "spirv/msl.h"

#include <spirv_cross/spirv_cross_c.h>

#include <memory>

namespace fenyx {

namespace {

struct ContextDeleter {
  void operator()(spvc_context_s* c) const { spvc_context_destroy(c); }
};
using Context = std::unique_ptr<spvc_context_s, ContextDeleter>;

SpvExecutionModel executionModel(Stage stage) {
  switch (stage) {
    case Stage::Vertex:
      return SpvExecutionModelVertex;
    case Stage::Compute:
      return SpvExecutionModelGLCompute;
    default:
      return SpvExecutionModelFragment;
  }
}

// The layout's Metal index of every resource, by its descriptor set and binding. Those the module
// does not declare are ignored by SPIRV-Cross.
bool addResourceBindings(spvc_compiler compiler, Stage stage, const Layout& layout) {
  auto add = [&](uint32_t set, uint32_t binding, uint32_t buffer, uint32_t texture, uint32_t sampler) {
    spvc_msl_resource_binding b;
    spvc_msl_resource_binding_init(&b);
    b.stage = executionModel(stage);
    b.desc_set = set;
    b.binding = binding;
    b.msl_buffer = buffer;
    b.msl_texture = texture;
    b.msl_sampler = sampler;
    return spvc_compiler_msl_add_resource_binding(compiler, &b) == SPVC_SUCCESS;
  };
  bool ok = true;
  for (const UniformBlock& b : layout.blocks) ok &= add(b.set, b.binding, b.mslBuffer, 0, 0);
  for (const StorageImage& s : layout.storageImages) ok &= add(s.set, s.binding, 0, s.mslTexture, 0);
  for (const TextureBinding& t : layout.textures) {
    ok &= add(t.set, t.textureBinding, 0, t.mslTexture, 0);
    ok &= add(t.set, t.samplerBinding, 0, 0, t.mslSampler);
  }
  return ok;
}

}  // namespace

MslResult spirvToMsl(const std::vector<uint32_t>& spirv, Stage stage, const Layout& layout) {
  MslResult result;
  if (!hasMslStage(stage)) {
    result.error = std::string("Metal has no ") + stageInfo(stage).name + " stage here";
    return result;
  }
  spvc_context raw = nullptr;
  if (spvc_context_create(&raw) != SPVC_SUCCESS) {
    result.error = "cannot create a SPIRV-Cross context";
    return result;
  }
  Context context(raw);
  auto failed = [&] {
    result.error = spvc_context_get_last_error_string(raw);
    if (result.error.empty()) result.error = "SPIRV-Cross failed without a message";
    return result;
  };
  spvc_parsed_ir ir = nullptr;
  spvc_compiler compiler = nullptr;
  spvc_compiler_options options = nullptr;
  if (spvc_context_parse_spirv(raw, spirv.data(), spirv.size(), &ir) != SPVC_SUCCESS ||
      spvc_context_create_compiler(raw, SPVC_BACKEND_MSL, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP, &compiler) !=
          SPVC_SUCCESS ||
      spvc_compiler_create_compiler_options(compiler, &options) != SPVC_SUCCESS)
    return failed();
  if (spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_MSL_VERSION,
                                     SPVC_MAKE_MSL_VERSION(kMslVersionMajor, kMslVersionMinor, 0)) !=
          SPVC_SUCCESS ||
      spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_MSL_PLATFORM, SPVC_MSL_PLATFORM_MACOS) !=
          SPVC_SUCCESS ||
      spvc_compiler_install_compiler_options(compiler, options) != SPVC_SUCCESS ||
      !addResourceBindings(compiler, stage, layout))
    return failed();
  const char* source = nullptr;
  if (spvc_compiler_compile(compiler, &source) != SPVC_SUCCESS || !source) return failed();
  result.source = source;
  result.ok = true;
  return result;
}

std::string spirvCrossVersion() {
  unsigned major = 0, minor = 0, patch = 0;
  spvc_get_version(&major, &minor, &patch);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

}  // namespace fenyx
