// The Khronos glTF-Validator on each file named: prints one JSON line per file with its
// error, warning, info and hint counts and the messages of errors and warnings, and exits 1
// if any file has an error. Used by `cli/tests/export.rs`.
import { readFile } from "node:fs/promises";
import validator from "gltf-validator";

let failed = false;
for (const path of process.argv.slice(2)) {
  const bytes = new Uint8Array(await readFile(path));
  const report = await validator.validateBytes(bytes, { uri: path, maxIssues: 100 });
  const issues = report.issues;
  const messages = issues.messages
    .filter((m) => m.severity <= 1)
    .map((m) => `${m.severity === 0 ? "error" : "warning"} ${m.code} ${m.pointer ?? ""}: ${m.message}`);
  console.log(JSON.stringify({ path, errors: issues.numErrors, warnings: issues.numWarnings, infos: issues.numInfos, messages }));
  failed ||= issues.numErrors > 0;
}
process.exit(failed ? 1 : 0);
