// The tessellation evaluation (domain) stage.
#include "backend/printer.h"
#include "dialect.h"
#include "expression_printer.h"
#include "integer_helpers.h"
#include "matrix_helpers.h"
#include "noise_helpers.h"
#include "tessellation_resources.h"
#include "varyings.h"

namespace fenyx {

// Interpolates the patch at the tessellator's barycentric coordinates and, for a displaced
// material, moves the point along the normal by the displacement graph and recomputes the normal
// from two nearby displaced points.
PrintedSource printTessEvaluationStage(const ir::Module* displacement, const Layout& layout,
                                       Language language) {
  const Dialect& d = Dialect::of(language);
  Writer w;
  d.header(w, layout.material, "Tessellation evaluation");
  const VaryingMask out = surfaceWrites(layout), points = controlPoints(layout);
  const std::string f2 = d.vector(2), f3 = d.vector(3);
  d.declareTessEvaluationInterface(w, points, out);
  w.line();
  declareTessellationResources(w, layout, d, false);
  if (displacement) {
    declareNoiseHelpers(w, *displacement, d);
    declareIntegerHelpers(w, *displacement);
    declareMatrixHelpers(w, *displacement, d);
    w.line("// The displacement graph: a distance along the normal at a point of the undisplaced surface.");
    w.line("float displacementAt(" + f3 + " worldPosition, " + f3 + " worldNormal, " + f2 + " uv) {");
    w.indent();
    w.line("return " + printStatements(*displacement, layout, d, w, true) + ";");
    w.dedent();
    w.line("}");
    w.line();
  }
  // The surface point at barycentric coordinates b of the patch, displaced.
  w.line(f3 + " surfaceAt(" + f3 + " b, " + f3 + " positions[3], " + f3 + " normals[3], " + f2 +
         " uvs[3]) {");
  w.indent();
  w.line(f3 + " p = b.x * positions[0] + b.y * positions[1] + b.z * positions[2];");
  if (displacement) {
    w.line(f3 + " n = b.x * normals[0] + b.y * normals[1] + b.z * normals[2];");
    w.line(f2 + " uv = b.x * uvs[0] + b.y * uvs[1] + b.z * uvs[2];");
    w.line("return p + normalize(n) * displacementAt(p, n, uv);");
  } else {
    w.line("return p;");
  }
  w.dedent();
  w.line("}");
  w.line();
  d.beginEntryPoint(w, EntryPoint::TessEvaluation);
  // The patch's three values of a varying; zeros where the vertex stage does not write it (then
  // nothing reads it).
  auto corners = [&](int varying, Type type, bool written) {
    std::vector<std::string> items;
    for (int i = 0; i < 3; ++i)
      items.push_back(written ? d.patchInput(varying, std::to_string(i)) : d.zero(type));
    return d.arrayOf(d.typeName(type), items);
  };
  w.line(f3 + " positions[3] = " + corners(kWorldPositionVarying, Type::Float3, true) + ";");
  w.line(f3 + " normals[3] = " + corners(kWorldNormalVarying, Type::Float3, points[kWorldNormalVarying]) +
         ";");
  w.line(f2 + " uvs[3] = " + corners(kUvVarying, Type::Float2, points[kUvVarying]) + ";");
  d.declareTessCoord(w);
  d.beginOutput(w, "DomainOutput");
  w.line(f3 + " position = surfaceAt(b, positions, normals, uvs);");
  w.line(f3 + " interpolatedNormal = b.x * normals[0] + b.y * normals[1] + b.z * normals[2];");
  w.line(f3 + " normal = interpolatedNormal;");
  if (displacement) {
    w.line("// The displaced surface's normal: central differences along the patch's two edge directions,");
    w.line("// half a tessellated segment each way (a step the displacement's own resolution, a texture's");
    w.line("// included, does not drown in rounding), turned to the interpolated normal's side.");
    w.line("float h = 0.5 / " + d.tessLevelInnerIn() + ";");
    w.line(f3 + " alongSecond = " + f3 + "(-h, h, 0.0);");
    w.line(f3 + " alongThird = " + f3 + "(-h, 0.0, h);");
    w.line(
        f3 +
        " towardsSecond = surfaceAt(b + alongSecond, positions, normals, uvs) - surfaceAt(b - alongSecond, "
        "positions, normals, uvs);");
    w.line(f3 +
           " towardsThird = surfaceAt(b + alongThird, positions, normals, uvs) - surfaceAt(b - alongThird, "
           "positions, normals, uvs);");
    w.line("normal = normalize(cross(towardsSecond, towardsThird));");
    w.line("if (dot(normal, interpolatedNormal) < 0.0) normal = -normal;");
  }
  w.line(d.clipPositionOut() + " = " + d.transform("viewProjection", d.vector(4) + "(position, 1.0)", false) +
         ";");
  if (out[kWorldPositionVarying]) w.line(d.varyingOut(kWorldPositionVarying) + " = position;");
  if (out[kWorldNormalVarying]) w.line(d.varyingOut(kWorldNormalVarying) + " = normal;");
  if (out[kUvVarying]) w.line(d.varyingOut(kUvVarying) + " = b.x * uvs[0] + b.y * uvs[1] + b.z * uvs[2];");
  // The other mesh attributes are interpolated over the patch as they are (the displacement does not
  // move them).
  for (int v : {kWorldTangentVarying, kColorVarying, kUv1Varying})
    if (out[size_t(v)])
      w.line(d.varyingOut(v) + " = b.x * " + d.patchInput(v, "0") + " + b.y * " + d.patchInput(v, "1") +
             " + b.z * " + d.patchInput(v, "2") + ";");
  d.returnOutput(w);
  w.dedent();
  w.line("}");
  return w.take();
}

}  // namespace fenyx
