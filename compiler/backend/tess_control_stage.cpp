// The tessellation control (hull) stage.
#include "backend/printer.h"
#include "dialect.h"
#include "tessellation_resources.h"
#include "varyings.h"

namespace fenyx {

// Passes the triangle's three control points through and sets its tessellation factors: one
// constant, or per edge from the distance of the edge's midpoint to the eye (neighbouring patches
// compute the same factor for a shared edge, so no cracks open between them).
PrintedSource printTessControlStage(const Layout& layout, Language language) {
  const Dialect& d = Dialect::of(language);
  Writer w;
  d.header(w, layout.material, "Tessellation control");
  const TessellationConfig& t = layout.tessellation;
  const VaryingMask points = controlPoints(layout);
  d.declareControlPointInterface(w, points);
  w.line();
  declareTessellationResources(w, layout, d, true);
  const std::string f3 = d.vector(3);
  if (t.lod) {
    w.line("// View-dependent LOD: the factor falls linearly from " + floatLiteral(t.maxFactor) +
           " at distance " + floatLiteral(t.near) + " to " + floatLiteral(t.minFactor) + " at " +
           floatLiteral(t.far) + ".");
    w.line("float edgeFactor(" + f3 + " a, " + f3 + " b) {");
    w.indent();
    w.line("float d = distance(eyePosition, 0.5 * (a + b));");
    w.line("return " + d.lerp() + "(" + floatLiteral(t.maxFactor) + ", " + floatLiteral(t.minFactor) +
           ", clamp((d - " + floatLiteral(t.near) + ") / " + floatLiteral(t.far - t.near) + ", 0.0, 1.0));");
    w.dedent();
    w.line("}");
    w.line();
  }
  // Edge i is the one opposite vertex i, in both languages.
  auto edge = [&](int i) {
    return t.lod ? "edgeFactor(" + d.patchInput(kWorldPositionVarying, std::to_string((i + 1) % 3)) + ", " +
                       d.patchInput(kWorldPositionVarying, std::to_string((i + 2) % 3)) + ")"
                 : floatLiteral(t.factor);
  };
  d.tessControlEntryPoints(w, points, [&](Writer& body) {
    for (int i = 0; i < 3; ++i) body.line(d.tessLevelOuter(i) + " = " + edge(i) + ";");
    body.line(d.tessLevelInner() + " = max(" + d.tessLevelOuter(0) + ", max(" + d.tessLevelOuter(1) + ", " +
              d.tessLevelOuter(2) + "));");
  });
  return w.take();
}

}  // namespace fenyx
