#!/usr/bin/env node
// The wasm bundle's size against its budget: prints the raw and the gzip -9 size and exits 1
// when the gzipped size is above BUDGET bytes (KB = 1000 B, as in docs/performance.md).
//
//   node scripts/wasm-size.mjs FILE.wasm BUDGET_BYTES
import fs from 'node:fs';
import zlib from 'node:zlib';

const [file, budgetArg] = process.argv.slice(2);
const budget = Number(budgetArg);
if (!file || !Number.isFinite(budget) || budget <= 0) {
  console.error('usage: wasm-size.mjs FILE.wasm BUDGET_BYTES');
  process.exit(2);
}
const raw = fs.readFileSync(file);
const gz = zlib.gzipSync(raw, { level: 9 }).length;
const kb = (n) => `${(n / 1000).toFixed(1)} KB`;
const ok = gz <= budget;
console.log(`wasm-size: ${file}: ${kb(raw.length)} raw, ${kb(gz)} gzipped (${gz} B; budget ${budget} B) ${ok ? 'ok' : 'OVER BUDGET'}`);
process.exit(ok ? 0 : 1);
