#!/usr/bin/env node
// The reproduction report in a real browser: `haptic report` writes a small
// report (one scene, a few hands), headless Chromium loads it from disk with
// the network cut off, and the test checks that the claims table shows a
// row per claim, that every image loads, that every link resolves, and
// saves a screenshot.
//
//   node report_browser_test.mjs --haptic build/bin/haptic --scene SCENE --modules PATH/node_modules --out DIR
//
// Exit 0: passed; 1: failed; 77: no Chromium (skipped, CTest's SKIP_RETURN_CODE).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { findChromium, importPlaywright } from '../../../support/browser.mjs';

const options = {};
const argv = process.argv.slice(2);
for (let i = 0; i + 1 < argv.length; i += 2) options[argv[i].replace(/^--/, '')] = argv[i + 1];
for (const key of ['haptic', 'scene', 'modules', 'out'])
  if (!options[key]) {
    console.error(`report_browser_test: --${key} is required`);
    process.exit(1);
  }

const chromiumPath = findChromium();
if (!chromiumPath) {
  console.log("SKIP: no chromium found (install Debian's chromium)");
  process.exit(77);
}

function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}

fs.rmSync(options.out, { recursive: true, force: true });
execFileSync(options.haptic, ['report', options.scene, '--operators', '2', '--points', '4', '--out', options.out,
  '--no-progress', '--jobs', '2'], { stdio: ['ignore', 'inherit', 'inherit'] });
const index = path.join(options.out, 'index.html');
if (!fs.existsSync(index)) fail(`haptic report wrote no ${index}`);

const chromium = await importPlaywright(options.modules);
const browser = await chromium.launch({ executablePath: chromiumPath, headless: true,
  args: ['--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'] });
try {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  // Self-contained: anything but the report's own files is refused.
  const outside = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file://')) return route.continue();
    outside.push(url);
    return route.abort();
  });
  const page = await context.newPage();
  await page.goto(pathToFileURL(path.resolve(index)).href, { waitUntil: 'load' });
  if (outside.length) fail(`the report asked for outside resources: ${outside.join(', ')}`);

  const rows = await page.$$eval('#claims tr', (trs) => trs.length - 1);
  const sections = await page.$$eval('div.claim', (divs) => divs.length);
  if (rows < 1) fail('the claims table has no row');
  if (rows !== sections) fail(`${rows} table rows but ${sections} claim sections`);
  console.log(`ok: the table has a row per claim (${rows})`);

  const images = await page.$$eval('img', (imgs) => imgs.map((i) => ({ src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 })));
  if (images.length === 0) fail('the report has no image (maps, loops, time traces)');
  const broken = images.filter((i) => !i.ok).map((i) => i.src);
  if (broken.length) fail(`images that do not load: ${broken.join(', ')}`);
  console.log(`ok: every image loads (${images.length})`);

  const links = await page.$$eval('a[href]', (as) => as.map((a) => a.getAttribute('href')));
  for (const href of links) {
    if (href.startsWith('#')) {
      if (!(await page.$(href))) fail(`link ${href} points to no element`);
    } else if (!fs.existsSync(path.join(options.out, href))) {
      fail(`link ${href} points to no file`);
    }
  }
  console.log(`ok: every link resolves (${links.length})`);

  const shot = path.join(options.out, 'report.png');
  await page.screenshot({ path: shot });
  if (fs.statSync(shot).size < 10_000) fail('the screenshot is nearly empty');
  const text = await page.$eval('#claims', (t) => t.innerText);
  if (!/agrees/.test(text) || !/holds for/.test(text)) fail('the table has no "agrees" or "holds for" column');
  console.log(`ok: screenshot ${shot}`);
} finally {
  await browser.close();
}
