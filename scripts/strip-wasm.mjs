#!/usr/bin/env node
// Removes the custom "name" section (function names for stack traces, ≈ 150 KB raw /
// ≈ 50 KB gzipped) from a built wasm module, in place. wasm-bindgen's glue does not use it and
// Debian's wasm-opt, which would normally strip it, is broken (see Cargo.toml). Panic messages
// keep their text and source location (they live in the data section). Idempotent.
//
//   node scripts/strip-wasm.mjs pkg/rotorlab_bg.wasm
import fs from 'node:fs';

const file = process.argv[2];
if (!file) {
  console.error('usage: strip-wasm.mjs FILE.wasm');
  process.exit(2);
}
const buf = fs.readFileSync(file);
if (buf.readUInt32LE(0) !== 0x6d736100) {
  console.error(`${file}: not a wasm module`);
  process.exit(1);
}
function leb(at) {
  let value = 0;
  let shift = 0;
  for (;;) {
    const b = buf[at++];
    value += (b & 0x7f) * 2 ** shift;
    shift += 7;
    if (b < 0x80) return [value, at];
  }
}
const keep = [buf.subarray(0, 8)];
let removed = 0;
let at = 8;
while (at < buf.length) {
  const start = at;
  const id = buf[at];
  const [size, body] = leb(at + 1);
  const end = body + size;
  if (end > buf.length) {
    console.error(`${file}: truncated section at byte ${start}`);
    process.exit(1);
  }
  let drop = false;
  if (id === 0) {
    const [len, nameAt] = leb(body);
    drop = buf.toString('utf8', nameAt, nameAt + len) === 'name';
  }
  if (drop) removed += end - start;
  else keep.push(buf.subarray(start, end));
  at = end;
}
if (removed > 0) {
  const tmp = `${file}.tmp`;
  fs.writeFileSync(tmp, Buffer.concat(keep));
  fs.renameSync(tmp, file);
}
console.log(`strip-wasm: ${file}: removed ${removed} bytes (name section)`);
