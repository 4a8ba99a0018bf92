// A post-process graph's compute stage: one invocation shades one pixel of the rendered image.
#include "backend/printer.h"
#include "dialect.h"
#include "expression_printer.h"
#include "integer_helpers.h"
#include "matrix_helpers.h"
#include "noise_helpers.h"

namespace fenyx {

PrintedSource printComputeStage(const ir::Module& m, const Layout& layout, Language language) {
  if (!m.postProcess) return printFragmentStage(m, layout, language);
  const Dialect& d = Dialect::of(language);
  Writer w;
  d.header(w, layout.material, "Compute");
  d.declareWorkgroupSize(w);
  for (const StorageImage& s : layout.storageImages) d.declareStorageImage(w, s);
  w.line();
  for (const UniformBlock& b : layout.blocks)
    if (b.compute) {
      d.declareBlock(w, b);
      w.line();
    }
  declareNoiseHelpers(w, m, d);
  declareIntegerHelpers(w, m);
  declareMatrixHelpers(w, m, d);
  d.beginEntryPoint(w, EntryPoint::Compute);
  d.declarePixelAndSize(w, "sourceImage");
  const std::string n = std::to_string(kPostLocalSize);
  w.line("// The dispatch covers the image in " + n + " x " + n +
         " groups: invocations past its edge have no pixel.");
  w.line("if (pixel.x >= size.x || pixel.y >= size.y) return;");
  w.line(d.imageStore("targetImage", "pixel", printStatements(m, layout, d, w)));
  w.dedent();
  w.line("}");
  return w.take();
}

}  // namespace fenyx
