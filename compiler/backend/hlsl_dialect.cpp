// HLSL, shader model 5 style, that FXC (D3D11), DXC and glslang's HLSL front end all parse: every
// resource's register is its Vulkan binding (glslang's default mapping: binding = register number,
// set = space), varyings are struct members with semantics, each stage's entry point taking and
// returning them. The two things only SPIR-V needs, a location declaration order cannot give and
// the storage image's format, are attributes behind `#ifdef __spirv__` (docs/formats.md, "HLSL for
// D3D compilers").
#include "dialect.h"

namespace fenyx {

namespace {

// `register(t3)`, or `register(t3, space1)` outside set 0.
std::string registerOf(char letter, uint32_t number, uint32_t set) {
  return "register(" + std::string(1, letter) + std::to_string(number) +
         (set ? ", space" + std::to_string(set) : "") + ")";
}

// glslang numbers the stage inputs (and outputs) that have no location in declaration order, from
// 0, skipping those that have one. So the members whose location is the count of unattributed ones
// before them need nothing; the others (after a gap: a varying the stage does not pass) get
// FENYX_LOCATION, which is [[vk::location(N)]] under __spirv__ and nothing for D3D, whose
// compilers link stages by semantic.
class LocationAttributes {
 public:
  std::string operator()(uint32_t location) {
    if (location == implicit_) {
      ++implicit_;
      return "";
    }
    return "FENYX_LOCATION(" + std::to_string(location) + ") ";
  }

 private:
  uint32_t implicit_ = 0;
};

// FXC (shader model 5.0) has samplers s0-s15 and textures t0-t127. A material with more than 6
// texture parameters has samplers past s15 (docs/formats.md, "HLSL for D3D compilers"): the line
// says so, for whoever feeds the file to FXC; glslang, DXC and Vulkan take such registers.
constexpr uint32_t kFxcSamplers = 16, kFxcTextures = 128;
constexpr const char* kPastFxc = "  // past FXC's range (shader model 5.0); DXC, glslang and Vulkan take it";

// `struct NAME { float4 clipPosition : SV_Position; ...the varyings of mask };`
void declareVaryingStruct(Writer& w, const char* name, const VaryingMask& mask, bool frontFacing = false) {
  w.line(std::string("struct ") + name + " {");
  w.indent();
  w.line("float4 clipPosition : SV_Position;");
  if (frontFacing) w.line("bool frontFacing : SV_IsFrontFace;");
  LocationAttributes location;
  for (int i = 0; i < kVaryingCount; ++i)
    if (mask[size_t(i)])
      w.line(location(uint32_t(i)) + (kVaryings[i].flat ? "nointerpolation " : "") + kVaryings[i].type + " " +
             kVaryings[i].name + " : " + kVaryings[i].semantic + ";");
  w.dedent();
  w.line("};");
}

void declarePatchConstants(Writer& w) {
  w.line("struct PatchConstants {");
  w.indent();
  w.line("float edges[3] : SV_TessFactor;");
  w.line("float inside : SV_InsideTessFactor;");
  w.dedent();
  w.line("};");
}

std::string list(const std::vector<std::string>& items) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s;
}

class HlslDialect final : public Dialect {
 public:
  std::string vector(int components) const override { return "float" + std::to_string(components); }
  std::string matrix4() const override { return "float4x4"; }
  std::string matrix3() const override { return "float3x3"; }
  std::string intVector2() const override { return "int2"; }
  std::string vectorName(Scalar s, int n) const override {
    static constexpr const char* kScalar[] = {"float", "int", "uint", "bool"};
    return kScalar[int(s)] + (n <= 1 ? std::string() : std::to_string(n));
  }
  std::string compare(const char* infix, const std::string& a, const std::string& b, int) const override {
    return a + " " + infix + " " + b;
  }
  std::string logical(const char* infix, const std::string& a, const std::string& b, int) const override {
    return a + " " + infix + " " + b;
  }
  std::string logicalNot(const std::string& a, int) const override { return "!" + a; }
  std::string selectEach(const std::string& condition, const std::string& a, const std::string& b,
                         Type) const override {
    return condition + " ? " + a + " : " + b;
  }
  std::string bitcast(Scalar, Type to, const std::string& a) const override {
    const Scalar s = scalarOf(to);
    return std::string(s == Scalar::Float ? "asfloat(" : s == Scalar::Int ? "asint(" : "asuint(") + a + ")";
  }
  std::string intVector2Zero() const override { return "int2(0, 0)"; }
  std::string vectorConstant(Type t, const std::vector<std::string>& components, bool) const override {
    return typeName(t) + "(" + list(components) + ")";
  }
  std::string floatFromBits(const std::string& bits) const override { return "asfloat(" + bits + ")"; }
  std::string arrayOf(const std::string&, const std::vector<std::string>& items) const override {
    return "{" + list(items) + "}";
  }
  const ir::Spelling& spelling(const ir::OpInfo& info) const override { return info.hlsl; }
  std::string splat(Type t, const std::string& x) const override {
    return "((" + typeName(t) + ")" + x + ")";
  }
  std::string saturate(const std::string& x) const override { return "saturate(" + x + ")"; }
  std::string lerp() const override { return "lerp"; }
  // HLSL has normalize and reflect for vectors only (glslang calls a scalar argument ambiguous):
  // for a float they are written out, x / |x| and i - 2 n i n, as GLSL computes them.
  std::string normalize(const std::string& x, int components) const override {
    if (components == 1) return x + " / abs(" + x + ")";
    return "normalize(" + x + ")";
  }
  std::string reflect(const std::string& i, const std::string& n, int components) const override {
    if (components == 1) return i + " - 2.0 * " + n + " * " + i + " * " + n;
    return "reflect(" + i + ", " + n + ")";
  }
  std::string transform(const std::string& matrix, const std::string& vector, bool) const override {
    return "mul(" + matrix + ", " + vector + ")";
  }
  std::string upper3x3(const std::string& matrix) const override { return "((float3x3)" + matrix + ")"; }
  // The constructor's arguments are rows: the columns make the transpose.
  std::string matrixFromColumns(Type matrix, const std::vector<std::string>& columns) const override {
    return "transpose(" + typeName(matrix) + "(" + list(columns) + "))";
  }
  std::string matrixColumn(const std::string& matrix, int column) const override {
    return "transpose(" + matrix + ")[" + std::to_string(column) + "]";
  }
  bool hasInverse() const override { return false; }
  std::string fragCoord() const override { return "input.clipPosition.xy"; }
  std::string frontFacing() const override { return "(input.frontFacing ? 1.0 : 0.0)"; }
  std::string frontFacingBool() const override { return "input.frontFacing"; }
  void declarePixelInputs(Writer& w, const VaryingMask& mask, bool frontFacing, bool) const override {
    declareVaryingStruct(w, "PixelInput", mask, frontFacing);
    w.line();
  }
  std::string sample(const std::string& texture, const std::string& sampler,
                     const std::string& uv) const override {
    return texture + ".Sample(" + sampler + ", " + uv + ")";
  }
  std::string sampleLevelZero(const std::string& texture, const std::string& sampler,
                              const std::string& uv) const override {
    return texture + ".SampleLevel(" + sampler + ", " + uv + ", 0.0)";
  }
  std::string imageLoad(const std::string& image, const std::string& at) const override {
    return image + "[" + at + "]";
  }
  std::string imageStore(const std::string& image, const std::string& at,
                         const std::string& value) const override {
    return image + "[" + at + "] = " + value + ";";
  }
  std::string countedLoop(const char* i, int count) const override {
    const std::string n = std::to_string(count) + "u";
    return std::string("for (uint ") + i + " = 0u; " + i + " < " + n + "; ++" + i + ") {";
  }

  std::string vertexAttribute(const std::string& name) const override { return "input." + name; }
  std::string varyingIn(int varying) const override {
    return std::string("input.") + kVaryings[varying].name;
  }
  std::string varyingOut(int varying) const override {
    return std::string("output.") + kVaryings[varying].name;
  }
  std::string primitiveInput(int varying, const std::string& index) const override {
    return "input[" + index + "]." + kVaryings[varying].name;
  }
  std::string patchInput(int varying, const std::string& index) const override {
    return "patch[" + index + "]." + kVaryings[varying].name;
  }
  std::string clipPositionIn(const std::string& index) const override {
    return "input[" + index + "].clipPosition";
  }
  std::string clipPositionOut() const override { return "output.clipPosition"; }
  std::string tessLevelOuter(int edge) const override { return "c.edges[" + std::to_string(edge) + "]"; }
  std::string tessLevelInner() const override { return "c.inside"; }
  std::string tessLevelInnerIn() const override { return "constants.inside"; }

  void declareBlock(Writer& w, const UniformBlock& b) const override {
    w.line("cbuffer " + b.name + " : " + registerOf('b', b.hlslRegister, b.set) + " {");
    w.indent();
    for (const BlockMember& m : b.members) {
      const std::string type = (isMatrix(m.type) && m.rowMajor ? "row_major " : "") + typeName(m.type);
      w.line(type + " " + m.symbol + (m.arraySize ? "[" + std::to_string(m.arraySize) + "]" : "") +
             " : packoffset(c" + std::to_string(m.offset / 16) + ");");
    }
    w.dedent();
    w.line("};");
  }
  void declareTexture(Writer& w, const TextureBinding& t) const override {
    w.line("Texture2D<float4> " + t.symbol + " : " + registerOf('t', t.hlslRegister, t.set) + ";" +
           (t.hlslRegister >= kFxcTextures ? kPastFxc : ""));
    w.line("SamplerState " + t.samplerSymbol + " : " + registerOf('s', t.samplerHlslRegister, t.set) + ";" +
           (t.samplerHlslRegister >= kFxcSamplers ? kPastFxc : ""));
  }
  void declareStorageImage(Writer& w, const StorageImage& s) const override {
    // Without the format glslang would take float4's, rgba32f; the image is rgba8.
    w.line("FENYX_FORMAT_RGBA8 RWTexture2D<float4> " + s.symbol + " : " +
           registerOf('u', s.hlslRegister, s.set) + ";");
  }
  void declareVertexAttributes(Writer& w, const std::vector<VertexInput>& inputs) const override {
    w.line("struct VertexInput {");
    w.indent();
    LocationAttributes location;
    for (const VertexInput& v : inputs)
      w.line(location(v.location) + typeName(v.type) + " " + v.name + " : " + v.semantic + ";");
    w.dedent();
    w.line("};");
    w.line();
  }
  void declareInputs(Writer& w, const char* structName, const VaryingMask& mask, bool) const override {
    declareVaryingStruct(w, structName, mask);
    w.line();
  }
  void declareOutputs(Writer& w, const char* structName, const VaryingMask& mask) const override {
    declareVaryingStruct(w, structName, mask);
  }
  void declarePrimitives(Writer&, const char*, const char*, int) const override {}  // in the signature
  void declareFragmentOutput(Writer&) const override {}                             // the return value
  void declareWorkgroupSize(Writer&) const override {}                              // [numthreads]
  void declareControlPointInterface(Writer& w, const VaryingMask& points) const override {
    declareVaryingStruct(w, "ControlPoint", points);
    w.line();
    declarePatchConstants(w);
  }
  void declareTessEvaluationInterface(Writer& w, const VaryingMask& points,
                                      const VaryingMask& out) const override {
    declareVaryingStruct(w, "ControlPoint", points);
    w.line();
    declarePatchConstants(w);
    w.line();
    declareVaryingStruct(w, "DomainOutput", out);
  }

  void beginEntryPoint(Writer& w, EntryPoint e) const override {
    switch (e) {
      case EntryPoint::Vertex:
        w.line("VertexOutput main(VertexInput input) {");
        break;
      case EntryPoint::Fragment:
        w.line("float4 main(PixelInput input) : SV_Target0 {");
        break;
      case EntryPoint::Geometry:
        w.line("[maxvertexcount(3)]");
        w.line("void main(triangle GeometryInput input[3], inout TriangleStream<GeometryOutput> stream) {");
        break;
      case EntryPoint::Sprite:
        w.line("[maxvertexcount(4)]");
        w.line("void main(point GeometryInput input[1], inout TriangleStream<GeometryOutput> stream) {");
        break;
      case EntryPoint::TessEvaluation:
        w.line("[domain(\"tri\")]");
        w.line("DomainOutput main(PatchConstants constants, float3 b : SV_DomainLocation,");
        w.line("                  const OutputPatch<ControlPoint, 3> patch) {");
        break;
      case EntryPoint::Compute: {
        const std::string n = std::to_string(kPostLocalSize);
        w.line("[numthreads(" + n + ", " + n + ", 1)]");
        w.line("void main(uint3 dispatchThread : SV_DispatchThreadID) {");
        break;
      }
    }
    w.indent();
  }
  void beginOutput(Writer& w, const char* structName) const override {
    w.line(std::string(structName) + " output;");
  }
  void returnOutput(Writer& w) const override { w.line("return output;"); }
  std::string fragmentResult(const std::string& color) const override { return "return " + color + ";"; }
  void emitVertex(Writer& w) const override { w.line("stream.Append(output);"); }
  void endPrimitive(Writer& w) const override { w.line("stream.RestartStrip();"); }
  void declarePixelAndSize(Writer& w, const std::string& image) const override {
    w.line("int2 pixel = int2(dispatchThread.xy);");
    w.line("uint width, height;");
    w.line(image + ".GetDimensions(width, height);");
    w.line("int2 size = int2(width, height);");
  }
  void declareTessCoord(Writer&) const override {}  // the SV_DomainLocation parameter
  void tessControlEntryPoints(Writer& w, const VaryingMask&,
                              const std::function<void(Writer&)>& factors) const override {
    w.line("PatchConstants patchConstants(InputPatch<ControlPoint, 3> patch) {");
    w.indent();
    w.line("PatchConstants c;");
    factors(w);
    w.line("return c;");
    w.dedent();
    w.line("}");
    w.line();
    w.line("[domain(\"tri\")]");
    w.line("[partitioning(\"integer\")]");
    w.line("[outputtopology(\"triangle_ccw\")]");
    w.line("[outputcontrolpoints(3)]");
    w.line("[patchconstantfunc(\"patchConstants\")]");
    w.line("ControlPoint main(InputPatch<ControlPoint, 3> patch, uint id : SV_OutputControlPointID) {");
    w.indent();
    w.line("return patch[id];");
    w.dedent();
    w.line("}");
  }

 protected:
  const char* versionDirective() const override { return ""; }
  const char* description() const override { return "HLSL, shader model 5 style"; }
  void prelude(Writer& w) const override {
    w.line("// SPIR-V only (glslang, and DXC with -spirv, define __spirv__): locations that declaration");
    w.line("// order does not give, and the storage format. D3D links stages by semantic.");
    w.line("#ifdef __spirv__");
    w.line("#define FENYX_LOCATION(n) [[vk::location(n)]]");
    w.line("#define FENYX_FORMAT_RGBA8 [[spv::format_rgba8]]");
    w.line("#else");
    w.line("#define FENYX_LOCATION(n)");
    w.line("#define FENYX_FORMAT_RGBA8");
    w.line("#endif");
    w.line();
  }
};

}  // namespace

const Dialect& hlslDialect() {
  static const HlslDialect dialect;
  return dialect;
}

}  // namespace fenyx
