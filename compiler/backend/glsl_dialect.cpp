// GLSL in its four profiles: 440 for Vulkan (resources in descriptor sets by layout qualifiers),
// and the OpenGL dialects 4.10 core, 3.30 core and ES 3.00 (docs/formats.md, "OpenGL and OpenGL
// ES"), which cannot state bindings or offsets: blocks are std140 with padding members where the
// layout leaves a gap, textures are combined sampler2Ds, and the layout's gl_binding and gl_unit
// say where the engine binds them. Varyings and builtins (gl_Position, gl_TessLevelOuter...) are
// globals and every stage is `void main()` in all four.
#include <algorithm>
#include <cctype>

#include "dialect.h"

namespace fenyx {

namespace {

// What a GLSL profile can state, and how it differs from GLSL 440 for Vulkan.
struct GlslProfile {
  Language language;        // its #version line is languageInfo's
  const char* description;  // in the header comment
  bool vulkan;              // set, binding and offset qualifiers; separate texture2D and sampler
  bool varyingLocations;    // location qualifiers on varyings (440, 410; 330 and ES 3.00 match by name)
  bool es;                  // precision statements; gl_FragCoord has its origin at the bottom left
};

constexpr GlslProfile kVulkan440{Language::Glsl, "GLSL 440 for Vulkan", true, true, false};
constexpr GlslProfile kGl410{Language::Glsl410, "GLSL 4.10 core for OpenGL 4.1", false, true, false};
constexpr GlslProfile kGl330{Language::Glsl330, "GLSL 3.30 core for OpenGL 3.3", false, false, false};
constexpr GlslProfile kEs300{Language::Essl300, "GLSL ES 3.00 for OpenGL ES 3.0 and WebGL 2", false, false,
                             true};

std::string memberType(const std::string& t) {
  if (t == "float2") return "vec2";
  if (t == "float3") return "vec3";
  if (t == "float4") return "vec4";
  return t;  // float, uint
}

// The per-vertex array a stage after the vertex stage reads: vWorldPosition -> inWorldPosition.
std::string arrayedName(int varying) {
  return "in" + std::string(kVaryings[varying].glslName).substr(1);
}

// std140 alignment of a block member (arrays and matrices: 16), for the padding the OpenGL
// dialects declare in place of offset qualifiers.
uint32_t std140Alignment(const BlockMember& m) {
  if (m.arraySize || isMatrix(m.type)) return 16;
  const int n = widthOf(m.type);
  return n == 1 ? 4 : n == 2 ? 8 : 16;
}

class GlslDialect final : public Dialect {
 public:
  explicit constexpr GlslDialect(const GlslProfile& profile) : profile_(profile) {}

  std::string vector(int components) const override { return "vec" + std::to_string(components); }
  std::string matrix4() const override { return "mat4"; }
  std::string matrix3() const override { return "mat3"; }
  std::string intVector2() const override { return "ivec2"; }
  std::string vectorName(Scalar s, int n) const override {
    static constexpr const char* kScalar[] = {"float", "int", "uint", "bool"};
    static constexpr const char* kPrefix[] = {"vec", "ivec", "uvec", "bvec"};
    if (n <= 1) return kScalar[int(s)];
    return kPrefix[int(s)] + std::to_string(n);
  }
  std::string compare(const char* infix, const std::string& a, const std::string& b, int n) const override {
    if (n <= 1) return a + " " + infix + " " + b;
    const std::string op = infix;
    const char* fn = op == "<"    ? "lessThan"
                     : op == "<=" ? "lessThanEqual"
                     : op == ">"  ? "greaterThan"
                     : op == ">=" ? "greaterThanEqual"
                     : op == "==" ? "equal"
                                  : "notEqual";
    return std::string(fn) + "(" + a + ", " + b + ")";
  }
  // GLSL's && and || take scalars only: bool vectors go through uint's bitwise & and |.
  std::string logical(const char* infix, const std::string& a, const std::string& b, int n) const override {
    if (n <= 1) return a + " " + infix + " " + b;
    const std::string u = vectorName(Scalar::Uint, n), bv = vectorName(Scalar::Bool, n);
    return bv + "(" + u + "(" + a + ") " + infix[0] + " " + u + "(" + b + "))";
  }
  std::string logicalNot(const std::string& a, int n) const override {
    return n <= 1 ? "!" + a : "not(" + a + ")";
  }
  // GLSL 4.50 and ES 3.10 have mix(x, y, bvec) for every element; before them it takes floats only,
  // so every dialect (440 for Vulkan too) picks integer and bool components one by one.
  std::string selectEach(const std::string& condition, const std::string& a, const std::string& b,
                         Type t) const override {
    if (scalarOf(t) == Scalar::Float)
      return "mix(" + b + ", " + a + ", " + condition + ")";  // mix picks its second argument where true
    auto component = [](const std::string& e, int i) {        // e.x, or (e).x for more than a name
      const bool name =
          std::all_of(e.begin(), e.end(), [](char ch) { return std::isalnum(ch) || ch == '_'; });
      return (name ? e : "(" + e + ")") + "." + "xyzw"[i];
    };
    std::string s = typeName(t) + "(";
    for (int i = 0; i < widthOf(t); ++i)
      s += (i ? ", " : "") + component(condition, i) + " ? " + component(a, i) + " : " + component(b, i);
    return s + ")";
  }
  std::string bitcast(Scalar from, Type to, const std::string& a) const override {
    const Scalar s = scalarOf(to);
    if (from != Scalar::Float && s != Scalar::Float)
      return typeName(to) + "(" + a + ")";  // int <-> uint: bits kept
    if (s == Scalar::Float)
      return std::string(from == Scalar::Int ? "intBitsToFloat(" : "uintBitsToFloat(") + a + ")";
    return std::string(s == Scalar::Int ? "floatBitsToInt(" : "floatBitsToUint(") + a + ")";
  }
  std::string intVector2Zero() const override { return "ivec2(0)"; }
  std::string vectorConstant(Type t, const std::vector<std::string>& components, bool same) const override {
    if (same) return typeName(t) + "(" + components[0] + ")";
    std::string s = typeName(t) + "(";
    for (size_t i = 0; i < components.size(); ++i) s += (i ? ", " : "") + components[i];
    return s + ")";
  }
  std::string floatFromBits(const std::string& bits) const override {
    return "uintBitsToFloat(" + bits + ")";
  }
  std::string arrayOf(const std::string& element, const std::vector<std::string>& items) const override {
    std::string s = element + "[" + std::to_string(items.size()) + "](";
    for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
    return s + ")";
  }
  const ir::Spelling& spelling(const ir::OpInfo& info) const override {
    // OpenGL's window y grows upwards, Vulkan's (and fenyx's screen space) downwards.
    static constexpr ir::Spelling kDdyDown{ir::Form::Call, "-dFdy"};
    if (!profile_.vulkan && info.op == ir::Op::Ddy) return kDdyDown;
    return info.glsl;
  }
  std::string splat(Type t, const std::string& x) const override { return typeName(t) + "(" + x + ")"; }
  std::string saturate(const std::string& x) const override { return "clamp(" + x + ", 0.0, 1.0)"; }
  std::string lerp() const override { return "mix"; }
  std::string normalize(const std::string& x, int) const override { return "normalize(" + x + ")"; }
  std::string reflect(const std::string& i, const std::string& n, int) const override {
    return "reflect(" + i + ", " + n + ")";
  }
  std::string transform(const std::string& matrix, const std::string& vector, bool primary) const override {
    const std::string product = matrix + " * " + vector;
    return primary ? "(" + product + ")" : product;
  }
  std::string upper3x3(const std::string& matrix) const override { return "mat3(" + matrix + ")"; }
  std::string matrixFromColumns(Type matrix, const std::vector<std::string>& columns) const override {
    std::string s = typeName(matrix) + "(";
    for (size_t i = 0; i < columns.size(); ++i) s += (i ? ", " : "") + columns[i];
    return s + ")";
  }
  std::string matrixColumn(const std::string& matrix, int column) const override {
    return matrix + "[" + std::to_string(column) + "]";
  }
  bool hasInverse() const override { return true; }
  // Desktop GL moves gl_FragCoord's origin to the top left (declarePixelInputs); ES cannot, so it
  // flips y with the render target's height, a uniform the layout lists (gl_uniforms).
  std::string fragCoord() const override {
    return profile_.es ? "vec2(gl_FragCoord.x, fenyxViewportHeight - gl_FragCoord.y)" : "gl_FragCoord.xy";
  }
  std::string frontFacing() const override { return "(gl_FrontFacing ? 1.0 : 0.0)"; }
  std::string frontFacingBool() const override { return "gl_FrontFacing"; }
  void declarePixelInputs(Writer& w, const VaryingMask& mask, bool, bool fragCoord) const override {
    declareVaryings(w, mask, "in", false);
    if (fragCoord && !profile_.vulkan)
      w.line(profile_.es ? "uniform float fenyxViewportHeight;  // the render target's height in pixels"
                         : "layout(origin_upper_left) in vec4 gl_FragCoord;");
  }
  std::string sample(const std::string& texture, const std::string& sampler,
                     const std::string& uv) const override {
    return "texture(" + combined(texture, sampler) + ", " + uv + ")";
  }
  std::string sampleLevelZero(const std::string& texture, const std::string& sampler,
                              const std::string& uv) const override {
    return "textureLod(" + combined(texture, sampler) + ", " + uv + ", 0.0)";
  }
  std::string imageLoad(const std::string& image, const std::string& at) const override {
    return "imageLoad(" + image + ", " + at + ")";
  }
  std::string imageStore(const std::string& image, const std::string& at,
                         const std::string& value) const override {
    return "imageStore(" + image + ", " + at + ", " + value + ");";
  }
  std::string countedLoop(const char* i, int count) const override {
    const std::string n = std::to_string(count);
    return std::string("for (int ") + i + " = 0; " + i + " < " + n + "; ++" + i + ") {";
  }

  std::string vertexAttribute(const std::string& name) const override {
    return "in" + std::string(1, char(name[0] - 'a' + 'A')) + name.substr(1);
  }
  std::string varyingIn(int varying) const override { return kVaryings[varying].glslName; }
  std::string varyingOut(int varying) const override { return kVaryings[varying].glslName; }
  std::string primitiveInput(int varying, const std::string& index) const override {
    return arrayedName(varying) + "[" + index + "]";
  }
  std::string patchInput(int varying, const std::string& index) const override {
    return primitiveInput(varying, index);
  }
  std::string clipPositionIn(const std::string& index) const override {
    return "gl_in[" + index + "].gl_Position";
  }
  std::string clipPositionOut() const override { return "gl_Position"; }
  std::string tessLevelOuter(int edge) const override {
    return "gl_TessLevelOuter[" + std::to_string(edge) + "]";
  }
  std::string tessLevelInner() const override { return "gl_TessLevelInner[0]"; }
  std::string tessLevelInnerIn() const override { return tessLevelInner(); }

  void declareBlock(Writer& w, const UniformBlock& b) const override {
    if (!profile_.vulkan) return declareGlBlock(w, b);
    w.line("layout(std140, set = " + std::to_string(b.set) + ", binding = " + std::to_string(b.binding) +
           ") uniform " + b.name + " {");
    w.indent();
    for (const BlockMember& m : b.members) {
      const bool rowMajor = isMatrix(m.type) && m.rowMajor;
      std::string q = "layout(offset = " + std::to_string(m.offset) + (rowMajor ? ", row_major" : "") + ") ";
      w.line(q + memberDeclaration(m));
    }
    w.dedent();
    w.line("};");
  }
  void declareTexture(Writer& w, const TextureBinding& t) const override {
    if (!profile_.vulkan) {
      w.line("uniform sampler2D " + t.symbol + ";  // texture unit " + std::to_string(t.glUnit));
      return;
    }
    const std::string set = std::to_string(t.set);
    w.line("layout(set = " + set + ", binding = " + std::to_string(t.textureBinding) +
           ") uniform texture2D " + t.symbol + ";");
    w.line("layout(set = " + set + ", binding = " + std::to_string(t.samplerBinding) + ") uniform sampler " +
           t.samplerSymbol + ";");
  }
  void declareStorageImage(Writer& w, const StorageImage& s) const override {
    w.line("layout(set = " + std::to_string(s.set) + ", binding = " + std::to_string(s.binding) +
           ", rgba8) uniform " + (s.write ? "writeonly" : "readonly") + " image2D " + s.symbol + ";");
  }
  void declareVertexAttributes(Writer& w, const std::vector<VertexInput>& inputs) const override {
    for (const VertexInput& v : inputs)
      w.line("layout(location = " + std::to_string(v.location) + ") in " + typeName(v.type) + " " +
             vertexAttribute(v.name) + ";");
  }
  void declareInputs(Writer& w, const char*, const VaryingMask& mask, bool arrayed) const override {
    declareVaryings(w, mask, "in", arrayed);
  }
  void declareOutputs(Writer& w, const char*, const VaryingMask& mask) const override {
    declareVaryings(w, mask, "out", false);
  }
  void declarePrimitives(Writer& w, const char* in, const char* out, int maxVertices) const override {
    w.line(std::string("layout(") + in + ") in;");
    w.line(std::string("layout(") + out + ", max_vertices = " + std::to_string(maxVertices) + ") out;");
    w.line();
  }
  void declareFragmentOutput(Writer& w) const override {
    w.line("layout(location = 0) out vec4 fragColor;");
    w.line();
  }
  void declareWorkgroupSize(Writer& w) const override {
    const std::string n = std::to_string(kPostLocalSize);
    w.line("layout(local_size_x = " + n + ", local_size_y = " + n + ", local_size_z = 1) in;");
  }
  void declareControlPointInterface(Writer& w, const VaryingMask& points) const override {
    w.line("layout(vertices = 3) out;");
    w.line();
    declareVaryings(w, points, "in", true);
    for (int i = 0; i < kVaryingCount; ++i)
      if (points[size_t(i)])
        w.line("layout(location = " + std::to_string(i) + ") out " + memberType(kVaryings[i].type) + " tc" +
               std::string(kVaryings[i].glslName).substr(1) + "[];");
  }
  void declareTessEvaluationInterface(Writer& w, const VaryingMask& points,
                                      const VaryingMask& out) const override {
    w.line("layout(triangles, equal_spacing, ccw) in;");
    w.line();
    declareVaryings(w, points, "in", true);
    declareVaryings(w, out, "out", false);
  }

  void beginEntryPoint(Writer& w, EntryPoint) const override {
    w.line("void main() {");
    w.indent();
  }
  void beginOutput(Writer&, const char*) const override {}
  void returnOutput(Writer&) const override {}
  std::string fragmentResult(const std::string& color) const override { return "fragColor = " + color + ";"; }
  void emitVertex(Writer& w) const override { w.line("EmitVertex();"); }
  void endPrimitive(Writer& w) const override { w.line("EndPrimitive();"); }
  void declarePixelAndSize(Writer& w, const std::string& image) const override {
    w.line("ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);");
    w.line("ivec2 size = imageSize(" + image + ");");
  }
  void declareTessCoord(Writer& w) const override { w.line("vec3 b = gl_TessCoord;"); }
  void tessControlEntryPoints(Writer& w, const VaryingMask& points,
                              const std::function<void(Writer&)>& factors) const override {
    w.line("void main() {");
    w.indent();
    for (int i = 0; i < kVaryingCount; ++i) {
      if (!points[size_t(i)]) continue;
      const std::string n = std::string(kVaryings[i].glslName).substr(1);
      w.line("tc" + n + "[gl_InvocationID] = in" + n + "[gl_InvocationID];");
    }
    w.line("gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;");
    w.line("if (gl_InvocationID == 0) {");
    w.indent();
    factors(w);
    w.dedent();
    w.line("}");
    w.dedent();
    w.line("}");
  }

 protected:
  const char* versionDirective() const override { return languageInfo(profile_.language).version; }
  const char* description() const override { return profile_.description; }
  void prelude(Writer& w) const override {
    if (!profile_.es) return;
    // ES has no default float precision in the fragment stage, and samplers default to lowp.
    w.line("precision highp float;");
    w.line("precision highp int;");
    w.line("precision highp sampler2D;");
    w.line();
  }

 private:
  const GlslProfile& profile_;

  // In GLSL 440 a sampler2D is made where it is sampled from the texture and the sampler; the
  // OpenGL dialects declare one sampler2D named after the texture.
  std::string combined(const std::string& texture, const std::string& sampler) const {
    return profile_.vulkan ? "sampler2D(" + texture + ", " + sampler + ")" : texture;
  }
  std::string memberDeclaration(const BlockMember& m) const {
    return typeName(m.type) + " " + m.symbol + (m.arraySize ? "[" + std::to_string(m.arraySize) + "]" : "") +
           ";";
  }
  // std140 places each member at the next offset its alignment allows; where the layout's offset
  // is further on, scalar padding members fill the gap (their names say where they are).
  void declareGlBlock(Writer& w, const UniformBlock& b) const {
    w.line("layout(std140) uniform " + b.name + " {  // binding point " + std::to_string(b.glBinding));
    w.indent();
    std::string pad = b.name;  // FenyxMaterial -> fenyxMaterialPad8
    pad[0] = char(pad[0] - 'A' + 'a');
    uint32_t next = 0;
    for (const BlockMember& m : b.members) {
      const uint32_t align = std140Alignment(m);
      for (; (next + align - 1) / align * align < m.offset; next += 4)
        w.line("float " + pad + "Pad" + std::to_string(next) + ";");
      const bool rowMajor = isMatrix(m.type) && m.rowMajor;
      w.line(std::string(rowMajor ? "layout(row_major) " : "") + memberDeclaration(m));
      next = m.offset + m.size;
    }
    w.dedent();
    w.line("};");
  }
  // `layout(location = i) [flat] in|out TYPE NAME[[]];` for each varying of mask.
  void declareVaryings(Writer& w, const VaryingMask& mask, const char* direction, bool arrayed) const {
    for (int i = 0; i < kVaryingCount; ++i) {
      if (!mask[size_t(i)]) continue;
      const std::string name = arrayed ? arrayedName(i) + "[]" : std::string(kVaryings[i].glslName);
      const std::string location =
          profile_.varyingLocations ? "layout(location = " + std::to_string(i) + ") " : "";
      w.line(location + (kVaryings[i].flat ? "flat " : "") + direction + " " + memberType(kVaryings[i].type) +
             " " + name + ";");
    }
  }
};

}  // namespace

const Dialect& glslDialect(Language language) {
  static const GlslDialect vulkan(kVulkan440), gl410(kGl410), gl330(kGl330), es300(kEs300);
  switch (language) {
    case Language::Glsl410:
      return gl410;
    case Language::Glsl330:
      return gl330;
    case Language::Essl300:
      return es300;
    default:
      return vulkan;
  }
}

}  // namespace fenyx
