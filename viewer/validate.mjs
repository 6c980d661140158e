// Validate glb/gltf files with the Khronos glTF validator (npm package gltf-validator).
// Usage: node validate.mjs FILE... ; prints one JSON summary per file on stdout and
// exits 1 if any file has validation errors (warnings and infos are reported, not fatal).
import { readFile } from "node:fs/promises";
import path from "node:path";
import validator from "gltf-validator";

let failed = false;
for (const file of process.argv.slice(2)) {
  const data = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(data, {
    uri: path.basename(file),
    maxIssues: 200,
    externalResourceFunction: (uri) =>
      readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const issues = report.issues;
  const summary = {
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    messages: issues.messages.filter((m) => m.severity <= 1).slice(0, 20),
    extensionsUsed: report.info ? report.info.extensionsUsed : undefined,
  };
  if (issues.numErrors > 0) failed = true;
  console.log(JSON.stringify(summary));
}
process.exit(failed ? 1 : 0);
