#include "frame.h"

#include <cstring>

#include "vk_check.h"

namespace fenyx::vk {

bool createRenderTarget(const VulkanDevice& gpu, VkRenderPass renderPass, uint32_t width, uint32_t height,
                        VkImageUsageFlags extraColorUsage, RenderTarget* out, std::string* error,
                        VkFormat colorFormat) {
  VkDevice device = gpu.device.get();
  if (!createDeviceImage(
          gpu, width, height, colorFormat,
          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | extraColorUsage,
          VK_IMAGE_ASPECT_COLOR_BIT, &out->color, error) ||
      !createDeviceImage(gpu, width, height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                         VK_IMAGE_ASPECT_DEPTH_BIT, &out->depth, error) ||
      !createHostBuffer(gpu, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        &out->readback, error))
    return false;
  VkImageView views[2] = {out->color.view.get(), out->depth.view.get()};
  VkFramebufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  info.renderPass = renderPass;
  info.attachmentCount = 2;
  info.pAttachments = views;
  info.width = width;
  info.height = height;
  info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  if (!check(vkCreateFramebuffer(device, &info, nullptr, &framebuffer), "vkCreateFramebuffer", error))
    return false;
  out->framebuffer = FramebufferHandle(device, framebuffer);
  out->width = width;
  out->height = height;
  return true;
}

bool checkMesh(const Mesh& mesh, std::string* error) {
  if (!mesh.points && mesh.indices.size() % 3 != 0) {
    *error = "mesh has " + std::to_string(mesh.indices.size()) + " indices, not a multiple of 3";
    return false;
  }
  if (mesh.indices.size() > UINT32_MAX) {
    *error = "mesh has more than 2^32-1 indices";
    return false;
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.vertices.size()) {
      *error = "mesh index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
               ", but there are " + std::to_string(mesh.vertices.size()) + " vertices";
      return false;
    }
  }
  return true;
}

bool createMeshBuffers(const VulkanDevice& gpu, const Mesh& mesh, MeshBuffers* out, std::string* error) {
  if (mesh.indices.empty()) return true;  // nothing to draw: the frame is background only
  size_t vertexBytes = mesh.vertices.size() * sizeof(Vertex),
         indexBytes = mesh.indices.size() * sizeof(uint32_t);
  if (!createHostBuffer(gpu, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, &out->vertices, error) ||
      !createHostBuffer(gpu, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, &out->indices, error))
    return false;
  std::memcpy(out->vertices.mapped, mesh.vertices.data(), vertexBytes);
  std::memcpy(out->indices.mapped, mesh.indices.data(), indexBytes);
  out->indexCount = static_cast<uint32_t>(mesh.indices.size());
  return true;
}

void recordFrame(VkCommandBuffer cmd, VkRenderPass renderPass, const RenderTarget& target,
                 const std::vector<FrameDraw>& draws, const std::array<float, 4>& background) {
  VkClearValue clears[2]{};
  for (int i = 0; i < 4; ++i) clears[0].color.float32[i] = background[i];
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  begin.renderPass = renderPass;
  begin.framebuffer = target.framebuffer.get();
  begin.renderArea = {{0, 0}, {target.width, target.height}};
  begin.clearValueCount = 2;
  begin.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  for (const FrameDraw& draw : draws) {
    if (draw.mesh->indexCount == 0) continue;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline->pipeline.get());
    if (draw.bindings->set != VK_NULL_HANDLE)
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline->layout.get(), 0, 1,
                              &draw.bindings->set, 0, nullptr);
    VkBuffer vertexBuffer = draw.mesh->vertices.buffer.get();
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
    vkCmdBindIndexBuffer(cmd, draw.mesh->indices.buffer.get(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, draw.mesh->indexCount, 1, 0, 0, 0);
  }
  vkCmdEndRenderPass(cmd);
}

void recordReadback(VkCommandBuffer cmd, const RenderTarget& target) {
  recordReadback(cmd, target, target.color.image.get());
}

void recordReadback(VkCommandBuffer cmd, const RenderTarget& target, VkImage image) {
  VkBufferImageCopy region{};
  region.bufferRowLength = 0;  // tightly packed
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {target.width, target.height, 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.readback.buffer.get(), 1,
                         &region);
  VkBufferMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.buffer = target.readback.buffer.get();
  barrier.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1,
                       &barrier, 0, nullptr);
}

void copyReadback(const RenderTarget& target, Image* out) {
  out->width = target.width;
  out->height = target.height;
  out->rgba.resize(size_t(target.width) * target.height * 4);
  std::memcpy(out->rgba.data(), target.readback.mapped, out->rgba.size());
}

}  // namespace fenyx::vk
