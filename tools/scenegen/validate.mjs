// Validates glTF files with the Khronos glTF-Validator; prints one line per file and exits 1 if any
// file has errors. Usage: node validate.mjs PATH/TO/gltf-validator FILE.gltf...
import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

const [validatorDir, ...files] = process.argv.slice(2);
const validator = createRequire(import.meta.url)(path.resolve(validatorDir));

let failed = 0;
for (const file of files) {
  const dir = path.dirname(file);
  let report;
  try {
    report = await validator.validateBytes(new Uint8Array(await readFile(file)), {
      uri: path.basename(file),
      maxIssues: 0,
      externalResourceFunction: (uri) =>
        readFile(path.join(dir, decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
  } catch (e) {
    console.log(`${file}: FAILED to validate: ${e}`);
    failed++;
    continue;
  }
  const s = report.issues;
  const status = s.numErrors > 0 ? 'FAIL' : 'ok';
  console.log(`${status} ${file}: ${s.numErrors} errors, ${s.numWarnings} warnings, ` +
              `${s.numInfos} infos, ${s.numHints} hints`);
  for (const m of s.messages) {
    if (m.severity <= (process.env.VALIDATE_VERBOSE ? 3 : 1)) {  // 0 error, 1 warning, 2 info, 3 hint
      console.log(`    ${["error", "warning", "info", "hint"][m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
    }
  }
  if (s.numErrors > 0) failed++;
}
process.exit(failed > 0 ? 1 : 0);
