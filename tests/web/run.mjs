// LightLab's browser tests (docs/web.md, docs/testing.md): Debian's Chromium,
// headless, with WebGL2 on SwiftShader (the CPU), opens the web build served
// from build-web/ and checks what the desktop's tests check of the window.
//   node tests/web/run.mjs WEB_DIR REF_DIR OUT_DIR
// REF_DIR holds the native program's images (tests/web/browser_tests.sh
// makes them with `lightlab render --msaa 0`); failures write the page's
// image and a difference image to OUT_DIR. Exit 0 when every check passes.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import puppeteer from 'puppeteer-core';
import { PNG } from 'pngjs';

const [webDir, refDir, outDir] = process.argv.slice(2);
if (!webDir || !refDir || !outDir) {
  console.error('usage: node run.mjs WEB_DIR REF_DIR OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');

// --- A static server for the build folder (what `make web-serve` does) ---
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.data': 'application/octet-stream' };
const server = http.createServer((req, res) => {
  const file = path.join(path.resolve(webDir), decodeURIComponent(new URL(req.url, 'http://x').pathname));
  if (!file.startsWith(path.resolve(webDir)) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}/index.html`;

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  protocolTimeout: 90000,
  args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--run-all-compositor-stages-before-draw', '--disable-dev-shm-usage', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
});

let failures = 0;
const results = [];
function check(name, ok, detail) {
  results.push({ name, ok, detail });
  console.log(`${ok ? 'PASS' : 'FAIL'} ${name}: ${detail}`);
  if (!ok) failures++;
}

// --- Images ---
function crop(img, x0, y0, w, h) {
  const out = new PNG({ width: w, height: h });
  for (let y = 0; y < h; y++) img.data.copy(out.data, y * w * 4, ((y0 + y) * img.width + x0) * 4, ((y0 + y) * img.width + x0 + w) * 4);
  return out;
}
function readPng(file) { return PNG.sync.read(fs.readFileSync(file)); }
function writePng(file, img) { fs.writeFileSync(file, PNG.sync.write(img)); }
// Per-channel absolute differences of RGB: mean and 99th percentile.
function difference(a, b) {
  if (a.width !== b.width || a.height !== b.height) return { mean: Infinity, p99: Infinity, max: Infinity };
  const counts = new Array(256).fill(0);
  let sum = 0, max = 0;
  const diff = new PNG({ width: a.width, height: a.height });
  for (let i = 0; i < a.width * a.height; i++) {
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.data[i * 4 + c] - b.data[i * 4 + c]);
      counts[d]++;
      sum += d;
      worst = Math.max(worst, d);
    }
    max = Math.max(max, worst);
    const v = Math.min(255, worst * 16);
    diff.data.set([v, v, v, 255], i * 4);
  }
  const n = a.width * a.height * 3;
  let seen = 0, p99 = 0;
  for (; p99 < 256; p99++) { seen += counts[p99]; if (seen >= 0.99 * n) break; }
  return { mean: sum / n, p99, max, diff };
}

// --- The page ---
async function openPage(query, width, height) {
  const page = await browser.newPage();
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  const errors = [];
  page.on('pageerror', (e) => { errors.push(e.message); console.log('pageerror', e.message); });
  const t0 = Date.now();
  await page.goto(`${base}?${query}`);
  const status = await waitStatus(page, (s) => s.frames >= 2 || s.error);
  return { page, status, errors, loadMs: Date.now() - t0 };
}
async function readStatus(page) {
  return page.$eval('#status', (e) => { try { return JSON.parse(e.textContent); } catch { return {}; } });
}
async function waitStatus(page, predicate, timeoutMs = 60000) {
  const t0 = Date.now();
  for (;;) {
    const s = await readStatus(page);
    if (predicate(s)) return s;
    if (Date.now() - t0 > timeoutMs) return s;
    await new Promise((r) => setTimeout(r, 50));
  }
}
// A few more frames drawn (keys and clicks take effect on the next frame).
async function settle(page, frames = 3) {
  const start = (await readStatus(page)).frames;
  return waitStatus(page, (s) => s.frames >= start + frames);
}
// The next frame, as the program drew it (lightlab_web_capture: the back
// buffer read before the swap, as the desktop's --screenshot): Chromium's
// own screenshots can stall while SwiftShader is busy.
async function canvasImage(page, file) {
  const before = (await readStatus(page)).captures || 0;
  await page.evaluate(() => Module.ccall('lightlab_web_capture', null, [], []));
  const s = await waitStatus(page, (st) => (st.captures || 0) > before || st.stopped, 30000);
  if (!((s.captures || 0) > before)) throw new Error(`no frame captured (status ${JSON.stringify(s)})`);
  const bytes = await page.evaluate(() => Array.from(Module.FS.readFile('/capture.png')));
  fs.writeFileSync(file, Buffer.from(bytes));
  return readPng(file);
}
function compareToReference(name, img, refFile, meanLimit, p99Limit) {
  const ref = readPng(refFile);
  const d = difference(img, ref);
  const ok = d.mean < meanLimit && d.p99 <= p99Limit;
  check(name, ok, `mean ${d.mean.toFixed(3)} (< ${meanLimit}), p99 ${d.p99} (<= ${p99Limit}), max ${d.max}`);
  if (!ok && d.diff) writePng(path.join(outDir, `${name}.diff.png`), d.diff);
  return d;
}

const W = 320, H = 240;
try {
  const only = process.env.LIGHTLAB_WEB_ONLY;  // one check's block, for debugging: render, grid, keys, probe, files, exercise, shadowmap, grade
  const run = (name) => !only || only === name;
  // (1) The canvas with panel=0 is `lightlab render --msaa 0` of the same
  // scene and size, in each shading mode.
  for (const shading of run('render') ? ['flat', 'gouraud', 'phong'] : []) {
    const { page, status, loadMs } = await openPage(`panel=0&size=${W}x${H}&shading=${shading}`, W, H);
    check(`loads-${shading}`, status.ready && !status.error, `status ${JSON.stringify(status)} in ${loadMs} ms`);
    const img = await canvasImage(page, path.join(outDir, `render-${shading}.png`));
    compareToReference(`render-${shading}`, img, path.join(refDir, `${shading}.png`), 1.0, 4);
    await page.close();
  }

  // (2) The grid view: nine cells, all different.
  if (run('grid')) {
    const { page } = await openPage(`panel=0&size=960x720&view=grid`, 960, 720);
    const img = await canvasImage(page, path.join(outDir, 'grid.png'));
    const cells = [];
    for (let r = 0; r < 3; r++)
      for (let c = 0; c < 3; c++) {
        // The middle half of each cell (labels and gaps left out).
        const x0 = Math.round((c + 0.25) * 320), y0 = Math.round((r + 0.25) * 240);
        cells.push(crop(img, x0, y0, 160, 120));
      }
    let least = Infinity;
    for (let i = 0; i < 9; i++) for (let j = i + 1; j < 9; j++) least = Math.min(least, difference(cells[i], cells[j]).mean);
    check('grid-nine-different-cells', least > 0.5, `least mean difference between two cells ${least.toFixed(3)} (> 0.5)`);
    await page.close();
  }

  // (3) Keys and the mouse, as on the desktop: 1 flat, 3 Phong, G the grid
  // (the same picture as view=grid), a drag orbits.
  if (run('keys')) {
    const grid = await openPage(`panel=0&size=${W}x${H}&view=grid`, W, H);
    const gridRef = await canvasImage(grid.page, path.join(outDir, 'grid-small.png'));
    await grid.page.close();
    const { page } = await openPage(`panel=0&size=${W}x${H}`, W, H);
    await page.focus('#canvas');
    await page.keyboard.press('1');
    await settle(page);
    compareToReference('key-1-flat', await canvasImage(page, path.join(outDir, 'key-1.png')), path.join(refDir, 'flat.png'), 1.0, 4);
    await page.keyboard.press('3');
    await settle(page);
    compareToReference('key-3-phong', await canvasImage(page, path.join(outDir, 'key-3.png')), path.join(refDir, 'phong.png'), 1.0, 4);
    await page.keyboard.press('g');
    await settle(page);
    const g = difference(await canvasImage(page, path.join(outDir, 'key-g.png')), gridRef);
    check('key-g-grid', g.mean < 1.0 && g.p99 <= 4, `against view=grid: mean ${g.mean.toFixed(3)} (< 1), p99 ${g.p99} (<= 4)`);
    await page.keyboard.press('g');
    await settle(page);
    const before = await canvasImage(page, path.join(outDir, 'before-drag.png'));
    await page.mouse.move(W / 2, H / 2);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(W / 2 + i * 8, H / 2);
    await page.mouse.up();
    await settle(page);
    const dragged = difference(before, await canvasImage(page, path.join(outDir, 'after-drag.png')));
    check('mouse-drag-orbits', dragged.mean > 2, `mean change ${dragged.mean.toFixed(2)} (> 2)`);
    await page.close();
  }

  // (4) A click on the sphere probes its pixel: the equation's numbers (in
  // the panel's probe window; the status carries the same numbers).
  if (run('probe')) {
    const { page } = await openPage(`size=900x600`, 900, 600);
    const before = await canvasImage(page, path.join(outDir, 'before-probe.png'));
    // As a hand does it: there, then down, then up, a frame apart.
    await page.mouse.move(480, 250);
    await settle(page, 1);
    await page.mouse.down();
    await settle(page, 1);
    await page.mouse.up();
    const st = await waitStatus(page, (s) => s.probe, 20000);
    await settle(page, 2);
    const p = st.probe;
    const shown = difference(before, await canvasImage(page, path.join(outDir, 'after-probe.png')));
    const agree = p && p.cpu.every((c, i) => Math.abs(c - p.gpu[i]) <= 2);
    check('probe-click-numbers', !!p && p.object === 1 && agree && p.lights.length >= 1 && p.ambient[0] > 0 && p.lit[0] > p.ambient[0],
          p ? `object ${p.object} (the sphere: 1), CPU ${p.cpu} GPU ${p.gpu}, ambient ${p.ambient.map((v) => v.toFixed(3))}, ` +
              `di ${p.lights[0] && p.lights[0].di.toFixed(3)}, lit ${p.lit.map((v) => v.toFixed(3))}` : 'no probe in the status');
    check('probe-window-shown', shown.mean > 0.5, `mean change ${shown.mean.toFixed(2)} (> 0.5: the probe window and the arrows)`);
    await page.close();
  }

  // (5) A model file through the file input appears; (7) a broken scene
  // file shows a message and the scene stays.
  if (run('files')) {
    const { page } = await openPage(`size=900x600`, 900, 600);
    const before = await canvasImage(page, path.join(outDir, 'before-upload.png'));
    const input = await page.$('#files');
    await input.uploadFile(path.join(root, 'tests/data/models/cube.obj'), path.join(root, 'tests/data/models/cube.mtl'));
    await settle(page, 4);
    const after = await canvasImage(page, path.join(outDir, 'after-upload.png'));
    const added = difference(before, after);
    const st = await readStatus(page);
    check('file-input-model-appears', added.mean > 0.5 && !st.error, `mean change ${added.mean.toFixed(2)} (> 0.5), error "${st.error}"`);
    await input.uploadFile(path.join(root, 'tests/web/data/broken-scene.json'));
    const broken = await waitStatus(page, (s) => s.error, 20000);
    await settle(page, 2);
    // The view above the message area (the panel's path box and the messages change).
    const view = (img) => crop(img, 400, 0, 500, 420);
    const kept = difference(view(after), view(await canvasImage(page, path.join(outDir, 'after-broken.png'))));
    check('broken-scene-message', /broken|expected|parse|syntax/i.test(broken.error || ''), `error "${broken.error}"`);
    // The panel shows the message (its pixels change); the view's stay.
    check('broken-scene-keeps-scene', kept.mean < 0.5, `mean change of the view ${kept.mean.toFixed(3)} (< 0.5)`);
    await page.close();
  }

  // (6) The exercise with its editor: the sheet's starting point fails its
  // steps; the correct shaders saved into the student's folder turn the
  // crosses into ticks, as a save does on the desktop.
  if (run('exercise')) {
    // The student's folder in the page (/persist/exercise), as a save from
    // the editor writes it and as the check reads it.
    const writeStudent = (pg, name, text) => pg.evaluate((n, t) => Module.FS.writeFile('/persist/exercise/' + n, t), name, text);
    const readStudent = (pg, name) =>
      pg.evaluate((n) => new TextDecoder().decode(Module.FS.readFile('/persist/exercise/' + n)), name);
    const { page, status } = await openPage(`exercise=1&size=1280x800`, 1280, 800);
    const first = await waitStatus(page, (s) => s.report || s.error, 60000);
    const failing = first.report ? first.report.steps.filter((st) => !st.passed).map((st) => st.id) : [];
    check('exercise-starts-with-crosses', !!first.report && failing.length > 0 && !status.error,
          first.report ? `failing at the start: ${failing.join(', ')}` : `no report (error "${first.error}")`);
    // The correct files saved into the student's folder, as the editor's
    // Ctrl+S saves them (typing them through ImGui from a script loses
    // keys: ImGui 1.86 reads keys once a frame, and puppeteer types '/',
    // '*', '-', '+' as keypad keys).
    for (const f of ['lights.vert', 'lights.frag']) {
      const text = fs.readFileSync(path.join(root, 'exercises/solutions/lights', f), 'utf8');
      await writeStudent(page, f, text);
    }
    // Every save is checked; the window may see the first file saved before
    // the second: the report where every step passes, or the last.
    const fixed = await waitStatus(page, (s) => s.report && s.report.passed, 60000);
    const ticks = fixed.report ? fixed.report.steps.filter((st) => st.passed).map((st) => st.id) : [];
    const turned = failing.filter((id) => ticks.includes(id));
    if (fixed.report) for (const st of fixed.report.steps) if (!st.passed) console.log(`  ${st.id}: ${st.message}`);
    // Every step, on SwiftShader too: four of them miss the CPU reference
    // by a few levels there (its 1/16-pixel vertex snapping at the meshes'
    // small triangles, its pow), and match the exercise's solution drawn by
    // the same WebGL (exercise/judge.hpp).
    check('exercise-save-turns-crosses-to-ticks', fixed.report && fixed.report.compile.ok && fixed.report.finished &&
          fixed.report.passed && turned.length === failing.length,
          `now passing: ${ticks.join(', ') || 'none'}${fixed.report && fixed.report.compile.ok ? '' : ' (did not compile: ' + JSON.stringify(fixed.report && fixed.report.compile.log) + ')'}`);
    // And back to a known mistake: the check still tells it from the
    // solution drawn by the same WebGL, and names it.
    const mistakeFrag = fs.readFileSync(path.join(root, 'tests/data/exercise/mistake_diffuse_without_clamp/lights.frag'), 'utf8');
    await writeStudent(page, 'lights.frag', mistakeFrag);
    const broken = await waitStatus(page, (s) => s.report && !s.report.passed, 60000);
    const diffuse = broken.report ? broken.report.steps.find((st) => st.id === 'diffuse') : null;
    check('exercise-mistake-still-a-cross', diffuse && !diffuse.passed && diffuse.mistakes.includes('diffuse_without_clamp'),
          diffuse ? `diffuse: ${diffuse.message}` : 'no report');
    // Through the editor itself, as a student does it: a click into the
    // fragment shader's field (the lower half of the editor, right of the
    // 380-point panel), Ctrl+A, the solution pasted (the page's paste
    // event, as Ctrl+V gives it), Ctrl+S: saved, checked, every step ticked again.
    // Keys are held over a few frames: ImGui 1.86 reads them once a frame.
    const solutionFrag = fs.readFileSync(path.join(root, 'exercises/solutions/lights/lights.frag'), 'utf8');
    await page.mouse.click(380 + (1280 - 380) / 2, 800 - 40);
    await settle(page, 2);
    const chord = async (key) => {
      await page.keyboard.down('Control');
      await page.keyboard.down(key);
      await settle(page, 2);
      await page.keyboard.up(key);
      await page.keyboard.up('Control');
      await settle(page, 2);
    };
    await chord('a');
    await page.evaluate((t) => {
      const data = new DataTransfer();
      data.setData('text/plain', t);
      document.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }));
    }, solutionFrag);
    await settle(page, 3);
    await chord('s');
    const pasted = await waitStatus(page, (s) => s.report && s.report.passed, 60000);
    const savedFrag = await readStudent(page, 'lights.frag');
    check('exercise-editor-paste-and-save', pasted.report && pasted.report.passed && savedFrag === solutionFrag,
          `after Ctrl+A, paste, Ctrl+S: ${pasted.report ? pasted.report.steps.filter((st) => st.passed).length : 0} of ${pasted.report ? pasted.report.steps.length : 0} steps pass, ` +
          `the saved lights.frag ${savedFrag === solutionFrag ? 'is' : 'is not'} the pasted text (${savedFrag.length} of ${solutionFrag.length} characters)`);
    // Every correct formulation of tests/data/exercise/ passes in the page
    // too: the sheet's written otherwise, and the course's own conventions
    // (no layout, vs_in_normal, vs_out_tex0, uniforms with initializers,
    // which GLSL ES has not: the page takes them out; #version 130, none),
    // a file saved with a byte-order mark. A directional-only shader's
    // point-light steps, and a point-only one's directional step, do not apply.
    for (const name of ['correct_max', 'correct_vec3', 'course_conventions', 'course_conventions_directional', 'solution_bom']) {
      // An empty file first: its report (not built) tells the next one
      // from the report before, which passed as well.
      await writeStudent(page, 'lights.frag', '');
      await waitStatus(page, (s) => s.report && s.report.compile && !s.report.compile.ok, 60000);
      for (const f of ['lights.vert', 'lights.frag']) {
        await writeStudent(page, f, fs.readFileSync(path.join(root, 'tests/data/exercise', name, f), 'utf8'));
        await settle(page, 2);
      }
      const done = await waitStatus(page, (s) => s.report && s.report.passed, 60000);
      const notPassed = done.report ? done.report.steps.filter((st) => st.state !== 'passed').map((st) => `${st.id}: ${st.state}`) : [];
      const allowed = done.report && done.report.steps.every((st) => st.state === 'passed' || st.state === 'not_applicable');
      check(`exercise-formulation-${name}`, done.report && done.report.passed && allowed,
            !done.report ? 'no report'
            : !done.report.compile.ok ? `did not build: ${JSON.stringify(done.report.compile.log.slice(0, 2))}`
            : `${done.report.passed ? 'passed' : 'failed'}; not ticked: ${notPassed.join(', ') || 'none'}`);
    }
    await writeStudent(page, 'lights.vert', fs.readFileSync(path.join(root, 'exercises/solutions/lights/lights.vert'), 'utf8'));
    // An endless loop saved: the page's check stops it (its loops are
    // guarded, exercise/loop_guard.hpp) and says so; the page goes on.
    const endlessFrag = fs.readFileSync(path.join(root, 'tests/data/exercise/endless_loop/lights.frag'), 'utf8');
    await writeStudent(page, 'lights.frag', endlessFrag);
    const stopped = await waitStatus(page, (s) => s.report && s.report.finished === false, 60000);
    const framesThen = (await readStatus(page)).frames;
    const goesOn = await settle(page, 3);
    check('exercise-endless-loop-stopped', stopped.report && stopped.report.finished === false &&
          /a loop ran over 4096 times/.test(stopped.report.steps[0].message) && goesOn.frames >= framesThen + 3,
          stopped.report ? `"${stopped.report.steps[0].message}", frames go on (${framesThen} -> ${goesOn.frames})` : 'no report');
    if (!(fixed.report && fixed.report.passed) || savedFrag !== solutionFrag) {
      for (const f of ['lights.vert', 'lights.frag']) {  // what the editor saved, for the failure
        const saved = await readStudent(page, f);
        fs.writeFileSync(path.join(outDir, 'exercise-' + f), saved);
      }
    }
    await page.close();
  }

  // The README's screenshot: the default page with its panel.
  if (!only) {
    const { page } = await openPage(`size=1280x720`, 1280, 720);
    await settle(page, 2);
    // Chromium's screenshot (the page as shown, file input included); a
    // stalled one is given up after 60 s: the README picture is not a check.
    await Promise.race([page.screenshot({ path: path.join(outDir, 'browser.png') }),
                        new Promise((r) => setTimeout(r, 60000))]);
    await page.close();
  }

  // (8) The shadow map window: the panel's "Shadow map" box (at its place
  // in the default page at 1280x720) opens it, and it shows the map drawn
  // into a colour image (WebGL2 reads no depth back: docs/web.md): near
  // and far parts of the scene in different greys, not an empty window.
  if (run('shadowmap')) {
    const { page } = await openPage(`size=1280x720`, 1280, 720);
    await settle(page, 2);
    const before = await canvasImage(page, path.join(outDir, 'shadowmap-before.png'));
    await page.mouse.click(229, 340);
    await settle(page, 3);
    await new Promise((r) => setTimeout(r, 700));  // the map is read twice a second
    await settle(page, 2);
    const after = await canvasImage(page, path.join(outDir, 'shadowmap-after.png'));
    // The pixels that changed, and the greys among them (r = g = b): the map.
    let changed = 0, lit = 0;
    const greys = new Set();
    for (let i = 0; i < after.data.length; i += 4) {
      const d = Math.abs(after.data[i] - before.data[i]) + Math.abs(after.data[i + 1] - before.data[i + 1]) +
                Math.abs(after.data[i + 2] - before.data[i + 2]);
      if (d === 0) continue;
      changed++;
      if (after.data[i] === after.data[i + 1] && after.data[i] === after.data[i + 2]) {
        greys.add(after.data[i]);
        if (after.data[i] > 80) lit++;  // the map's near parts: an empty window is dark grey at most
      }
    }
    const status = await readStatus(page);
    check('shadow-map-window-shows-the-map', changed > 20000 && greys.size > 16 && lit > 5000 && !status.error,
          `${changed} pixels changed, ${greys.size} grey levels among them (> 16: the map's depths), ` +
          `${lit} of them brighter than 80 (> 5000), error "${status.error || ''}"`);
    await page.close();
  }
  // (9) `lightlab grade`'s report.html, as a teacher opens it from the
  // disk: nothing fetched from the network, the class table there and
  // sortable, the failed step's three pictures shown, a student's name
  // that is markup shown as text (browser_tests.sh grades the class).
  const report = process.env.LIGHTLAB_GRADE_REPORT;
  if (run('grade') && report) {
    const page = await browser.newPage();
    const fetched = [];
    page.on('request', (r) => { if (!/^(file|data):/.test(r.url())) fetched.push(r.url()); });
    const dialogs = [];
    page.on('dialog', async (d) => { dialogs.push(d.message()); await d.dismiss(); });
    await page.goto('file://' + path.resolve(report), { waitUntil: 'load' });
    const names = () => page.$$eval('#class-table tbody tr', (rows) => rows.map((r) => r.dataset.name));
    const rows = await names();
    check('grade-report-table', rows.length === 4 && ['Alice', 'Bob', 'Carol'].every((n) => rows.includes(n)),
          `rows ${JSON.stringify(rows)}`);
    // The score's heading sorts: lowest first, then highest first.
    const scoreHeading = await page.$$('#class-table thead th');
    await scoreHeading[2].click();
    const up = await page.$$eval('#class-table tbody tr', (rs) => rs.map((r) => parseFloat(r.cells[2].dataset.value)));
    await scoreHeading[2].click();
    const down = await page.$$eval('#class-table tbody tr', (rs) => rs.map((r) => parseFloat(r.cells[2].dataset.value)));
    const sorted = (a, f) => a.every((v, i) => i === 0 || f(a[i - 1], v));
    check('grade-report-sorts', sorted(up, (a, b) => a <= b) && sorted(down, (a, b) => a >= b) && up[0] !== down[0],
          `by score up ${JSON.stringify(up)}, down ${JSON.stringify(down)}`);
    // Bob's failed step: three pictures, decoded.
    const bob = await page.$eval('#class-table tbody tr[data-name="Bob"] a', (a) => a.getAttribute('href'));
    const pictures = await page.$$eval(`${bob} img`, (imgs) => imgs.map((i) => [i.src.slice(0, 22), i.naturalWidth]));
    check('grade-report-pictures', pictures.length >= 3 && pictures.every(([src, w]) => src === 'data:image/png;base64,' && w > 0),
          `Bob's pictures ${JSON.stringify(pictures)}`);
    const text = await page.$eval('#class-table', (t) => t.innerText);
    const scripts = await page.$$eval('script', (s) => s.length);
    const handlers = await page.$$eval('[onerror]', (s) => s.length);
    check('grade-report-escapes', text.includes('Eve <img src=x onerror=alert(1)>') && scripts === 1 && handlers === 0 &&
          dialogs.length === 0,
          `markup name shown as text: ${text.includes('Eve <img')}, ${scripts} script element(s), ${handlers} onerror ` +
          `attribute(s), dialogs ${JSON.stringify(dialogs)}`);
    check('grade-report-offline', fetched.length === 0, `fetched ${JSON.stringify(fetched)}`);
    await page.close();
  }
} catch (e) {
  check('run', false, e.stack || String(e));
} finally {
  await browser.close();
  server.close();
}
fs.writeFileSync(path.join(outDir, 'results.json'), JSON.stringify(results, null, 1));
console.log(failures ? `${failures} browser check(s) failed (images in ${outDir})` : 'all browser checks passed');
process.exit(failures ? 1 : 0);
