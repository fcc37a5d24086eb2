// What the browser tests share: Debian's chromium and the build's
// playwright-core (installed with the view's npm packages).
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

// $HAPTIC_CHROMIUM, else /usr/bin/chromium; null when neither runs.
export function findChromium() {
  for (const candidate of [process.env.HAPTIC_CHROMIUM, '/usr/bin/chromium']) {
    if (!candidate) continue;
    try {
      fs.accessSync(candidate, fs.constants.X_OK);
      return candidate;
    } catch {
      if (candidate === process.env.HAPTIC_CHROMIUM)
        console.log(`note: HAPTIC_CHROMIUM=${candidate} is not an executable; trying /usr/bin/chromium`);
    }
  }
  return null;
}

// playwright-core's chromium launcher from a node_modules folder.
export async function importPlaywright(modulesDir) {
  const dir = path.resolve(modulesDir, 'playwright-core');
  const manifest = JSON.parse(fs.readFileSync(path.join(dir, 'package.json'), 'utf8'));
  const root = manifest.exports?.['.'];
  const entry = (typeof root === 'object' && (root.import ?? root.default)) || manifest.main || 'index.js';
  const module = await import(pathToFileURL(path.join(dir, entry)).href);
  return module.chromium ?? module.default?.chromium;
}
