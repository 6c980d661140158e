// farm-scene viewer: opens one tile's binary glTF (EXT_mesh_gpu_instancing) or streams a
// region's OGC 3D Tiles 1.1 tileset.json with 3DTilesRendererJS (screen-space-error
// refinement over the whole region, external block tilesets, HLOD).  Everything (three.js,
// 3d-tiles-renderer, three's meshopt decoder) is bundled into dist/viewer.js by esbuild;
// nothing is fetched from the internet.
//
// URL parameters:
//   ?glb=URL          a tile glb (default: data/scene.glb when no tileset is given)
//   ?tileset=URL      a tileset.json, streamed by screen-space error
//   ?view=oblique|top|eye|overview   initial camera (default oblique; overview = region seen
//                     from 3 km, eye = 1.7 m above the ground, looking over the region)
//   ?sse=N            the renderer's errorTarget in pixels (default 16)
//   ?distance=M       overview distance in metres (default 3000)
// The page sets document.title to "ready: ..." when the first frame of the view is drawn,
// "error: ..." on failure.  window.__viewerStatus holds the counts (see README.md).
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { MeshoptDecoder } from "three/examples/jsm/libs/meshopt_decoder.module.js";
import { TilesRenderer } from "3d-tiles-renderer";
import { GLTFExtensionsPlugin, ReorientationPlugin } from "3d-tiles-renderer/plugins";

const params = new URLSearchParams(window.location.search);
const info = document.getElementById("info");
const status = {
  loaded: false, meshes: 0, instances: 0, triangles: 0, tiles: 0, error: null,
  // tileset mode
  tilesLoaded: 0, tilesetsLoaded: 0, tilesFailed: 0, failed: [], visible: 0, frames: 0,
  firstFrameMs: null, frameMs: null, lastDrawMs: null, drawnShare: null, groundY: null, view: null,
};
window.__viewerStatus = status;

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.outputColorSpace = THREE.SRGBColorSpace;
document.body.appendChild(renderer.domElement);

const SKY = 0xaecde8;
const scene = new THREE.Scene();
scene.background = new THREE.Color(SKY);
scene.fog = new THREE.Fog(SKY, 2000, 8000);
const camera = new THREE.PerspectiveCamera(50, window.innerWidth / window.innerHeight, 0.1, 20000);
const controls = new OrbitControls(camera, renderer.domElement);
scene.add(new THREE.HemisphereLight(0xdfefff, 0x4a4030, 1.4));
const sun = new THREE.DirectionalLight(0xfff4e0, 2.2);
sun.position.set(0.35, 0.85, 0.4);
scene.add(sun);

const world = new THREE.Group();
scene.add(world);
const loader = new GLTFLoader();
loader.setMeshoptDecoder(MeshoptDecoder);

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

// share of (sampled) pixels that differ from the sky colour: the page's own "not blank" check
function drawnShare() {
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px); // also waits for the frame to finish
  const sky = [174, 205, 232]; // #aecde8
  let n = 0, d = 0;
  for (let y = 0; y < h; y += 4) {
    for (let x = 0; x < w; x += 4) {
      const i = (y * w + x) * 4;
      n += 1;
      if (Math.abs(px[i] - sky[0]) + Math.abs(px[i + 1] - sky[1]) + Math.abs(px[i + 2] - sky[2]) > 40) d += 1;
    }
  }
  return n ? d / n : 0;
}

// ------------------------------------------------------------------ single glb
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

async function showGlb(glb, view) {
  say(`loading ${glb}`);
  world.add(await loadGlb(glb));
  countScene(world);
  frame(view);
  renderer.render(scene, camera);
  controls.addEventListener("change", () => renderer.render(scene, camera));
  status.loaded = true;
  status.drawnShare = drawnShare();
  status.firstFrameMs = performance.now();
  say(`${glb} | ${status.instances.toLocaleString()} instances, ${Math.round(status.triangles).toLocaleString()} triangles drawn | drag to orbit, wheel to zoom`);
  document.title = `ready: ${status.meshes} meshes, ${status.instances} instances`;
}

// ------------------------------------------------------------------ tileset
function streamTileset(url, view) {
  const tiles = new TilesRenderer(url);
  tiles.registerPlugin(new GLTFExtensionsPlugin({ meshoptDecoder: MeshoptDecoder, metadata: true, rtc: true }));
  // the region's centre at the origin, local up = three's +y (east-north-up frame of the centre)
  tiles.registerPlugin(new ReorientationPlugin({ recenter: true }));
  tiles.errorTarget = parseFloat(params.get("sse") || "16");
  tiles.setCamera(camera);
  tiles.setResolutionFromRenderer(camera, renderer);
  scene.add(tiles.group);
  window.__tiles = tiles;
  status.view = view;

  let dirty = true;
  let placed = false; // camera in its final place (eye view: after the ground under it is known)
  let quiet = 0; // consecutive updates with nothing queued, downloading or parsing
  let sphere = null;
  let lastDraw = 0;
  let replaced = 0; // eye view: times the camera moved onto refined ground

  tiles.addEventListener("load-model", ({ scene: s }) => {
    status.tilesLoaded += 1;
    s.traverse((o) => {
      if (o.isInstancedMesh) o.frustumCulled = false;
    });
    dirty = true;
  });
  tiles.addEventListener("load-tileset", () => {
    status.tilesetsLoaded += 1;
    dirty = true;
  });
  tiles.addEventListener("load-error", ({ tile, url: u, error }) => {
    status.tilesFailed += 1;
    const where = String(u || (tile && tile.content && tile.content.uri) || "?");
    status.failed.push(where);
    console.warn(`tile failed: ${where}: ${error && error.message ? error.message : error}`);
    dirty = true;
  });
  tiles.addEventListener("dispose-model", () => (dirty = true));
  tiles.addEventListener("tile-visibility-change", () => (dirty = true));
  tiles.addEventListener("needs-render", () => (dirty = true));
  tiles.addEventListener("needs-update", () => (dirty = true));
  controls.addEventListener("change", () => (dirty = true));

  function region() {
    const s = new THREE.Sphere();
    if (!tiles.getBoundingSphere(s)) return null;
    tiles.group.updateMatrixWorld(true);
    return s.applyMatrix4(tiles.group.matrixWorld);
  }

  function ground(x, z) {
    const top = (sphere ? sphere.center.y + sphere.radius : 1000) + 10;
    const ray = new THREE.Raycaster(new THREE.Vector3(x, top, z), new THREE.Vector3(0, -1, 0));
    const hit = ray.intersectObject(tiles.group, true).find((h) => !h.object.isInstancedMesh);
    return hit ? hit.point.y : null;
  }

  function placeCamera() {
    const r = sphere.radius;
    const c = sphere.center;
    if (view === "eye") {
      // 1.7 m above the ground at a point south-west of the centre, looking towards the centre
      const p = new THREE.Vector3(c.x - 0.25 * r, c.y, c.z + 0.25 * r);
      const g = ground(p.x, p.z);
      camera.near = 0.1;
      camera.far = Math.max(4 * r, 2000);
      if (g === null) {
        // no terrain loaded below yet: wait at the mid height of the region
        camera.position.set(p.x, c.y + 1.7, p.z);
      } else {
        status.groundY = g;
        camera.position.set(p.x, g + 1.7, p.z);
        placed = true;
      }
      controls.target.set(c.x, camera.position.y - 0.5, c.z);
    } else {
      const d = view === "overview" ? parseFloat(params.get("distance") || "3000") : r * 1.6;
      const dir = view === "top" ? new THREE.Vector3(0, 1, 0.001) : new THREE.Vector3(-0.45, 0.75, 0.5);
      camera.position.copy(c).addScaledVector(dir.normalize(), d);
      controls.target.copy(c);
      camera.near = Math.max(0.5, d / 2000);
      camera.far = d + 4 * r;
      placed = true;
    }
    camera.updateProjectionMatrix();
    controls.update();
  }

  function loop() {
    requestAnimationFrame(loop);
    if (!sphere && tiles.root) {
      sphere = region();
      if (sphere) placeCamera();
    } else if (sphere && !placed) {
      placeCamera();
    }
    camera.updateMatrixWorld();
    tiles.update();
    const st = tiles.stats;
    const busy = st.queued + st.downloading + st.parsing + tiles.loadingTiles.size;
    quiet = busy === 0 && !tiles.isLoading ? quiet + 1 : 0;
    status.visible = st.visible;
    // while tiles stream in, draw at most once a second (software GL spends seconds per frame)
    const now = performance.now();
    if ((dirty && (busy === 0 || now - lastDraw > 1000)) || (quiet === 2 && status.firstFrameMs === null)) {
      renderer.render(scene, camera);
      status.frames += 1;
      dirty = false;
      lastDraw = performance.now();
      status.lastDrawMs = lastDraw - now; // (submission only; the GPU work finishes at readPixels)
    }
    if (status.firstFrameMs === null && placed && quiet >= 2 && view === "eye") {
      // the terrain under the eye may have been refined since: stand on the finest ground loaded
      const g = ground(camera.position.x, camera.position.z);
      if (g !== null && Math.abs(g - status.groundY) > 0.05 && replaced < 8) {
        replaced += 1;
        placed = false;
        quiet = 0;
        return;
      }
    }
    if (status.firstFrameMs === null && placed && quiet >= 2 && status.tilesLoaded > 0) {
      // everything the current view needs is loaded and this frame drew it
      status.drawnShare = drawnShare();
      status.firstFrameMs = performance.now();
      status.frameMs = status.firstFrameMs - now; // the first frame's draw + read back
      status.loaded = true;
      const gap = status.tilesFailed ? ` | ${status.tilesFailed} tile(s) failed to load: ${status.failed.slice(0, 3).join(", ")}` : "";
      say(`${url}: ${status.tilesLoaded} contents loaded, ${st.visible} visible, first frame ${(status.firstFrameMs / 1000).toFixed(1)} s${gap} | drag to orbit, wheel to zoom`);
      document.title = `ready: ${status.tilesLoaded} contents, ${st.visible} visible`;
    }
    if (tiles.rootLoadingState === -1 /* FAILED */) fail(new Error(`${url}: root tileset failed`));
  }
  say(`loading ${url}`);
  loop();
}

function fail(e) {
  if (status.error) return;
  status.error = String(e && e.message ? e.message : e);
  document.title = `error: ${status.error}`;
  say(`error: ${status.error}`);
  console.error(e);
}

async function main() {
  const view = params.get("view") || "oblique";
  const tileset = params.get("tileset");
  const glb = params.get("glb") || (tileset ? null : "data/scene.glb");
  try {
    if (tileset) streamTileset(tileset, view);
    else await showGlb(glb, view);
  } catch (e) {
    fail(e);
  }
}

window.addEventListener("resize", () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.render(scene, camera);
});

main();
