// The browser tests' driver: Debian's Chromium, headless, through puppeteer-core (npm). Its WebGL 2
// runs on SwiftShader, an implementation nobody here wrote.
//   node driver.js render SCRIPT OUT SCENE.json...
// loads SCRIPT (runtime/web/fenyx_webgl.js) into one page, draws each fenyx WebGL scene
// (runtime/web/webgl_scene.h) and writes OUT/<scene file name>.rgba (RGBA bytes, top row first),
// or OUT/<scene file name>.error with the one-line reason.
//   node driver.js page ROOT PATH OUT
// serves the folder ROOT over HTTP on a free localhost port (as a web engine's page is served),
// opens PATH there, waits for the page to set window.fenyxExample, and writes the pixels of its
// first canvas (a WebGL 2 canvas drawn with preserveDrawingBuffer) as OUT.rgba and a screenshot of
// the page as OUT.png, or OUT.error with the reason.
//   node driver.js gallery OUT PAGE.html...
// opens each fenyx gallery page (tools/gallery) from file:// as a reader would, waits for
// window.fenyxGallery, and writes OUT/<page name>.json, what the page shows and does: every node
// (its thumbnail, its errors), every source's lines, the lines highlighted while each node is
// hovered, the live canvas's pixels changed by moving the first slider (or colour picker) and back;
// OUT/<page name>.png, a screenshot of the page.
// Exit 0 when the browser ran, 2 without one (the tests then skip, saying so), 1 on anything else.
"use strict";
const fs = require("fs");
const path = require("path");

const kChromium = process.env.FENYX_CHROMIUM || "/usr/bin/chromium";

async function launch() {
  const puppeteer = require("puppeteer-core");
  return puppeteer.launch({
    executablePath: kChromium,
    headless: true,
    args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
           "--disable-gpu-driver-bug-workarounds"],
  });
}

async function render(script, out, scenes) {
  const browser = await launch();
  try {
    const page = await browser.newPage();
    await page.setContent("<!doctype html><title>fenyx WebGL 2</title>");
    await page.addScriptTag({path: script});
    for (const file of scenes) {
      const name = path.basename(file);
      const result = await page.evaluate((text) => {
        try {
          const gl = document.createElement("canvas").getContext("webgl2", {antialias: false});
          if (!gl) return {error: "no WebGL 2 context"};
          const pixels = fenyxWebGl.drawScene(gl, JSON.parse(text));
          let binary = "";
          for (let i = 0; i < pixels.length; i += 0x8000)
            binary += String.fromCharCode.apply(null, pixels.subarray(i, i + 0x8000));
          return {rgba: btoa(binary)};
        } catch (e) {
          return {error: String(e.message || e).replace(/\s+/g, " ")};
        }
      }, fs.readFileSync(file, "utf8"));
      if (result.error) fs.writeFileSync(path.join(out, name + ".error"), result.error + "\n");
      else fs.writeFileSync(path.join(out, name + ".rgba"), Buffer.from(result.rgba, "base64"));
    }
  } finally {
    await browser.close();
  }
}

const kTypes = {".html": "text/html", ".js": "text/javascript", ".json": "application/json", ".png": "image/png"};

function serve(root) {
  const http = require("http");
  const server = http.createServer((request, response) => {
    const file = path.join(root, decodeURIComponent(new URL(request.url, "http://x").pathname));
    if (!file.startsWith(path.resolve(root)) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      response.writeHead(404);
      return response.end();
    }
    response.writeHead(200, {"Content-Type": kTypes[path.extname(file)] || "text/plain"});
    fs.createReadStream(file).pipe(response);
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(server)));
}

async function page(root, urlPath, out) {
  const server = await serve(path.resolve(root));
  const browser = await launch();
  try {
    const tab = await browser.newPage();
    await tab.goto(`http://127.0.0.1:${server.address().port}/${urlPath}`);
    await tab.waitForFunction(() => window.fenyxExample, {timeout: 30000});
    const result = await tab.evaluate(() => {
      if (window.fenyxExample.error) return {error: window.fenyxExample.error};
      const canvas = document.querySelector("canvas");
      const gl = canvas.getContext("webgl2");
      const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
      const pixels = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      const rows = new Uint8Array(pixels.length);
      for (let y = 0; y < h; ++y) rows.set(pixels.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
      let binary = "";
      for (let i = 0; i < rows.length; i += 0x8000) binary += String.fromCharCode.apply(null, rows.subarray(i, i + 0x8000));
      return {rgba: btoa(binary), width: w, height: h};
    });
    if (result.error) fs.writeFileSync(out + ".error", result.error + "\n");
    else fs.writeFileSync(out + ".rgba", Buffer.from(result.rgba, "base64"));
    await tab.screenshot({path: out + ".png"});
  } finally {
    await browser.close();
    server.close();
  }
}

async function galleryPage(browser, file, out) {
  const tab = await browser.newPage();
  await tab.setViewport({width: 1600, height: 1000});
  const errors = [];
  tab.on("pageerror", (e) => errors.push(String(e.message || e)));
  await tab.goto("file://" + path.resolve(file));
  await tab.waitForFunction(() => window.fenyxGallery && window.fenyxGallery.ready, {timeout: 30000});
  const report = await tab.evaluate(() => ({
    liveError: window.fenyxGallery.error,
    nodes: Array.from(document.querySelectorAll("g.node")).map((g) => ({
      id: g.dataset.node,
      thumbnail: !!g.querySelector("image.thumbnail[href^='data:image/png;base64,']"),
      note: (g.querySelector(".no-preview title") || {}).textContent || "",
      errors: Array.from(g.querySelectorAll(".node-error")).map((e) => e.dataset.message),
    })),
    sources: Array.from(document.querySelectorAll(".source pre")).map((pre) =>
      Array.from(pre.querySelectorAll(".line")).map((l) => l.textContent)),
    sliders: document.querySelectorAll("input.param[type=range]").length,
  }));
  report.pageErrors = errors;
  // Hovering: the mouse on each node in turn, the highlighted lines read as (source, line) pairs.
  report.hovered = {};
  const handles = await tab.$$("g.node");
  for (const handle of handles) {
    const id = await handle.evaluate((g) => g.dataset.node);
    await handle.hover();
    report.hovered[id] = await tab.evaluate((node) => {
      const marked = [];
      document.querySelectorAll(".source pre").forEach((pre, s) => {
        pre.querySelectorAll(".line").forEach((l, i) => {
          if (l.classList.contains("hl")) marked.push([s, i]);
        });
      });
      const g = Array.from(document.querySelectorAll("g.node")).find((n) => n.dataset.node === node);
      return {lines: marked, nodeMarked: !!(g && g.classList.contains("hover"))};
    }, id);
  }
  await tab.mouse.move(0, 0);
  // The first slider moved to the far end of its range (or, without one, the first colour picker
  // set to the complement of its colour), then back to where it was.
  report.slider = await tab.evaluate(() => {
    const control = document.querySelector("input.param[type=range]") || document.querySelector("input.param[type=color]");
    if (!control) return null;
    // The live canvas's pixels (a WebGL 2 canvas with preserveDrawingBuffer).
    const canvasPixels = () => {
      const gl = document.querySelector("canvas#live").getContext("webgl2");
      const pixels = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
      gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      return pixels;
    };
    const differing = (a, b) => {
      let n = 0;
      for (let i = 0; i < a.length; i += 4)
        if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) ++n;
      return n;
    };
    const set = (v) => {
      control.value = String(v);
      control.dispatchEvent(new Event("input", {bubbles: true}));
    };
    const original = control.value;
    let far;
    if (control.type === "color") {
      far = "#" + (0xffffff - parseInt(original.substr(1), 16)).toString(16).padStart(6, "0");
    } else {
      const v = Number(original), low = Number(control.min), high = Number(control.max);
      far = Math.abs(high - v) > Math.abs(low - v) ? control.max : control.min;
    }
    const before = window.fenyxGallery.draws;
    const first = canvasPixels();
    set(far);
    const moved = canvasPixels();
    set(original);
    const back = canvasPixels();
    return {param: control.dataset.param, kind: control.type, from: original, to: far,
            draws: window.fenyxGallery.draws - before, changed: differing(first, moved),
            restored: differing(first, back)};
  });
  report.colours = await tab.evaluate(() => document.querySelectorAll("input.param[type=color]").length);
  // The screenshot with the output node hovered (the graph scrolled to it), its lines highlighted.
  const output = await tab.$("g.node.output");
  if (output) await output.hover();
  await tab.evaluate(() => window.scrollTo(0, 0));
  await tab.screenshot({path: out + ".png", fullPage: true});
  fs.writeFileSync(out + ".json", JSON.stringify(report));
  await tab.close();
}

async function gallery(out, pages) {
  const browser = await launch();
  try {
    for (const file of pages) await galleryPage(browser, file, path.join(out, path.basename(file, ".html")));
  } finally {
    await browser.close();
  }
}

async function main() {
  const [command, ...args] = process.argv.slice(2);
  if (!(command === "render" && args.length >= 2) && !(command === "page" && args.length === 3) &&
      !(command === "gallery" && args.length >= 2)) {
    console.error("usage: node driver.js render SCRIPT OUT SCENE.json... | page ROOT PATH OUT | gallery OUT PAGE.html...");
    process.exit(1);
  }
  if (!fs.existsSync(kChromium)) {
    console.error("no browser: " + kChromium + " does not exist (Debian package chromium)");
    process.exit(2);
  }
  try {
    require.resolve("puppeteer-core");
  } catch (e) {
    console.error("no puppeteer-core: run npm ci in tests/web (scripts/install-deps.sh does)");
    process.exit(2);
  }
  if (command === "render") await render(args[0], args[1], args.slice(2));
  else if (command === "gallery") await gallery(args[0], args.slice(1));
  else await page(args[0], args[1], args[2]);
}

main().catch((e) => {
  console.error(String(e.stack || e));
  process.exit(1);
});
