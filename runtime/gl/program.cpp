#include "gl/program.h"

#include <vector>

namespace fenyx::gl {

namespace {

GLenum shaderType(Stage s) {
  switch (s) {
    case Stage::Vertex:
      return GL_VERTEX_SHADER;
    case Stage::Fragment:
      return GL_FRAGMENT_SHADER;
    case Stage::Geometry:
      return GL_GEOMETRY_SHADER;
    case Stage::TessControl:
      return GL_TESS_CONTROL_SHADER;
    case Stage::TessEvaluation:
      return GL_TESS_EVALUATION_SHADER;
    case Stage::Compute:
      break;
  }
  return GL_COMPUTE_SHADER;
}

// The info log on one line: its lines joined with "; " (a driver's log is several).
std::string oneLine(std::string log) {
  while (!log.empty() && (log.back() == '\n' || log.back() == '\0' || log.back() == ' ')) log.pop_back();
  std::string out;
  for (char c : log) {
    if (c == '\n')
      out += "; ";
    else
      out += c;
  }
  return out;
}

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(size_t(length > 0 ? length : 1), '\0');
  glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
  return oneLine(std::string(log.data()));
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(size_t(length > 0 ? length : 1), '\0');
  glGetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
  return oneLine(std::string(log.data()));
}

bool compileStage(Stage stage, const std::string& source, Name* out, std::string* error) {
  Name shader = createShaderName(shaderType(stage));
  const char* text = source.c_str();
  const GLint length = GLint(source.size());
  glShaderSource(shader.get(), 1, &text, &length);
  glCompileShader(shader.get());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    *error = "the OpenGL driver rejected the " + std::string(stageInfo(stage).name) +
             " stage: " + shaderLog(shader.get());
    return false;
  }
  *out = std::move(shader);
  return true;
}

// The dialects cannot say where blocks and samplers are bound: the layout does.
bool bindResources(GLuint program, const Layout& layout, std::string* error) {
  for (const UniformBlock& block : layout.blocks) {
    const GLuint index = glGetUniformBlockIndex(program, block.name.c_str());
    if (index == GL_INVALID_INDEX) continue;  // declared by no stage, or unused and dropped by the linker
    GLint size = 0;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    // std140 places every member at its layout offset (the dialects pad): the block cannot be larger.
    if (size < 0 || uint32_t(size) > block.size) {
      *error = "uniform block '" + block.name + "' is " + std::to_string(size) +
               " bytes in OpenGL's std140, larger than the layout's " + std::to_string(block.size);
      return false;
    }
    glUniformBlockBinding(program, index, block.glBinding);
  }
  glUseProgram(program);
  for (const TextureBinding& t : layout.textures) {
    const GLint location = glGetUniformLocation(program, t.symbol.c_str());
    if (location >= 0) glUniform1i(location, GLint(t.glUnit));
  }
  glUseProgram(0);
  return true;
}

}  // namespace

bool buildProgram(const StageSources& sources, const Layout& layout, Name* program, std::string* error) {
  std::vector<Name> shaders;
  for (Stage s : layout.stages()) {
    const std::string* source = sources[size_t(s)];
    if (!source || source->empty()) {
      *error =
          "the draw request has no GLSL source for the layout's " + std::string(stageInfo(s).name) + " stage";
      return false;
    }
    if (!compileStage(s, *source, &shaders.emplace_back(), error)) return false;
  }
  Name linked = createProgramName();
  for (const Name& shader : shaders) glAttachShader(linked.get(), shader.get());
  glLinkProgram(linked.get());
  GLint ok = GL_FALSE;
  glGetProgramiv(linked.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    *error = "the OpenGL driver could not link the stages: " + programLog(linked.get());
    return false;
  }
  if (!bindResources(linked.get(), layout, error)) return false;
  *program = std::move(linked);
  return true;
}

}  // namespace fenyx::gl
