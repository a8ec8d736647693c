// The live view in a browser page as Foxglove's web app is one: the protocol's own client (@foxglove/ws-protocol) on
// the browser's WebSocket, pogo/state decoded with the readers Foxglove uses (@foxglove/omgidl-parser,
// @foxglove/omgidl-serialization) from the schema the server advertised. Bundled for the browser by esbuild
// (tests/graph/test_foxglove_page.sh) into foxglove_page.js, which foxglove_page.html loads.
//
//   foxglove_page.html?url=ws://127.0.0.1:8765&seconds=20[&connect=wait][&topic=pogo/state]
//
// It connects at once (or, with connect=wait, when window.pogoConnect() is called), watches from its subscription
// until window.pogoStop() is called or for SECONDS at most, then closes. What it shows is what the test reads
// (tests/graph/check_foxglove_page.py): <body data-state> ready, connecting, watching, done or failed; the seconds
// watched; the server's name; the channel (topic, encodings, schema name); per vehicle the states decoded, the last
// position, the highest z, the non-finite values seen and the validity; the decode failures, statuses and errors.

import { FoxgloveClient } from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const params = new URLSearchParams(location.search);
const url = params.get("url");
const seconds = Number(params.get("seconds") ?? "20");
const topic = params.get("topic") ?? "pogo/state";
const waitToConnect = params.get("connect") === "wait";

const $ = (id) => document.getElementById(id);
const vehicles = new Map();  // vehicle id -> what is shown of it
const plot = [];             // [seconds since the first state, z] of every vehicle, for the canvas
let failures = 0;
let firstStampNs = null;
let channel = null;          // {id, reader, validityNames}
let subscription = null;
let subscribedAt = null;     // performance.now() at the subscription
let finished = false;

function setState(state, text) {
  document.body.dataset.state = state;
  $("connection").textContent = text;
}

function problem(text) {
  const li = document.createElement("li");
  li.textContent = text;
  $("errors").append(li);
}

// Errors of the page itself belong on the page: a test that reads only the DOM must see them.
window.addEventListener("error", (e) => problem(`page error: ${e.message}`));
window.addEventListener("unhandledrejection", (e) => problem(`page error: ${e.reason}`));

// The validity enum's enumerators by value, from the parsed IDL (an enum is a module of constants there).
function enumNames(definitions, scopedName) {
  const m = definitions.find((d) => d.aggregatedKind === "module" && d.name === scopedName);
  return new Map((m?.definitions ?? []).map((c) => [c.value, c.name]));
}

function fmt(v, digits = 3) {
  return Number.isFinite(v) ? v.toFixed(digits) : String(v);
}

function render() {
  const rows = [...vehicles.entries()].sort(([a], [b]) => a - b).map(([id, v]) => {
    const tr = document.createElement("tr");
    tr.dataset.vehicle = String(id);
    const cells = {
      vehicle: String(id), count: String(v.count), x: fmt(v.x), y: fmt(v.y), z: fmt(v.z), max_z: fmt(v.maxZ),
      nonfinite: String(v.nonfinite), validity: v.validity,
      rate_hz: v.count > 1 ? fmt((v.count - 1) / ((v.lastNs - v.firstNs) / 1e9), 1) : "",
    };
    for (const [field, text] of Object.entries(cells)) {
      const td = document.createElement("td");
      td.dataset.field = field;
      td.textContent = text;
      tr.append(td);
    }
    return tr;
  });
  $("states").replaceChildren(...rows);
  $("failures").textContent = String(failures);
  $("watched").textContent = watchedS().toFixed(1);
  drawPlot();
}

function drawPlot() {
  const canvas = $("plot");
  const g = canvas.getContext("2d");
  const w = canvas.width, h = canvas.height, zMax = 0.5;
  g.fillStyle = "#fff";
  g.fillRect(0, 0, w, h);
  g.strokeStyle = "#ccc";
  g.fillStyle = "#555";
  g.font = "12px sans-serif";
  for (const z of [0, 0.1, 0.2, 0.3, 0.4]) {
    const y = h - (z / zMax) * h;
    g.beginPath(); g.moveTo(40, y); g.lineTo(w, y); g.stroke();
    g.fillText(`${z.toFixed(1)} m`, 2, y - 2);
  }
  if (plot.length < 2) return;
  const tMax = Math.max(1, plot[plot.length - 1][0]);
  g.strokeStyle = "#1565c0";
  g.lineWidth = 2;
  g.beginPath();
  plot.forEach(([t, z], i) => {
    const x = 40 + (t / tMax) * (w - 40), y = h - (Math.min(Math.max(z, 0), zMax) / zMax) * h;
    if (i === 0) g.moveTo(x, y); else g.lineTo(x, y);
  });
  g.stroke();
}

function onState(value, logTimeNs) {
  const id = value.vehicle_id;
  const p = value.position_m;
  let v = vehicles.get(id);
  if (!v) {
    v = { count: 0, maxZ: -Infinity, nonfinite: 0, firstNs: logTimeNs };
    vehicles.set(id, v);
  }
  v.count += 1;
  v.lastNs = logTimeNs;
  v.x = p.x; v.y = p.y; v.z = p.z;
  if (![p.x, p.y, p.z].every(Number.isFinite)) v.nonfinite += 1;
  else v.maxZ = Math.max(v.maxZ, p.z);
  v.validity = channel.validityNames.get(value.validity) ?? String(value.validity);
  firstStampNs ??= logTimeNs;
  if (v.count % 3 === 1) plot.push([(logTimeNs - firstStampNs) / 1e9, p.z]);
}

function watchedS() {
  return subscribedAt === null ? 0 : (performance.now() - subscribedAt) / 1000;
}

function finish(state, text) {
  if (finished) return;
  finished = true;
  render();
  setState(state, text);
}

// The connection, with the browser's own WebSocket offering the protocol's subprotocol, as Foxglove's web app opens
// one; its loss before the watch is over ends it.
function connect() {
  setState("connecting", `connecting to ${url}`);
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  client.on("open", () => setState("connecting", `connected to ${url}, waiting for ${topic}`));
  client.on("error", (e) => problem(`connection to ${url}: ${e?.message ?? e}`));
  client.on("close", (e) => finish("failed", `connection closed (${`${e?.code ?? "?"} ${e?.reason ?? ""}`.trim()})`));
  client.on("serverInfo", (info) => { $("server").textContent = info.name; });
  client.on("status", (s) => {
    const li = document.createElement("li");
    li.textContent = `${s.level}: ${s.message}`;
    $("statuses").append(li);
  });
  client.on("advertise", (list) => {
    const ch = list.find((c) => c.topic === topic);
    if (!ch || subscription !== null) return;
    $("channel").textContent = `${ch.id}`;
    $("encoding").textContent = ch.encoding;
    $("schema-encoding").textContent = ch.schemaEncoding;
    $("schema-name").textContent = ch.schemaName;
    try {
      const definitions = parseIDL(ch.schema);
      const struct = definitions.find((d) => d.name === ch.schemaName);
      const validityField = struct?.definitions.find((f) => f.name === "validity");
      channel = {
        id: ch.id,
        reader: new MessageReader(ch.schemaName, definitions),
        validityNames: enumNames(definitions, validityField?.enumType ?? ""),
      };
    } catch (e) {
      problem(`${topic}: its schema ${ch.schemaName} does not parse: ${e.message}`);
      return;
    }
    subscription = client.subscribe(ch.id);
    subscribedAt = performance.now();
    setState("watching", `watching ${topic} on ${url} (for ${seconds} s at most)`);
    const stop = () => {
      finish("done", `watched ${topic} on ${url} for ${watchedS().toFixed(1)} s`);
      client.close();
    };
    setTimeout(stop, seconds * 1000);
    // What the test calls when its flight is over (foxglove_page_browser.mjs, its stop file).
    window.pogoStop = stop;
  });
  client.on("unadvertise", (ids) => {
    if (channel && ids.includes(channel.id)) problem(`${topic} was unadvertised while watched`);
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    if (subscriptionId !== subscription || finished) return;
    try {
      onState(channel.reader.readMessage(data), Number(timestamp));
    } catch (e) {
      failures += 1;
      if (failures === 1) problem(`${topic}: a message does not decode with its schema: ${e.message}`);
    }
  });
}

if (!url) {
  finish("failed", "no ?url= given");
} else {
  $("url").textContent = url;
  $("topic").textContent = topic;
  if (waitToConnect) {
    // Opened before the graph is up, connected once it is, as a person opens the connection (the test calls this).
    window.pogoConnect = () => { delete window.pogoConnect; connect(); };
    setState("ready", `ready to connect to ${url}`);
  } else {
    connect();
  }
  // Shown once a second, not at the states' 60 Hz: each repaint is a frame through the browser's processes, which
  // under the loopback guard's tracer costs the graph beside it its timing; numbers are read at this pace anyway.
  setInterval(() => { if (!finished) render(); }, 1000);
}
