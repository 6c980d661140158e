// farm-scene viewer: opens one tile's binary glTF (EXT_mesh_gpu_instancing) or a region's
// OGC 3D Tiles 1.1 tileset.json with an orbit camera.  Everything (three.js included) is
// bundled into dist/viewer.js by esbuild; nothing is fetched from the internet.
//
// URL parameters:
//   ?glb=URL          a tile glb (default: data/scene.glb when no tileset is given)
//   ?tileset=URL      a tileset.json; every leaf content is loaded (max ?max=16 tiles,
//                     nearest to the region centre first) and placed by the tiles'
//                     transforms relative to the root (the root's globe transform is dropped)
//   ?view=oblique|top|eye   initial camera (default oblique)
// The page sets document.title to "ready: ..." when the scene is drawn, "error: ..." on failure.
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const params = new URLSearchParams(window.location.search);
const info = document.getElementById("info");
const status = { loaded: false, meshes: 0, instances: 0, triangles: 0, tiles: 0, error: null };
window.__viewerStatus = status;

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.outputColorSpace = THREE.SRGBColorSpace;
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xaecde8);
scene.fog = new THREE.Fog(0xaecde8, 2000, 8000);
const camera = new THREE.PerspectiveCamera(50, window.innerWidth / window.innerHeight, 0.1, 20000);
const controls = new OrbitControls(camera, renderer.domElement);
// render on demand only (no animation loop): cheap on CPU-only machines and lets headless
// screenshots settle
function draw() {
  renderer.render(scene, camera);
}
controls.addEventListener("change", draw);
scene.add(new THREE.HemisphereLight(0xdfefff, 0x4a4030, 1.4));
const sun = new THREE.DirectionalLight(0xfff4e0, 2.2);
sun.position.set(0.35, 0.85, 0.4);
scene.add(sun);

const world = new THREE.Group();
scene.add(world);
const loader = new GLTFLoader();

function say(text) {
  if (info) info.textContent = text;
}

function countScene(root) {
  root.traverse((o) => {
    if (!o.isMesh) return;
    status.meshes += 1;
    const g = o.geometry;
    const tris = g.index ? g.index.count / 3 : g.attributes.position.count / 3;
    const n = o.isInstancedMesh ? o.count : 1;
    if (o.isInstancedMesh) status.instances += n;
    status.triangles += tris * n;
    if (o.isInstancedMesh) o.frustumCulled = false; // instance spread exceeds the model's bounds
  });
}

function loadGlb(url) {
  return new Promise((resolve, reject) => loader.load(url, (g) => resolve(g.scene), undefined, reject));
}

function mat4(arr) {
  const m = new THREE.Matrix4();
  if (arr) m.fromArray(arr); // 3D Tiles matrices are column-major like three's
  return m;
}

async function loadTileset(url, maxTiles) {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`${url}: HTTP ${res.status}`);
  const ts = await res.json();
  const leaves = [];
  // the finest content of every branch (HLOD parents refine by REPLACE); external tilesets
  // (content *.json, e.g. the region's blocks) are fetched and walked in the referencing frame
  const walk = async (node, m, isRoot, base) => {
    const local = isRoot ? new THREE.Matrix4() : mat4(node.transform);
    const mm = m.clone().multiply(local);
    const uri = node.content && node.content.uri ? new URL(node.content.uri, base).href : null;
    if (uri && uri.split("?")[0].endsWith(".json")) {
      const sub = await fetch(uri);
      if (!sub.ok) throw new Error(`${uri}: HTTP ${sub.status}`);
      await walk((await sub.json()).root, mm, false, new URL(uri));
      return;
    }
    const kids = node.children || [];
    if (uri && (kids.length === 0 || node.refine === "ADD")) leaves.push({ uri, m: mm });
    for (const ch of kids) await walk(ch, mm, false, base);
  };
  await walk(ts.root, new THREE.Matrix4(), true, new URL(url, window.location.href));
  // nearest to the region centre first
  const c = new THREE.Vector3();
  leaves.forEach((l) => (l.p = new THREE.Vector3().setFromMatrixPosition(l.m)));
  leaves.forEach((l) => c.add(l.p));
  c.divideScalar(Math.max(1, leaves.length));
  leaves.sort((a, b) => a.p.distanceTo(c) - b.p.distanceTo(c));
  // z-up root frame -> three's y-up; glTF content is y-up -> z-up (3D Tiles rule)
  const zUpToYUp = new THREE.Matrix4().makeRotationX(-Math.PI / 2);
  const yUpToZUp = new THREE.Matrix4().makeRotationX(Math.PI / 2);
  const picked = leaves.slice(0, maxTiles);
  let done = 0;
  await Promise.all(
    picked.map(async (l) => {
      const obj = await loadGlb(l.uri);
      const m = zUpToYUp.clone().multiply(l.m).multiply(yUpToZUp);
      const holder = new THREE.Group();
      holder.matrixAutoUpdate = false;
      holder.matrix.copy(m);
      holder.add(obj);
      world.add(holder);
      done += 1;
      status.tiles = done;
      say(`loading tiles ${done}/${picked.length}`);
    })
  );
  return { total: leaves.length, shown: picked.length };
}

function frame(view) {
  world.updateMatrixWorld(true);
  const box = new THREE.Box3();
  world.traverse((o) => {
    if (o.isMesh && !o.isInstancedMesh) box.expandByObject(o);
  });
  if (box.isEmpty()) box.setFromObject(world);
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3());
  const span = Math.max(size.x, size.z, 10);
  controls.target.copy(centre);
  if (view === "top") {
    camera.position.set(centre.x, centre.y + span * 1.1, centre.z + 0.001);
  } else if (view === "eye") {
    // eye level (1.7 m) at the south-west quarter, looking north-east over the tile
    const p = new THREE.Vector3(box.min.x + size.x * 0.3, 0, box.max.z - size.z * 0.3);
    const ray = new THREE.Raycaster(new THREE.Vector3(p.x, box.max.y + 100, p.z), new THREE.Vector3(0, -1, 0));
    const hit = ray.intersectObjects(world.children, true).find((h) => !h.object.isInstancedMesh);
    const ground = hit ? hit.point.y : centre.y;
    camera.position.set(p.x, ground + 1.7, p.z);
    controls.target.set(p.x + 40, ground + 1.2, p.z - 40);
  } else {
    camera.position.set(centre.x - span * 0.6, centre.y + span * 0.6, centre.z + span * 0.75);
  }
  camera.near = Math.max(0.05, span / 20000);
  camera.far = span * 20;
  camera.updateProjectionMatrix();
  controls.update();
}

async function main() {
  const view = params.get("view") || "oblique";
  const tileset = params.get("tileset");
  const glb = params.get("glb") || (tileset ? null : "data/scene.glb");
  try {
    let label;
    if (tileset) {
      const r = await loadTileset(tileset, parseInt(params.get("max") || "16", 10));
      label = `${tileset}: ${r.shown}/${r.total} tiles`;
    } else {
      say(`loading ${glb}`);
      world.add(await loadGlb(glb));
      label = glb;
    }
    countScene(world);
    frame(view);
    renderer.render(scene, camera);
    status.loaded = true;
    say(`${label} | ${status.instances.toLocaleString()} instances, ${Math.round(status.triangles).toLocaleString()} triangles drawn | drag to orbit, wheel to zoom`);
    document.title = `ready: ${status.meshes} meshes, ${status.instances} instances`;
  } catch (e) {
    status.error = String(e && e.message ? e.message : e);
    document.title = `error: ${status.error}`;
    say(`error: ${status.error}`);
    console.error(e);
  }
}

window.addEventListener("resize", () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  draw();
});

main();
