// LightLab's browser tests (docs/web.md, docs/testing.md): Debian's Chromium,
// headless, with WebGL2 on SwiftShader (the CPU), opens the web build served
// from build-web/ and checks what the desktop's tests check of the window.
//   node tests/web/run.mjs WEB_DIR REF_DIR OUT_DIR
// REF_DIR holds the native program's images (tests/web/browser_tests.sh
// makes them with `lightlab render --msaa 0`); failures write the page's
// image and a difference image to OUT_DIR. Exit 0 when every check passes.
import http from 'node:http';
import { spawn, execFileSync } from 'node:child_process';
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
// Under /no-data/, the same files without index.data: a page whose
// download failed (nowebgl's checks).
const server = http.createServer((req, res) => {
  let name = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  if (name.startsWith('/no-data/')) {
    name = name.slice('/no-data'.length);
    if (name === '/index.data') { res.writeHead(404).end(); return; }
  }
  const file = path.join(path.resolve(webDir), name);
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
async function openPage(query, width, height, at = base) {
  const page = await browser.newPage();
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  const errors = [];
  page.on('pageerror', (e) => { errors.push(e.message); console.log('pageerror', e.message); });
  const t0 = Date.now();
  await page.goto(`${at}?${query}`);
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
  const only = process.env.LIGHTLAB_WEB_ONLY;  // one check's block, for debugging: render, grid, keys, probe, files, exercise, shadowmap, grade, course, nowebgl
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
    // The canvas 1280x520 (the checklist and the three views), the page's
    // editor under it.
    const { page, status } = await openPage(`exercise=1&size=1280x520`, 1280, 860);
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
    // Through the page's editor, as a student does it: a click into the
    // fragment shader, Ctrl+A, the solution pasted (a paste event, as
    // Ctrl+V gives it from the system's clipboard), Ctrl+S: saved,
    // checked, every step ticked again.
    const solutionFrag = fs.readFileSync(path.join(root, 'exercises/solutions/lights/lights.frag'), 'utf8');
    const fragEditor = '#editor .editor-pane[data-file="lights.frag"] .cm-content';
    const chord = async (key, ...held) => {
      for (const k of held) await page.keyboard.down(k);
      await page.keyboard.press(key);
      for (const k of held.reverse()) await page.keyboard.up(k);
    };
    // Everything in the fragment shader replaced by `text`, pasted, then saved.
    const pasteAndSave = async (text) => {
      await page.click(fragEditor);
      await chord('a', 'Control');
      await page.$eval(fragEditor, (e, t) => {
        const data = new DataTransfer();
        data.setData('text/plain', t);
        e.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }));
      }, text);
      await chord('s', 'Control');
    };
    await pasteAndSave(solutionFrag);
    const pasted = await waitStatus(page, (s) => s.report && s.report.passed, 60000);
    const savedFrag = await readStudent(page, 'lights.frag');
    check('exercise-editor-paste-and-save', pasted.report && pasted.report.passed && savedFrag === solutionFrag,
          `after Ctrl+A, paste, Ctrl+S: ${pasted.report ? pasted.report.steps.filter((st) => st.passed).length : 0} of ${pasted.report ? pasted.report.steps.length : 0} steps pass, ` +
          `the saved lights.frag ${savedFrag === solutionFrag ? 'is' : 'is not'} the pasted text (${savedFrag.length} of ${solutionFrag.length} characters)`);
    // docs/web/exercise-editor.png: the exercise page, every step ticked
    // (not a check; a stalled screenshot is given up after 60 s).
    if (!only || only === 'exercise')
      await Promise.race([page.screenshot({ path: path.join(outDir, 'exercise-editor.png') }),
                          new Promise((r) => setTimeout(r, 60000))]);
    // Typed key by key, as a person types: the main keyboard's / * - + =
    // (puppeteer sends some as keypad keys), the numeric keypad's
    // operators, AltGr's characters as Windows sends them (Ctrl and Alt
    // held: { } [ ] \ | & on a Hungarian keyboard), letters beyond ASCII;
    // then Ctrl+S saves exactly that text. Undo (Ctrl+Z), redo (Ctrl+Y) and
    // search (Ctrl+F) work.
    const editorText = () => page.evaluate(() => LightLabPage.editor().texts()['lights.frag']);
    await page.click(fragEditor);
    await chord('a', 'Control');
    await page.keyboard.press('Delete');
    const typed = 'float a = 1.0 / 2.0 * 3.0 - 4.0 + 5.0; int b = 7 % 3;';
    await page.keyboard.type(typed);
    for (const k of ['NumpadDivide', 'NumpadMultiply', 'NumpadSubtract', 'NumpadAdd']) await page.keyboard.press(k);
    await page.keyboard.down('Control');
    await page.keyboard.down('Alt');
    const altGr = '{}[]\\|&@#<>~^$';
    for (const c of altGr) await page.keyboard.press(c);
    await page.keyboard.up('Alt');
    await page.keyboard.up('Control');
    await page.keyboard.type(' // ő ű é');
    const expected = typed + '/*-+' + altGr + ' // ő ű é';
    const inEditor = await editorText();
    await chord('s', 'Control');
    const savedTyped = await waitStatus(page, (s) => s.report && !s.report.compile.ok, 60000);
    const typedFile = await readStudent(page, 'lights.frag');
    check('editor-typed-text-arrives', inEditor === expected && typedFile === expected && !!savedTyped.report,
          `editor ${JSON.stringify(inEditor)}, saved ${JSON.stringify(typedFile)}, expected ${JSON.stringify(expected)}`);
    await chord('z', 'Control');
    const undone = await editorText();
    await chord('y', 'Control');
    const redone = await editorText();
    await chord('f', 'Control');
    const search = await page.$('#editor .editor-pane[data-file="lights.frag"] .cm-search');
    await page.keyboard.press('Escape');
    check('editor-undo-redo-search', undone !== expected && redone === expected && !!search,
          `after Ctrl+Z ${JSON.stringify(undone.slice(-20))}, after Ctrl+Y ${redone === expected ? 'the typed text' : JSON.stringify(redone)}, ` +
          `Ctrl+F ${search ? 'opens' : 'does not open'} the search panel`);
    // A compile error: its line is marked, with the message as its title,
    // and the message listed under the file. The solution with line 30
    // (in main) broken, pasted and saved.
    const brokenLines = solutionFrag.split('\n');
    brokenLines[29] = '\tfloat di = ;';
    const brokenFrag = brokenLines.join('\n');
    await pasteAndSave(brokenFrag);
    const failed = await waitStatus(page, (s) => s.report && !s.report.compile.ok &&
      s.report.compile.log.some((m) => m.file === 'lights.frag' && m.line === 30), 60000);
    await settle(page, 2);
    const marks = await page.$$eval('#editor .editor-pane[data-file="lights.frag"] .cm-line', (lines) =>
      lines.map((l, i) => [i + 1, l.classList.contains('cm-error-line'), l.title]).filter((x) => x[1]));
    const listed = await page.$$eval('#editor .editor-pane[data-file="lights.frag"] .editor-messages li', (li) => li.map((l) => l.textContent));
    const log = failed.report ? failed.report.compile.log : [];
    check('editor-compile-error-line-marked', marks.length >= 1 && marks[0][0] === 30 && marks[0][2].length > 0 &&
          listed.some((t) => t.startsWith('30: ')),
          `marked lines ${JSON.stringify(marks)}, listed ${JSON.stringify(listed)}, log ${JSON.stringify(log.slice(0, 2))}`);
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
    // Typed and not saved, then the page reloaded (the browser asks
    // first; accepted): the unsaved text is in the editor again, marked
    // unsaved, and the file on disk is as it was.
    const vertEditor = '#editor .editor-pane[data-file="lights.vert"]';
    const vertOnDisk = await readStudent(page, 'lights.vert');
    await page.click(`${vertEditor} .cm-content`);
    await chord('End', 'Control');
    await page.keyboard.type('// not saved yet');
    const unsaved = await page.evaluate(() => LightLabPage.editor().texts()['lights.vert']);
    const asked = [];
    page.on('dialog', async (d) => { asked.push(d.type()); await d.accept(); });
    await page.reload();
    await waitStatus(page, (s) => s.report || s.error, 60000);
    const restored = await page.evaluate(() => LightLabPage.editor().texts()['lights.vert']);
    const marked = await page.$eval(`${vertEditor} header`, (h) => h.classList.contains('modified'));
    const diskAfter = await readStudent(page, 'lights.vert');
    check('editor-unsaved-text-survives-a-reload', restored === unsaved && unsaved.endsWith('// not saved yet') && marked &&
          diskAfter === vertOnDisk && asked.includes('beforeunload'),
          `after the reload the editor ${restored === unsaved ? 'holds' : 'lost'} the unsaved text, marked unsaved: ${marked}, ` +
          `the file ${diskAfter === vertOnDisk ? 'unchanged' : 'changed'}, the browser asked: ${JSON.stringify(asked)}`);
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
  // (10) The course's folder as a teacher hosts it: `make web-dist`'s
  // output (browser_tests.sh makes it) served by `python3 -m http.server`.
  // course.html's links open the course's scene and exercise, fetched
  // over HTTP with the files they name; the scene is `lightlab render
  // --msaa 0` of the same files; a missing or broken file says so, naming
  // its URL, and the default scene is drawn; the exercise's hand-in
  // (Download / Open my shaders, the checklist) works as a student uses it.
  const dist = process.env.LIGHTLAB_WEB_DIST;
  if (run('course') && dist) {
    fs.writeFileSync(path.join(dist, 'course/broken.json'), '{"objects": [{"shape": "sphere", "radius": -1}]}\n');
    const port = await new Promise((ok) => { const s = http.createServer(); s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => ok(p)); }); });
    const python = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', dist], { stdio: 'ignore' });
    const site = `http://127.0.0.1:${port}`;
    try {
      for (let i = 0; i < 100; i++) {  // the server is up
        try { if ((await fetch(`${site}/course.html`)).ok) break; } catch { /* not yet */ }
        await new Promise((r) => setTimeout(r, 100));
      }
      // course.html, its first link followed as a person does.
      const index = await browser.newPage();
      await index.setViewport({ width: 900, height: 600, deviceScaleFactor: 1 });
      await index.goto(`${site}/course.html`);
      const links = await index.$$eval('a', (as) => as.map((a) => a.getAttribute('href')));
      check('course-index-links', links.includes('index.html?scene=course/week8/scene.json') &&
            links.includes('index.html?exercise=course/week8/exercise.json'), `links ${JSON.stringify(links)}`);
      await Promise.all([index.waitForNavigation(), index.click('#scene')]);
      const followed = await waitStatus(index, (s) => s.frames >= 2 || s.error, 90000);
      const statusShown = await index.$eval('#status', (e) => getComputedStyle(e).display !== 'none');
      const shownText = await index.evaluate(() => document.body.innerText);
      check('course-link-opens-the-scene', followed.ready && !followed.error && !statusShown && !shownText.includes('{"'),
            `status ${JSON.stringify({ ready: followed.ready, error: followed.error })}, status element ${statusShown ? 'shown' : 'hidden'}`);
      await index.close();
      // The scene, pixel for pixel the native program's.
      const scene = await openPage(`scene=course/week8/scene.json&panel=0&size=${W}x${H}`, W, H, `${site}/index.html`);
      check('course-scene-loads', scene.status.ready && !scene.status.error, `status error "${scene.status.error}"`);
      compareToReference('course-scene', await canvasImage(scene.page, path.join(outDir, 'course-scene.png')),
                         path.join(refDir, 'course-scene.png'), 1.0, 4);
      await scene.page.close();
      // A scene packed into index.data still opens by its path, not fetched.
      const packed = await openPage(`scene=scenes/default.json&panel=0&size=${W}x${H}`, W, H, `${site}/index.html`);
      check('course-packed-scene-still-opens', packed.status.ready && !packed.status.error, `status error "${packed.status.error}"`);
      compareToReference('course-packed-scene', await canvasImage(packed.page, path.join(outDir, 'course-packed.png')),
                         path.join(refDir, 'phong.png'), 1.0, 4);
      await packed.page.close();
      // A missing file and a broken one: the message names the URL; the default scene is drawn.
      for (const [name, file, pattern] of [['missing', 'course/nope.json', /: cannot be downloaded \(HTTP 404/],
                                           ['broken', 'course/broken.json', /: objects\[0\]/]]) {
        const bad = await openPage(`scene=${file}&panel=0&size=${W}x${H}`, W, H, `${site}/index.html`);
        const st = await waitStatus(bad.page, (s) => s.error && s.frames >= 2, 30000);
        const notice = await bad.page.$eval('#notice', (e) => (e.hidden ? '' : e.querySelector('span').textContent));
        const url = `${site}/${file}`;
        check(`course-${name}-file-message`, (st.error || '').startsWith(url + ':') && pattern.test(st.error) && notice === st.error,
              `status error "${st.error}", notice "${notice}"`);
        // The default scene, above the window's message (its lower third).
        const top = (img) => crop(img, 0, 0, W, 150);
        const drawn = top(await canvasImage(bad.page, path.join(outDir, `course-${name}.png`)));
        const d = difference(drawn, top(readPng(path.join(refDir, 'phong.png'))));
        check(`course-${name}-file-default-scene`, d.mean < 1.0 && d.p99 <= 4, `above the message: mean ${d.mean.toFixed(3)} (< 1), p99 ${d.p99} (<= 4)`);
        await bad.page.close();
      }
      // The exercise: the course's own (its name, its folder in the page).
      const ex = await openPage('exercise=course/week8/exercise.json&size=1280x520', 1280, 860, `${site}/index.html`);
      const first = await waitStatus(ex.page, (s) => s.report || s.error, 90000);
      const info = await ex.page.evaluate(() => LightLabPage.exercise());
      check('course-exercise-opens', !!info && info.name === 'week8_lights' && info.dir.startsWith('/persist/course/') &&
            !!first.report && !first.report.passed && !first.error,
            `exercise ${JSON.stringify(info)}, ${first.report ? first.report.steps.filter((st) => st.passed).length + ' steps pass' : 'no report'}, error "${first.error}"`);
      // Open my shaders: the student's own files, checked at once.
      const opener = await ex.page.$('#open-shaders');
      await opener.uploadFile(path.join(root, 'exercises/solutions/lights/lights.vert'), path.join(root, 'exercises/solutions/lights/lights.frag'));
      const opened = await waitStatus(ex.page, (s) => s.report && s.report.passed, 90000);
      check('course-open-my-shaders-checked', opened.report && opened.report.passed,
            opened.report ? `${opened.report.steps.filter((st) => st.passed).length} of ${opened.report.steps.length} steps pass` : 'no report');
      // Download my shaders: the saved files, byte for byte (CRLF and
      // UTF-8 kept), in one zip named for the exercise.
      const downloads = path.join(outDir, 'course-downloads');
      fs.rmSync(downloads, { recursive: true, force: true });
      fs.mkdirSync(downloads, { recursive: true });
      const cdp = await ex.page.createCDPSession();
      await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
      const solutionFrag = fs.readFileSync(path.join(root, 'exercises/solutions/lights/lights.frag'), 'utf8');
      const saved = solutionFrag.replace(/\n/g, '\r\n') + '// a hallgató megjegyzése: ő, ű\r\n';
      await ex.page.evaluate((dir, t) => Module.FS.writeFile(dir + '/lights.frag', t), info.dir, saved);
      await waitStatus(ex.page, (s) => s.report && s.report.passed, 90000);
      await settle(ex.page, 3);
      const waitFile = async (name) => {
        const file = path.join(downloads, name);
        for (let i = 0; i < 200 && !fs.existsSync(file); i++) await new Promise((r) => setTimeout(r, 100));
        return fs.existsSync(file) ? file : null;
      };
      await ex.page.click('#download-shaders');
      const zipFile = await waitFile('week8_lights.zip');
      let same = false, detail = 'no week8_lights.zip downloaded';
      if (zipFile) {
        const unpacked = path.join(downloads, 'unzipped');
        execFileSync('python3', ['-m', 'zipfile', '-e', zipFile, unpacked]);  // also checks each file's CRC
        const inPage = await ex.page.evaluate((dir) => ['lights.vert', 'lights.frag'].map((n) => Array.from(Module.FS.readFile(dir + '/' + n))), info.dir);
        const got = ['lights.vert', 'lights.frag'].map((n) => fs.readFileSync(path.join(unpacked, n)));
        same = got.every((b, i) => Buffer.compare(b, Buffer.from(inPage[i])) === 0) && got[1].toString('utf8') === saved;
        detail = `the zip's lights.vert and lights.frag ${same ? 'equal' : 'differ from'} the saved files (${got.map((b) => b.length)} bytes)`;
      }
      check('course-download-my-shaders', same, detail);
      // The checklist: the same JSON as the page's report (lightlab check --json's).
      await ex.page.click('#checklist');
      const listFile = await waitFile('week8_lights-checklist.json');
      const report = (await readStatus(ex.page)).report;
      const list = listFile ? JSON.parse(fs.readFileSync(listFile, 'utf8')) : null;
      check('course-checklist-download', !!list && JSON.stringify(list) === JSON.stringify(report) && list.steps.length === 10,
            list ? `${list.steps.length} steps, ${JSON.stringify(list) === JSON.stringify(report) ? 'equal to' : 'not'} the page's report` : 'no checklist downloaded');
      await ex.page.close();
      // A missing exercise: its message, and the lab's own exercise.
      const noEx = await openPage('exercise=course/week9/exercise.json&size=1280x520', 1280, 860, `${site}/index.html`);
      const noExSt = await waitStatus(noEx.page, (s) => s.report || (s.error && s.frames > 2), 90000);
      const noExInfo = await noEx.page.evaluate(() => LightLabPage.exercise());
      const noExNotice = await noEx.page.$eval('#notice', (e) => (e.hidden ? '' : e.querySelector('span').textContent));
      check('course-missing-exercise-message', noExNotice.startsWith(`${site}/course/week9/exercise.json: cannot be downloaded (HTTP 404`) &&
            !!noExInfo && noExInfo.name === 'lights', `notice "${noExNotice}", exercise ${JSON.stringify(noExInfo)}`);
      await noEx.page.close();
    } finally {
      python.kill();
    }
  }

  // (11) Without WebGL2 (Chromium with its GPU and software rasterizer
  // off), and without the page's data: words a person reads, in the
  // page's language, with no JSON shown.
  if (run('nowebgl')) {
    const bare = await puppeteer.launch({
      executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, protocolTimeout: 90000,
      args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-software-rasterizer', '--disable-dev-shm-usage',
             '--disable-background-networking', '--disable-component-update', '--no-first-run'],
    });
    try {
      const cases = [['no-webgl2-en', bare, `${base}?language=en`, 'LightLab needs WebGL2'],
                     ['no-webgl2-hu', bare, `${base}?language=hu`, 'A LightLabhoz WebGL2 kell'],
                     ['no-data-en', browser, base.replace('/index.html', '/no-data/index.html'), 'The page’s files could not be downloaded'],
                     ['no-data-hu', browser, base.replace('/index.html', '/no-data/index.html') + '?language=hu', 'Az oldal fájljai nem töltődtek le']];
      for (const [name, b, url, title] of cases) {
        const pg = await b.newPage();
        await pg.goto(url);
        let h1 = '';
        try {
          await pg.waitForSelector('#fatal:not([hidden])', { timeout: 60000 });
          h1 = await pg.$eval('#fatal h1', (e) => e.textContent);
        } catch { /* not shown: the check says so */ }
        const shown = await pg.evaluate(() => document.body.innerText);
        const canvasShown = await pg.$eval('#canvas', (e) => !e.hidden);
        check(name, h1.startsWith(title) && !shown.includes('{"') && !canvasShown,
              `heading "${h1}", JSON shown: ${shown.includes('{"')}, canvas shown: ${canvasShown}`);
        await pg.close();
      }
    } finally {
      await bare.close();
    }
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
