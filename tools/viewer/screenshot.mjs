#!/usr/bin/env node
// Opens a replay page of `aerobat view` in headless Chromium, moves the playback to a time, takes a
// screenshot and prints what the page reports, as one JSON line:
//   {"frames":N,"t":12.5,"q_IB":[w,x,y,z],"load_ms":...,"page_load_ms":...,"canvas":{"pixels":...,
//    "non_background":...,"colours":...},"screenshot":"out.png"}
// Used by the CTest test (tests/viz/viewer_test.cc) and to make docs/images/*.png (docs/viewer.md).
//
//   node tools/viewer/screenshot.mjs PAGE.html --t 12.5 --out shot.png [--camera follow|fixed]
//        [--width 1280 --height 800] [--chromium /usr/bin/chromium] [--timeout-s 60]
//        [--show velocity,accel,force,wing] [--hide ghost,path,trail,axes] [--help-overlay]
//
// Exit codes: 0 ok, 1 the page did not load (message on stderr), 2 usage or no browser.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';

function die(code, message) {
  process.stderr.write(`screenshot.mjs: ${message}\n`);
  process.exit(code);
}

const args = process.argv.slice(2);
const opt = { t: null, out: null, camera: 'follow', width: 1280, height: 800,
  chromium: process.env.AEROBAT_CHROMIUM || '/usr/bin/chromium', timeoutS: 60, help: '0' };
let page = null;
for (let k = 0; k < args.length; ++k) {
  const a = args[k], next = () => { if (k + 1 >= args.length) die(2, `${a} needs a value`); return args[++k]; };
  if (a === '--t') opt.t = parseFloat(next());
  else if (a === '--out') opt.out = next();
  else if (a === '--camera') opt.camera = next();
  else if (a === '--width') opt.width = parseInt(next(), 10);
  else if (a === '--height') opt.height = parseInt(next(), 10);
  else if (a === '--chromium') opt.chromium = next();
  else if (a === '--timeout-s') opt.timeoutS = parseFloat(next());
  else if (a === '--help-overlay') opt.help = '1';
  else if (a === '--show') opt.show = next();
  else if (a === '--hide') opt.hide = next();
  else if (a.startsWith('--')) die(2, `unknown option ${a}`);
  else page = a;
}
if (!page || !opt.out) die(2, 'usage: screenshot.mjs PAGE.html --out shot.png [--t seconds] [--camera follow|fixed]');
if (!fs.existsSync(page)) die(2, `page not found: ${page}`);
if (!fs.existsSync(opt.chromium)) {
  die(2, `Chromium not found at ${opt.chromium}: install Debian's chromium (tools/install-deps.sh) or set AEROBAT_CHROMIUM`);
}

const here = path.dirname(fileURLToPath(import.meta.url));
let chromium;
try {
  ({ chromium } = await import(pathToFileURL(path.join(here, 'node_modules/playwright-core/index.mjs')).href));
} catch (e) {
  die(2, `playwright-core not found in ${here}/node_modules: run tools/install-deps.sh (npm ci in tools/viewer)`);
}

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'aerobat-chromium-'));
let context;
try {
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: opt.chromium,
    headless: true,
    viewport: { width: opt.width, height: opt.height },
    timeout: opt.timeoutS * 1000,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  const tab = context.pages()[0] || await context.newPage();
  const messages = [];
  tab.on('pageerror', (e) => messages.push(`page error: ${e.message}`));
  tab.on('console', (m) => { if (m.type() === 'error') messages.push(`console: ${m.text()}`); });
  // The page must need no network: any request that is not the file itself or a data/blob URL fails.
  await tab.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:')) return route.continue();
    messages.push(`network request blocked: ${url}`);
    return route.abort();
  });
  const hash = new URLSearchParams();
  if (opt.t !== null) hash.set('t', String(opt.t));
  hash.set('camera', opt.camera);
  hash.set('help', opt.help);
  if (opt.show) hash.set('show', opt.show);
  if (opt.hide) hash.set('hide', opt.hide);
  const url = pathToFileURL(path.resolve(page)).href + '#' + hash.toString();
  const start = Date.now();
  await tab.goto(url, { waitUntil: 'load', timeout: opt.timeoutS * 1000 });
  try {
    await tab.waitForFunction(() => document.body.dataset.loaded !== 'false', null, { timeout: opt.timeoutS * 1000 });
  } catch (e) {
    die(1, `the page did not report data-loaded within ${opt.timeoutS} s. ${messages.join('; ')}`);
  }
  const loadMs = Date.now() - start;
  const state = await tab.evaluate(() => ({ ...document.body.dataset }));
  if (state.loaded !== 'true') die(1, `the page failed: ${state.error || messages.join('; ')}`);
  if (opt.help === '1') await tab.evaluate(() => { document.getElementById('help').hidden = false; });
  await tab.screenshot({ path: opt.out });
  // Canvas statistics from a screenshot of the 3-D view alone, decoded in the page.
  const png = (await tab.locator('#view canvas').screenshot()).toString('base64');
  const canvas = await tab.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const g = c.getContext('2d');
    g.drawImage(bitmap, 0, 0);
    const d = g.getImageData(0, 0, bitmap.width, bitmap.height).data;
    const background = [0x1b, 0x1f, 0x24];
    let nonBackground = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      const diff = Math.abs(d[i] - background[0]) + Math.abs(d[i + 1] - background[1]) + Math.abs(d[i + 2] - background[2]);
      if (diff > 24) ++nonBackground;
      colours.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | (d[i + 2] >> 3));
    }
    return { pixels: d.length / 4, non_background: nonBackground, colours: colours.size };
  }, png);
  const q = state.qIb.split(' ').map(Number);
  process.stdout.write(JSON.stringify({ frames: Number(state.frames), t: Number(state.t), frame: Number(state.frame),
    q_IB: q, load_ms: loadMs, page_load_ms: Number(state.loadMs), canvas, screenshot: opt.out,
    messages }) + '\n');
} finally {
  if (context) await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
