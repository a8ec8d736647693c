#!/usr/bin/env node
// Damaged copies for run_interop.sh, to show that check_mcap.mjs fails on them.
//   damage_mcap.mjs flip-chunk IN.mcap OUT.mcap        one bit flipped in the middle of the first chunk's records
//   damage_mcap.mjs cut IN.mcap OUT.mcap               the file cut inside its data section
//   damage_mcap.mjs wrong-statistics IN.mcap OUT.mcap  Statistics.message_count + 1, summary CRC made to match
//   damage_mcap.mjs wrong-index IN.mcap OUT.mcap       a Message Index entry's log_time + 1, data CRC made to match
//   damage_mcap.mjs change-expected IN.json OUT.json   the last digit of one 64-bit expected value changed
import { readFile, writeFile } from "node:fs/promises";

import { crc32 } from "@foxglove/crc";

const [mode, input, output] = process.argv.slice(2);
const bytes = new Uint8Array(await readFile(input));
const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
const recordLength = (at) => 9 + Number(view.getBigUint64(at + 1, true));
/// Offset of the first top-level record with `opcode` at or after `from`.
function find(opcode, from = 8) {
  for (let at = from; at < bytes.byteLength - 8; at += recordLength(at)) {
    if (view.getUint8(at) === opcode) return at;
  }
  throw new Error(`${input}: no record with opcode ${opcode}`);
}
const footerAt = bytes.byteLength - 8 - (9 + 20);

if (mode === "flip-chunk") {
  const chunk = find(0x06);
  const at = chunk + recordLength(chunk) - Math.floor(recordLength(chunk) / 3);  // inside the records field
  bytes[at] ^= 0x10;
  console.log(`${output}: bit 4 of byte ${at} flipped (chunk at ${chunk})`);
} else if (mode === "cut") {
  const chunk = find(0x06);
  await writeFile(output, bytes.subarray(0, chunk + recordLength(chunk) + 5));
  console.log(`${output}: cut inside the data section, after the first chunk`);
  process.exit(0);
} else if (mode === "wrong-statistics") {
  const summaryStart = Number(view.getBigUint64(footerAt + 9, true));
  const stats = find(0x0b, summaryStart);
  view.setBigUint64(stats + 9, view.getBigUint64(stats + 9, true) + 1n, true);
  view.setUint32(footerAt + 9 + 16, crc32(bytes.subarray(summaryStart, footerAt + 9 + 16)), true);
  console.log(`${output}: Statistics.message_count + 1, Footer.summary_crc recomputed`);
} else if (mode === "wrong-index") {
  const index = find(0x07);
  const entry = index + 9 + 2 + 4;  // channel_id, byte length of the records array, then (log_time, offset)
  view.setBigUint64(entry, view.getBigUint64(entry, true) + 1n, true);
  const dataEnd = find(0x0f);
  view.setUint32(dataEnd + 9, crc32(bytes.subarray(0, dataEnd)), true);
  console.log(`${output}: first Message Index entry's log_time + 1, DataEnd.data_section_crc recomputed`);
} else if (mode === "change-expected") {
  const expected = JSON.parse(new TextDecoder().decode(bytes));
  const value = expected[0].value.time.stamp_ns;
  expected[0].value.time.stamp_ns = value.slice(0, -1) + ((Number(value.at(-1)) + 1) % 10);
  await writeFile(output, JSON.stringify(expected, null, 1));
  console.log(`${output}: message 0 time.stamp_ns ${value} -> ${expected[0].value.time.stamp_ns}`);
  process.exit(0);
} else {
  console.error("usage: damage_mcap.mjs flip-chunk|cut|wrong-statistics|wrong-index|change-expected IN OUT");
  process.exit(2);
}
await writeFile(output, bytes);
