#!/usr/bin/env node
// Goals from a Foxglove client, as the Publish panel sends them: the protocol's own npm client (@foxglove/ws-protocol)
// advertises a JSON channel on pogo/goal/request (schema pogo::msg::Goal) and publishes each MESSAGE given, one a
// second, collecting the statuses the server answers with.
//
//   node foxglove_publish.mjs URL WAIT_S MESSAGE...
//
// Prints one line of JSON: the server's capabilities and supported encodings, and the statuses in order, each
// {level, message}; as soon as there are as many statuses as messages, else WAIT_S after the last message. Exit 0
// connected, 1 otherwise, 2 usage.

import wsProtocol from "@foxglove/ws-protocol";
import { WebSocket } from "ws";

const { FoxgloveClient } = wsProtocol;
const [url, waitText, ...messages] = process.argv.slice(2);
const wait = Number(waitText);
if (!url || !(wait >= 0) || messages.length === 0) {
  console.error("usage: node foxglove_publish.mjs URL WAIT_S MESSAGE...");
  process.exit(2);
}

const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const out = { capabilities: null, supportedEncodings: null, statuses: [] };
let started = false;
const timer = setTimeout(() => {
  console.error("no serverInfo in 10 s");
  process.exit(1);
}, 10000);

client.on("serverInfo", (info) => {
  if (started) return;
  started = true;
  clearTimeout(timer);
  out.capabilities = info.capabilities;
  out.supportedEncodings = info.supportedEncodings ?? [];
  const channel = client.advertise({ topic: "pogo/goal/request", encoding: "json", schemaName: "pogo::msg::Goal" });
  messages.forEach((m, i) => setTimeout(() => client.sendMessage(channel, new TextEncoder().encode(m)), 200 + 1000 * i));
  setTimeout(done, 200 + 1000 * (messages.length - 1) + 1000 * wait);
});
function done() {
  console.log(JSON.stringify(out));
  client.close();
  process.exit(0);
}
client.on("status", (s) => {
  out.statuses.push({ level: s.level, message: s.message });
  if (out.statuses.length >= messages.length) setTimeout(done, 100);
});
client.on("error", (e) => {
  console.error(`client error: ${e?.message ?? e}`);
  process.exit(1);
});
