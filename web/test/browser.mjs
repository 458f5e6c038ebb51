// The browser test of the web build (web/test.sh runs it): for each backend, one launch of
// headless Chromium. The page must load without console errors, start on that backend, draw
// the thesis scene (the cube's centre pixel lit, the view's corners the background), switch
// to Blinn-Phong on key 2 (the highlight changes), and match `shadelab render` of the same
// scene at the view's size by pixel statistics (ANGLE/SwiftShader round differently from the
// native llvmpipe, so not exactly).
//
// usage: node browser.mjs URL OUT_DIR NATIVE_BINARY
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';
import { PNG } from 'pngjs';

const [url, outDir, nativeBinary] = process.argv.slice(2);
if (!url || !outDir || !nativeBinary) {
  console.error('usage: node browser.mjs URL OUT_DIR NATIVE_BINARY');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });

// Without the background-networking flags Chromium keeps dialling Google on a closed network.
const COMMON = [
  '--headless=new', '--no-sandbox', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--disable-quic', '--disable-default-apps',
  '--window-size=1280,800', '--enable-unsafe-swiftshader',
];
// WebGPU needs Vulkan over SwiftShader, and then WebGL2 is unavailable: one launch each.
const BACKENDS = {
  WebGL2: [],
  WebGPU: ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-angle=vulkan',
           '--use-vulkan=swiftshader'],
  // WebGPU as Chromium has it without flags: no timestamp-query (hidden from the page, see
  // hideTimestamps), so the plot and Measure say what they measure instead.
  'WebGPU-no-timestamps': ['--enable-unsafe-webgpu', '--enable-features=Vulkan',
                           '--use-angle=vulkan', '--use-vulkan=swiftshader'],
};
// The backend a launch starts on: its name up to a variant's "-".
const backendOf = (name) => name.split('-')[0];

// Hides WebGPU's timestamp-query from the page before it loads, as a browser without the
// feature would (the flags above are needed for WebGPU at all here, and they allow it).
async function hideTimestamps(page) {
  await page.evaluateOnNewDocument(() => {
    const features = Object.getOwnPropertyDescriptor(GPUAdapter.prototype, 'features');
    Object.defineProperty(GPUAdapter.prototype, 'features', {
      get() {
        const set = new Set(features.get.call(this));
        set.delete('timestamp-query');
        return set;
      },
    });
  });
}
const START_TIMEOUT_MS = 120_000;
const FRAME_TIMEOUT_MS = 60_000;

// Tolerances against the native render, with why.
const TOLERANCE = {
  // Channel levels a pixel may differ from the background and still count as background
  // (8-bit rounding of the clear colour through the browser's compositor).
  background: 3,
  // The cube's silhouettes must overlap this much (intersection over union): rasterisation
  // rules agree, but the web view's edge pixels may be a pixel off.
  coverage: 0.95,
  // Mean absolute difference over the pixels both call cube, in 8-bit levels per channel:
  // SwiftShader and llvmpipe round the same equations differently.
  meanLevels: 6,
};

function fail(message) {
  throw new Error(message);
}

const decode = (buffer) => PNG.sync.read(buffer);
const at = (img, x, y) => {
  const i = (img.width * y + x) * 4;
  return [img.data[i], img.data[i + 1], img.data[i + 2]];
};
const near = (a, b, tol) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

// The view: the bounding box of the pixels of the background's colour (the panels are other
// greys, the cube other colours).
function findView(img, background) {
  let [x0, y0, x1, y1, n] = [img.width, img.height, -1, -1, 0];
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      if (near(at(img, x, y), background, TOLERANCE.background)) {
        n++;
        x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
      }
    }
  }
  if (n < 10_000) return null;
  return { x: x0, y: y0, w: x1 - x0 + 1, h: y1 - y0 + 1 };
}

function crop(img, r) {
  const out = new PNG({ width: r.w, height: r.h });
  PNG.bitblt(img, out, r.x, r.y, r.w, r.h, 0, 0);
  return out;
}

// Where a view differs from the background: the cube (and any overlay).
function mask(img, background) {
  const m = new Uint8Array(img.width * img.height);
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      m[y * img.width + x] = near(at(img, x, y), background, 12) ? 0 : 1;
    }
  }
  return m;
}

function compare(web, native, background) {
  const a = mask(web, background);
  const b = mask(native, background);
  let both = 0, either = 0, sum = 0;
  for (let i = 0; i < a.length; i++) {
    if (a[i] || b[i]) either++;
    if (a[i] && b[i]) {
      both++;
      for (let c = 0; c < 3; c++) sum += Math.abs(web.data[i * 4 + c] - native.data[i * 4 + c]);
    }
  }
  return { coverage: either ? both / either : 0, meanLevels: both ? sum / (3 * both) : Infinity };
}

// The blobs of `m`, largest first (the cube, then the light's marker): size, centre, box.
function blobs(m, width, height) {
  const seen = new Uint8Array(m.length);
  const found = [];
  for (let start = 0; start < m.length; start++) {
    if (!m[start] || seen[start]) continue;
    const stack = [start];
    seen[start] = 1;
    let [n, sx, sy, x0, y0, x1, y1] = [0, 0, 0, width, height, 0, 0];
    while (stack.length) {
      const i = stack.pop();
      const [x, y] = [i % width, Math.floor(i / width)];
      n++; sx += x; sy += y;
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
      for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
        const [nx, ny] = [x + dx, y + dy];
        const j = ny * width + nx;
        if (nx >= 0 && ny >= 0 && nx < width && ny < height && m[j] && !seen[j]) {
          seen[j] = 1;
          stack.push(j);
        }
      }
    }
    found.push({ n, x: Math.round(sx / n), y: Math.round(sy / n),
                 box: { x: x0, y: y0, w: x1 - x0 + 1, h: y1 - y0 + 1 } });
  }
  return found.sort((a, b) => b.n - a.n);
}

// The pixels of `r` that differ between a and b at all.
function diffCount(a, b, r) {
  let n = 0;
  for (let y = r.y; y < r.y + r.h; y++) {
    for (let x = r.x; x < r.x + r.w; x++) {
      if (!near(at(a, x, y), at(b, x, y), 0)) n++;
    }
  }
  return n;
}

async function poll(what, timeoutMs, f) {
  const until = Date.now() + timeoutMs;
  let last;
  while (Date.now() < until) {
    last = await f();
    if (last.ok) return last;
    await new Promise((r) => setTimeout(r, 500));
  }
  if (last?.img) fs.writeFileSync(path.join(outDir, 'failed.png'), PNG.sync.write(last.img));
  fail(`${what} (after ${timeoutMs / 1000} s): ${last?.why ?? 'nothing'}`);
}

// The native render's background, and the thesis scene at `size`, as the reference.
function nativeRender(size, model) {
  const file = path.join(outDir, `native-${model}-${size}.png`);
  execFileSync(nativeBinary, ['render', '--model', model, '--size', size, '--out', file],
               { stdio: 'inherit' });
  return decode(fs.readFileSync(file));
}

// Step "work without threads" (issue 26, item 3): a page has no threads, so the radiosity
// solver and the traced reference run in slices of its frames. File › Examples › cornell-box.ron
// starts the box's solution (its view shows radiosity); over a few seconds the console's
// progress lines ("shadelab: radiosity Running, step N, …", logged by the app at most once a
// second) must rise and the view's pixels change, with no console error. Then the split view
// with B the traced reference: its "shadelab: traced reference W×H in S s" line must come and
// B show the green wall. Where egui lays out the widgets at 1280×800 (the app's kittest layout
// at that size, egui_kittest's accessibility rects): File (8–32, 2–22), Examples (15–149,
// 121–141), cornell-box.ron (165–297, 213–233); with the box open the Compare tab (266–335,
// 27–47), its "Split view" header (8–89, 59–79), "split" (114–156, 82–102), B's combo box
// (148–248, 105–125) and in it "traced reference (CPU)" (156–304, 132–152).
const SOLVE_WATCH_MS = 6_000;
const TRACE_TIMEOUT_MS = 240_000;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function radiosityInSlices(page, name) {
  const errors = [];
  const progress = [];
  let traced = null;
  page.on('console', (m) => {
    const text = m.text();
    if (m.type() === 'error') errors.push(text);
    const p = text.match(/shadelab: radiosity (\w+), step (\d+), ([\d.]+) steps\/s, unshot ([\d.]+)/);
    if (p) progress.push({ at: Date.now(), phase: p[1], steps: +p[2], rate: +p[3], unshot: +p[4] });
    const t = text.match(/shadelab: traced reference (\d+)x(\d+) in ([\d.]+) s/);
    if (t) traced = { w: +t[1], h: +t[2], seconds: +t[3] };
  });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  const shot = async () => decode(await page.screenshot({ type: 'png' }));
  const view = { x: 400, y: 60, w: 820, h: 440 };

  await page.mouse.click(20, 12);
  await sleep(400);
  await page.mouse.move(60, 131);
  await sleep(400);
  await page.mouse.move(80, 131);
  await sleep(600);
  await page.mouse.click(230, 223);
  const first = await poll('the Cornell box\'s solution did not start', FRAME_TIMEOUT_MS,
    async () => {
      const running = progress.find((p) => p.phase === 'Running' && p.steps > 0);
      return { ok: !!running || errors.length > 0, running, why: `progress lines: ${progress.length}` };
    });
  if (errors.length) fail(`console errors opening the Cornell box:\n  ${errors.join('\n  ')}`);
  const before = await shot();
  fs.writeFileSync(path.join(outDir, `${name}-cornell-start.png`), PNG.sync.write(before));
  await sleep(SOLVE_WATCH_MS);
  const after = await shot();
  fs.writeFileSync(path.join(outDir, `${name}-cornell-solving.png`), PNG.sync.write(after));
  const seen = progress.filter((p) => p.at >= first.running.at);
  const last = seen[seen.length - 1];
  const rises = seen.every((p, i) => i === 0 || p.steps >= seen[i - 1].steps);
  if (seen.length < 3 || !(last.steps > first.running.steps) || !rises) {
    fail(`the solution's progress did not rise: ${JSON.stringify(seen)}`);
  }
  if (!(last.unshot < first.running.unshot)) fail(`unshot did not fall: ${JSON.stringify(seen)}`);
  const changed = diffCount(before, after, view);
  if (changed < 2000) fail(`the view changed in ${changed} pixels only while solving`);
  const span = (last.at - first.running.at) / 1000;
  const rate = (last.steps - first.running.steps) / span;
  console.log(`${name}: Cornell box solving in slices: step ${first.running.steps} → ` +
    `${last.steps} in ${span.toFixed(1)} s (${rate.toFixed(1)} steps/s by the page's clock; ` +
    `the app says ${last.rate} steps/s), unshot ${first.running.unshot} → ${last.unshot}, ` +
    `${changed} view pixels changed`);

  // The split view, B the traced reference. The solver still runs in slices, so a frame can
  // take 400 ms or more (WebGPU on SwiftShader): each click waits 1.5 s, several frames, for
  // the next widget to be laid out. At 700 ms the click meant for B's opened combo landed
  // before its list was drawn, on the "B radiosity view" combo below it (CI, WebGPU).
  for (const [x, y] of [[300, 37], [48, 69], [135, 92], [198, 115], [230, 142]]) {
    await page.mouse.click(x, y);
    await sleep(1500);
  }
  const placeholder = await shot();
  fs.writeFileSync(path.join(outDir, `${name}-traced-waiting.png`), PNG.sync.write(placeholder));
  await poll('the traced reference did not appear', TRACE_TIMEOUT_MS, async () =>
    ({ ok: traced !== null || errors.length > 0, why: 'no "shadelab: traced reference" line' }));
  if (errors.length) fail(`console errors while tracing:\n  ${errors.join('\n  ')}`);
  await sleep(1000);
  const img = await shot();
  fs.writeFileSync(path.join(outDir, `${name}-traced.png`), PNG.sync.write(img));
  // B (the view's right quarter) shows the lit green wall: green well above red and blue.
  let green = 0;
  for (let y = view.y; y < view.y + view.h; y++) {
    for (let x = view.x + Math.round(view.w * 0.75); x < view.x + view.w; x++) {
      const [r, g, b] = at(img, x, y);
      if (g > 40 && g > r + 20 && g > b + 20) green++;
    }
  }
  if (green < 1000) fail(`B shows ${green} green pixels: no traced green wall`);
  console.log(`${name}: traced reference ${traced.w}×${traced.h} in ${traced.seconds} s ` +
    `(in slices), ${green} green pixels in B`);
}

// One headless Chromium with a backend's flags and a fresh profile (removed by the caller).
async function launch(flags) {
  const userDir = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: [...COMMON, ...flags, `--user-data-dir=${userDir}`],
    defaultViewport: { width: 1280, height: 800, deviceScaleFactor: 1 },
    headless: true,
  });
  return { browser, userDir };
}

async function testBackend(name, flags) {
  const began = Date.now();
  const { browser, userDir } = await launch(flags);
  const errors = [];
  // Every console line, for the steps that wait for one the app logs.
  const consoleLines = [];
  let started = null;
  try {
    const page = await browser.newPage();
    if (name.endsWith('-no-timestamps')) await hideTimestamps(page);
    page.on('console', (m) => {
      const text = m.text();
      consoleLines.push(text);
      if (m.type() === 'error') errors.push(text);
      if (process.env.SHADELAB_WEB_CONSOLE) console.log(`  [${name} console ${m.type()}] ${text}`);
      const s = text.match(/shadelab: started on (\S+)/);
      if (s) started = s[1];
    });
    page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
    page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
    await page.goto(url, { waitUntil: 'load' });
    await poll('the app did not start', START_TIMEOUT_MS, async () =>
      ({ ok: started !== null || errors.length > 0, why: 'no "shadelab: started" line' }));
    if (errors.length) fail(`console errors while starting:\n  ${errors.join('\n  ')}`);
    if (started !== backendOf(name)) fail(`started on ${started}, expected ${backendOf(name)}`);

    const background = at(nativeRender('64x48', 'phong'), 0, 0);
    const shot = async () => decode(await page.screenshot({ type: 'png' }));
    // The view, and where the cube and the lamp are in it, from the native render at the
    // view's size. The view shrinks when the plot's first GPU times arrive: found each time.
    const natives = new Map();
    const geometry = (img) => {
      const view = findView(img, background);
      if (!view) return null;
      const size = `${view.w}x${view.h}`;
      if (!natives.has(size)) {
        const native = nativeRender(size, 'phong');
        const [cube, lamp] = blobs(mask(native, background), native.width, native.height);
        natives.set(size, { native, cube, lamp });
      }
      return { view, ...natives.get(size) };
    };
    const drawn = await poll('the cube was not drawn', FRAME_TIMEOUT_MS, async () => {
      const img = await shot();
      const g = geometry(img);
      if (!g) return { ok: false, img, why: `no view of the background colour ${background}` };
      const { view, native, cube, lamp } = g;
      const centre = at(img, view.x + cube.x, view.y + cube.y);
      const drawn = !near(centre, background, 12);
      return { ok: drawn, img, view, native, cube, lamp, why: `cube centre ${centre} not drawn` };
    });
    // The cube starts selected: its outline and gizmo cover it. A click on the lamp selects
    // that instead (and gives the canvas the keys).
    await page.bringToFront();
    await page.mouse.click(drawn.view.x + drawn.lamp.x, drawn.view.y + drawn.lamp.y);
    let phong_last = null;
    const phong = await poll('the cube was not lit, or stayed selected', FRAME_TIMEOUT_MS,
                             async () => {
      const img = await shot();
      const g = geometry(img);
      if (!g) return { ok: false, img, why: 'the view is gone' };
      const nativeCentre = at(g.native, g.cube.x, g.cube.y);
      const centre = at(img, g.view.x + g.cube.x, g.view.y + g.cube.y);
      const lit = centre.some((v, i) => v > background[i] + 30);
      const asNative = near(centre, nativeCentre, 24);
      // Still: the same view twice in a row (the plot's panel has settled).
      const still = phong_last && JSON.stringify(phong_last) === JSON.stringify(g.view);
      phong_last = g.view;
      return { ok: lit && asNative && still, img, centre, nativeCentre, ...g,
               why: `cube centre ${centre}, natively ${nativeCentre}` };
    });
    const { view, native, cube, nativeCentre } = phong;
    fs.writeFileSync(path.join(outDir, `${name}-phong.png`), PNG.sync.write(phong.img));
    // The view's corners but the top left (the first-steps hint sits there): the background.
    for (const [x, y] of [[view.w - 4, 4], [4, view.h - 4], [view.w - 4, view.h - 4]]) {
      const p = at(phong.img, view.x + x, view.y + y);
      if (!near(p, background, TOLERANCE.background)) {
        fail(`view corner (${x}, ${y}) is ${p}, not the background ${background}`);
      }
    }

    // The same scene natively at the view's size.
    // Compared around the cube (its box and a margin): the lamp's gizmo and the first-steps
    // hint are elsewhere.
    const size = `${view.w}x${view.h}`;
    const m = 8;
    const around = { x: cube.box.x - m, y: cube.box.y - m, w: cube.box.w + 2 * m,
                     h: cube.box.h + 2 * m };
    const inView = (r) => ({ ...r, x: r.x + view.x, y: r.y + view.y });
    const stats = compare(crop(phong.img, inView(around)), crop(native, around), background);
    const within = stats.coverage >= TOLERANCE.coverage && stats.meanLevels <= TOLERANCE.meanLevels;

    // Key 2: Blinn-Phong (eframe takes keys while the canvas has focus: the click gave it).
    await page.keyboard.press('2');
    const blinn = await poll('key 2 changed nothing in the view', 10_000, async () => {
      const img = await shot();
      // With the thesis's k = 4 Blinn's highlight is Phong's size: natively some 7000 pixels
      // of a 920×670 view change, by at most 4 levels. A still frame repeats exactly.
      const changed = diffCount(phong.img, img, inView(around));
      return { ok: changed > 1000, img, changed, why: `${changed} pixels changed` };
    });
    fs.writeFileSync(path.join(outDir, `${name}-blinn-phong.png`), PNG.sync.write(blinn.img));
    const blinnStats = compare(crop(blinn.img, inView(around)),
                               crop(nativeRender(size, 'blinn-phong'), around), background);
    if (errors.length) fail(`console errors:\n  ${errors.join('\n  ')}`);
    const line = (s) => `coverage ${s.coverage.toFixed(3)}, mean |web - native| ` +
      `${s.meanLevels.toFixed(2)} levels`;
    console.log(`${name}: view ${size} at (${view.x}, ${view.y}), cube centre ${phong.centre} ` +
      `(natively ${nativeCentre}); ` +
      `Phong vs native: ${line(stats)}; Blinn-Phong: ${blinn.changed} pixels changed, vs ` +
      `native: ${line(blinnStats)}; ${((Date.now() - began) / 1000).toFixed(1)} s`);
    const blinnWithin = blinnStats.coverage >= TOLERANCE.coverage &&
      blinnStats.meanLevels <= TOLERANCE.meanLevels;
    if (!within || !blinnWithin) {
      fail(`${name}: the web frame differs from shadelab render beyond the tolerance ` +
        `(coverage >= ${TOLERANCE.coverage}, mean <= ${TOLERANCE.meanLevels} levels)`);
    }
    // The page's title names the scene as the window's does, an edit (the model) marked.
    const title = await page.title();
    if (title !== 'untitled * — shadelab') fail(`the page's title is "${title}"`);
    // The read-backs, polled from later frames (a page cannot wait for the GPU).
    const step = { name, browser, page, shot, geometry, errors, consoleLines, background };
    await stepInspectorGpuValue(step);
    await stepSaveImagePixels(step);
    await stepMeasureRuns(step);

    // The solvers and the files do not depend on timestamp queries: not again without them.
    if (!name.endsWith('-no-timestamps')) await radiosityInSlices(page, name);
  } finally {
    await browser.close();
    fs.rmSync(userDir, { recursive: true, force: true });
  }
}

// ---- Files in a browser (issue 26 item 2): one more launch per backend, so the steps above
// keep their fresh page. Open a scene through the browser's file chooser (it must render as
// `shadelab render` renders it), Save (a download that parses back to the edited scene), a
// reload after the edit (the autosave in localStorage is offered, as after a desktop crash;
// Restore brings it back), and a corrupt localStorage entry (kept aside, with the sentence,
// no crash).

// The scene opened through the chooser: one that looks nothing like the thesis scene.
const PICKED_SCENE = 'three-lights.ron';
// The scene with an environment opened last (its maps are prepared in the page).
const ENVIRONMENT_SCENE = 'environment-spheres.ron';
// The autosave's keys (src/platform/web/host.rs: the "directory" is a key prefix).
const AUTOSAVE_KEY = 'localStorage:shadelab/autosave.ron';
const UNREADABLE_PREFIX = 'localStorage:shadelab/autosave.unreadable-';
// The share of the view's pixels within 24 levels of the native render for "renders as
// natively": the selected object's outline and gizmo and the first-steps hint cover the rest.
const MATCHING_SHARE = 0.85;


// The share of the pixels of `view` in `img` within `tol` levels of `native` (the view's size).
function matchingShare(img, view, native, tol = 24) {
  let n = 0;
  for (let y = 0; y < view.h; y++) {
    for (let x = 0; x < view.w; x++) {
      if (near(at(img, view.x + x, view.y + y), at(native, x, y), tol)) n++;
    }
  }
  return n / (view.w * view.h);
}

function nativeRenderOf(scene, size, extra = []) {
  const file = path.join(outDir, `native-${path.basename(scene, '.ron')}-${size}` +
                         `${extra.join('')}.png`);
  execFileSync(nativeBinary, ['render', '--scene', scene, '--size', size, '--out', file,
                              ...extra], { stdio: 'inherit' });
  return decode(fs.readFileSync(file));
}

// A page of the app, its console watched: `started`, the lines it logged and its errors.
async function openApp(browser, name) {
  const page = await browser.newPage();
  const app = { page, started: null, lines: [], errors: [] };
  page.on('console', (m) => {
    const text = m.text();
    app.lines.push(text);
    if (m.type() === 'error') app.errors.push(text);
    if (process.env.SHADELAB_WEB_CONSOLE) console.log(`  [${name} files ${m.type()}] ${text}`);
    const s = text.match(/shadelab: started on (\S+)/);
    if (s) app.started = s[1];
  });
  page.on('pageerror', (e) => app.errors.push(`page error: ${e.message}`));
  // The browser's own messages (a refused file chooser says why there).
  const cdp = await page.createCDPSession();
  await cdp.send('Log.enable');
  cdp.on('Log.entryAdded', ({ entry }) => {
    if (process.env.SHADELAB_WEB_CONSOLE) console.log(`  [${name} browser] ${entry.text}`);
  });
  await page.goto(url, { waitUntil: 'load' });
  await waitForStart(app);
  return app;
}

async function waitForStart(app) {
  await poll('the app did not start', START_TIMEOUT_MS, async () =>
    ({ ok: app.started !== null || app.errors.length > 0, why: 'no "shadelab: started" line' }));
  if (app.errors.length) fail(`console errors while starting:\n  ${app.errors.join('\n  ')}`);
}

async function reload(app) {
  app.started = null;
  app.lines = [];
  await app.page.reload({ waitUntil: 'load' });
  await waitForStart(app);
}

const shotOf = async (page) => decode(await page.screenshot({ type: 'png' }));

async function ctrl(page, key) {
  await page.keyboard.down('Control');
  await page.keyboard.press(key);
  await page.keyboard.up('Control');
}

// Step: Ctrl+O opens the browser's file chooser; the picked scene renders as natively.
async function openSceneThroughTheChooser(app, name, view, scene = PICKED_SCENE,
                                          shotName = 'files-opened') {
  const { page } = app;
  // A click on the view's empty top right gives the canvas the keys.
  await page.mouse.click(view.x + view.w - 30, view.y + 30);
  const picked = path.join(outDir, `picked-${scene}`);
  fs.copyFileSync(path.join('assets', 'scenes', scene), picked);
  // The interception is switched on by a command of its own: let it arrive before the key.
  const chooserShown = page.waitForFileChooser({ timeout: 15_000 });
  await sleep(300);
  await ctrl(page, 'o');
  const chooser = await chooserShown;
  await chooser.accept([picked]);
  const size = `${view.w}x${view.h}`;
  const native = nativeRenderOf(picked, size);
  const thesis = nativeRender(size, 'phong');
  const opened = await poll('the picked scene was not drawn as natively', FRAME_TIMEOUT_MS,
                            async () => {
    const img = await shotOf(page);
    const share = matchingShare(img, view, native);
    return { ok: share >= MATCHING_SHARE, img, share, why: `${share.toFixed(3)} of the view ` +
             `as natively (at least ${MATCHING_SHARE})` };
  });
  fs.writeFileSync(path.join(outDir, `${name}-${shotName}.png`), PNG.sync.write(opened.img));
  const asThesis = matchingShare(opened.img, view, thesis);
  if (asThesis >= MATCHING_SHARE) fail(`the view still looks like the thesis scene (${asThesis})`);
  if (app.errors.length) fail(`console errors after opening:\n  ${app.errors.join('\n  ')}`);
  console.log(`${name}: opened ${scene} through the file chooser: ` +
    `${opened.share.toFixed(3)} of the view as \`shadelab render\` draws it ` +
    `(${asThesis.toFixed(3)} as the thesis scene)`);
  return { picked, native };
}

// Step: an edit (key 3: Gouraud), then Ctrl+S: the scene comes as a download of the picked
// file's name, which natively renders exactly as the picked file does with the edit.
async function saveDownloadsTheScene(app, name, browser, picked, view, gouraud) {
  const { page } = app;
  const downloads = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-downloads-'));
  const cdp = await browser.target().createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
  // The chooser took the focus: a click gives the canvas the keys again. Then key 3, until the
  // view shows Gouraud as natively.
  await page.mouse.click(view.x + view.w - 30, view.y + 30);
  await page.keyboard.press('3');
  await poll('key 3 did not switch to Gouraud', FRAME_TIMEOUT_MS, async () => {
    const img = await shotOf(page);
    const share = matchingShare(img, view, gouraud);
    return { ok: share >= MATCHING_SHARE, img, why: `${share.toFixed(3)} as natively` };
  });
  await ctrl(page, 's');
  const file = path.join(downloads, path.basename(picked));
  await poll('Save did not download the scene', 15_000, async () =>
    ({ ok: fs.existsSync(file) && fs.statSync(file).size > 0, why: `no ${file}` }));
  await sleep(300);
  const text = fs.readFileSync(file, 'utf8');
  fs.copyFileSync(file, path.join(outDir, `${name}-downloaded.ron`));
  // Parsed back natively (strictly: a bad file fails the command) and drawn: the same pixels
  // as the picked file with the edit.
  const saved = nativeRenderOf(file, '160x120');
  const expected = nativeRenderOf(picked, '160x120', ['--model', 'gouraud']);
  const differ = diffCount(saved, expected, { x: 0, y: 0, w: 160, h: 120 });
  if (differ !== 0) fail(`the downloaded scene renders ${differ} pixels differently`);
  if (!/model: "gouraud"/.test(text)) fail('the downloaded scene does not hold the edit');
  fs.rmSync(downloads, { recursive: true, force: true });
  console.log(`${name}: Save downloaded ${path.basename(file)} (${text.length} bytes), which ` +
    'renders natively as the edited scene');
}

// The buttons of the dialog in the middle of the view, left to right: blobs of egui's light
// theme's button fill (230 grey, exactly neutral: the scene's greys are tinted), of a button's
// size, away from the view's top (where the first-steps hint has its own).
function dialogButtons(img, view) {
  const m = new Uint8Array(img.width * img.height);
  for (let y = view.y; y < view.y + view.h; y++) {
    for (let x = view.x; x < view.x + view.w; x++) {
      m[y * img.width + x] = near(at(img, x, y), [230, 230, 230], 1) ? 1 : 0;
    }
  }
  return blobs(m, img.width, img.height)
    .filter((b) => b.box.h >= 14 && b.box.h <= 32 && b.box.w >= 30 && b.box.w <= 160 &&
                   b.y > view.y + view.h * 0.25 && b.y < view.y + view.h * 0.75)
    .sort((a, b) => a.x - b.x);
}

// Step: once the edit is autosaved, a reload offers it (the page never closed cleanly), and
// Restore (reached with Shift+Tab from the dialog's end, then Enter) brings it back.
async function reloadRecoversTheEdit(app, name, view, native) {
  const { page } = app;
  await poll('the edit was not autosaved', 15_000, async () => {
    const saved = await page.evaluate((k) => localStorage.getItem(k), AUTOSAVE_KEY);
    return { ok: saved !== null && saved.includes('model: "gouraud"'), why: `${AUTOSAVE_KEY}` };
  });
  await reload(app);
  const offer = await poll('no recovery was offered', 20_000, async () => {
    const line = app.lines.find((l) => l.includes("offering the last session's autosave"));
    return { ok: !!line, line, why: 'no "offering" line' };
  });
  if (!/autosave \(\d+ objects, Gouraud\)/.test(offer.line)) fail(`offered: ${offer.line}`);
  const dialog = await shotOf(page);
  fs.writeFileSync(path.join(outDir, `${name}-files-recovery-offer.png`), PNG.sync.write(dialog));
  // Restore: the dialog's first button; the view must then show the picked scene with the
  // edit, as natively.
  const button = dialogButtons(dialog, view)[0] ?? fail('no buttons in the recovery dialog');
  await page.mouse.click(button.x, button.y);
  const restored = await poll('Restore did not bring the edited scene back', FRAME_TIMEOUT_MS,
                              async () => {
    const img = await shotOf(page);
    const share = matchingShare(img, view, native);
    return { ok: share >= MATCHING_SHARE, img, share,
             why: `${share.toFixed(3)} of the view as natively` };
  });
  fs.writeFileSync(path.join(outDir, `${name}-files-restored.png`), PNG.sync.write(restored.img));
  console.log(`${name}: reload after the edit: ${offer.line.replace(/.*shadelab: /, '')}; ` +
    `restored: ${restored.share.toFixed(3)} of the view as natively`);
}

// An octahedron, as a picked OBJ file: nothing like the scenes' shapes.
const OCTAHEDRON = ['v 1 0 0', 'v -1 0 0', 'v 0 1 0', 'v 0 -1 0', 'v 0 0 1', 'v 0 0 -1',
  'f 1 3 5', 'f 3 2 5', 'f 2 4 5', 'f 4 1 5', 'f 3 1 6', 'f 2 3 6', 'f 4 2 6', 'f 1 4 6']
  .join('\n') + '\n';

// The side panel's first button (the objects' "add object": the rows above it are labels).
function firstPanelButton(img, view) {
  const m = new Uint8Array(img.width * img.height);
  for (let y = view.y; y < view.y + view.h; y++) {
    for (let x = 0; x < view.x; x++) {
      m[y * img.width + x] = near(at(img, x, y), [230, 230, 230], 1) ? 1 : 0;
    }
  }
  return blobs(m, img.width, img.height)
    .filter((b) => b.box.h >= 14 && b.box.h <= 32 && b.box.w >= 40 && b.box.w <= 160)
    .sort((a, b) => a.box.y - b.box.y || a.box.x - b.box.x)[0];
}

// Step: add object › OBJ file… opens the chooser; the picked OBJ's object renders as the
// saved scene does natively (with the OBJ beside it), and after a reload the autosave that
// names it still opens (the page kept the picked file in its storage).
async function addObjThroughTheChooser(app, name, browser, view) {
  const { page } = app;
  const obj = path.join(outDir, 'picked-octahedron.obj');
  fs.writeFileSync(obj, OCTAHEDRON);
  const add = firstPanelButton(await shotOf(page), view) ?? fail('no "add object" button');
  await page.mouse.click(add.x, add.y);
  await sleep(700);
  // "OBJ file…" is the menu's eighth entry, 23 pixels apart, below the button (egui's
  // default spacing at scale 1).
  const chooserShown = page.waitForFileChooser({ timeout: 15_000 });
  await sleep(300);
  await page.mouse.click(add.box.x + 30, add.y + 188);
  const chooser = await chooserShown;
  await chooser.accept([obj]);
  await sleep(1500);
  const added = await shotOf(page);
  fs.writeFileSync(path.join(outDir, `${name}-files-obj-added.png`), PNG.sync.write(added));
  // Saved (a download) and drawn natively with the OBJ beside the scene file.
  const downloads = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-downloads-'));
  const cdp = await browser.target().createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
  await page.mouse.click(view.x + view.w - 30, view.y + 30);
  await ctrl(page, 's');
  const saved = await poll('Save did not download the scene with the OBJ', 15_000, async () => {
    const f = fs.readdirSync(downloads).find((n) => n.endsWith('.ron'));
    return { ok: !!f, f, why: 'no .ron downloaded' };
  });
  await sleep(300);
  const scene = path.join(downloads, saved.f);
  const text = fs.readFileSync(scene, 'utf8');
  if (!text.includes('path: "picked-octahedron.obj"')) fail('the saved scene names no OBJ');
  fs.copyFileSync(obj, path.join(downloads, 'picked-octahedron.obj'));
  const native = nativeRenderOf(scene, `${view.w}x${view.h}`);
  fs.rmSync(downloads, { recursive: true, force: true });
  const share = matchingShare(added, view, native);
  if (share < MATCHING_SHARE) {
    fail(`the view with the OBJ is ${share.toFixed(3)} as natively (${MATCHING_SHARE})`);
  }
  // The octahedron itself: where the native renders with and without it differ, the web view
  // must be the one with it (the selection's outline and gizmo cover a little of it).
  const without = nativeRender(`${view.w}x${view.h}`, 'phong');
  const objShare = (img) => {
    let [n, same] = [0, 0];
    for (let y = 0; y < view.h; y++) {
      for (let x = 0; x < view.w; x++) {
        if (near(at(native, x, y), at(without, x, y), 24)) continue;
        n++;
        if (near(at(img, view.x + x, view.y + y), at(native, x, y), 24)) same++;
      }
    }
    return { n, share: n ? same / n : 0 };
  };
  const octahedron = objShare(added);
  if (octahedron.n < 300 || octahedron.share < 0.6) {
    fail(`the octahedron: ${JSON.stringify(octahedron)} (at least 300 pixels, 0.6 as natively)`);
  }
  // Autosaved, then a reload: the autosave names the OBJ and must still open.
  await poll('the OBJ was not autosaved', 15_000, async () => {
    const a = await page.evaluate((k) => localStorage.getItem(k), AUTOSAVE_KEY);
    return { ok: !!a && a.includes('picked-octahedron.obj'), why: 'not in the autosave' };
  });
  await reload(app);
  const offer = await poll('no recovery was offered', 20_000, async () => {
    const line = app.lines.find((l) => l.includes("offering the last session's autosave"));
    return { ok: !!line, line, why: 'no "offering" line' };
  });
  const dialog = await shotOf(page);
  const button = dialogButtons(dialog, view)[0] ?? fail('no buttons in the recovery dialog');
  await page.mouse.click(button.x, button.y);
  const restored = await poll('the scene with the OBJ did not come back', FRAME_TIMEOUT_MS,
                              async () => {
    const img = await shotOf(page);
    const share = objShare(img).share;
    return { ok: share >= 0.6, img, share, why: `${share.toFixed(3)} of the octahedron` };
  });
  fs.writeFileSync(path.join(outDir, `${name}-files-obj-restored.png`),
                   PNG.sync.write(restored.img));
  if (app.errors.length) fail(`console errors:\n  ${app.errors.join('\n  ')}`);
  console.log(`${name}: added picked-octahedron.obj through the chooser: ${share.toFixed(3)} ` +
    `of the view and ${octahedron.share.toFixed(3)} of the octahedron's ${octahedron.n} ` +
    `pixels as natively; after a reload (${offer.line.replace(/.*shadelab: /, '')}) ` +
    `restored with it: ${restored.share.toFixed(3)} of the octahedron`);
}

// Step: a scene with an environment (issue 24): the shipped studio HDRI lights the spheres and
// is the background. Its maps are made on the page's GPU, so the view matches the native
// render only if every preparation pass works on this backend. The corrupt entry's dialog is
// closed first (OK), so that it covers none of the view, and the frame times' panel too (the
// top bar's toggle): with GPU times it gains the environment's row, which would shrink the
// view under the comparison. The view is found again without it, on the thesis scene.
async function environmentAsNatively(app, name, view, background) {
  const dialog = await shotOf(app.page);
  const ok = dialogButtons(dialog, view)[0] ?? fail('no OK in the corrupt entry\'s dialog');
  await app.page.mouse.click(ok.x, ok.y);
  await sleep(500);
  await app.page.mouse.click(...AT.frameTimes);
  let last = null;
  const { tall } = await poll('the frame times did not close', FRAME_TIMEOUT_MS, async () => {
    const img = await shotOf(app.page);
    const tall = findView(img, background);
    const still = tall && last && JSON.stringify(tall) === JSON.stringify(last);
    last = tall;
    return { ok: !!still && tall.h > view.h, img, tall, why: `view ${JSON.stringify(tall)}` };
  });
  await openSceneThroughTheChooser(app, name, tall, ENVIRONMENT_SCENE, 'files-environment');
}

// Resolves once the page's autosave entries have not changed for `quietMs` (fails after
// `timeoutMs`), with how many changes it saw and the seconds it waited.
async function autosavesSettled(page, quietMs, timeoutMs) {
  const started = Date.now();
  let changes = 0;
  const entries = () => page.evaluate(() => JSON.stringify(Object.keys(localStorage).sort()
    .filter((k) => k.startsWith('localStorage:shadelab/autosave'))
    .map((k) => [k, localStorage.getItem(k)])));
  let last = await entries();
  let since = Date.now();
  await poll('the autosaves kept changing', timeoutMs, async () => {
    const now = await entries();
    if (now !== last) {
      last = now;
      since = Date.now();
      changes += 1;
    }
    return { ok: Date.now() - since >= quietMs, why: 'an autosave was written within the wait' };
  });
  return { changes, seconds: (Date.now() - started) / 1000 };
}

// Step: a corrupt autosave entry: the page starts, the entry is kept aside under its own key
// with the bytes it had, and the sentence says so (in the status bar and the console, not as an error).
async function corruptEntryIsKeptAside(app, name) {
  const { page } = app;
  const garbage = '(version: 3, objects: [ garbage';
  // The step before restored a scene, which the page autosaves DELAY (3 s) later, at its next
  // frame. A save that lands after the garbage is written and before the reload rotates the
  // garbage out of the newest slot (and no sentence comes). Wait for the stored autosaves to
  // stay unchanged for longer than that delay before writing it.
  const settled = await autosavesSettled(page, 4_000, 30_000);
  await page.evaluate((k, v) => {
    for (const key of Object.keys(localStorage)) {
      if (key.startsWith('localStorage:shadelab/autosave')) localStorage.removeItem(key);
    }
    localStorage.setItem(k, v);
  }, AUTOSAVE_KEY, garbage);
  await reload(app);
  const note = await poll('no sentence about the unreadable autosave', 20_000, async () => {
    const line = app.lines.find((l) => l.includes('autosave could not be read'));
    return { ok: !!line, line, why: 'no "could not be read" line' };
  });
  const kept = await page.evaluate((prefix) => Object.keys(localStorage)
    .filter((k) => k.startsWith(prefix) && k.endsWith('.ron'))
    .map((k) => [k, localStorage.getItem(k)]), UNREADABLE_PREFIX);
  if (kept.length !== 1 || kept[0][1] !== garbage) fail(`kept aside: ${JSON.stringify(kept)}`);
  if (!note.line.includes(`It is kept as ${kept[0][0]}.`)) fail(`the sentence: ${note.line}`);
  if (!note.line.includes(`${AUTOSAVE_KEY}:1:`)) fail(`no place in: ${note.line}`);
  if (app.errors.length) fail(`console errors:\n  ${app.errors.join('\n  ')}`);
  await sleep(1000);
  fs.writeFileSync(path.join(outDir, `${name}-files-corrupt-entry.png`),
                   PNG.sync.write(await shotOf(page)));
  console.log(`${name}: corrupt entry kept aside as ${kept[0][0]} (written after the ` +
    `autosaves settled: ${settled.changes} change(s) in ${settled.seconds.toFixed(1)} s): ` +
    note.line.replace(/.*shadelab: /, ''));
}

async function testFiles(name, flags) {
  const { browser, userDir } = await launch(flags);
  try {
    const app = await openApp(browser, name);
    const background = at(nativeRender('64x48', 'phong'), 0, 0);
    // The view, found on the thesis scene it starts with (still: the same twice running).
    let last = null;
    const { view } = await poll('no view', FRAME_TIMEOUT_MS, async () => {
      const img = await shotOf(app.page);
      const view = findView(img, background);
      const still = view && last && JSON.stringify(view) === JSON.stringify(last);
      last = view;
      return { ok: !!still, img, view, why: `view ${JSON.stringify(view)}` };
    });
    await addObjThroughTheChooser(app, name, browser, view);
    const { picked } = await openSceneThroughTheChooser(app, name, view);
    const edited = nativeRenderOf(picked, `${view.w}x${view.h}`, ['--model', 'gouraud']);
    await saveDownloadsTheScene(app, name, browser, picked, view, edited);
    await reloadRecoversTheEdit(app, name, view, edited);
    await corruptEntryIsKeptAside(app, name);
    await environmentAsNatively(app, name, view, background);
  } finally {
    await browser.close();
    fs.rmSync(userDir, { recursive: true, force: true });
  }
}

// ---- The GPU read-backs in a page (issue 26: everything awaiting the GPU is async) ----

// Where the top bar's buttons and the windows' controls are at 1280×800 (egui lays them out
// the same on both backends; from the screenshots in web/test-output).
const AT = {
  inspect: [641, 12],
  measure: [795, 12],
  frameTimes: [730, 12],
  file: [19, 12],
  fileSaveImage: [55, 186],
  savePng: [60, 217],
  measureFrames: [757, 144],
  timeModels: [830, 144],
};
// Where those clicks change the page: the window or menu they open.
const REGION = {
  inspector: { x: 830, y: 40, w: 430, h: 200 },
  fileMenu: { x: 10, y: 30, w: 140, h: 160 },
  saveImage: { x: 20, y: 45, w: 330, h: 180 },
  measure: { x: 625, y: 65, w: 610, h: 90 },
  measureFrames: { x: 740, y: 134, w: 36, h: 20 },
  // shadelab's own file dialog, in the view's middle.
};

// 8-bit levels a read-back pixel may differ from the screenshot's: the compositor copies the
// view's texels, so they agree but for the canvas's rounding.
const READBACK_LEVELS = 2;

// The first console line from `from` on that matches `re`, waited for.
async function consoleLine(step, re, from, what, timeoutMs) {
  const found = await poll(what, timeoutMs, async () => {
    const line = step.consoleLines.slice(from).find((l) => re.test(l));
    // The page as it was, for the failure's picture (failed.png).
    const img = line ? null : await step.shot();
    return { ok: !!line, line, img, why: `no console line matching ${re}` };
  });
  return found.line.match(re);
}

// Clicks at `xy` and waits until the page changes inside `region` (a menu or window opened):
// a software-rendered page draws a frame in up to a second, so a fixed wait is not enough.
async function clickUntilChanged(step, xy, region, what) {
  const before = await step.shot();
  await step.page.mouse.click(...xy);
  await poll(what, 20_000, async () => {
    const img = await step.shot();
    const changed = diffCount(before, img, region);
    return { ok: changed > 20, img, why: `${changed} pixels changed` };
  });
  // The frame after: egui may still be laying the new window out.
  await sleep(500);
}

function noErrors(step, what) {
  if (step.errors.length) fail(`${what}: console errors:\n  ${step.errors.join('\n  ')}`);
}

// Clicking a pixel with "inspect" on: its GPU value arrives (logged when it does) and is the
// pixel the page shows there.
async function stepInspectorGpuValue(step) {
  const { page, name } = step;
  await clickUntilChanged(step, AT.inspect, REGION.inspector, 'inspector: the window did not open');
  const before = await step.shot();
  const g = step.geometry(before);
  if (!g) fail('inspector: the view is gone');
  // Left of the cube's centre: the inspector window opens on the view's right.
  const [vx, vy] = [g.cube.x - Math.round(g.cube.box.w / 6), g.cube.y];
  const from = step.consoleLines.length;
  await page.mouse.click(g.view.x + vx, g.view.y + vy);
  const m = await consoleLine(step,
    /shadelab: inspected pixel \((\d+), (\d+)\): GPU \((\d+), (\d+), (\d+)\)/, from,
    'inspector: the GPU value did not arrive', 20_000);
  const [x, y, ...gpu] = m.slice(1).map(Number);
  const shown = at(before, g.view.x + x, g.view.y + y);
  await sleep(500);
  const after = await step.shot();
  fs.writeFileSync(path.join(outDir, `${name}-inspector.png`), PNG.sync.write(after));
  if (Math.abs(x - vx) > 1 || Math.abs(y - vy) > 1) {
    fail(`inspector: read pixel (${x}, ${y}), clicked (${vx}, ${vy})`);
  }
  if (!near(gpu, shown, READBACK_LEVELS)) {
    fail(`inspector: GPU value ${gpu} at (${x}, ${y}), the page shows ${shown}`);
  }
  noErrors(step, 'inspector');
  console.log(`${name}: inspector: pixel (${x}, ${y}) GPU ${gpu}, page ${shown}`);
  // Closes it again (the top bar's button toggles the window).
  await clickUntilChanged(step, AT.inspect, REGION.inspector, 'inspector: the window did not close');
}

// Save image at the viewport's size: the pixels arrive later and are the page's view. With a
// browser download for Save image, the PNG downloaded is compared whole; else the samples the
// app logs when the pixels arrive.
async function stepSaveImagePixels(step) {
  const { page, name } = step;
  const downloads = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab-downloads-'));
  const session = await step.browser.target().createCDPSession();
  await session.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
  try {
    const from = step.consoleLines.length;
    await clickUntilChanged(step, AT.file, REGION.fileMenu, 'save image: the File menu did not open');
    await clickUntilChanged(step, AT.fileSaveImage, REGION.saveImage,
                            'save image: the Save image window did not open');
    // The view as the window offers to save it ("viewport size"), the window over its corner.
    const view = await step.shot();
    const g = step.geometry(view);
    if (!g) fail('save image: the view is gone');
    await page.mouse.click(...AT.savePng);
    await sleep(4000);
    const re = /shadelab: image read back, (\d+)x(\d+), samples (.*)$/;
    const m = await consoleLine(step, re, from, 'save image: the pixels did not arrive', 30_000);
    const [w, h] = [Number(m[1]), Number(m[2])];
    if (w !== g.view.w || h !== g.view.h) fail(`save image: ${w}x${h}, the view is ${g.view.w}x${g.view.h}`);
    const samples = m[3].split(' ').map((s) => s.split(',').map(Number));
    // The grid of gpu_reads::samples: 16 × 12 cells' middles.
    const [cols, rows] = [16, 12];
    let agree = 0, cube = 0;
    for (let j = 0; j < rows; j++) {
      for (let i = 0; i < cols; i++) {
        const [x, y] = [Math.floor((2 * i + 1) * w / (2 * cols)), Math.floor((2 * j + 1) * h / (2 * rows))];
        const saved = samples[j * cols + i];
        const shown = at(view, g.view.x + x, g.view.y + y);
        if (near(saved, shown, READBACK_LEVELS)) {
          agree++;
          if (!near(saved, step.background, 12)) cube++;
        }
      }
    }
    // The view's overlays (the first-steps hint, the gizmo, the outline) cover some samples.
    const share = agree / (cols * rows);
    if (share < 0.85 || cube < 4) {
      fail(`save image: ${agree} of ${cols * rows} samples agree with the page (${cube} on the cube)`);
    }
    await sleep(1000);
    const png = fs.readdirSync(downloads).find((f) => f.endsWith('.png'));
    if (!png) fail('save image: the pixels arrived but no PNG was downloaded');
    let download;
    {
      const saved = decode(fs.readFileSync(path.join(downloads, png)));
      fs.copyFileSync(path.join(downloads, png), path.join(outDir, `${name}-saved-image.png`));
      if (saved.width !== w || saved.height !== h) fail(`save image: ${png} is ${saved.width}x${saved.height}`);
      // Every pixel: those the overlays leave (the same share as the samples) are the view's.
      let same = 0;
      for (let y = 0; y < h; y++) {
        for (let x = 0; x < w; x++) {
          if (near(at(saved, x, y), at(view, g.view.x + x, g.view.y + y), READBACK_LEVELS)) same++;
        }
      }
      const pixels = same / (w * h);
      if (pixels < 0.85) fail(`save image: ${png} has ${(100 * pixels).toFixed(1)} % of the view's pixels`);
      download = `downloaded ${png}: ${(100 * pixels).toFixed(1)} % of its pixels as the page's view`;
    }
    noErrors(step, 'save image');
    console.log(`${name}: save image: ${w}x${h}, ${agree} of ${cols * rows} samples as the page ` +
                `(${cube} on the cube); ${download}`);
    // Whatever the save left open (an error dialog where the page cannot write files).
    await page.keyboard.press('Escape');
    await sleep(300);
    fs.writeFileSync(path.join(outDir, `${name}-save-image.png`), PNG.sync.write(await step.shot()));
  } finally {
    await session.detach().catch(() => {});
    fs.rmSync(downloads, { recursive: true, force: true });
  }
}

// Measure's "Time models" (3 frames per model) runs to a result, with GPU times where the
// adapter has timestamp queries and its sentence where not, and no console error.
async function stepMeasureRuns(step) {
  const { page, name } = step;
  await clickUntilChanged(step, AT.measure, REGION.measure, 'measure: the window did not open');
  await clickUntilChanged(step, AT.measureFrames, REGION.measureFrames,
                          'measure: the frames field did not take the click');
  for (let k = 0; k < 4; k++) await page.keyboard.press('Backspace');
  await page.keyboard.type('3');
  await page.keyboard.press('Enter');
  await sleep(1500);
  const from = step.consoleLines.length;
  await page.mouse.click(...AT.timeModels);
  const m = await consoleLine(step,
    /shadelab: timing finished: (\d+) modes, (\d+) with GPU times; GPU time (.*)$/, from,
    'measure: the timing did not finish', 240_000);
  await sleep(1000);
  fs.writeFileSync(path.join(outDir, `${name}-measure.png`), PNG.sync.write(await step.shot()));
  noErrors(step, 'measure');
  const [modes, timed, note] = [Number(m[1]), Number(m[2]), m[3]];
  if (modes < 2) fail(`measure: ${modes} modes timed`);
  // With timestamp queries every mode has its GPU time (the results come between frames);
  // without, none, and the window says what it measured instead (its screenshot).
  const timestamps = note.startsWith('timestamp queries');
  if (name.endsWith('-no-timestamps') && timestamps) fail('measure: timestamp-query was not hidden');
  if (timed !== (timestamps ? modes : 0)) {
    fail(`measure: ${timed} of ${modes} modes with GPU times, GPU time ${note}`);
  }
  console.log(`${name}: measure: ${modes} modes, ${timed} with GPU times; GPU time ${note}`);
  // Closed again (the top bar's toggle): the steps after it need the view uncovered.
  await clickUntilChanged(step, AT.measure, REGION.measure, 'measure: the window did not close');
}

const only = process.env.SHADELAB_WEB_BACKENDS?.split(',') ?? Object.keys(BACKENDS);
let failed = 0;
for (const name of only) {
  try {
    // SHADELAB_WEB_FILES_ONLY=1: only the files' steps (quicker while working on them).
    if (!process.env.SHADELAB_WEB_FILES_ONLY) {
      await testBackend(name, BACKENDS[name] ?? fail(`unknown backend ${name}`));
      console.log(`ok: ${name}`);
    }
    if (!process.env.SHADELAB_WEB_SKIP_FILES && !name.endsWith('-no-timestamps')) {
      await testFiles(name, BACKENDS[name]);
      console.log(`ok: ${name} files`);
    }
  } catch (e) {
    failed++;
    console.error(`FAILED: ${name}: ${e.message}`);
  }
}
process.exit(failed ? 1 : 0);
