// A real browser client of `zebc view`'s pages for zebc's tests: Debian's
// Chromium, driven headless by playwright-core, opens the page (a file, as a
// file:// URL, or the http://127.0.0.1 URL of `zebc view --watch`), waits for
// window.zebcViewer.ready and prints one JSON object:
//   node view_check.mjs [--screenshot-dir DIR] [--frame-rate]
//                       [--wait-generation N] [--edit FILE=SOURCE]... [--timeout-ms T] PAGE.html|URL
//   -> {"page", "state": {sign, signs, duration_s, fps, key_postures, views,
//       status, diagnostics, readyMs, generation, ...},
//       "errors": [{type, text}], "failed_requests": [{url, reason}],
//       "screenshots": {first, last, differing_pixels},
//       "frame_rate": {...} with --frame-rate, "watch": {...} with --wait-generation,
//       "edits": [{latency_ms, status, diagnostics, before, after}, ...] with --edit}
// --edit FILE=SOURCE (watch pages, in order): SOURCE's text written over
// FILE once the page is ready, then the time until the page shows the next
// generation (latency_ms: from the write to the page's update) and its
// state then.
// errors are the console's error messages ("console", and "network" for
// Chromium's "Failed to load resource" lines) and the page's uncaught errors ("pageerror");
// failed_requests every request that failed, went to another host than the
// page's own, or (file:// pages) any http/https request at all: those are
// aborted, so a page that tries the network is caught without reaching it.
// The screenshots are of the 3D canvas alone (what overlaps it hidden) at the
// first and at the last key posture's start, paused: each is blank when all
// its pixels have one colour, and differing_pixels counts the pixels that
// differ between the two. --wait-generation N (watch mode) first pauses at
// the last key posture, then waits until the page shows generation N or
// later: "watch" has the time, sign and camera before and after. Exit code 0
// when the page was opened (the caller judges the figures; ready false, or a
// check that failed on the page as "check_error", included), 2 when Chromium
// could not be launched or the page not opened, or on a usage error.
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { parseArgs } from './cli_args.mjs';

const CHROMIUM = '/usr/bin/chromium';
const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const STATE_KEYS = ['ready', 'readyMs', 'framesDrawn', 'sign', 'signIndex', 'signs', 'duration_s', 'fps',
  'key_postures', 'time_s', 'playing', 'speed', 'loop', 'keyPosture', 'views', 'status', 'diagnostics',
  'generation', 'connection', 'cameraState', 'error'];

function usage(message) {
  if (message) console.error(`view_check: ${message}`);
  console.error('usage: node view_check.mjs [--screenshot-dir DIR] [--frame-rate] [--wait-generation N] [--timeout-ms T] PAGE.html|URL');
  process.exit(2);
}

// This client's own options; what is left (the page) goes through the shared parser.
function parseOptions(argv) {
  const options = { screenshotDir: null, frameRate: false, waitGeneration: null, edits: [], timeoutMs: 15000 };
  const rest = [];
  for (let i = 0; i < argv.length; i++) {
    const value = () => (i + 1 < argv.length ? argv[++i] : usage(`${argv[i]} needs a value`));
    if (argv[i] === '--screenshot-dir') options.screenshotDir = value();
    else if (argv[i] === '--frame-rate') options.frameRate = true;
    else if (argv[i] === '--wait-generation') options.waitGeneration = Number(value());
    else if (argv[i] === '--timeout-ms') options.timeoutMs = Number(value());
    else if (argv[i] === '--edit') {
      const [file, source] = value().split('=');
      if (!file || !source) usage('--edit takes FILE=SOURCE');
      options.edits.push({ file, source });
    }
    else rest.push(argv[i]);
  }
  const { files } = parseArgs(rest);
  if (files.length !== 1) usage('one page, please');
  const page = files[0];
  if (/^https?:\/\//.test(page)) return { ...options, url: page, local: false };
  if (!existsSync(page)) usage(`no such page: ${page}`);
  return { ...options, url: pathToFileURL(resolve(page)).href, local: true };
}

// Records what the page must not do: console errors, uncaught errors,
// failed requests and requests that leave the page's own host.
async function watchPage(context, page, url, local) {
  const report = { errors: [], failed_requests: [] };
  const blocked = new Set();
  const own = local ? null : new URL(url).host;
  await context.route('**/*', (route) => {
    const target = route.request().url();
    const network = /^(https?|wss?):/.test(target);
    if (network && (local || new URL(target).host !== own)) {
      blocked.add(target);
      report.failed_requests.push({ url: target, reason: local ? 'network request from a file:// page' : 'request to another host' });
      return route.abort('blockedbyclient');
    }
    return route.continue();
  });
  page.on('console', (message) => {
    if (message.type() !== 'error') return;
    // Chromium's own line for a failed load (its request is in failed_requests too), apart
    // from the page's console.error calls and the engine's errors.
    const type = message.text().startsWith('Failed to load resource') ? 'network' : 'console';
    report.errors.push({ type, text: message.text(), location: message.location()?.url ?? '' });
  });
  page.on('pageerror', (error) => report.errors.push({ type: 'pageerror', text: String(error?.stack ?? error) }));
  page.on('requestfailed', (request) => {
    if (!blocked.has(request.url())) report.failed_requests.push({ url: request.url(), reason: request.failure()?.errorText ?? 'failed' });
  });
  page.on('response', (response) => {
    if (response.status() >= 400) report.failed_requests.push({ url: response.url(), reason: `HTTP ${response.status()}` });
  });
  return report;
}

async function readState(page) {
  return page.evaluate((keys) => {
    const viewer = window.zebcViewer ?? {};
    return Object.fromEntries(keys.filter((k) => k in viewer).map((k) => [k, viewer[k]]));
  }, STATE_KEYS);
}

// Moves the page to time t, paused, and waits until that frame is drawn.
async function showTime(page, t) {
  const drawn = await page.evaluate((time) => {
    window.zebcViewer.pause();
    window.zebcViewer.setTime(time);
    return window.zebcViewer.framesDrawn;
  }, t);
  await page.waitForFunction((n) => window.zebcViewer.framesDrawn > n, drawn, { timeout: 5000 });
}

// The canvas alone: the page's overlays (buttons, labels, tooltips) hidden
// while the picture is taken, so that "blank" means nothing was drawn.
async function canvasScreenshot(page) {
  const canvas = page.locator('canvas').first();
  await page.evaluate(() => {
    const c = document.querySelector('canvas').getBoundingClientRect();
    for (const e of document.body.querySelectorAll('*')) {
      const r = e.getBoundingClientRect();
      const overlaps = r.left < c.right && r.right > c.left && r.top < c.bottom && r.bottom > c.top;
      if (overlaps && e.tagName !== 'CANVAS' && !e.contains(document.querySelector('canvas'))) {
        e.dataset.viewCheckHidden = e.style.visibility;
        e.style.visibility = 'hidden';
      }
    }
  });
  const png = await canvas.screenshot({ type: 'png', animations: 'disabled' });
  await page.evaluate(() => {
    for (const e of document.querySelectorAll('[data-view-check-hidden]')) {
      e.style.visibility = e.dataset.viewCheckHidden;
      delete e.dataset.viewCheckHidden;
    }
  });
  return png;
}

// Decodes both PNGs in the page (createImageBitmap + OffscreenCanvas: no PNG
// decoder here) and compares them pixel by pixel.
async function comparePngs(page, first, last) {
  return page.evaluate(async ([a, b]) => {
    const pixels = async (base64) => {
      const bytes = Uint8Array.from(atob(base64), (ch) => ch.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const context = canvas.getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return new Uint32Array(context.getImageData(0, 0, bitmap.width, bitmap.height).data.buffer);
    };
    const [pa, pb] = [await pixels(a), await pixels(b)];
    const blank = (p) => p.every((v) => v === p[0]);
    let differing = 0;
    const n = Math.min(pa.length, pb.length);
    for (let i = 0; i < n; i++) if (pa[i] !== pb[i]) differing++;
    return { first_blank: blank(pa), last_blank: blank(pb), differing_pixels: differing + Math.abs(pa.length - pb.length), pixels: n };
  }, [first.toString('base64'), last.toString('base64')]);
}

async function screenshotChecks(page, state, dir) {
  const kps = state.key_postures ?? [];
  const moments = kps.length ? [kps[0], kps[kps.length - 1]] : [{ start_s: 0 }, { start_s: state.duration_s ?? 0 }];
  const shots = [];
  for (const kp of moments) {
    await showTime(page, kp.start_s);
    shots.push({ time_s: kp.start_s, key_posture: kp.number ?? null, png: await canvasScreenshot(page) });
  }
  const compared = await comparePngs(page, shots[0].png, shots[1].png);
  const result = { differing_pixels: compared.differing_pixels, pixels: compared.pixels };
  ['first', 'last'].forEach((name, i) => {
    result[name] = { time_s: shots[i].time_s, key_posture: shots[i].key_posture, blank: compared[`${name}_blank`] };
    if (dir) {
      mkdirSync(dir, { recursive: true });
      result[name].path = join(dir, `${name}_key_posture.png`);
      writeFileSync(result[name].path, shots[i].png);
    }
  });
  return result;
}

// Frames drawn per second over 2 s of playing, and how fast the sign's time
// runs against the frames' clock (1 when the timing is true): sampled in
// requestAnimationFrame callbacks, after the page's own, inside one pass of
// the sign (a slower speed when the sign is short).
async function measureFrameRate(page) {
  return page.evaluate(async () => {
    const viewer = window.zebcViewer;
    const sleep = (ms) => new Promise((done) => setTimeout(done, ms));
    const frame = () => new Promise((done) => requestAnimationFrame((ts) => done([ts, viewer.time_s])));
    const speed = [1, 0.5, 0.25].find((s) => viewer.duration_s / s >= 1.2) ?? 0.25;
    viewer.pause();
    viewer.setTime(0);
    viewer.setSpeed(speed);
    viewer.play();
    await frame();
    const [ts1, t1] = await frame();
    await sleep(Math.max(0, Math.min(1000, ((viewer.duration_s - t1) / speed) * 1000 - 200)));
    const [ts2, t2] = await frame();
    const time_rate = ts2 > ts1 ? (t2 - t1) / ((ts2 - ts1) / 1000) / speed : null;
    viewer.setSpeed(1);
    const frames0 = viewer.framesDrawn, start = performance.now();
    await sleep(2000);
    const seconds = (performance.now() - start) / 1000;
    const frames_per_s = (viewer.framesDrawn - frames0) / seconds;
    viewer.pause();
    return { frames_per_s, seconds, time_rate, time_rate_speed: speed };
  });
}

// Watch mode: the time and the camera before and after the page took the new generation.
async function waitGeneration(page, generation, timeoutMs) {
  const before = await page.evaluate(() => {
    const viewer = window.zebcViewer;
    viewer.pause();
    const kps = viewer.key_postures;
    viewer.setTime(kps.length ? kps[kps.length - 1].start_s : viewer.duration_s / 2);
    return { generation: viewer.generation, time_s: viewer.time_s, sign: viewer.sign, camera: viewer.cameraState ?? null };
  });
  const started = Date.now();
  const reached = await page.waitForFunction((n) => window.zebcViewer.generation >= n, generation,
    { timeout: timeoutMs, polling: 50 }).then(() => true, () => false);
  const after = await page.evaluate(() => {
    const viewer = window.zebcViewer;
    return { generation: viewer.generation, time_s: viewer.time_s, sign: viewer.sign, camera: viewer.cameraState ?? null };
  });
  return { wait_generation: generation, reached, waited_ms: Date.now() - started, before, after };
}

// Watch mode: writes SOURCE's text over FILE and waits for the page to show
// the next generation; how long it took and what the page shows then.
async function editAndWait(page, edit, timeoutMs) {
  const text = readFileSync(edit.source);
  const before = await page.evaluate(() => {
    const viewer = window.zebcViewer;
    viewer.pause();   // so that a kept time is seen as kept
    return { generation: viewer.generation, time_s: viewer.time_s, camera: viewer.cameraState ?? null };
  });
  const written = Date.now();
  writeFileSync(edit.file, text);
  const reached = await page.waitForFunction((n) => window.zebcViewer.generation > n, before.generation,
    { timeout: timeoutMs, polling: 10 }).then(() => true, () => false);
  const latency_ms = Date.now() - written;
  const after = await page.evaluate(() => {
    const viewer = window.zebcViewer;
    return { generation: viewer.generation, time_s: viewer.time_s, camera: viewer.cameraState ?? null,
      status: viewer.status, diagnostics: viewer.diagnostics, sign: viewer.sign, views: viewer.views,
      banner: (() => { const b = document.getElementById('error-banner'); return b && !b.hidden ? b.textContent : null; })() };
  });
  return { file: edit.file, source: edit.source, reached, latency_ms, before, after };
}

async function open(options) {
  const userDataDir = mkdtempSync(join(tmpdir(), 'zebc-view-check-'));
  let context;
  try {
    context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS,
      viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1,
    });
  } catch (error) {
    rmSync(userDataDir, { recursive: true, force: true });
    throw new Error(`could not launch ${CHROMIUM}: ${error.message}`);
  }
  const page = context.pages()[0] ?? await context.newPage();
  const report = await watchPage(context, page, options.url, options.local);
  const close = async () => {
    await context.close();
    rmSync(userDataDir, { recursive: true, force: true });
  };
  try {
    await page.goto(options.url, { waitUntil: 'load', timeout: options.timeoutMs });
  } catch (error) {
    await close();
    throw new Error(`could not open ${options.url}: ${error.message}`);
  }
  return { page, report, close };
}

async function check(options) {
  const { page, report, close } = await open(options);
  const out = { page: options.url };
  try {
    const ready = await page.waitForFunction(() => window.zebcViewer?.ready === true, null,
      { timeout: options.timeoutMs }).then(() => true, () => false);
    if (ready && options.waitGeneration !== null) out.watch = await waitGeneration(page, options.waitGeneration, options.timeoutMs);
    if (ready && options.edits.length) {
      out.edits = [];
      for (const edit of options.edits) out.edits.push(await editAndWait(page, edit, options.timeoutMs));
    }
    out.state = await readState(page);
    if (ready && options.frameRate) out.frame_rate = await measureFrameRate(page);
    if (ready) out.screenshots = await screenshotChecks(page, out.state, options.screenshotDir);
  } catch (error) {
    out.check_error = error.message;   // the page misbehaved: the caller sees it in the report
  } finally {
    Object.assign(out, report);
    await close();
  }
  return out;
}

const options = parseOptions(process.argv.slice(2));
try {
  process.stdout.write(JSON.stringify(await check(options)) + '\n');
} catch (error) {
  console.error(`view_check: ${error.message}`);
  process.stdout.write(JSON.stringify({ page: options.url, error: error.message }) + '\n');
  process.exit(2);
}
