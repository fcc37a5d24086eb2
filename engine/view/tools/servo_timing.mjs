#!/usr/bin/env node
// Servo period statistics of `haptic run --json` with and without the view,
// interleaved over several rounds so that machine noise falls on every case
// alike. Prints one markdown row per case: the median over the rounds of
// each statistic of |period - 1 ms|, and each run's overruns.
//
//   node engine/view/tools/servo_timing.mjs --haptic build/bin/haptic \
//        --modules build/view-npm/node_modules [--scene scenes/flat_wall.json] [--seconds 30] [--rounds 3] \
//        [--pin yes]
//
// --pin yes: haptic (servo and server threads) on CPU 0, the browser on
// CPU 1, so the browser's own load does not share the servo's core.
//
// Cases: no view; the view with no page; the view with a page that only
// reads the tick stream (a browser tab without drawing); the view with the
// whole page (3-D in software WebGL and the plots) in headless chromium.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const args = {};
for (let i = 2; i + 1 < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const haptic = args.haptic ?? 'build/bin/haptic';
const modules = args.modules ?? 'build/view-npm/node_modules';
const scene = args.scene ?? 'scenes/flat_wall.json';
const seconds = Number(args.seconds ?? 30);
const rounds = Number(args.rounds ?? 3);
const pin = args.pin === 'yes';
let chromiumPath = process.env.HAPTIC_CHROMIUM ?? '/usr/bin/chromium';
if (pin) {
  const wrapper = path.join(os.tmpdir(), `servo_timing_chromium_${process.pid}.sh`);
  fs.writeFileSync(wrapper, `#!/bin/sh\nexec taskset -c 1 ${chromiumPath} "$@"\n`, { mode: 0o755 });
  chromiumPath = wrapper;
}
const port = 18600 + (process.pid % 200);

const { chromium } = await import(pathToFileURL(path.resolve(modules, 'playwright-core/index.mjs')).href);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function waitForServer() {
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(`http://127.0.0.1:${port}/api/scene`)).ok) return;
    } catch {}
    await sleep(50);
  }
  throw new Error('the view did not answer');
}

// One run; `client` is null, 'reader' or 'page'. Returns the run's JSON figures.
async function runCase(client) {
  const out = path.join(os.tmpdir(), `servo_timing_${process.pid}.json`);
  const argv = ['run', scene, '--duration', `${seconds} s`, '--json', out];
  if (client !== 'none') argv.push('--view', `127.0.0.1:${port}`);
  // The browser starts before the run: its start-up is not a page's cost.
  const browsing = client === 'reader' || client === 'page';
  const browser = browsing
    ? await chromium.launch({ executablePath: chromiumPath, args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'] })
    : null;
  const page = browsing ? await browser.newPage({ viewport: { width: 1280, height: 800 } }) : null;
  const child = pin
    ? spawn('taskset', ['-c', '0', haptic, ...argv], { stdio: ['ignore', 'ignore', 'inherit'] })
    : spawn(haptic, argv, { stdio: ['ignore', 'ignore', 'inherit'] });
  const exited = new Promise((r) => child.on('exit', r));
  let ticks = 0;
  if (browsing) {
    await waitForServer();
    if (client === 'page') {
      await page.goto(`http://127.0.0.1:${port}/`);
    } else {
      await page.goto(`http://127.0.0.1:${port}/api/scene`);
      await page.evaluate((p) => {
        window.ticks = 0;
        new WebSocket(`ws://127.0.0.1:${p}/ws`).onmessage = (e) => { if (JSON.parse(e.data).type === 'tick') window.ticks++; };
      }, port);
    }
    await exited;
    if (client === 'reader') ticks = await page.evaluate(() => window.ticks).catch(() => 0);
    await browser.close();
  }
  await exited;
  const figures = JSON.parse(fs.readFileSync(out, 'utf8'));
  figures.client_ticks = ticks;
  return figures;
}

const cases = [
  ['none', 'no view'],
  ['nopage', '`--view`, no page'],
  ['reader', '`--view`, a tab reading the ticks'],
  ['page', '`--view`, the page drawing (software WebGL)'],
];
const results = Object.fromEntries(cases.map(([k]) => [k, []]));
for (let r = 0; r < rounds; r++)
  for (const [key] of cases) {
    results[key].push(await runCase(key));
    process.stderr.write(`round ${r + 1}/${rounds}: ${key} done\n`);
  }

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); const n = s.length; return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2; };
console.log(`${scene}, ${seconds} s a run, ${rounds} rounds interleaved${pin ? ', haptic on CPU 0 and the browser on CPU 1' : ''}; |period - nominal| in us, median over the rounds`);
console.log('');
console.log('| case | p50 | p99 | p99.9 | max | overruns, each run | ticks |');
console.log('| --- | --- | --- | --- | --- | --- | --- |');
for (const [key, label] of cases) {
  const rs = results[key];
  const stat = (k) => median(rs.map((x) => x.period_error_us[k])).toFixed(1);
  const overruns = rs.map((x) => x.overruns).join(', ');
  const ticks = rs.reduce((a, x) => a + x.ticks, 0);
  console.log(`| ${label} | ${stat('p50')} | ${stat('p99')} | ${stat('p99_9')} | ${stat('max')} | ${overruns} | ${ticks} |`);
}
