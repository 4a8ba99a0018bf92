// The fragment stage: the material's graph, shading one interpolated surface point.
#include "backend/printer.h"
#include "dialect.h"
#include "expression_printer.h"
#include "integer_helpers.h"
#include "matrix_helpers.h"
#include "noise_helpers.h"
#include "varyings.h"

namespace fenyx {

PrintedSource printFragmentStage(const ir::Module& m, const Layout& layout, Language language) {
  if (m.postProcess) return printComputeStage(m, layout, language);
  const Dialect& d = Dialect::of(language);
  Writer w;
  d.header(w, layout.material, "Fragment");
  for (const UniformBlock& b : layout.blocks)
    if (b.fragment) {
      d.declareBlock(w, b);
      w.line();
    }
  for (const TextureBinding& t : layout.textures)
    if (t.fragment) d.declareTexture(w, t);
  if (!layout.textures.empty()) w.line();
  const RenderState state = layout.state();
  bool frontFacing = state.doubleSided, fragCoord = false;
  for (const ir::Inst& inst : m.insts) {
    frontFacing |= inst.op == ir::Op::FrontFacing;
    fragCoord |= inst.op == ir::Op::FragCoord;
  }
  d.declarePixelInputs(w, fragmentReads(layout), frontFacing, fragCoord);
  d.declareFragmentOutput(w);
  declareNoiseHelpers(w, m, d);
  declareIntegerHelpers(w, m);
  declareMatrixHelpers(w, m, d);
  d.beginEntryPoint(w, EntryPoint::Fragment);
  const std::string color = printStatements(m, layout, d, w);
  if (state.blend == BlendMode::Masked) {
    // Alpha cut-out: the fragment is not written at all (colour or depth) below the cutoff.
    w.line("// render_state: masked, alpha_cutoff " + floatLiteral(state.alphaCutoff) + ".");
    w.line("if ((" + color + ").a < " + floatLiteral(state.alphaCutoff) + ") discard;");
  }
  w.line(d.fragmentResult(color));
  w.dedent();
  w.line("}");
  return w.take();
}

}  // namespace fenyx
