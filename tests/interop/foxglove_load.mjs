#!/usr/bin/env node
// A cheap Foxglove client for load: subscribes to every channel as it is advertised and counts what it receives,
// decoding nothing (the load benchmark runs eight of these beside a fleet on two cores: its cost is the server's).
//
//   node foxglove_load.mjs URL
//
// Runs until SIGINT or SIGTERM, then prints one line of JSON: channels subscribed, messages and bytes received, and
// the server's warning statuses (a slow client is told what it lost). Exit 1 when it could not connect.

import { WebSocket } from "ws";

const url = process.argv[2];
if (!url) {
  console.error("usage: node foxglove_load.mjs URL");
  process.exit(2);
}
const ws = new WebSocket(url, ["foxglove.websocket.v1"]);
const out = { channels: 0, messages: 0, bytes: 0, warnings: [] };
let next = 1;
ws.on("message", (data, binary) => {
  if (binary) {
    out.messages++;
    out.bytes += data.length;
    return;
  }
  const m = JSON.parse(data.toString());
  if (m.op === "advertise") {
    const subscriptions = m.channels.map((c) => ({ id: next++, channelId: c.id }));
    out.channels += subscriptions.length;
    ws.send(JSON.stringify({ op: "subscribe", subscriptions }));
  } else if (m.op === "status" && m.level >= 1 && out.warnings.length < 20) {
    out.warnings.push(m.message);
  }
});
ws.on("error", (e) => {
  console.error(`foxglove_load: ${e.message}`);
  process.exit(1);
});
const finish = () => {
  console.log(JSON.stringify(out));
  process.exit(0);
};
process.on("SIGINT", finish);
process.on("SIGTERM", finish);
