// The example: graphs/seed_phong.json, compiled with `fenyx compile --target essl300 -o out`, on a
// three.js plane facing the camera (both moved off the origin by (0.5, 0.3, 0)), lit by one directional light, drawn once. The page sets
// window.fenyxExample = {ready: true} (or {error}) when the frame is drawn; its canvas keeps the
// pixels (preserveDrawingBuffer) so that a test can read them (tests/render/three_example_test.cpp).
import * as THREE from "three";
import {fenyxMaterial} from "./fenyx_three.js";

async function text(path) {
  const response = await fetch(path);
  if (!response.ok) throw new Error(path + ": " + response.status);
  return response.text();
}

async function main() {
  const name = new URLSearchParams(location.search).get("material") || "seed_phong";
  const layout = JSON.parse(await text(`./out/${name}.layout.json`));
  const canvas = document.getElementById("view");
  const renderer = new THREE.WebGLRenderer({canvas, antialias: false, preserveDrawingBuffer: true});
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.width, canvas.height, false);
  renderer.setClearColor(0x000000, 1);
  const material = fenyxMaterial(THREE, renderer, {
    layout,
    vertexShader: await text(`./out/${name}.essl300.vert.glsl`),
    fragmentShader: await text(`./out/${name}.essl300.frag.glsl`),
  });
  const f = material.fenyx;
  f.setParameter("ambientColor", [0.2, 0.05, 0.05, 1]);
  f.setParameter("diffuseColor", [0.4, 0.1, 0.1, 1]);
  f.setParameter("specularColor", [0.2, 0.2, 0.2, 1]);
  f.setParameter("specularPower", 8);
  f.setAmbient([0.5, 0.5, 0.5, 1]);
  f.setLights([{type: "directional", direction: [0, 0, -1], diffuse: [1, 1, 1, 1], specular: [1, 1, 1, 1]}]);

  const scene = new THREE.Scene();
  // Off the origin, so that every matrix has a translation (a transposed one would move the plane).
  const mesh = new THREE.Mesh(new THREE.PlaneGeometry(2, 2));
  mesh.position.set(0.5, 0.3, 0);
  f.attach(mesh);
  scene.add(mesh);
  const camera = new THREE.PerspectiveCamera(45, canvas.width / canvas.height, 0.1, 100);
  camera.position.set(0.5, 0.3, 3);
  camera.lookAt(0.5, 0.3, 0);
  renderer.compile(scene, camera);
  f.bindProgram();
  renderer.render(scene, camera);
  document.getElementById("status").textContent = `${name}: ${layout.uniform_blocks.length} blocks`;
  window.fenyxExample = {ready: true};
}

main().catch((e) => {
  document.getElementById("status").textContent = String(e);
  window.fenyxExample = {error: String(e.message || e)};
});
