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
  const bool position = writes[kWorldPositionVarying], normal = writes[kWorldNormalVarying];
  // The attributes read: position, and those whose varying this stage writes.
  std::vector<VertexInput> reads;
  for (const VertexInput& v : layout.vertexInputs)
    if (v.name == "position" || writes[size_t(varyingOfAttribute(v.name))]) reads.push_back(v);
  d.declareVertexAttributes(w, reads);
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
  if (writes[kWorldTangentVarying]) {
    const std::string tangent = d.vertexAttribute("tangent");
    w.line("// The tangent is a direction on the surface: World carries it. A mirroring World (negative");
    w.line("// determinant) turns the bitangent, w * cross(normal, tangent), around: w follows.");
    w.line(d.varyingOut(kWorldTangentVarying) + " = " + d.vector(4) + "(" +
           d.transform("world", d.vector(4) + "(" + tangent + ".xyz, 0.0)", true) + ".xyz, " + tangent +
           ".w * (determinant(" + d.upper3x3("world") + ") < 0.0 ? -1.0 : 1.0));");
  }
  // The attributes that pass through as they are.
  for (const VertexInput& v : reads)
    if (v.name == "uv" || v.name == "color" || v.name == "uv1")
      w.line(d.varyingOut(varyingOfAttribute(v.name)) + " = " + d.vertexAttribute(v.name) + ";");
  d.returnOutput(w);
  w.dedent();
  w.line("}");
  return w.take();
}

}  // namespace fenyx
