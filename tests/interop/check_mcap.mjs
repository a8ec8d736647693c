#!/usr/bin/env node
// Checks an MCAP recording the way Foxglove and Lichtblick read it: with their reference reader
// (@mcap/core, indexed and streaming, every CRC) and their CDR decoder (@foxglove/omgidl-serialization,
// built from the omgidl schema inside the file), plus the specification's structural rules the readers do
// not enforce themselves (data section CRC, message and chunk indexes, statistics, summary offsets).
//
//   node check_mcap.mjs FILE EXPECTED.json   every message must decode to the expected values, in file order
//   node check_mcap.mjs FILE                 every message must decode, completely, to a value its schema allows
//
// EXPECTED.json: [{"topic", "log_time", "publish_time", "sequence", "value"}, ...] in file order. 64-bit
// integers (and the times) are decimal strings, since JSON numbers stop being exact at 2^53; other integers
// and doubles are JSON numbers (doubles printed with 17 significant digits, so they compare exactly).
// Exit status: 0 all checks passed, 1 a check failed (each failure is printed), 2 usage.

import { open, readFile } from "node:fs/promises";

import { crc32 } from "@foxglove/crc";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader, MessageWriter } from "@foxglove/omgidl-serialization";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";

const Op = {
  Header: 0x01, Footer: 0x02, Schema: 0x03, Channel: 0x04, Message: 0x05, Chunk: 0x06, MessageIndex: 0x07,
  ChunkIndex: 0x08, Attachment: 0x09, AttachmentIndex: 0x0a, Statistics: 0x0b, Metadata: 0x0c,
  MetadataIndex: 0x0d, SummaryOffset: 0x0e, DataEnd: 0x0f,
};
const opName = (op) => Object.keys(Op).find((k) => Op[k] === op) ?? `0x${op.toString(16)}`;
const MAGIC_LENGTH = 8;
const RECORD_PREFIX = 9;  // opcode + uint64 content length

const problems = [];
const notes = [];
function fail(message) {
  problems.push(message);
}
const show = (v) =>
  JSON.stringify(v, (_k, x) =>
    typeof x === "bigint" ? `${x}n` : Object.is(x, -0) ? "-0" : ArrayBuffer.isView(x) ? Array.from(x) : x);

// ---- records at byte level: where each one is (the readers do not say) ----

function walkRecords(bytes, start, end, where) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const records = [];
  let offset = start;
  while (offset < end) {
    if (end - offset < RECORD_PREFIX) throw new Error(`${where}: ${end - offset} stray bytes at offset ${offset}`);
    const opcode = view.getUint8(offset);
    const contentLength = view.getBigUint64(offset + 1, true);
    const length = BigInt(RECORD_PREFIX) + contentLength;
    if (BigInt(offset) + length > BigInt(end)) {
      throw new Error(`${where}: ${opName(opcode)} record at offset ${offset} runs past the end (${length} bytes)`);
    }
    records.push({ offset, opcode, length: Number(length) });
    offset += Number(length);
  }
  return records;
}

/// The library's parse of the record at bytes[offset, offset + length) (a chunk's contents stay unparsed).
function parseRecord(bytes, offset, length, decompressHandlers) {
  const reader = new McapStreamReader({ noMagicPrefix: true, includeChunks: true, decompressHandlers });
  // The stream reader hands out a Footer only with the trailing magic after it.
  const end = bytes[offset] === Op.Footer ? offset + length + MAGIC_LENGTH : offset + length;
  reader.append(bytes.subarray(offset, end));
  const first = reader.nextRecord();
  if (!first) throw new Error(`no record parses at offset ${offset}`);
  return first;
}

// ---- the structural checks ----

function checkStructure(bytes, decompressHandlers) {
  const size = bytes.byteLength;
  const top = walkRecords(bytes, MAGIC_LENGTH, size - MAGIC_LENGTH, "file");
  const parse = (r) => parseRecord(bytes, r.offset, r.length, decompressHandlers);
  if (top.length < 2 || top[0].opcode !== Op.Header || top[top.length - 1].opcode !== Op.Footer) {
    fail("the file is not <Magic><Header>...<Footer><Magic>");
    return {};
  }
  const dataEndAt = top.findIndex((r) => r.opcode === Op.DataEnd);
  if (dataEndAt < 0) {
    fail("no DataEnd record (spec: the last record of the data section MUST be Data End)");
    return {};
  }
  const data = top.slice(1, dataEndAt);
  const afterData = top.slice(dataEndAt + 1, top.length - 1);
  const firstOffset = afterData.findIndex((r) => r.opcode === Op.SummaryOffset);
  const summary = firstOffset < 0 ? afterData : afterData.slice(0, firstOffset);
  const summaryOffsets = firstOffset < 0 ? [] : afterData.slice(firstOffset);

  const allowed = (records, ops, section) => {
    for (const r of records) {
      if (!ops.includes(r.opcode)) fail(`${opName(r.opcode)} record at offset ${r.offset} is not allowed in the ${section}`);
    }
  };
  allowed(data, [Op.Schema, Op.Channel, Op.Message, Op.Attachment, Op.Chunk, Op.MessageIndex, Op.Metadata], "data section");
  allowed(summary, [Op.Schema, Op.Channel, Op.ChunkIndex, Op.AttachmentIndex, Op.Statistics, Op.MetadataIndex], "summary section");
  allowed(summaryOffsets, [Op.SummaryOffset], "summary offset section");

  // Footer and the two CRCs over whole sections.
  const footer = parse(top[top.length - 1]);
  const wantSummaryStart = summary.length > 0 ? summary[0].offset : 0;
  if (footer.summaryStart !== BigInt(wantSummaryStart)) {
    fail(`Footer.summary_start ${footer.summaryStart}, the first summary record is at ${wantSummaryStart}`);
  }
  const wantOffsetStart = summaryOffsets.length > 0 ? summaryOffsets[0].offset : 0;
  if (footer.summaryOffsetStart !== BigInt(wantOffsetStart)) {
    fail(`Footer.summary_offset_start ${footer.summaryOffsetStart}, the first Summary Offset record is at ${wantOffsetStart}`);
  }
  if (footer.summaryCrc === 0) fail("Footer.summary_crc is 0 (not available): the summary cannot be verified");
  const dataEnd = parse(top[dataEndAt]);
  if (dataEnd.dataSectionCrc === 0) {
    fail("DataEnd.data_section_crc is 0 (not available): the data section cannot be verified");
  } else {
    const crc = crc32(bytes.subarray(0, top[dataEndAt].offset));
    if (crc !== dataEnd.dataSectionCrc) {
      fail(`data section CRC ${crc} (bytes 0..${top[dataEndAt].offset}), DataEnd says ${dataEnd.dataSectionCrc}`);
    }
  }

  // Summary: grouped by opcode, and each Summary Offset names exactly its group.
  const groups = new Map();
  let previous;
  for (const r of summary) {
    if (r.opcode !== previous && groups.has(r.opcode)) {
      fail(`summary records are not grouped by opcode: ${opName(r.opcode)} again at offset ${r.offset} (spec: MUST be grouped)`);
    }
    if (!groups.has(r.opcode)) groups.set(r.opcode, { start: r.offset, length: 0 });
    groups.get(r.opcode).length += r.length;
    previous = r.opcode;
  }
  const offsetsSeen = new Set();
  for (const r of summaryOffsets) {
    const so = parse(r);
    offsetsSeen.add(so.groupOpcode);
    const group = groups.get(so.groupOpcode);
    if (!group) {
      fail(`Summary Offset for ${opName(so.groupOpcode)}, which has no records in the summary`);
    } else if (so.groupStart !== BigInt(group.start) || so.groupLength !== BigInt(group.length)) {
      fail(`Summary Offset for ${opName(so.groupOpcode)}: start ${so.groupStart} length ${so.groupLength}, ` +
           `the group is at ${group.start} length ${group.length}`);
    }
  }
  for (const op of groups.keys()) {
    if (!offsetsSeen.has(op)) notes.push(`no Summary Offset for the ${opName(op)} group`);
  }

  // Chunks: contents, CRC, times, and the Message Index records that follow each.
  const chunks = [];
  let looseMessages = 0;
  for (let i = 0; i < data.length; ++i) {
    const r = data[i];
    if (r.opcode === Op.Message) ++looseMessages;
    if (r.opcode !== Op.Chunk) continue;
    const chunk = parse(r);
    const where = `chunk at offset ${r.offset}`;
    let records = chunk.records;
    if (chunk.compression !== "") {
      const decompress = decompressHandlers[chunk.compression];
      if (!decompress) {
        fail(`${where}: unknown compression '${chunk.compression}'`);
        continue;
      }
      records = decompress(chunk.records, chunk.uncompressedSize);
    }
    if (BigInt(records.byteLength) !== chunk.uncompressedSize) {
      fail(`${where}: uncompressed_size ${chunk.uncompressedSize}, decompressed ${records.byteLength} bytes`);
    }
    if (chunk.uncompressedCrc === 0) {
      fail(`${where}: uncompressed_crc is 0 (not available)`);
    } else if (crc32(records) !== chunk.uncompressedCrc) {
      fail(`${where}: CRC of the records ${crc32(records)}, uncompressed_crc says ${chunk.uncompressedCrc}`);
    }
    const inner = walkRecords(records, 0, records.byteLength, where);
    const innerView = new DataView(records.buffer, records.byteOffset, records.byteLength);
    const messages = new Map();  // channel id -> [[log_time, offset]]
    let start, end;
    for (const m of inner) {
      if (![Op.Schema, Op.Channel, Op.Message].includes(m.opcode)) {
        fail(`${where}: ${opName(m.opcode)} record inside a chunk`);
        continue;
      }
      if (m.opcode !== Op.Message) continue;
      const channelId = innerView.getUint16(m.offset + RECORD_PREFIX, true);
      const logTime = innerView.getBigUint64(m.offset + RECORD_PREFIX + 2 + 4, true);
      if (!messages.has(channelId)) messages.set(channelId, []);
      messages.get(channelId).push([logTime, BigInt(m.offset)]);
      if (start === undefined || logTime < start) start = logTime;
      if (end === undefined || logTime > end) end = logTime;
    }
    start ??= 0n;
    end ??= 0n;
    if (chunk.messageStartTime !== start || chunk.messageEndTime !== end) {
      fail(`${where}: message_start/end_time ${chunk.messageStartTime}/${chunk.messageEndTime}, its messages span ${start}/${end}`);
    }
    // The Message Index records right after the chunk: exactly one per channel with messages in it.
    const indexes = new Map();
    let j = i + 1;
    for (; j < data.length && data[j].opcode === Op.MessageIndex; ++j) {
      const mi = parse(data[j]);
      if (indexes.has(mi.channelId)) fail(`${where}: two Message Index records for channel ${mi.channelId}`);
      indexes.set(mi.channelId, { offset: data[j].offset, records: mi.records });
    }
    const messageIndexLength = j > i + 1 ? data[j - 1].offset + data[j - 1].length - data[i + 1].offset : 0;
    for (const [channelId, entries] of messages) {
      const index = indexes.get(channelId);
      if (!index) {
        fail(`${where}: no Message Index for channel ${channelId} (${entries.length} messages; spec: exactly one per channel in the chunk)`);
        continue;
      }
      const key = ([t, o]) => `${t}@${o}`;
      const want = entries.map(key).sort();
      const got = index.records.map(key).sort();
      if (want.join() !== got.join()) {
        fail(`${where}: Message Index of channel ${channelId} lists ${got.length} (log_time@offset) entries ` +
             `${got.slice(0, 4).join(" ")}..., the chunk holds ${want.length}: ${want.slice(0, 4).join(" ")}...`);
      }
    }
    for (const channelId of indexes.keys()) {
      if (!messages.has(channelId)) fail(`${where}: Message Index for channel ${channelId}, which has no message in the chunk`);
    }
    chunks.push({
      offset: r.offset, length: r.length, compression: chunk.compression, compressedSize: chunk.records.byteLength,
      uncompressedSize: chunk.uncompressedSize, start, end, indexes, messageIndexLength,
      messageCount: [...messages.values()].reduce((n, e) => n + e.length, 0),
    });
  }
  const metadataRecords = data.filter((r) => r.opcode === Op.Metadata);
  const attachmentRecords = data.filter((r) => r.opcode === Op.Attachment);
  return { chunks, looseMessages, metadataRecords, attachmentRecords, parse };
}

function checkSummary(indexed, structure, streamed) {
  const { chunks, looseMessages, metadataRecords, attachmentRecords } = structure;
  // Chunk Index: one per chunk, each field as the chunk and its indexes are.
  const byOffset = new Map();
  for (const ci of indexed.chunkIndexes) {
    const at = Number(ci.chunkStartOffset);
    if (byOffset.has(at)) fail(`two Chunk Index records for the chunk at ${at}`);
    byOffset.set(at, ci);
  }
  if (indexed.chunkIndexes.length !== chunks.length) {
    fail(`${indexed.chunkIndexes.length} Chunk Index records for ${chunks.length} chunks (spec: one for every chunk)`);
  }
  for (const c of chunks) {
    const ci = byOffset.get(c.offset);
    const where = `Chunk Index of the chunk at ${c.offset}`;
    if (!ci) {
      fail(`the chunk at offset ${c.offset} has no Chunk Index`);
      continue;
    }
    const expect = (name, got, want) => {
      if (got !== want) fail(`${where}: ${name} ${got}, the file has ${want}`);
    };
    expect("chunk_length", ci.chunkLength, BigInt(c.length));
    expect("message_start_time", ci.messageStartTime, c.start);
    expect("message_end_time", ci.messageEndTime, c.end);
    expect("compression", ci.compression, c.compression);
    expect("compressed_size", ci.compressedSize, BigInt(c.compressedSize));
    expect("uncompressed_size", ci.uncompressedSize, c.uncompressedSize);
    expect("message_index_length", ci.messageIndexLength, BigInt(c.messageIndexLength));
    const want = [...c.indexes].map(([ch, x]) => `${ch}:${x.offset}`).sort().join(" ");
    const got = [...ci.messageIndexOffsets].map(([ch, o]) => `${ch}:${o}`).sort().join(" ");
    if (want !== got) fail(`${where}: message_index_offsets {${got}}, the Message Index records are at {${want}}`);
    if (c.messageCount > 0 && ci.messageIndexOffsets.size === 0) fail(`${where}: no message index offsets (not indexed)`);
  }
  if (looseMessages > 0 && chunks.length > 0) {
    fail(`${looseMessages} Message records outside chunks in an indexed file (spec: should all be in chunks; indexed readers miss them)`);
  }

  // Statistics: present and equal to what the file holds.
  const s = indexed.statistics;
  if (!s) {
    fail("no Statistics record in the summary");
  } else {
    const perChannel = new Map();
    let first, last;
    for (const m of streamed.messages) {
      perChannel.set(m.channelId, (perChannel.get(m.channelId) ?? 0n) + 1n);
      if (first === undefined || m.logTime < first) first = m.logTime;
      if (last === undefined || m.logTime > last) last = m.logTime;
    }
    const expect = (name, got, want) => {
      if (got !== want) fail(`Statistics.${name} ${got}, the file has ${want}`);
    };
    expect("message_count", s.messageCount, BigInt(streamed.messages.length));
    expect("chunk_count", s.chunkCount, chunks.length);
    expect("schema_count", s.schemaCount, streamed.schemas.size);
    expect("channel_count", s.channelCount, streamed.channels.size);
    expect("metadata_count", s.metadataCount, metadataRecords.length);
    expect("attachment_count", s.attachmentCount, attachmentRecords.length);
    expect("message_start_time", s.messageStartTime, first ?? 0n);
    expect("message_end_time", s.messageEndTime, last ?? 0n);
    if (s.channelMessageCounts.size === 0) {
      notes.push("Statistics.channel_message_counts is empty (not available)");
    } else {
      const want = [...perChannel].map(([c, n]) => `${c}:${n}`).sort().join(" ");
      const got = [...s.channelMessageCounts].filter(([, n]) => n > 0n).map(([c, n]) => `${c}:${n}`).sort().join(" ");
      if (want !== got) fail(`Statistics.channel_message_counts {${got}}, the file has {${want}}`);
    }
  }

  // Summary copies of Schemas and Channels: every channel of the file (spec: MUST for channels in chunk
  // indexes and with channel_message_counts), identical to the data section's.
  for (const [id, channel] of streamed.channels) {
    const copy = indexed.channelsById.get(id);
    if (!copy) {
      fail(`channel ${id} (${channel.topic}) has no Channel record in the summary`);
      continue;
    }
    if (copy.topic !== channel.topic || copy.schemaId !== channel.schemaId || copy.messageEncoding !== channel.messageEncoding ||
        show([...copy.metadata]) !== show([...channel.metadata])) {
      fail(`channel ${id}: the summary's Channel record differs from the data section's`);
    }
  }
  for (const [id, schema] of streamed.schemas) {
    const copy = indexed.schemasById.get(id);
    if (!copy) {
      fail(`schema ${id} (${schema.name}) has no Schema record in the summary`);
      continue;
    }
    if (copy.name !== schema.name || copy.encoding !== schema.encoding || Buffer.compare(copy.data, schema.data) !== 0) {
      fail(`schema ${id}: the summary's Schema record differs from the data section's`);
    }
  }
  for (const [id, channel] of indexed.channelsById) {
    if (channel.schemaId !== 0 && !indexed.schemasById.has(channel.schemaId)) {
      fail(`channel ${id} (${channel.topic}) refers to schema ${channel.schemaId}, which is not in the summary`);
    }
  }
  // Metadata Index: one per Metadata record, pointing at it.
  const metadataAt = new Map(metadataRecords.map((r) => [r.offset, r]));
  if (indexed.metadataIndexes.length !== metadataRecords.length) {
    fail(`${indexed.metadataIndexes.length} Metadata Index records for ${metadataRecords.length} Metadata records`);
  }
  for (const mi of indexed.metadataIndexes) {
    const r = metadataAt.get(Number(mi.offset));
    if (!r || BigInt(r.length) !== mi.length) {
      fail(`Metadata Index '${mi.name}' (offset ${mi.offset}, length ${mi.length}) does not point at a Metadata record`);
    } else if (structure.parse(r).name !== mi.name) {
      fail(`Metadata Index '${mi.name}' points at the Metadata record '${structure.parse(r).name}'`);
    }
  }
  if (indexed.attachmentIndexes.length !== attachmentRecords.length) {
    fail(`${indexed.attachmentIndexes.length} Attachment Index records for ${attachmentRecords.length} Attachment records`);
  }
}

// ---- decoding ----

const INTEGER_RANGES = {
  int8: [-(2 ** 7), 2 ** 7 - 1], uint8: [0, 2 ** 8 - 1], int16: [-(2 ** 15), 2 ** 15 - 1], uint16: [0, 2 ** 16 - 1],
  int32: [-(2 ** 31), 2 ** 31 - 1], uint32: [0, 2 ** 32 - 1], char: [0, 255], byte: [0, 255], octet: [0, 255],
};
const BIG_RANGES = { int64: [-(2n ** 63n), 2n ** 63n - 1n], uint64: [0n, 2n ** 64n - 1n] };

/// Checks that `value` is a value the schema allows: every member present, integers in range, enums one of
/// their enumerators, arrays of their length, bounded strings and sequences within their bounds.
function checkShape(defs, typeName, value, path, out) {
  const def = defs.get(typeName);
  if (!def) return out.push(`${path}: type ${typeName} not in the schema`);
  if (typeof value !== "object" || value === null) return out.push(`${path}: ${show(value)} is not a ${typeName}`);
  if (def.aggregatedKind !== "struct") return undefined;  // unions: the decoder chose the case
  const members = def.definitions.filter((f) => !f.isConstant);
  for (const f of members) {
    const v = value[f.name];
    const where = `${path}.${f.name}`;
    if (v === undefined) {
      out.push(`${where}: missing`);
    } else if (f.isArray) {
      if (!Array.isArray(v) && !ArrayBuffer.isView(v)) {
        out.push(`${where}: not an array`);
        continue;
      }
      if (f.arrayLengths && v.length !== f.arrayLengths.reduce((a, b) => a * b, 1)) {
        out.push(`${where}: ${v.length} elements, the array has ${f.arrayLengths.join("x")}`);
      }
      if (f.arrayUpperBound !== undefined && v.length > f.arrayUpperBound) {
        out.push(`${where}: ${v.length} elements, the sequence is bounded to ${f.arrayUpperBound}`);
      }
      for (let i = 0; i < v.length; ++i) checkScalar(defs, f, v[i], `${where}[${i}]`, out);
    } else {
      checkScalar(defs, f, v, where, out);
    }
  }
  const extra = Object.keys(value).filter((k) => !members.some((f) => f.name === k));
  if (extra.length > 0) out.push(`${path}: members not in the schema: ${extra.join(", ")}`);
  return undefined;
}

function checkScalar(defs, f, v, where, out) {
  if (f.isComplex) return checkShape(defs, f.type, v, where, out);
  if (f.enumType) {
    const e = defs.get(f.enumType);
    if (!e || !e.definitions.some((c) => c.value === v)) out.push(`${where}: ${show(v)} is not an enumerator of ${f.enumType}`);
    return undefined;
  }
  if (f.type in INTEGER_RANGES) {
    const [lo, hi] = INTEGER_RANGES[f.type];
    if (!Number.isInteger(v) || v < lo || v > hi) out.push(`${where}: ${show(v)} is not a ${f.type}`);
  } else if (f.type in BIG_RANGES) {
    const [lo, hi] = BIG_RANGES[f.type];
    if (typeof v !== "bigint" || v < lo || v > hi) out.push(`${where}: ${show(v)} is not a ${f.type}`);
  } else if (f.type === "float32" || f.type === "float64") {
    if (typeof v !== "number") out.push(`${where}: ${show(v)} is not a ${f.type}`);
    else if (!Number.isFinite(v)) out.nonFinite = (out.nonFinite ?? 0) + 1;
  } else if (f.type === "bool") {
    if (typeof v !== "boolean") out.push(`${where}: ${show(v)} is not a bool`);
  } else if (f.type === "string") {
    if (typeof v !== "string") out.push(`${where}: ${show(v)} is not a string`);
    else if (f.upperBound !== undefined && Buffer.byteLength(v) > f.upperBound) {
      out.push(`${where}: ${Buffer.byteLength(v)} bytes, the string is bounded to ${f.upperBound}`);
    }
  } else {
    out.push(`${where}: type ${f.type} is not checked by this script`);
  }
  return undefined;
}

/// Exact comparison with an expected JSON value (64-bit integers as decimal strings).
function compareValue(path, actual, expected, out) {
  if (Array.isArray(expected)) {
    if (!Array.isArray(actual) && !ArrayBuffer.isView(actual)) return out.push(`${path}: ${show(actual)}, expected an array`);
    if (actual.length !== expected.length) return out.push(`${path}: ${actual.length} elements, expected ${expected.length}`);
    for (let i = 0; i < expected.length; ++i) compareValue(`${path}[${i}]`, actual[i], expected[i], out);
  } else if (typeof expected === "object" && expected !== null) {
    if (typeof actual !== "object" || actual === null) return out.push(`${path}: ${show(actual)}, expected ${show(expected)}`);
    const a = Object.keys(actual).sort().join();
    const e = Object.keys(expected).sort().join();
    if (a !== e) return out.push(`${path}: members {${a}}, expected {${e}}`);
    for (const k of Object.keys(expected)) compareValue(`${path}.${k}`, actual[k], expected[k], out);
  } else if (typeof actual === "bigint") {
    if (typeof expected !== "string" || actual.toString() !== expected) out.push(`${path}: ${actual}, expected ${show(expected)}`);
  } else if (!Object.is(actual, expected)) {
    out.push(`${path}: ${show(actual)}, expected ${show(expected)}`);
  }
  return undefined;
}

/// The value with every non-ASCII string replaced by an ASCII one of as many UTF-8 bytes: @foxglove/cdr 3.5's
/// CdrWriter.string() sizes a string by its UTF-16 length, so it cannot re-encode non-ASCII text (reading is fine).
function withAsciiStrings(value) {
  let replaced = false;
  const walk = (v) => {
    if (typeof v === "string") {
      const n = Buffer.byteLength(v);
      if (n === v.length) return v;
      replaced = true;
      return "x".repeat(n);
    }
    if (Array.isArray(v)) return v.map(walk);
    if (typeof v === "object" && v !== null && !ArrayBuffer.isView(v)) {
      return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, walk(x)]));
    }
    return v;
  };
  const out = walk(value);
  return { value: out, replaced };
}

function decoderFor(schema, topic) {
  const where = `topic ${topic}, schema ${schema.id} '${schema.name}'`;
  if (schema.encoding !== "omgidl") throw new Error(`${where}: encoding '${schema.encoding}', this check decodes omgidl`);
  const text = new TextDecoder("utf-8", { fatal: true }).decode(schema.data);
  let definitions;
  try {
    definitions = parseIDL(text);
  } catch (error) {
    throw new Error(`${where}: @foxglove/omgidl-parser rejects the schema text: ${error.message.split("\n")[0]}`);
  }
  const defs = new Map(definitions.map((d) => [d.name, d]));
  if (!defs.has(schema.name)) {
    throw new Error(`${where}: the schema text does not define ${schema.name} (defines ${[...defs.keys()].join(", ")})`);
  }
  return { defs, reader: new MessageReader(schema.name, definitions), writer: new MessageWriter(schema.name, definitions) };
}

// ---- main ----

async function main() {
  const [file, expectedPath, ...rest] = process.argv.slice(2);
  if (!file || rest.length > 0 || file.startsWith("-")) {
    console.error("usage: check_mcap.mjs FILE.mcap [EXPECTED.json]");
    process.exit(2);
  }
  const bytes = new Uint8Array(await readFile(file));
  const decompressHandlers = await loadDecompressHandlers();

  // 1. The streaming reader over every record, in pieces as a network stream would come, CRCs on.
  const streamed = { messages: [], schemas: new Map(), channels: new Map(), header: undefined };
  try {
    const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
    const piece = 65536;
    for (let at = 0; at < bytes.byteLength; at += piece) {
      reader.append(bytes.subarray(at, Math.min(at + piece, bytes.byteLength)));
      for (let record; (record = reader.nextRecord()); ) {
        if (record.type === "Header") streamed.header = record;
        else if (record.type === "Message") streamed.messages.push(record);
        else if (record.type === "Schema" && !streamed.schemas.has(record.id)) streamed.schemas.set(record.id, record);
        else if (record.type === "Channel" && !streamed.channels.has(record.id)) streamed.channels.set(record.id, record);
        else if (record.type === "Schema") {
          const first = streamed.schemas.get(record.id);
          if (first.name !== record.name || Buffer.compare(first.data, record.data) !== 0) {
            fail(`schema ${record.id} recorded twice with different contents (spec: must be identical)`);
          }
        }
      }
    }
    if (!reader.done()) throw new Error(`the file ends before its Footer and magic (${reader.bytesRemaining()} bytes unparsed)`);
  } catch (error) {
    throw new Error(`McapStreamReader: ${error.message}`);
  }

  // 2. The indexed reader through a file handle, as Foxglove opens a local file: summary CRC, chunk CRCs,
  //    message indexes.
  const handle = await open(file, "r");
  const indexedMessages = [];
  let indexed;
  try {
    indexed = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers });
    for await (const m of indexed.readMessages({ validateCrcs: true })) indexedMessages.push(m);
    let reversed = 0;
    for await (const m of indexed.readMessages({ validateCrcs: true, reverse: true })) {
      void m;
      ++reversed;
    }
    if (reversed !== indexedMessages.length) fail(`reverse indexed read gives ${reversed} messages, forward ${indexedMessages.length}`);
    // By topic, as a plot panel reads (this goes through the per-channel message index offsets).
    const stated = new Map();
    for (const channel of indexed.channelsById.values()) {
      const n = indexed.statistics?.channelMessageCounts.get(channel.id) ?? 0n;
      stated.set(channel.topic, (stated.get(channel.topic) ?? 0n) + n);
    }
    for (const [topic, count] of stated) {
      let n = 0n;
      for await (const m of indexed.readMessages({ topics: [topic], validateCrcs: true })) {
        void m;
        ++n;
      }
      if (n !== count) fail(`indexed read of topic ${topic}: ${n} messages, Statistics says ${count}`);
    }
    let metadata = 0;
    for await (const m of indexed.readMetadata()) {
      void m;
      ++metadata;
    }
    for await (const a of indexed.readAttachments({ validateCrcs: true })) void a;
    if (metadata !== indexed.metadataIndexes.length) fail(`readMetadata gives ${metadata} records for ${indexed.metadataIndexes.length} indexes`);
  } catch (error) {
    throw new Error(`McapIndexedReader: ${error.message}`);
  } finally {
    await handle.close();
  }

  // 3. The structure the readers trust without checking.
  const structure = checkStructure(bytes, decompressHandlers);
  if (structure.chunks) checkSummary(indexed, structure, streamed);

  // 4. Both readers see the same messages.
  const key = (m) => `${m.logTime}|${m.channelId}|${m.sequence}|${m.publishTime}|${Buffer.from(m.data).toString("hex")}`;
  if (indexedMessages.length !== streamed.messages.length) {
    fail(`the indexed reader gives ${indexedMessages.length} messages, the stream reader ${streamed.messages.length}`);
  } else {
    const a = indexedMessages.map(key).sort();
    const b = streamed.messages.map(key).sort();
    const differ = a.findIndex((k, i) => k !== b[i]);
    if (differ >= 0) fail(`the indexed and the stream reader disagree on message ${differ} (in log-time order)`);
  }
  for (let i = 1; i < indexedMessages.length; ++i) {
    if (indexedMessages[i].logTime < indexedMessages[i - 1].logTime) {
      fail(`indexed read is not in log-time order at message ${i}`);
      break;
    }
  }

  // 5. Decode every message with the schema inside the file; check what it decodes to.
  const decoders = new Map();
  const expected = expectedPath ? JSON.parse(await readFile(expectedPath, "utf8")) : undefined;
  if (expected && expected.length !== streamed.messages.length) {
    fail(`${streamed.messages.length} messages in the file, ${expected.length} expected`);
  }
  const perTopic = new Map();
  let nonFinite = 0;
  let byteDiffers = 0;
  let padded = 0;
  for (let i = 0; i < streamed.messages.length; ++i) {
    const m = streamed.messages[i];
    const channel = indexed.channelsById.get(m.channelId) ?? streamed.channels.get(m.channelId);
    const where = `message ${i} (topic ${channel.topic}, log_time ${m.logTime})`;
    perTopic.set(channel.topic, (perTopic.get(channel.topic) ?? 0) + 1);
    if (channel.messageEncoding !== "cdr") {
      fail(`${where}: message encoding '${channel.messageEncoding}', expected cdr`);
      continue;
    }
    if (!decoders.has(m.channelId)) {
      const schema = indexed.schemasById.get(channel.schemaId);
      try {
        if (!schema) throw new Error(`topic ${channel.topic}: schema ${channel.schemaId} not in the file`);
        decoders.set(m.channelId, decoderFor(schema, channel.topic));
      } catch (error) {
        decoders.set(m.channelId, error);
      }
      if (decoders.get(m.channelId) instanceof Error) fail(decoders.get(m.channelId).message);
    }
    const decoder = decoders.get(m.channelId);
    if (decoder instanceof Error) continue;
    let value;
    try {
      value = decoder.reader.readMessage(m.data);
    } catch (error) {
      fail(`${where}: does not decode: ${error.message}`);
      continue;
    }
    const shape = [];
    checkShape(decoder.defs, decoder.reader.rootDefinition.name, value, "value", shape);
    nonFinite += shape.nonFinite ?? 0;
    for (const p of shape) fail(`${where}: ${p}`);
    // Decoded completely: the reference encoder gives back as many bytes (no trailing bytes left unread).
    const { value: sized, replaced } = withAsciiStrings(value);
    const again = decoder.writer.writeMessage(sized);
    // A DDS writer may pad the payload to a multiple of 4 (RTPS serialized payload padding, announced in
    // the encapsulation options): up to 3 bytes more than the reference encoder writes are not trailing data.
    const padding = m.data.byteLength - again.byteLength;
    if (padding > 0 && padding < 4 && m.data.byteLength % 4 === 0) {
      ++padded;
    } else if (again.byteLength !== m.data.byteLength) {
      fail(`${where}: ${m.data.byteLength} bytes, the decoded value re-encodes to ${again.byteLength}`);
    } else if (!replaced && Buffer.compare(again, m.data) !== 0) {
      ++byteDiffers;
    }
    if (expected && i < expected.length) {
      const e = expected[i];
      const out = [];
      if (e.topic !== channel.topic) out.push(`topic ${channel.topic}, expected ${e.topic}`);
      if (`${m.logTime}` !== e.log_time) out.push(`log_time ${m.logTime}, expected ${e.log_time}`);
      if (`${m.publishTime}` !== e.publish_time) out.push(`publish_time ${m.publishTime}, expected ${e.publish_time}`);
      if (m.sequence !== e.sequence) out.push(`sequence ${m.sequence}, expected ${e.sequence}`);
      compareValue("value", value, e.value, out);
      for (const p of out) fail(`${where}: ${p}`);
    }
  }
  if (nonFinite > 0) notes.push(`${nonFinite} non-finite floating-point values`);
  if (padded > 0) notes.push(`${padded} messages padded to a multiple of 4 bytes by their writer`);
  if (byteDiffers > 0) notes.push(`${byteDiffers} messages re-encode to other bytes of the same length (alignment padding)`);

  const compressions = [...new Set(structure.chunks?.map((c) => c.compression || "none") ?? [])].join(", ");
  console.log(`${file}: library '${streamed.header?.library}', profile '${streamed.header?.profile}', ` +
              `${structure.chunks?.length ?? 0} chunks (${compressions || "-"}), ${streamed.messages.length} messages`);
  for (const [topic, n] of [...perTopic].sort()) console.log(`  ${topic}: ${n}`);
  for (const n of notes) console.log(`  note: ${n}`);
  if (problems.length > 0) {
    const shown = problems.slice(0, 50);
    for (const p of shown) console.error(`FAIL: ${p}`);
    if (problems.length > shown.length) console.error(`FAIL: ... and ${problems.length - shown.length} more`);
    console.error(`${file}: ${problems.length} problems`);
    process.exit(1);
  }
  console.log(`${file}: OK (${expected ? "every message equals the expected value" : "every message decodes to a value its schema allows"})`);
}

main().catch((error) => {
  console.error(`FAIL: ${process.argv[2]}: ${error.message}`);
  process.exit(1);
});
