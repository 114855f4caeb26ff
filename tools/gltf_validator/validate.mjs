// The Khronos glTF-Validator on files: prints each file's counts and its
// issues, and exits 1 when any file has an error or a warning (infos and
// hints are printed only), 2 when a file cannot be read.
//   node tools/gltf_validator/validate.mjs out/default/default.glb ...
// scripts/deps.sh installs the validator here (npm ci).
import fs from 'node:fs';
import path from 'node:path';
import * as validator from 'gltf-validator';

const kSeverity = ['error', 'warning', 'info', 'hint'];

async function Validate(file) {
  const data = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(data, {
    uri: file,
    maxIssues: 0,  // all
    externalResourceFunction: (uri) =>
      fs.promises.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((d) => new Uint8Array(d)),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints (glTF-Validator ${report.validatorVersion})`);
  for (const m of issues.messages)
    console.log(`  ${kSeverity[m.severity] ?? m.severity} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  return issues.numErrors + issues.numWarnings;
}

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate.mjs FILE.glb|FILE.gltf ...');
  process.exit(2);
}
let bad = 0;
for (const file of files) {
  try {
    bad += await Validate(file);
  } catch (e) {
    console.error(`${file}: cannot validate: ${e}`);
    process.exit(2);
  }
}
process.exit(bad > 0 ? 1 : 0);
