// farm-scene region tileset in CesiumJS (offline): ellipsoid terrain, no imagery (a single-colour
// globe), no ion.  Click a plant or tree to see its per-instance metadata (EXT_instance_features +
// EXT_structural_metadata: field id, crop, growth stage, vitality; species, height).
//
// URL parameters: ?tileset=URL (required), ?view=oblique|top|overview (overview: 3 km away),
// ?sse=N (maximumScreenSpaceError, default 16), ?distance=M (camera distance from the region's
// centre: default 3000 for overview, 1.6 x the region's bounding radius otherwise).
// document.title becomes "ready: ..." when every tile the view needs is loaded and drawn,
// "error: ..." on failure; window.__cesiumStatus holds the counts, window.__pickScan(n, need) picks
// on an n x n grid of the canvas and returns the first feature's properties (with property `need`).
const Cesium = window.Cesium;
const params = new URLSearchParams(window.location.search);
const info = document.getElementById("info");
const pickedBox = document.getElementById("picked");
const SKY = [174, 205, 232];
const GROUND = [128, 128, 128];
const status = {
  tilesLoaded: 0, tilesFailed: 0, failed: [], allLoaded: false, firstFrameMs: null, drawnShare: null,
  error: null, picked: null, loaded: false, frames: 0,
};
window.__cesiumStatus = status;

function say(t) {
  if (info) info.textContent = t;
}

function fail(e) {
  if (status.error) return;
  status.error = String(e && e.message ? e.message : e);
  document.title = `error: ${status.error}`;
  say(`error: ${status.error}`);
  console.error(e);
}

// share of sampled pixels that are neither sky nor the bare globe
function drawnShare(scene) {
  const gl = scene.context._gl;
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const far = (i, c) => Math.abs(px[i] - c[0]) + Math.abs(px[i + 1] - c[1]) + Math.abs(px[i + 2] - c[2]) > 40;
  let n = 0, d = 0;
  for (let y = 0; y < h; y += 4) {
    for (let x = 0; x < w; x += 4) {
      const i = (y * w + x) * 4;
      n += 1;
      if (far(i, SKY) && far(i, GROUND)) d += 1;
    }
  }
  return n ? d / n : 0;
}

function properties(feature) {
  if (!feature || typeof feature.getPropertyIds !== "function") return null;
  const out = {};
  for (const id of feature.getPropertyIds()) {
    const v = feature.getProperty(id);
    out[id] = typeof v === "bigint" ? Number(v) : v;
  }
  return out;
}

async function main() {
  const url = params.get("tileset");
  if (!url) throw new Error("no ?tileset= given");
  Cesium.Ion.defaultAccessToken = ""; // no ion: nothing here may reach the internet
  const widget = new Cesium.CesiumWidget("globe", {
    baseLayer: false, // no imagery provider
    terrainProvider: new Cesium.EllipsoidTerrainProvider(),
    skyBox: false,
    skyAtmosphere: false,
    shadows: false,
    scene3DOnly: true,
    contextOptions: { webgl: { preserveDrawingBuffer: true } },
    // draw only when something changed (a tile loaded, the camera moved): software GL takes
    // seconds per frame
    requestRenderMode: true,
    maximumRenderTimeChange: Infinity,
  });
  const scene = widget.scene;
  scene.backgroundColor = Cesium.Color.fromBytes(...SKY, 255);
  scene.globe.baseColor = Cesium.Color.fromBytes(...GROUND, 255);
  scene.globe.showGroundAtmosphere = false;
  scene.globe.enableLighting = false;
  scene.fog.enabled = false;
  if (scene.sun) scene.sun.show = false;
  if (scene.moon) scene.moon.show = false;
  widget.creditDisplay.container.style.display = "none";
  window.__cesium = widget;

  const tileset = await Cesium.Cesium3DTileset.fromUrl(url, {
    maximumScreenSpaceError: parseFloat(params.get("sse") || "16"),
  });
  scene.primitives.add(tileset);
  window.__tileset = tileset;
  tileset.tileLoad.addEventListener(() => (status.tilesLoaded += 1));
  tileset.tileFailed.addEventListener((e) => {
    status.tilesFailed += 1;
    status.failed.push(String(e.url));
    console.warn(`tile failed: ${e.url}: ${e.message}`);
  });

  const view = params.get("view") || "oblique";
  const bs = tileset.boundingSphere;
  const pitch = view === "top" ? -Math.PI / 2 : Cesium.Math.toRadians(view === "overview" ? -60 : -45);
  const range = params.get("distance") ? parseFloat(params.get("distance")) : view === "overview" ? 3000 : bs.radius * 1.6;
  widget.camera.viewBoundingSphere(bs, new Cesium.HeadingPitchRange(Cesium.Math.toRadians(30), pitch, range));
  widget.camera.lookAtTransform(Cesium.Matrix4.IDENTITY);

  // "first frame": allTilesLoaded (nothing the current view needs is pending) and the frame after it drawn
  let settled = false;
  tileset.allTilesLoaded.addEventListener(() => (settled = true));
  scene.postRender.addEventListener(() => {
    status.frames += 1;
    if (!settled || status.firstFrameMs !== null || !tileset.tilesLoaded) return;
    status.drawnShare = drawnShare(scene);
    status.firstFrameMs = performance.now();
    status.allLoaded = true;
    status.loaded = true;
    const gap = status.tilesFailed ? ` | ${status.tilesFailed} tile(s) failed: ${status.failed.slice(0, 3).join(", ")}` : "";
    say(`${url}: ${status.tilesLoaded} tiles loaded, first frame ${(status.firstFrameMs / 1000).toFixed(1)} s${gap} | click a plant for its metadata`);
    document.title = `ready: ${status.tilesLoaded} tiles`;
  });

  const show = (props) => {
    status.picked = props;
    pickedBox.style.display = props ? "block" : "none";
    pickedBox.textContent = props ? Object.entries(props).map(([k, v]) => `${k}: ${typeof v === "number" ? +v.toFixed(3) : v}`).join("\n") : "";
  };
  const handler = new Cesium.ScreenSpaceEventHandler(scene.canvas);
  handler.setInputAction((e) => show(properties(scene.pick(e.position))), Cesium.ScreenSpaceEventType.LEFT_CLICK);
  window.__pickScan = (n = 12, need = null) => {
    const c = scene.canvas;
    for (let j = 1; j < n; j += 1) {
      for (let i = 1; i < n; i += 1) {
        const p = new Cesium.Cartesian2((c.clientWidth * i) / n, (c.clientHeight * j) / n);
        const props = properties(scene.pick(p));
        if (props && (need === null || need in props)) {
          show(props);
          return { x: p.x, y: p.y, properties: props };
        }
      }
    }
    return null;
  };
  say(`loading ${url}`);
}

main().catch(fail);
