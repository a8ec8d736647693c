#!/usr/bin/env node
// Opens a page in headless Chromium and keeps what it showed: the DOM once the page says it is finished, and a
// screenshot. Drives the browser over --remote-debugging-pipe (the DevTools protocol on fds 3 and 4), so no debugging
// port is opened and no npm package is needed. Chromium runs with every feature that reaches beyond the machine off,
// every host name unresolvable but 127.0.0.1, and no IPv6 sockets: the test runs under the loopback guard.
//
//   node foxglove_page_browser.mjs URL DOM_OUT PNG_OUT PROFILE_DIR TIMEOUT_S [SIGNALS]
//
// The page's <body data-state> tells its progress; each change is printed as "page: STATE" (a test waits on these).
// A test steers the page with files: once SIGNALS.connect exists, the page's window.pogoConnect() is called, once
// SIGNALS.stop exists, its window.pogoStop(). Ends when the page is "done" or "failed", or after TIMEOUT_S.
// Exit status: 0 the page finished and DOM_OUT and PNG_OUT were written (whatever the page showed: judging it is the
// checker's), 1 otherwise, 2 usage. CHROMIUM names the browser (default: chromium, Debian's).

import { spawn } from "node:child_process";
import { existsSync, writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";

const [url, domOut, pngOut, profile, timeoutText, signals] = process.argv.slice(2);
const timeoutS = Number(timeoutText);
if (!url || !domOut || !pngOut || !profile || !(timeoutS > 0)) {
  console.error("usage: node foxglove_page_browser.mjs URL DOM_OUT PNG_OUT PROFILE_DIR TIMEOUT_S [SIGNALS]");
  process.exit(2);
}

const flags = [
  "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
  "--no-default-browser-check", `--user-data-dir=${profile}`, "--remote-debugging-pipe",
  "--window-size=900,780", "--hide-scrollbars", "--mute-audio", "--password-store=basic", "--use-mock-keychain",
  // Chromium's own traffic: updates, safe browsing, sync, metrics, crash reports, translation, field trials, time and
  // certificate-list fetches, the media router's discovery (mDNS/SSDP multicast), prefetch.
  "--disable-background-networking", "--disable-component-update", "--disable-sync", "--disable-default-apps",
  "--disable-domain-reliability", "--disable-extensions", "--disable-client-side-phishing-detection",
  "--disable-breakpad", "--metrics-recording-only", "--no-pings", "--disable-field-trial-config",
  "--media-router=0",
  "--disable-features=" + [
    "OptimizationHints", "MediaRouter", "DialMediaRouteProvider", "Translate", "AutofillServerCommunication",
    "CertificateTransparencyComponentUpdater", "NetworkTimeServiceQuerying", "SafeBrowsingEnhancedProtection",
    "InterestFeedContentSuggestions", "NetworkPrediction", "DnsOverHttps",
  ].join(","),
  // A name that resolves reaches nowhere: every host but 127.0.0.1 fails to resolve, and no DNS server is asked.
  "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
  "about:blank",
];

// Without IPv6 sockets: Chromium's IPv6 probe before each host resolution would connect() off loopback
// (without_ipv6.py says why).
const withoutIpv6 = fileURLToPath(new URL("./without_ipv6.py", import.meta.url));
const browser = spawn("python3", [withoutIpv6, process.env.CHROMIUM || "chromium", ...flags],
                      { stdio: ["ignore", "ignore", "pipe", "pipe", "pipe"] });
let browserLog = "";
browser.stderr.on("data", (d) => { browserLog = (browserLog + d).slice(-4000); });
const toBrowser = browser.stdio[3];
const fromBrowser = browser.stdio[4];
toBrowser.on("error", () => {});  // a closing browser's pipe: its exit is what is reported

let nextId = 1;
const pending = new Map();
const events = [];
let buffered = Buffer.alloc(0);
fromBrowser.on("data", (chunk) => {
  buffered = Buffer.concat([buffered, chunk]);
  let end;
  while ((end = buffered.indexOf(0)) >= 0) {
    const msg = JSON.parse(buffered.subarray(0, end).toString());
    buffered = buffered.subarray(end + 1);
    if (msg.id && pending.has(msg.id)) {
      const { resolve, reject, method } = pending.get(msg.id);
      pending.delete(msg.id);
      if (msg.error) reject(new Error(`${method}: ${msg.error.message}`));
      else resolve(msg.result);
    } else if (msg.method) {
      events.push(msg);
    }
  }
});

function send(method, params = {}, sessionId = undefined) {
  const id = nextId++;
  toBrowser.write(JSON.stringify({ id, method, params, ...(sessionId ? { sessionId } : {}) }) + "\0");
  return new Promise((resolve, reject) => pending.set(id, { resolve, reject, method }));
}

// Ends the browser (asked to close, then killed after 3 s) and this script with STATUS.
function quit(status, message) {
  if (message) console.error(message);
  clearTimeout(deadline);
  browser.removeAllListeners("exit");
  browser.on("exit", () => process.exit(status));
  send("Browser.close").catch(() => {});
  setTimeout(() => browser.kill("SIGKILL"), 3000);
}

browser.on("exit", (code, signal) => {
  console.error(`chromium exited (${code ?? signal}) before the page finished; its last output:\n${browserLog}`);
  process.exit(1);
});
// Stopped by the test's cleanup: the browser goes too (it is no child of the test's shell).
for (const sig of ["SIGINT", "SIGTERM"]) {
  process.on(sig, () => {
    browser.removeAllListeners("exit");
    browser.on("exit", () => process.exit(1));
    browser.kill("SIGTERM");
    setTimeout(() => { browser.kill("SIGKILL"); process.exit(1); }, 800);
  });
}
const deadline = setTimeout(() => quit(1, `the page did not finish within ${timeoutS} s`), timeoutS * 1000);

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

try {
  const { targetId } = await send("Target.createTarget", { url: "about:blank" });
  const { sessionId } = await send("Target.attachToTarget", { targetId, flatten: true });
  await send("Page.enable", {}, sessionId);
  await send("Runtime.enable", {}, sessionId);
  await send("Page.navigate", { url }, sessionId);
  const evaluate = async (expression) =>
    (await send("Runtime.evaluate", { expression, returnByValue: true }, sessionId)).result.value;
  let state = null;
  for (;;) {
    const now = await evaluate("document.readyState === 'complete' ? document.body.dataset.state : 'loading'");
    if (now !== state) {
      state = now;
      console.log(`page: ${state}`);
    }
    for (const { method, params } of events.splice(0)) {
      if (method === "Runtime.exceptionThrown") {
        const d = params.exceptionDetails;
        console.error(`page exception: ${d.exception?.description ?? d.text}`);
      } else if (method === "Runtime.consoleAPICalled") {
        console.error(`page console.${params.type}: ${params.args.map((a) => a.value ?? a.description).join(" ")}`);
      }
    }
    if (state === "done" || state === "failed") break;
    if (signals && state === "ready" && existsSync(`${signals}.connect`)) await evaluate("window.pogoConnect()");
    if (signals && state === "watching" && existsSync(`${signals}.stop`)) await evaluate("window.pogoStop()");
    await sleep(250);
  }
  // A last repaint of what the page wrote as it finished, then what a person would see.
  await sleep(300);
  writeFileSync(domOut, await evaluate("document.documentElement.outerHTML"));
  const { data } = await send("Page.captureScreenshot", { format: "png", captureBeyondViewport: true }, sessionId);
  writeFileSync(pngOut, Buffer.from(data, "base64"));
  quit(0);
} catch (e) {
  quit(1, `driving chromium: ${e.message}\n${browserLog}`);
}
