// A minimal hand-written Vulkan draw, the yardstick for the runtime's frame time: one instance and
// lavapipe device, one render pass (RGBA8 colour + D32 depth, as the runtime's), one pipeline from
// given SPIR-V, one interleaved fenyx::Vertex buffer, an index buffer and uniform buffers at set 0.
// Nothing is checked beyond what Vulkan returns; it exists to be timed.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/mesh.h"

namespace fenyx::bench {

struct UniformBuffer {
  uint32_t binding = 0;
  bool vertex = false, fragment = false;  // the stages that read it
  std::vector<uint8_t> bytes;
};

struct MinimalDrawRequest {
  std::vector<uint32_t> vertexSpirv, fragmentSpirv;
  std::string vertexEntry = "main", fragmentEntry = "main";
  std::vector<UniformBuffer> uniforms;
  const Mesh* mesh = nullptr;
  uint32_t width = 512, height = 512;
  float background[4] = {0, 0, 0, 1};
};

class MinimalDraw {
 public:
  static std::unique_ptr<MinimalDraw> create(const MinimalDrawRequest& request, std::string* error);
  // Creates and destroys only the instance and the device; the milliseconds creation took, or -1.
  static double timeInstanceAndDevice();
  ~MinimalDraw();
  double instanceMs() const;    // instance + device creation
  double pipelineMs() const;    // shader modules + descriptor set layout + pipeline layout + pipeline
  double firstFrameMs() const;  // the frame create() draws once, right after the pipeline
  // Records, submits and waits for one frame (what the runtime's Timings::frameMs measures).
  double frameMs();
  // Copies the colour target to a host buffer and returns its RGBA8 bytes (the runtime's readbackMs).
  std::vector<uint8_t> readback(double* ms);

 private:
  struct Impl;
  explicit MinimalDraw(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fenyx::bench
