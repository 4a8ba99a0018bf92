// fenyx_webgl.js: draws a fenyx WebGL 2 scene (runtime/web/webgl_scene.h, docs/formats.md "WebGL 2
// scenes") with fenyx's essl300 shaders, the way a WebGL engine binds them: uniform blocks at their
// gl_binding points, combined samplers at their texture units, attributes at their locations,
// fenyxViewportHeight where the fragment stage reads frag_coord. No dependencies; one global,
// `fenyxWebGl`, so that a page can load it with a plain <script> tag.
"use strict";

const fenyxWebGl = (() => {
  function bytesOf(base64) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return bytes;
  }

  function compile(gl, type, source, what) {
    const shader = gl.createShader(type);
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
      throw new Error(what + " does not compile: " + gl.getShaderInfoLog(shader));
    return shader;
  }

  function program(gl, object) {
    const p = gl.createProgram();
    gl.attachShader(p, compile(gl, gl.VERTEX_SHADER, object.vertex, object.material + " vertex stage"));
    gl.attachShader(p, compile(gl, gl.FRAGMENT_SHADER, object.fragment, object.material + " fragment stage"));
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS))
      throw new Error(object.material + " does not link: " + gl.getProgramInfoLog(p));
    return p;
  }

  const kWrap = (gl, name) => ({repeat: gl.REPEAT, clamp: gl.CLAMP_TO_EDGE, mirror: gl.MIRRORED_REPEAT})[name];

  // The texture's levels (fenyx's own mip chain, as the Vulkan path uploads it) and its sampler
  // state on the texture, at its unit.
  function texture(gl, p, t) {
    const tex = gl.createTexture();
    gl.activeTexture(gl.TEXTURE0 + t.unit);
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    t.levels.forEach((level, i) => {
      gl.texImage2D(gl.TEXTURE_2D, i, t.srgb ? gl.SRGB8_ALPHA8 : gl.RGBA8, level.width, level.height, 0, gl.RGBA,
                    gl.UNSIGNED_BYTE, bytesOf(level.rgba));
    });
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, t.levels.length - 1);
    const nearest = t.filter === "nearest";
    const min = t.mipmaps ? (nearest ? gl.NEAREST_MIPMAP_LINEAR : gl.LINEAR_MIPMAP_LINEAR)
                          : (nearest ? gl.NEAREST : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, min);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, nearest ? gl.NEAREST : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, kWrap(gl, t.wrap[0]));
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, kWrap(gl, t.wrap[1]));
    const location = gl.getUniformLocation(p, t.symbol);
    if (location) gl.uniform1i(location, t.unit);
    return tex;
  }

  function renderState(gl, r) {
    if (r.cull === "none") gl.disable(gl.CULL_FACE);
    else {
      gl.enable(gl.CULL_FACE);
      gl.cullFace(r.cull === "back" ? gl.BACK : gl.FRONT);
    }
    gl.frontFace(gl.CCW);  // the layout's front_face: counter_clockwise
    if (r.depth_test) {
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(gl.LESS);
    } else {
      gl.disable(gl.DEPTH_TEST);
    }
    gl.depthMask(r.depth_write);
    if (r.blend) {
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFuncSeparate(...r.blend.map((f) => gl[f]));
    } else {
      gl.disable(gl.BLEND);
    }
  }

  // What an object needs drawn, made once per object and context: a page that redraws the scene as
  // its parameters change (the gallery) does not compile or upload anything again.
  const prepared = new WeakMap();

  function prepare(gl, object) {
    const known = prepared.get(object);
    if (known && known.gl === gl) return known;
    const p = program(gl, object);
    gl.useProgram(p);
    const blocks = [];
    for (const b of object.blocks) {
      const index = gl.getUniformBlockIndex(p, b.name);
      if (index === gl.INVALID_INDEX) continue;  // neither stage reads it
      gl.uniformBlockBinding(p, index, b.binding);
      blocks.push({block: b, buffer: gl.createBuffer()});
    }
    const textures = object.textures.map((t) => {
      const tex = texture(gl, p, t);
      return {unit: t.unit, tex};
    });
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    for (const a of object.attributes) {
      const buffer = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(bytesOf(a.data).buffer), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(a.location);
      gl.vertexAttribPointer(a.location, a.components, gl.FLOAT, false, 0, 0);
    }
    const indices = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(bytesOf(object.indices).buffer), gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    const entry = {gl, program: p, blocks, textures, vao};
    prepared.set(object, entry);
    return entry;
  }

  // A block's bytes are its `data` (a Uint8Array a page may rewrite between draws) or its base64 `bytes`.
  function drawObject(gl, scene, object) {
    const o = prepare(gl, object);
    gl.useProgram(o.program);
    for (const {block, buffer} of o.blocks) {
      gl.bindBuffer(gl.UNIFORM_BUFFER, buffer);
      gl.bufferData(gl.UNIFORM_BUFFER, block.data || bytesOf(block.bytes), gl.DYNAMIC_DRAW);
      gl.bindBufferBase(gl.UNIFORM_BUFFER, block.binding, buffer);
    }
    for (const t of o.textures) {
      gl.activeTexture(gl.TEXTURE0 + t.unit);
      gl.bindTexture(gl.TEXTURE_2D, t.tex);
    }
    if (object.viewport_height) gl.uniform1f(gl.getUniformLocation(o.program, "fenyxViewportHeight"), scene.height);
    gl.bindVertexArray(o.vao);
    renderState(gl, object.render_state);
    gl.drawElements(gl.TRIANGLES, object.index_count, gl.UNSIGNED_INT, 0);
    gl.bindVertexArray(null);
  }

  function clearAndDraw(gl, scene) {
    gl.viewport(0, 0, scene.width, scene.height);
    gl.clearColor(...scene.background);
    gl.depthMask(true);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    for (const object of scene.objects) drawObject(gl, scene, object);
  }

  // Draws the scene on the context's own canvas (sized scene.width x scene.height by the page; a
  // linear scene: the canvas is not an sRGB target). Call it again after changing a block's `data`.
  function drawSceneToCanvas(gl, scene) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    clearAndDraw(gl, scene);
    const error = gl.getError();
    if (error !== gl.NO_ERROR) throw new Error("WebGL error " + error);
  }

  // Draws the scene into an offscreen framebuffer (RGBA8, or SRGB8_ALPHA8 for an sRGB output, and a
  // 24-bit depth buffer) and returns its pixels as RGBA bytes, top row first.
  function drawScene(gl, scene) {
    const fbo = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    const color = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, color);
    gl.renderbufferStorage(gl.RENDERBUFFER, scene.srgb_output ? gl.SRGB8_ALPHA8 : gl.RGBA8, scene.width,
                           scene.height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
    const depth = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, scene.width, scene.height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE)
      throw new Error("the framebuffer is incomplete");
    clearAndDraw(gl, scene);
    const pixels = new Uint8Array(scene.width * scene.height * 4);
    gl.readPixels(0, 0, scene.width, scene.height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const error = gl.getError();
    if (error !== gl.NO_ERROR) throw new Error("WebGL error " + error);
    // OpenGL's rows go up from the bottom; an image's go down from the top.
    const rows = new Uint8Array(pixels.length), stride = scene.width * 4;
    for (let y = 0; y < scene.height; ++y)
      rows.set(pixels.subarray((scene.height - 1 - y) * stride, (scene.height - y) * stride), y * stride);
    return rows;
  }

  return {drawScene, drawSceneToCanvas, bytesOf};
})();

if (typeof module !== "undefined") module.exports = fenyxWebGl;
