// The vertex stage: the mesh's vertex in world and clip space, and the varyings the later stages read.
#include "backend/printer.h"
#include "dialect.h"
#include "varyings.h"

namespace fenyx {

PrintedSource printVertexStage(const Layout& layout, Language language) {
  const Dialect& d = Dialect::of(language);
  Writer w;
  d.header(w, "", "Vertex");
  d.declareBlock(w, *layout.block(kFrameBlock));
  w.line();
  const VaryingMask writes = vertexWrites(layout);
  const bool position = writes[kWorldPositionVarying], normal = writes[kWorldNormalVarying],
             uv = writes[kUvVarying];
  d.declareVertexAttributes(w, normal, uv);
  d.declareOutputs(w, "VertexOutput", writes);
  w.line();
  d.beginEntryPoint(w, EntryPoint::Vertex);
  d.beginOutput(w, "VertexOutput");
  w.line(d.vector(4) + " modelPosition = " + d.vector(4) + "(" + d.vertexAttribute("position") + ", 1.0);");
  w.line(d.clipPositionOut() + " = " + d.transform("worldViewProjection", "modelPosition", false) + ";");
  if (position)
    w.line(d.varyingOut(kWorldPositionVarying) + " = " + d.transform("world", "modelPosition", true) +
           ".xyz;");
  if (normal) {
    w.line(
        "// The inverse-transpose of World keeps normals perpendicular under shear and non-uniform scale.");
    w.line(d.varyingOut(kWorldNormalVarying) + " = " +
           d.transform("normalMatrix", d.vector(4) + "(" + d.vertexAttribute("normal") + ", 0.0)", true) +
           ".xyz;");
  }
  if (uv) w.line(d.varyingOut(kUvVarying) + " = " + d.vertexAttribute("uv") + ";");
  d.returnOutput(w);
  w.dedent();
  w.line("}");
  return w.take();
}

}  // namespace fenyx
