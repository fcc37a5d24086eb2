#!/usr/bin/env node
// End-to-end test of the live view (docs/view.md) in a real browser: starts
// `haptic run SCENE --view 127.0.0.1:PORT`, loads the page in headless
// Chromium through playwright-core, and checks the 3-D canvas, the force
// read-out, a stabilizer swap, a rejected stiffness and Stop.
//
//   node tests/engine/view/browser_test.mjs --haptic build/bin/haptic --scene scenes/flat_wall.json \
//        --modules PATH/node_modules --port 18080 [--screenshot out.png]
//
// Exit 0: passed; 1: failed; 77: no Chromium (skipped, as CTest's SKIP_RETURN_CODE).
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { findChromium, importPlaywright } from '../../support/browser.mjs';

const OVERALL_TIMEOUT_MS = 90_000;
const SERVER_READY_TIMEOUT_MS = 20_000;
const SWAP_TIMEOUT_MS = 5_000;
const EXIT_TIMEOUT_MS = 10_000;
const FORCE_TOLERANCE_N = 0.2;
const FLOOR_RGB = [0x3c, 0x78, 0xb4];
const FLOOR_CHANNEL_TOLERANCE = 6;
const FLOOR_MIN_FRACTION = 0.01;
const MIN_DISTINCT_COLOURS = 4;
// Software WebGL for a headless browser without a GPU: ANGLE on SwiftShader.
// Debian's chromium 156 already falls back to it (and playwright-core adds
// --enable-unsafe-swiftshader itself); asking explicitly keeps it so when
// either default changes. (playwright-core also adds --no-sandbox, which
// chromium needs when run as root, as in containers.)
const CHROMIUM_ARGS = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

// --- arguments ---------------------------------------------------------------

function parseArgs(argv) {
  const options = {};
  for (let i = 0; i < argv.length; i++) {
    const key = argv[i];
    if (!key.startsWith('--') || i + 1 >= argv.length) usage(`unexpected argument ${key}`);
    options[key.slice(2)] = argv[++i];
  }
  for (const key of ['haptic', 'scene', 'modules']) if (!options[key]) usage(`--${key} is required`);
  return options;
}

function usage(problem) {
  console.error(`browser_test: ${problem}\nusage: node browser_test.mjs --haptic PATH --scene PATH `
    + '--modules PATH_TO_node_modules [--port N] [--screenshot FILE.png]');
  process.exit(1);
}

const options = parseArgs(process.argv.slice(2));

const chromiumPath = findChromium();
if (!chromiumPath) {
  console.log("SKIP: no chromium found (install Debian's chromium)");
  process.exit(77);
}

// --- clean-up: the child and the browser go away on every path ---------------

let child = null;
let childExit = null; // promise of {code, signal}
let childOutput = '';
let browser = null;
let cleaning = null; // the clean-up's promise, once started

function cleanup() {
  cleaning ??= (async () => {
    if (browser) await browser.close().catch(() => {});
    // child.pid is undefined when the spawn itself failed: nothing to wait for.
    if (child?.pid !== undefined && child.exitCode === null && child.signalCode === null) {
      child.kill('SIGTERM');
      const killer = setTimeout(() => child.kill('SIGKILL'), 3000);
      await Promise.race([childExit, sleep(5000)]);
      clearTimeout(killer);
    }
  })();
  return cleaning;
}

async function fail(message) {
  console.error(`FAIL: ${message}`);
  if (childOutput) console.error(`--- haptic output (last 2000 characters) ---\n${childOutput.slice(-2000)}`);
  await cleanup();
  process.exit(1);
}

const overall = setTimeout(() => fail(`the test took longer than ${OVERALL_TIMEOUT_MS / 1000} s`), OVERALL_TIMEOUT_MS);
process.on('SIGINT', () => fail('interrupted'));
process.on('SIGTERM', () => fail('terminated'));
process.on('unhandledRejection', (err) => fail(`unexpected error: ${err?.stack ?? err}`));

let checks = 0;
function pass(text) {
  checks++;
  console.log(`ok ${checks}: ${text}`);
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Polls `probe` until it returns a truthy value, or gives up after timeout_ms.
async function poll(probe, timeout_ms, interval_ms = 100) {
  const deadline = Date.now() + timeout_ms;
  for (;;) {
    const value = await probe().catch(() => null);
    if (value) return value;
    if (Date.now() > deadline) return null;
    await sleep(interval_ms);
  }
}

// --- helpers ------------------------------------------------------------------

async function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

const magnitude = (v) => Math.hypot(v[0], v[1], v[2]);

// --- the test -----------------------------------------------------------------

async function main() {
  const port = options.port ? Number(options.port) : await freePort();
  if (!Number.isInteger(port) || port <= 0 || port > 65535) usage(`--port: not a port: ${options.port}`);
  const base = `http://127.0.0.1:${port}`;
  const getJson = async (p) => {
    const response = await fetch(base + p);
    if (!response.ok) throw new Error(`GET ${p}: HTTP ${response.status}`);
    return response.json();
  };

  const chromium = await importPlaywright(options.modules).catch((err) =>
    fail(`cannot import playwright-core from ${options.modules}: ${err.message}`));

  // The server
  child = spawn(options.haptic, ['run', options.scene, '--view', `127.0.0.1:${port}`],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  childExit = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  child.on('error', (err) => fail(`cannot start ${options.haptic}: ${err.message}`));
  for (const stream of [child.stdout, child.stderr]) stream.on('data', (d) => { childOutput += d; });
  childExit.then(({ code, signal }) => {
    if (!cleaning && !stopping) fail(`haptic exited early (code ${code}, signal ${signal})`);
  });

  const scene = await poll(() => getJson('/api/scene'), SERVER_READY_TIMEOUT_MS, 200);
  if (!scene) return fail(`GET /api/scene did not answer within ${SERVER_READY_TIMEOUT_MS / 1000} s`);
  pass(`server answers GET /api/scene (scene "${scene.name}", ${scene.objects?.length} objects)`);
  const maxForce_N = scene.device?.max_force_N;
  if (!(maxForce_N > 0)) return fail(`scene.device.max_force_N is not a positive number: ${maxForce_N}`);

  // The browser
  browser = await chromium.launch({ executablePath: chromiumPath, headless: true, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  page.setDefaultTimeout(10_000);
  const pageErrors = [];
  page.on('pageerror', (err) => pageErrors.push(err.message));
  page.on('console', (msg) => { if (msg.type() === 'error') console.log(`  page console: ${msg.text()}`); });
  await page.goto(`${base}/`);

  const webgl = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    return gl ? gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) : null;
  });
  if (!webgl) return fail('the browser has no WebGL 2 (check the software GL flags)');
  pass(`WebGL 2 in headless chromium: ${webgl}`);

  const drawn = await poll(() => page.evaluate(() =>
    document.querySelector('#viewport canvas')?.dataset.renderedSeq !== undefined), 15_000);
  if (pageErrors.length) return fail(`the page threw: ${pageErrors.join('; ')}`);
  if (!drawn) return fail('the canvas never drew a tick within 15 s');
  pass('the canvas has drawn a frame with a tick');

  // The 3-D view: decode a screenshot of the canvas inside the page (no PNG
  // package needed) and look for the floor's flat colour.
  const canvas = page.locator('#viewport canvas');
  let stats = null;
  let png = null;
  const deadline = Date.now() + 10_000;
  do {
    png = await canvas.screenshot();
    stats = await page.evaluate(async ({ b64, floor, tolerance }) => {
      const image = new Image();
      image.src = `data:image/png;base64,${b64}`;
      await image.decode();
      const c = document.createElement('canvas');
      c.width = image.width;
      c.height = image.height;
      const g = c.getContext('2d');
      g.drawImage(image, 0, 0);
      const data = g.getImageData(0, 0, c.width, c.height).data;
      const pixels = c.width * c.height;
      const counts = new Map();
      let floorPixels = 0;
      let redPixels = 0;
      for (let i = 0; i < data.length; i += 4) {
        const r = data[i], gr = data[i + 1], b = data[i + 2];
        if (Math.abs(r - floor[0]) <= tolerance && Math.abs(gr - floor[1]) <= tolerance
          && Math.abs(b - floor[2]) <= tolerance) floorPixels++;
        if (r > 150 && gr < 90 && b < 90) redPixels++;
        const key = ((r >> 3) << 10) | ((gr >> 3) << 5) | (b >> 3); // 32 levels a channel
        counts.set(key, (counts.get(key) ?? 0) + 1);
      }
      // A colour counts when it covers more than a few stray pixels.
      const distinct = [...counts.values()].filter((n) => n >= pixels * 1e-4).length;
      return { width: c.width, height: c.height, floorFraction: floorPixels / pixels, distinct, redPixels };
    }, { b64: png.toString('base64'), floor: FLOOR_RGB, tolerance: FLOOR_CHANNEL_TOLERANCE });
    if (stats.distinct >= MIN_DISTINCT_COLOURS && stats.floorFraction >= FLOOR_MIN_FRACTION) break;
    await sleep(250);
  } while (Date.now() < deadline);
  if (options.screenshot) {
    fs.writeFileSync(options.screenshot, png);
    console.log(`  screenshot saved to ${options.screenshot}`);
  }
  const size = `${stats.width}x${stats.height}`;
  if (stats.distinct < MIN_DISTINCT_COLOURS)
    return fail(`the canvas (${size}) is nearly uniform: ${stats.distinct} distinct colours`);
  pass(`the canvas (${size}) is not uniform: ${stats.distinct} distinct colours`);
  if (stats.floorFraction < FLOOR_MIN_FRACTION)
    return fail(`only ${(stats.floorFraction * 100).toFixed(2)} % of the canvas is the floor colour #3c78b4`);
  pass(`${(stats.floorFraction * 100).toFixed(1)} % of the canvas is the floor colour #3c78b4 (±${FLOOR_CHANNEL_TOLERANCE}); `
    + `${stats.redPixels} red (device) pixels`);

  // The force read-out against the server's latest tick, read at the same
  // moment from inside the page; the scene repeats (the hand falls onto the
  // floor again), so a few readings may be taken before one matches.
  let forceReading = null;
  const forceDeadline = Date.now() + 8_000;
  do {
    const { text, latest } = await page.evaluate(async () => {
      const text = document.getElementById('force').textContent;
      const latest = await (await fetch('/api/latest')).json();
      return { text, latest };
    });
    const match = /^(-?\d+\.\d{3}) N$/.exec(text.trim());
    if (!match) return fail(`#force reads "${text}", not a force like "1.000 N"`);
    const page_N = Number(match[1]);
    const server_N = magnitude(latest.force_N);
    if (!Number.isFinite(page_N) || page_N < 0 || page_N > maxForce_N)
      return fail(`#force reads ${page_N} N, outside 0 to max_force_N ${maxForce_N} N`);
    if (Math.abs(page_N - server_N) <= FORCE_TOLERANCE_N) {
      forceReading = { page_N, server_N };
      break;
    }
    await sleep(100);
  } while (Date.now() < forceDeadline);
  if (!forceReading) return fail(`#force never matched |force_N| of /api/latest within ${FORCE_TOLERANCE_N} N`);
  pass(`#force reads ${forceReading.page_N.toFixed(3)} N; /api/latest |force_N| = ${forceReading.server_N.toFixed(3)} N `
    + `(within ${FORCE_TOLERANCE_N} N, below max ${maxForce_N} N)`);

  // Swap the stabilizer from the page.
  if (!(scene.stabilizers ?? []).includes('sfa')) return fail(`the registry has no "sfa": ${scene.stabilizers}`);
  const okBefore = await page.locator('#message .entry.ok').count();
  await page.selectOption('#stabilizer-select', 'sfa');
  await page.click('#swap');
  const swapped = await poll(async () => {
    const latest = await getJson('/api/latest');
    return latest.stabilizer === 'sfa' && latest.swaps >= 1 ? latest : null;
  }, SWAP_TIMEOUT_MS);
  if (!swapped) return fail(`/api/latest did not report stabilizer "sfa" with swaps >= 1 within ${SWAP_TIMEOUT_MS / 1000} s`);
  pass(`/api/latest reports stabilizer "sfa", swaps = ${swapped.swaps}`);
  const swapReply = await poll(async () => {
    if (await page.locator('#message .entry.ok').count() <= okBefore) return null;
    return page.locator('#message .entry.ok').first().textContent();
  }, SWAP_TIMEOUT_MS);
  if (!swapReply) return fail(`#message shows no ok reply to the swap: "${await page.textContent('#message')}"`);
  pass(`#message shows the swap's reply: "${swapReply}"`);
  const shown = await poll(async () => {
    const text = (await page.textContent('#stabilizer')).trim();
    return /^sfa(\s|$)/.test(text) ? text : null;
  }, SWAP_TIMEOUT_MS);
  if (!shown) return fail(`#stabilizer reads "${await page.textContent('#stabilizer')}", not sfa`);
  pass(`#stabilizer reads "${shown}"`);

  // A stiffness out of range: the server says no and the loop keeps running.
  const errorsBefore = await page.locator('#message .entry.error').count();
  await page.fill('#stiffness-value', '-5');
  await page.click('#stiffness-apply');
  const rejected = await poll(async () => {
    if (await page.locator('#message .entry.error').count() <= errorsBefore) return null;
    return page.locator('#message .entry.error').first().textContent();
  }, 5_000);
  if (!rejected) return fail(`#message shows no error for a stiffness of -5 N/mm: "${await page.textContent('#message')}"`);
  pass(`#message shows the rejected stiffness: "${rejected}"`);
  const seqBefore = (await getJson('/api/latest')).seq;
  const advanced = await poll(async () => {
    const latest = await getJson('/api/latest');
    return latest.seq > seqBefore && latest.running !== false ? latest : null;
  }, 3_000);
  if (!advanced) return fail(`/api/latest seq stayed at ${seqBefore} after the rejected stiffness`);
  pass(`the servo loop keeps running after it: seq ${seqBefore} -> ${advanced.seq}`);

  // Stop ends the run cleanly.
  stopping = true;
  await page.click('#stop');
  const exited = await Promise.race([childExit, sleep(EXIT_TIMEOUT_MS).then(() => null)]);
  if (!exited) return fail(`haptic did not exit within ${EXIT_TIMEOUT_MS / 1000} s of Stop`);
  if (exited.code !== 0) return fail(`haptic exited with code ${exited.code} (signal ${exited.signal}) after Stop`);
  pass('Stop: haptic exited with code 0');

  if (pageErrors.length) return fail(`the page threw: ${pageErrors.join('; ')}`);
  await cleanup();
  clearTimeout(overall);
  console.log(`PASS: ${checks} checks`);
  process.exit(0);
}

let stopping = false;
main().catch((err) => fail(err?.stack ?? String(err)));
