// The browser tests' driver: Debian's Chromium, headless, through puppeteer-core (npm). Its WebGL 2
// runs on SwiftShader, an implementation nobody here wrote.
//   node driver.js render SCRIPT OUT SCENE.json...
// loads SCRIPT (runtime/web/fenyx_webgl.js) into one page, draws each fenyx WebGL scene
// (runtime/web/webgl_scene.h) and writes OUT/<scene file name>.rgba (RGBA bytes, top row first),
// or OUT/<scene file name>.error with the one-line reason. Exit 0 when the browser ran, 2 without
// one (the tests then skip, saying so), 1 on anything else.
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

async function main() {
  const [command, script, out, ...scenes] = process.argv.slice(2);
  if (command !== "render" || !script || !out) {
    console.error("usage: node driver.js render SCRIPT OUT SCENE.json...");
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
  await render(script, out, scenes);
}

main().catch((e) => {
  console.error(String(e.stack || e));
  process.exit(1);
});
