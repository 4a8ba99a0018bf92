// fenyx_render_bench: the runtime's time per scene, split as vk::Timings splits it (instance and
// device creation, pipeline creation, frame, readback), and its frame against a minimal
// hand-written Vulkan draw (minimal_draw.h) of the same 512x512 sphere with the same SPIR-V and
// the same uniform bytes, alternating in one loop. See bench/README.md.
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "driver/compile.h"
#include "inputs/material_inputs.h"
#include "inputs/scene_uniforms.h"
#include "minimal_draw.h"
#include "render/render.h"
#include "scene/scene.h"
#include "vulkan/binding_plan.h"
#include "vulkan/renderer.h"
#include "vulkan/uniforms.h"

namespace fs = std::filesystem;
using namespace fenyx;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

// The seed material on a 512x512 sphere under a point light (perspective, both hemispheres lit
// and in shadow, a highlight): the scene both paths draw.
std::string sphereScene() {
  static const std::string path = [] {
    const fs::path dir = fs::temp_directory_path() / ("fenyx_render_bench_" + std::to_string(getpid()));
    fs::create_directories(dir);
    const fs::path scene = dir / "sphere.scene.json";
    std::ofstream(scene) << R"({
  "fenyx": 1,
  "material": ")" << (fs::path(FENYX_SOURCE_DIR) / "graphs" / "seed_phong.json").string()
                         << R"(",
  "mesh": "sphere",
  "camera": { "eye": [0, 0, 3.2], "perspective": { "fov_y_deg": 45 } },
  "ambient": [0.2, 0.2, 0.2, 1],
  "lights": [ { "type": "point", "position": [2, 2, 3], "diffuse": [1, 0.95, 0.9, 1] } ],
  "width": 512, "height": 512
})";
    return scene.string();
  }();
  return path;
}

// What render.cpp does before it draws: the scene, the compiled material (static lights) and the
// uniform values, kept for repeated draws.
struct Prepared {
  Scene scene;
  std::optional<Material> material;
  MaterialInputs inputs;
  CompiledMaterial compiled;
  vk::DrawRequest request;
  bench::MinimalDrawRequest minimal;
};

const Prepared& prepared() {
  static std::unique_ptr<Prepared> p = [] {
    auto p = std::make_unique<Prepared>();
    DiagnosticList diags;
    std::optional<Scene> scene = loadScene(sphereScene(), diags);
    if (!scene) throw std::runtime_error(diags.format());
    p->scene = std::move(*scene);
    p->material = loadMaterial(p->scene.objects.at(0).materialPath, diags);
    std::optional<MaterialInputs> inputs =
        resolveMaterialInputs(*p->material, p->scene, p->scene.objects.at(0), 16384, diags);
    if (!p->material || !inputs) throw std::runtime_error(diags.format());
    p->inputs = std::move(*inputs);
    CompileOptions options;
    options.lights.dynamic = false;
    for (const Light& l : p->scene.lights) options.lights.staticTypes.push_back(l.type);
    CompileResult r = compileMaterial(*p->material, options);
    if (!r.output) throw std::runtime_error(r.diags.format());
    p->compiled = std::move(*r.output);
    vk::DrawRequest& q = p->request;
    q.spirv[Stage::Vertex] = &p->compiled.spirv(Stage::Vertex, Language::Glsl);
    q.spirv[Stage::Fragment] = &p->compiled.spirv(Stage::Fragment, Language::Glsl);
    q.layout = &p->compiled.layout;
    q.uniforms = sceneUniforms(p->compiled.layout, p->scene, p->scene.objects.at(0), *p->material, p->inputs);
    q.mesh = p->scene.objects.at(0).mesh.get();
    q.width = p->scene.width;
    q.height = p->scene.height;
    // The same bytes for the minimal draw, from the same layout.
    vk::MaterialPlan layout;
    std::vector<std::vector<uint8_t>> blocks;
    std::string error;
    if (!vk::planMaterial(p->compiled.layout, &layout, &error) ||
        !vk::fillUniformBlocks(layout, q.uniforms, &blocks, &error))
      throw std::runtime_error(error);
    bench::MinimalDrawRequest& m = p->minimal;
    m.vertexSpirv = p->compiled.spirv(Stage::Vertex, Language::Glsl);
    m.fragmentSpirv = p->compiled.spirv(Stage::Fragment, Language::Glsl);
    m.vertexEntry = layout.entryPoint(Stage::Vertex);
    m.fragmentEntry = layout.entryPoint(Stage::Fragment);
    for (size_t i = 0; i < layout.uniformBlocks.size(); ++i)
      m.uniforms.push_back({layout.uniformBlocks[i].binding,
                            (layout.uniformBlocks[i].stages & VK_SHADER_STAGE_VERTEX_BIT) != 0,
                            (layout.uniformBlocks[i].stages & VK_SHADER_STAGE_FRAGMENT_BIT) != 0, blocks[i]});
    m.mesh = p->scene.objects.at(0).mesh.get();
    m.width = q.width;
    m.height = q.height;
    return p;
  }();
  return *p;
}

vk::Context& context() {
  static std::unique_ptr<vk::Context> ctx = [] {
    std::string error;
    auto c = vk::Context::create({}, &error);
    if (!c) throw std::runtime_error(error);
    return c;
  }();
  return *ctx;
}

// Instance and device creation in a fresh process (the first one in a process also loads the
// Vulkan loader's manifests and the lavapipe driver): each iteration forks a child that creates
// them and sends back the milliseconds it measured. Registered first: no Vulkan before it.
bool gVulkanUsed = false;

void BM_InstanceFirstUse(benchmark::State& state, bool fenyxRuntime) {
  if (gVulkanUsed) {
    state.SkipWithError("Vulkan was used in this process already: run BM_InstanceFirstUse first");
    return;
  }
  for (auto _ : state) {
    int fds[2];
    if (pipe(fds) != 0) return state.SkipWithError("pipe");
    const pid_t pid = fork();
    if (pid == 0) {
      double ms = -1;
      if (fenyxRuntime) {  // Context::create: instance, device, pipeline cache, render pass, command pool
        const auto start = std::chrono::steady_clock::now();
        std::string error;
        auto c = vk::Context::create({}, &error);
        if (c)
          ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      } else {
        ms = bench::MinimalDraw::timeInstanceAndDevice();
      }
      (void)!write(fds[1], &ms, sizeof ms);
      _exit(0);
    }
    close(fds[1]);
    double ms = -1;
    (void)!read(fds[0], &ms, sizeof ms);
    close(fds[0]);
    waitpid(pid, nullptr, 0);
    if (ms < 0) return state.SkipWithError("no lavapipe device");
    state.SetIterationTime(ms / 1000);
  }
}

// fenyx render of the sphere scene through Renderer, as `fenyx render` does it (scene and
// material loading, compilation, pipeline, frame, readback), one Renderer for all iterations.
void BM_RenderScene(benchmark::State& state, RenderPath via) {
  gVulkanUsed = true;
  Renderer renderer;
  RenderOptions options;
  options.via = via;
  std::vector<double> instance, pipeline, frame, readback;
  for (auto _ : state) {
    RenderResult r = renderer.render(sphereScene(), options);
    if (!r.image) {
      state.SkipWithError((r.deviceError + r.diags.format()).c_str());
      return;
    }
    instance.push_back(r.timings.instanceMs);
    pipeline.push_back(r.timings.pipelineMs);
    frame.push_back(r.timings.frameMs);
    readback.push_back(r.timings.readbackMs);
  }
  if (via == RenderPath::Cpu) return;
  state.counters["instance_ms"] = median(instance);
  state.counters["pipeline_ms"] = median(pipeline);
  state.counters["frame_ms"] = median(frame);
  state.counters["readback_ms"] = median(readback);
}

// One fenyx draw (vk::Context::draw with the compiled material) and one minimal frame per
// iteration; the reported time is fenyx's frame, the counters the medians of both and their ratio.
void BM_FrameVsMinimal(benchmark::State& state) {
  gVulkanUsed = true;
  const Prepared& p = prepared();
  vk::Context& ctx = context();
  std::string error;
  auto minimal = bench::MinimalDraw::create(p.minimal, &error);
  if (!minimal) {
    state.SkipWithError(error.c_str());
    return;
  }
  Image image;
  std::vector<double> fenyxFrame, minimalFrame, fenyxPipeline, fenyxReadback, minimalReadback;
  bool fenyxFirst = true;
  for (auto _ : state) {
    vk::Timings t;
    double minimalMs = 0;
    auto drawFenyx = [&] {
      if (!ctx.draw(p.request, &image, &error, &t)) state.SkipWithError(error.c_str());
    };
    if (fenyxFirst) {
      drawFenyx();
      minimalMs = minimal->frameMs();
    } else {
      minimalMs = minimal->frameMs();
      drawFenyx();
    }
    fenyxFirst = !fenyxFirst;
    fenyxFrame.push_back(t.frameMs);
    fenyxPipeline.push_back(t.pipelineMs);
    fenyxReadback.push_back(t.readbackMs);
    minimalFrame.push_back(minimalMs);
    state.SetIterationTime(t.frameMs / 1000);
  }
  double readbackMs = 0;
  const std::vector<uint8_t> pixels = minimal->readback(&readbackMs);
  int worst = 0;
  for (size_t i = 0; i < pixels.size() && i < image.rgba.size(); ++i)
    worst = std::max(worst, std::abs(int(pixels[i]) - int(image.rgba[i])));
  state.counters["fenyx_frame_ms"] = median(fenyxFrame);
  state.counters["minimal_frame_ms"] = median(minimalFrame);
  state.counters["frame_ratio"] = median(fenyxFrame) / median(minimalFrame);
  state.counters["fenyx_pipeline_ms"] = median(fenyxPipeline);
  state.counters["minimal_pipeline_ms"] = minimal->pipelineMs();
  state.counters["fenyx_readback_ms"] = median(fenyxReadback);
  state.counters["minimal_readback_ms"] = readbackMs;
  state.counters["minimal_first_frame_ms"] = minimal->firstFrameMs();
  state.counters["max_pixel_diff"] = worst;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_InstanceFirstUse/fenyx", BM_InstanceFirstUse, true)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->Iterations(7);
  benchmark::RegisterBenchmark("BM_InstanceFirstUse/minimal", BM_InstanceFirstUse, false)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->Iterations(7);
  benchmark::RegisterBenchmark("BM_RenderScene/glsl", BM_RenderScene, RenderPath::Glsl)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_RenderScene/hlsl", BM_RenderScene, RenderPath::Hlsl)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_RenderScene/cpu", BM_RenderScene, RenderPath::Cpu)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_FrameVsMinimal/sphere512", BM_FrameVsMinimal)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->MinTime(2.0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove_all(fs::temp_directory_path() / ("fenyx_render_bench_" + std::to_string(getpid())), ec);
  return 0;
}
