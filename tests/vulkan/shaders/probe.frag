#version 440
// Reads one kind of member, chosen by a uint, so that each test checks exactly one layout rule.
layout(location = 0) in vec2 inUv;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec4 outColor;

layout(std140, set = 0, binding = 0) uniform Probe {
  uint select;                          // offset 0
  layout(row_major) mat4 rowMatrix;     // offset 16, row r at 16 + 16*r
  layout(column_major) mat4 colMatrix;  // offset 80, column c at 80 + 16*c
  vec4 colors[3];                       // offset 144, stride 16
  float weights[4];                     // offset 192, stride 16
  vec2 pair;                            // offset 256
};

// m[c][r] is row r, column c: four elements off the diagonal, each transposed twin different.
vec4 offDiagonal(mat4 m) { return vec4(m[0][1], m[1][0], m[2][3], m[3][2]); }

void main() {
  vec4 unused = 0.0 * vec4(inUv, inNormal.xy);
  if (select == 0u)
    outColor = offDiagonal(rowMatrix);
  else if (select == 1u)
    outColor = offDiagonal(colMatrix);
  else if (select == 2u)
    outColor = colors[2];
  else if (select == 3u)
    outColor = vec4(weights[1], weights[3], pair.x, pair.y);
  else
    outColor = vec4(1.0, 0.0, 1.0, 1.0);
  outColor += unused;
}
