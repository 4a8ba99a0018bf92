// fenyx_three.js: a fenyx material in three.js, as a web engine embeds one. The material's
// `fenyx compile --target essl300` sources become a THREE.RawShaderMaterial, and its uniform
// blocks (FenyxFrame, FenyxLights, FenyxMaterial) are WebGL buffers this module fills from
// NAME.layout.json alone: each member at its std140 offset (row-major matrices, array strides), at
// the block's gl_binding point. three.js binds the textures (its own texture units) and the mesh's
// attributes by name, so the geometry carries fenyx's names (inPosition, inNormal, inUv...).
// docs/formats.md, "OpenGL and OpenGL ES", says what each field means.

const kAttributeNames = {position: "position", normal: "normal", uv: "uv", tangent: "tangent", color: "color",
                         uv1: "uv1"};

function withoutVersion(source) {  // three.js writes the #version line itself (glslVersion)
  return source.replace(/^#version 300 es\n/, "");
}

// One uniform block of the layout: its bytes, and writes of a member's values at its offset.
class Block {
  constructor(gl, description) {
    this.name = description.name;
    this.binding = description.gl_binding;
    this.bytes = new ArrayBuffer(description.size);
    this.view = new DataView(this.bytes);
    this.members = new Map(description.members.map((m) => [m.name, m]));
    this.buffer = gl.createBuffer();
    this.dirty = true;
  }
  has(name) {
    return this.members.has(name);
  }
  // values: numbers (a vector's components; a matrix row by row), or a THREE.Matrix4/Matrix3.
  set(name, values, index = 0) {
    const m = this.members.get(name);
    if (!m) return;
    let offset = m.offset + index * (m.array_stride || 0);
    if (values.isMatrix4 || values.isMatrix3) {
      const n = values.isMatrix4 ? 4 : 3;
      for (let r = 0; r < n; ++r)
        for (let c = 0; c < n; ++c)  // THREE's elements are column-major; fenyx's members row-major
          this.view.setFloat32(offset + 16 * r + 4 * c, values.elements[c * n + r], true);
    } else {
      const element = m.type.replace(/[0-9]+$/, "");
      for (const v of Array.isArray(values) ? values : [values]) {
        if (element === "int") this.view.setInt32(offset, v, true);
        else if (element === "uint" || element === "bool") this.view.setUint32(offset, Number(v), true);
        else this.view.setFloat32(offset, v, true);
        offset += 4;
      }
    }
    this.dirty = true;
  }
  bind(gl) {
    gl.bindBuffer(gl.UNIFORM_BUFFER, this.buffer);
    if (this.dirty) gl.bufferData(gl.UNIFORM_BUFFER, this.bytes, gl.DYNAMIC_DRAW);
    this.dirty = false;
    gl.bindBufferBase(gl.UNIFORM_BUFFER, this.binding, this.buffer);
  }
}

const kLightTypes = {directional: 0, point: 1, spot: 2};

// The material; `textures` maps the layout's texture names to THREE.Textures.
export function fenyxMaterial(THREE, renderer, {layout, vertexShader, fragmentShader, textures = {}}) {
  const gl = renderer.getContext();
  const state = layout.render_state || {cull: "none"};
  const material = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader: withoutVersion(vertexShader),
    fragmentShader: withoutVersion(fragmentShader),
    uniforms: {},
    side: state.cull === "back" ? THREE.FrontSide : state.cull === "front" ? THREE.BackSide : THREE.DoubleSide,
  });
  for (const t of layout.textures) material.uniforms[t.symbol] = {value: textures[t.name] || null};
  const usesHeight = (layout.gl_uniforms || []).some((u) => u.name === "fenyxViewportHeight");
  if (usesHeight) material.uniforms.fenyxViewportHeight = {value: 0};
  const blocks = new Map(layout.uniform_blocks.map((b) => [b.name, new Block(gl, b)]));
  const frame = blocks.get("FenyxFrame"), lights = blocks.get("FenyxLights"), params = blocks.get("FenyxMaterial");

  // The values: parameters by name (the layout's members of FenyxMaterial), the ambient light and
  // the lights; the frame's matrices come from attach.
  const fenyx = {
    blocks,
    setParameter(name, values) {
      if (params) params.set(name, values);
    },
    setAmbient(rgba) {
      frame.set("ambientLight", rgba);
    },
    // [{type, position, direction, diffuse, specular, attenuation, cosOuter, cosInner}]
    setLights(list) {
      if (!lights) return;
      lights.set("lightCount", list.length);
      list.forEach((l, i) => {
        lights.set("lightPosition", [...(l.position || [0, 0, 0]), 1], i);
        lights.set("lightDirection", [...(l.direction || [0, 0, -1]), 0], i);
        lights.set("lightDiffuse", l.diffuse || [1, 1, 1, 1], i);
        lights.set("lightSpecular", l.specular || [1, 1, 1, 1], i);
        lights.set("lightAttenuation", [...(l.attenuation || [1, 0, 0]), 0], i);
        lights.set("lightParams", [kLightTypes[l.type], l.cosOuter || 0, l.cosInner || 0, 0], i);
      });
    },
    // The program three.js compiled: its blocks at their binding points (GLSL ES 3.00 cannot
    // state them). Call after renderer.compile(scene, camera).
    bindProgram() {
      const program = renderer.properties.get(material).currentProgram;
      if (!program) throw new Error("compile the scene first (renderer.compile)");
      for (const b of blocks.values()) {
        const index = gl.getUniformBlockIndex(program.program, b.name);
        if (index !== gl.INVALID_INDEX) gl.uniformBlockBinding(program.program, index, b.binding);
      }
    },
    // The mesh drawn with the material: fenyx's attribute names beside three's, and the frame
    // block written from the mesh's and the camera's matrices before each draw (three.js's clip
    // space is OpenGL's, which the dialect expects).
    attach(mesh) {
      for (const v of layout.vertex_inputs) {
        const a = mesh.geometry.getAttribute(kAttributeNames[v.name]);
        if (a) mesh.geometry.setAttribute("in" + v.name[0].toUpperCase() + v.name.slice(1), a);
      }
      mesh.material = material;
      mesh.onBeforeRender = (r, scene, camera) => {
        const world = mesh.matrixWorld;
        const viewProjection = new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
        frame.set("world", world);
        frame.set("worldViewProjection", new THREE.Matrix4().multiplyMatrices(viewProjection, world));
        frame.set("normalMatrix", world.clone().invert().transpose());
        const eye = new THREE.Vector3().setFromMatrixPosition(camera.matrixWorld);
        frame.set("eyePosition", [eye.x, eye.y, eye.z]);
        frame.set("viewProjection", viewProjection);
        frame.set("worldInverse", world.clone().invert());
        frame.set("view", camera.matrixWorldInverse);
        frame.set("viewInverse", camera.matrixWorld);
        const size = r.getDrawingBufferSize(new THREE.Vector2());
        frame.set("viewportSize", [size.x, size.y]);
        if (usesHeight) material.uniforms.fenyxViewportHeight.value = size.y;
        for (const b of blocks.values()) b.bind(gl);
      };
    },
  };
  material.fenyx = fenyx;
  return material;
}
