// gallery.js: the behaviour of a fenyx gallery page (tools/gallery, docs/formats.md "Gallery").
// Hovering a node highlights the lines of the generated code that came from it (class "hl") and its
// diagnostics; hovering a line highlights its node. The live view draws the material's WebGL scene
// on the canvas with fenyx_webgl.js; each parameter control rewrites the parameter's bytes in the
// FenyxMaterial block (its layout offset) and draws again. window.fenyxGallery says when the page
// is ready (and why the live view failed, if it did), for the browser tests.
"use strict";

(() => {
  const status = {ready: false, error: null, draws: 0};

  const nodes = Array.from(document.querySelectorAll("g.node"));
  const lines = Array.from(document.querySelectorAll(".line[data-node]"));
  const listed = Array.from(document.querySelectorAll(".diagnostics li[data-node]"));

  function highlight(id, on) {
    for (const n of nodes) if (n.dataset.node === id) n.classList.toggle("hover", on);
    for (const d of listed) if (d.dataset.node === id) d.classList.toggle("hl", on);
    const first = new Map();  // per source, its first line of the node
    for (const l of lines) {
      if (l.dataset.node !== id) continue;
      l.classList.toggle("hl", on);
      const pre = l.parentElement;
      if (on && !first.has(pre)) first.set(pre, l);
    }
    // The lines' offsetParent is their <pre> (position: relative).
    for (const [pre, l] of first) pre.scrollTop = Math.max(0, l.offsetTop - pre.clientHeight / 3);
  }
  for (const n of nodes) {
    n.addEventListener("mouseenter", () => highlight(n.dataset.node, true));
    n.addEventListener("mouseleave", () => highlight(n.dataset.node, false));
  }
  for (const l of lines) {
    l.addEventListener("mouseenter", () => highlight(l.dataset.node, true));
    l.addEventListener("mouseleave", () => highlight(l.dataset.node, false));
  }

  const scene = JSON.parse(document.getElementById("fenyx-scene").textContent);
  const controls = JSON.parse(document.getElementById("fenyx-controls").textContent);

  function hex(rgb) {
    return "#" + rgb.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255).toString(16).padStart(2, "0")).join("");
  }

  function liveView() {
    const canvas = document.getElementById("live");
    canvas.width = scene.width;
    canvas.height = scene.height;
    const gl = canvas.getContext("webgl2", {antialias: false, preserveDrawingBuffer: true});
    if (!gl) throw new Error("this browser has no WebGL 2");
    const block = scene.objects[0].blocks.find((b) => b.name === "FenyxMaterial");
    if (block) block.data = fenyxWebGl.bytesOf(block.bytes);
    const draw = () => {
      fenyxWebGl.drawSceneToCanvas(gl, scene);
      ++status.draws;
    };
    // One component of a parameter, as the layout's member type stores it (little-endian std140).
    const write = (c, k, v) => {
      if (!block) return;
      const view = new DataView(block.data.buffer);
      const at = c.offset + 4 * k;
      if (c.scalar === "float") view.setFloat32(at, v, true);
      else if (c.scalar === "int") view.setInt32(at, Math.round(v), true);
      else view.setUint32(at, Math.max(0, Math.round(v)), true);
    };
    const panel = document.getElementById("controls");
    for (const c of controls) {
      const row = document.createElement("div");
      row.className = "control";
      const label = document.createElement("label");
      label.textContent = c.name + " (" + c.type + ")";
      row.appendChild(label);
      const input = (type, k, value) => {
        const el = document.createElement("input");
        el.type = type;
        el.className = "param";
        el.dataset.param = c.name;
        el.dataset.component = String(k);
        row.appendChild(el);
        return el;
      };
      if (c.widget === "colour") {
        const el = input("color", 0);
        el.value = hex(c.value.slice(0, 3));
        el.addEventListener("input", () => {
          for (let k = 0; k < 3; ++k) write(c, k, parseInt(el.value.substr(1 + 2 * k, 2), 16) / 255);
          draw();
        });
      } else if (c.widget === "checkbox") {
        const el = input("checkbox", 0);
        el.checked = c.value[0] !== 0;
        el.addEventListener("input", () => {
          write(c, 0, el.checked ? 1 : 0);
          draw();
        });
      } else {
        c.value.forEach((v, k) => {
          const el = input("range", k);
          el.min = String(c.min);
          el.max = String(c.max);
          el.step = c.step ? String(c.step) : "any";
          el.value = String(v);
          const shown = document.createElement("span");
          shown.className = "value";
          shown.textContent = String(v);
          row.appendChild(shown);
          el.addEventListener("input", () => {
            write(c, k, Number(el.value));
            shown.textContent = el.value;
            draw();
          });
        });
      }
      panel.appendChild(row);
    }
    draw();
  }

  try {
    if (scene) liveView();
  } catch (e) {
    status.error = String(e.message || e);
    const note = document.createElement("p");
    note.className = "live-note";
    note.textContent = status.error;
    document.querySelector("section.live").appendChild(note);
  }
  status.ready = true;
  window.fenyxGallery = status;
})();
