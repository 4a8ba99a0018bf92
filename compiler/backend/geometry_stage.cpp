// The geometry stage: per-triangle values for the fragment stage, or a sprite's quad per point.
#include "backend/printer.h"
#include "dialect.h"
#include "varyings.h"

namespace fenyx {

namespace {

// Emits the vertex the loop body wrote, closes the loop over the primitive's vertices, ends the
// primitive and the entry point: how both geometry stages end.
PrintedSource finishPrimitive(Writer& w, const Dialect& d) {
  d.emitVertex(w);
  w.dedent();
  w.line("}");
  d.endPrimitive(w);
  w.dedent();
  w.line("}");
  return w.take();
}

// A sprite material's geometry stage: each point becomes a square of spriteSize world units facing
// the camera (a strip of two triangles), with uv (0, 0) at its top-left corner as on the plane and
// the normal towards the camera.
PrintedSource printSpriteStage(const Layout& layout, const Dialect& d) {
  Writer w;
  d.header(w, layout.material, "Geometry");
  const VaryingMask in = surfaceWrites(layout), out = fragmentReads(layout);
  d.declarePrimitives(w, "points", "triangle_strip", 4);
  d.declareInputs(w, "GeometryInput", in, true);
  d.declareOutputs(w, "GeometryOutput", out);
  w.line();
  d.declareBlock(w, *layout.block(kFrameBlock));
  w.line();
  const std::string size = floatLiteral(layout.spriteSize);
  const std::string f2 = d.vector(2), f3 = d.vector(3);
  d.beginEntryPoint(w, EntryPoint::Sprite);
  w.line("const " + f2 + " corners[4] = " +
         d.arrayOf(f2, {f2 + "(0.0, 0.0)", f2 + "(0.0, 1.0)", f2 + "(1.0, 0.0)", f2 + "(1.0, 1.0)"}) + ";");
  w.line(f3 + " towardsCamera = cross(cameraRight, cameraUp);");
  w.line(d.countedLoop("i", 4));
  w.indent();
  w.line(f3 + " position = " + d.primitiveInput(kWorldPositionVarying, "0") + " + (corners[i].x - 0.5) * " +
         size + " * cameraRight + (0.5 - corners[i].y) * " + size + " * cameraUp;");
  d.beginOutput(w, "GeometryOutput");
  w.line(d.clipPositionOut() + " = " + d.transform("viewProjection", d.vector(4) + "(position, 1.0)", false) +
         ";");
  if (out[kWorldPositionVarying]) w.line(d.varyingOut(kWorldPositionVarying) + " = position;");
  if (out[kWorldNormalVarying]) w.line(d.varyingOut(kWorldNormalVarying) + " = towardsCamera;");
  if (out[kUvVarying]) w.line(d.varyingOut(kUvVarying) + " = corners[i];");
  return finishPrimitive(w, d);
}

}  // namespace

// Passes each triangle through unchanged and adds the per-triangle values the material reads: the
// face normal and the barycentric coordinates of the three corners (interpolated by the rasterizer).
PrintedSource printGeometryStage(const Layout& layout, Language language) {
  const Dialect& d = Dialect::of(language);
  if (layout.sprites) return printSpriteStage(layout, d);
  Writer w;
  d.header(w, layout.material, "Geometry");
  const VaryingMask in = surfaceWrites(layout), out = fragmentReads(layout);
  const bool faceNormal = out[kFaceNormalVarying], barycentric = out[kBarycentricVarying];
  d.declarePrimitives(w, "triangles", "triangle_strip", 3);
  d.declareInputs(w, "GeometryInput", in, true);
  d.declareOutputs(w, "GeometryOutput", out);
  w.line();
  d.beginEntryPoint(w, EntryPoint::Geometry);
  const std::string f3 = d.vector(3);
  auto at = [&](int varying, const char* index) { return d.primitiveInput(varying, index); };
  if (faceNormal) {
    w.line(
        "// The normal of the triangle's plane, turned to the side its vertex normals point to: the same "
        "for either winding and under a mirroring world matrix.");
    w.line(f3 + " faceNormal = normalize(cross(" + at(0, "1") + " - " + at(0, "0") + ", " + at(0, "2") +
           " - " + at(0, "0") + "));");
    w.line("if (dot(faceNormal, " + at(1, "0") + " + " + at(1, "1") + " + " + at(1, "2") +
           ") < 0.0) faceNormal = -faceNormal;");
  }
  if (barycentric)
    w.line("const " + f3 + " corners[3] = " +
           d.arrayOf(f3, {f3 + "(1.0, 0.0, 0.0)", f3 + "(0.0, 1.0, 0.0)", f3 + "(0.0, 0.0, 1.0)"}) + ";");
  w.line(d.countedLoop("i", 3));
  w.indent();
  d.beginOutput(w, "GeometryOutput");
  w.line(d.clipPositionOut() + " = " + d.clipPositionIn("i") + ";");
  for (int v = 0; v < kVaryingCount; ++v)
    if (isVertexVarying(v) && out[size_t(v)]) w.line(d.varyingOut(v) + " = " + at(v, "i") + ";");
  if (faceNormal) w.line(d.varyingOut(kFaceNormalVarying) + " = faceNormal;");
  if (barycentric) w.line(d.varyingOut(kBarycentricVarying) + " = corners[i];");
  return finishPrimitive(w, d);
}

}  // namespace fenyx
