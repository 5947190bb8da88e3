// Opens a page of `columba view` in headless Chromium (software GL) through the DevTools protocol,
// waits for its testing hook and prints what it found as one JSON object:
//
//   node --experimental-websocket page_probe.mjs FILE.html [--fragment F] [--screenshot OUT.png]
//        [--orbit SECONDS] [--times T1,T2,...] [--whole-page] [--timeout MS]
//
//   {"dataset": {...<body>'s data attributes}, "subtitle": "...", "title": "...", "table_rows": N,
//    "load_ms": wall time from navigation to the hook, "cpu_ms": the processor time Chromium's
//    processes spent meanwhile (user + system, every process of it; on a loaded machine the
//    steadier measure of the page's work), "pixels": {...} with --screenshot,
//    "times": [{"time", "markers", "min_separation"}, ...] with --times}
//
// --times moves a fleet's time slider as a person would (sets its value, fires "input") to each
// time in turn and reads back the hook: the markers' positions as drawn and the separation.
//
// pixels: of the 3-D scene's canvas only (the legend's swatches are outside it; --whole-page
// takes the window, for a picture of the page): its size, the
// share of background pixels, the number of distinct colours and, per pipeline colour, how many
// pixels lie within a small distance of it. Real time throughout: no virtual time budget, so the
// frame rate of --orbit is the machine's.

import { spawn } from "node:child_process";
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { inflateSync } from "node:zlib";

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const k = args.indexOf(name);
  return k >= 0 ? args[k + 1] : fallback;
};
const page = resolve(args[0]);
const fragment = option("--fragment", "");
const screenshot = option("--screenshot", "");
const orbit = option("--orbit", "");
const times = option("--times", "");
const wholePage = args.includes("--whole-page");
const timeout = Number(option("--timeout", "60000"));
const BACKGROUND = [0xf4, 0xf6, 0xf8];

function launch(profile) {
  const chromium = spawn("chromium", [
    "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    "--window-size=960,640", "--remote-debugging-port=0", `--user-data-dir=${profile}`,
    "--no-first-run", "--disable-extensions", "--in-process-gpu", "about:blank",
  ], { stdio: ["ignore", "ignore", "pipe"], env: { ...process.env, DBUS_SESSION_BUS_ADDRESS: "disabled:" } });
  return new Promise((resolveUrl, reject) => {
    let text = "";
    chromium.stderr.on("data", (chunk) => {
      text += chunk;
      const match = text.match(/DevTools listening on (ws:\/\/\S+)/);
      if (match) resolveUrl({ chromium, url: match[1] });
    });
    chromium.on("exit", (code) => reject(new Error(`chromium exited (${code}): ${text}`)));
  });
}

// A DevTools connection: send(method, params, sessionId) resolves with the result.
function connect(url) {
  const socket = new WebSocket(url);
  let next = 1;
  const waiting = new Map();
  socket.onmessage = (event) => {
    const message = JSON.parse(event.data);
    const entry = waiting.get(message.id);
    if (!entry) return;
    waiting.delete(message.id);
    if (message.error) entry.reject(new Error(JSON.stringify(message.error)));
    else entry.resolve(message.result);
  };
  const send = (method, params = {}, sessionId) => new Promise((ok, fail) => {
    const id = next++;
    waiting.set(id, { resolve: ok, reject: fail });
    socket.send(JSON.stringify({ id, method, params, ...(sessionId ? { sessionId } : {}) }));
  });
  return new Promise((ok, fail) => {
    socket.onopen = () => ok({ send, close: () => socket.close() });
    socket.onerror = () => fail(new Error(`cannot connect to ${url}`));
  });
}

// The processor time (ms) of the process `root` and all its descendants, from /proc (Linux; 0
// elsewhere).
function cpuMs(root) {
  const parent = new Map(), ticks = new Map();
  let entries = [];
  try { entries = readdirSync("/proc").filter((name) => /^\d+$/.test(name)); } catch { return 0; }
  for (const pid of entries) {
    try {
      const stat = readFileSync(`/proc/${pid}/stat`, "latin1");
      const fields = stat.slice(stat.lastIndexOf(")") + 2).split(" ");
      parent.set(Number(pid), Number(fields[1]));
      ticks.set(Number(pid), Number(fields[11]) + Number(fields[12]));
    } catch { /* the process has ended */ }
  }
  const inTree = (pid) => {
    for (let p = pid; p > 1; p = parent.get(p) ?? 0) if (p === root) return true;
    return false;
  };
  let total = 0;
  for (const [pid, t] of ticks) if (inTree(pid)) total += t;
  return (total * 1000) / 100;  // USER_HZ is 100 on Linux
}

const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

async function evaluate(send, session, expression) {
  const { result } = await send("Runtime.evaluate", { expression, returnByValue: true }, session);
  return result.value;
}

async function waitFor(send, session, expression, ms) {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    if (await evaluate(send, session, expression)) return true;
    await sleep(50);
  }
  return false;
}

function paeth(a, b, c) {
  const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// The pixels of an 8-bit RGB or RGBA PNG without interlacing (what Chromium writes).
function decodePng(buffer) {
  let offset = 8, width = 0, height = 0, channels = 0;
  const data = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset);
    const type = buffer.toString("latin1", offset + 4, offset + 8);
    const body = buffer.subarray(offset + 8, offset + 8 + length);
    if (type === "IHDR") {
      width = body.readUInt32BE(0); height = body.readUInt32BE(4);
      channels = body[9] === 6 ? 4 : 3;
    } else if (type === "IDAT") data.push(body);
    offset += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(data));
  const stride = width * channels, pixels = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    for (let x = 0; x < stride; x++) {
      const value = raw[y * (stride + 1) + 1 + x];
      const left = x >= channels ? pixels[y * stride + x - channels] : 0;
      const up = y > 0 ? pixels[(y - 1) * stride + x] : 0;
      const corner = x >= channels && y > 0 ? pixels[(y - 1) * stride + x - channels] : 0;
      const predictor = [0, left, up, (left + up) >> 1, paeth(left, up, corner)][filter];
      pixels[y * stride + x] = (value + predictor) & 0xff;
    }
  }
  return { width, height, channels, pixels };
}

function pixelStatistics(png, colours) {
  const { width, height, channels, pixels } = png;
  const near = Object.fromEntries(colours.map((c) => [c, 0]));
  const targets = colours.map((c) => [c, [1, 3, 5].map((k) => parseInt(c.slice(k, k + 2), 16))]);
  const distinct = new Set();
  let background = 0;
  for (let k = 0; k < width * height; k++) {
    const rgb = [pixels[k * channels], pixels[k * channels + 1], pixels[k * channels + 2]];
    distinct.add((rgb[0] << 16) | (rgb[1] << 8) | rgb[2]);
    const distance = (c) => Math.hypot(rgb[0] - c[0], rgb[1] - c[1], rgb[2] - c[2]);
    if (distance(BACKGROUND) < 6) background++;
    for (const [name, c] of targets) if (distance(c) < 24) near[name]++;
  }
  return { width, height, background_share: background / (width * height),
           distinct_colours: distinct.size, near };
}

async function probe(send, session, browser) {
  const started = Date.now(), cpuAtStart = cpuMs(browser);
  await send("Page.navigate", { url: `file://${page}${fragment ? "#" + fragment : ""}` }, session);
  const ready = await waitFor(send, session, "document.body && document.body.dataset.ready === 'true'", timeout);
  const out = { load_ms: Date.now() - started, cpu_ms: cpuMs(browser) - cpuAtStart, ready };
  if (ready && orbit) await waitFor(send, session, "'fps' in document.body.dataset", timeout + 1000 * Number(orbit));
  Object.assign(out, JSON.parse(await evaluate(send, session, `JSON.stringify({
    dataset: {...document.body.dataset}, title: document.title,
    subtitle: (document.getElementById('subtitle') || {}).textContent || '',
    table_rows: document.querySelectorAll('#table tbody tr').length,
    colours: (() => { try { return JSON.parse(document.getElementById('columba-data').textContent)
      .pipelines.map((p) => p.colour); } catch (e) { return []; } })(),
    scene: (() => { const r = document.querySelector('#scene canvas')?.getBoundingClientRect();
      return r ? {x: r.x, y: r.y, width: r.width, height: r.height} : null; })() })`)));
  if (ready && times) {
    out.times = [];
    for (const t of times.split(",").map(Number)) {
      out.times.push(JSON.parse(await evaluate(send, session, `(() => {
        const slider = document.getElementById('time');
        slider.value = String(${t});
        slider.dispatchEvent(new Event('input'));
        const d = document.body.dataset;
        return JSON.stringify({ time: Number(d.time), markers: JSON.parse(d.markers),
                                min_separation: JSON.parse(d.minSeparation) });
      })()`)));
    }
  }
  if (screenshot && out.scene) {
    const { data } = await send("Page.captureScreenshot",
      wholePage ? { format: "png" } : { format: "png", clip: { ...out.scene, scale: 1 } }, session);
    const png = Buffer.from(data, "base64");
    writeFileSync(screenshot, png);
    out.pixels = pixelStatistics(decodePng(png), out.colours);
  }
  return out;
}

// Ends Chromium and waits for it: asked to close, killed if it has not within a few seconds (its
// profile folder can be removed only once every process of it is gone).
async function stop(chromium, send) {
  const exited = new Promise((ok) => chromium.once("exit", ok));
  if (chromium.exitCode !== null || chromium.signalCode !== null) return;
  send("Browser.close").catch(() => {});
  const timer = setTimeout(() => chromium.kill("SIGKILL"), 5000);
  await exited;
  clearTimeout(timer);
}

async function main() {
  const profile = mkdtempSync(join(tmpdir(), "columba-probe-"));
  const { chromium, url } = await launch(profile);
  let send = () => Promise.reject(new Error("not connected"));
  try {
    const connection = await connect(url);
    send = connection.send;
    const { targetId } = await send("Target.createTarget", { url: "about:blank" });
    const { sessionId } = await send("Target.attachToTarget", { targetId, flatten: true });
    await send("Page.enable", {}, sessionId);
    const out = await probe(send, sessionId, chromium.pid);
    console.log(JSON.stringify(out));
  } finally {
    await stop(chromium, send);
    rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 });
  }
  process.exit(0);
}

main().catch((error) => { console.error(`page_probe: ${error.message}`); process.exit(1); });
