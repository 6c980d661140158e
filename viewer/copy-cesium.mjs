// Copy CesiumJS's static build (Cesium.js, Workers, Assets, Widgets, ThirdParty) into dist/cesium/
// for cesium.html.  23 MB, so not committed: `npm run build` (or scripts/setup_env.sh) makes it.
import { cpSync, existsSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const src = join(here, "node_modules", "cesium", "Build", "Cesium");
const dst = join(here, "dist", "cesium");
if (!existsSync(src)) {
  console.error(`${src} missing: run npm ci in viewer/`);
  process.exit(1);
}
const version = JSON.parse(readFileSync(join(here, "node_modules", "cesium", "package.json"), "utf8")).version;
const stamp = join(dst, "VERSION");
if (existsSync(stamp) && readFileSync(stamp, "utf8").trim() === version) process.exit(0);
rmSync(dst, { recursive: true, force: true });
cpSync(src, dst, { recursive: true });
writeFileSync(stamp, version + "\n");
console.log(`copied cesium ${version} to dist/cesium`);
