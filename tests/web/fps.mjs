// The web build's frame rate and page load, for `make bench` (bench/run.sh,
// docs/performance.md): headless Chromium with SwiftShader (WebGL2 on the
// CPU, as llvmpipe is for the native program) opens the default scene at
// 1280x720 without the panel, and prints one JSON line: the time from the
// navigation to the first drawn frame, frames a second over SECONDS, and
// the bytes the page downloads (raw and gzip -9).
//   [WEB_GL_ARGS=...] node tests/web/fps.mjs WEB_DIR [SECONDS] [QUERY] [--threejs]
// WEB_GL_ARGS: Chromium's WebGL back end, by default SwiftShader
// ('--use-angle=swiftshader --enable-unsafe-swiftshader'); '--use-angle=gl-egl'
// runs WebGL through ANGLE on Mesa's llvmpipe, the native program's renderer.
// QUERY: more of the page's parameters (docs/web.md), e.g. shading=flat.
// --threejs: instead of LightLab's page, three.js r170 drawing the same
// scene (bench/threejs/: MeshPhongMaterial, the same lights, camera,
// meshes and textures, a 2048 PCF-soft shadow map), measured the same way:
// the peer's frame rate on the same rasterizer, in the same browser.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import puppeteer from 'puppeteer-core';

const webDir = path.resolve(process.argv[2] || 'build-web');
const seconds = Number(process.argv[3] || 10);
const threejs = process.argv.includes('--threejs');
const extraQuery = process.argv[4] && process.argv[4] !== '--threejs' ? '&' + process.argv[4] : '';
const repo = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
// The three.js page's files: the page, the npm package, the scene's textures.
const roots = threejs ? [['/three/', path.join(repo, 'tests/web/node_modules/three')], ['/assets/', path.join(repo, 'assets')],
                         ['/', path.join(repo, 'bench/threejs')]]
                      : [['/', webDir]];
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.png': 'image/png' };
const server = http.createServer((req, res) => {
  const name = new URL(req.url, 'http://x').pathname;
  const [prefix, dir] = roots.find(([p]) => name.startsWith(p));
  const file = path.join(dir, name.slice(prefix.length));
  if (!file.startsWith(dir) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) { res.writeHead(404).end(); return; }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, protocolTimeout: 90000,
  args: ['--headless=new', '--no-sandbox', ...(process.env.WEB_GL_ARGS || '--use-angle=swiftshader --enable-unsafe-swiftshader').split(' '),
         '--disable-dev-shm-usage', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
const page = await browser.newPage();
await page.setViewport({ width: 1280, height: 720 });
const status = threejs
  ? () => page.evaluate(() => window.lightlabBench || {})
  : () => page.$eval('#status', (e) => { try { return JSON.parse(e.textContent); } catch { return {}; } });
const errors = [];
page.on('pageerror', (e) => errors.push(e.message));
const t0 = Date.now();
await page.goto(`http://127.0.0.1:${server.address().port}/index.html${threejs ? '' : '?panel=0&size=1280x720' + extraQuery}`);
let s;
while (!(s = await status()).ready && !s.error && Date.now() - t0 < 60000) await new Promise((r) => setTimeout(r, 10));
const firstFrameMs = Date.now() - t0;
const f0 = (await status()).frames, c0 = Date.now();
await new Promise((r) => setTimeout(r, seconds * 1000));
const f1 = (await status()).frames, c1 = Date.now();
// The rasterizer under the browser's WebGL (the status's renderer is the
// masked "WebKit WebGL"): SwiftShader, or Mesa's llvmpipe through ANGLE.
const unmasked = await page.evaluate(() => {
  const gl = document.createElement('canvas').getContext('webgl2');
  const ext = gl && gl.getExtension('WEBGL_debug_renderer_info');
  return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : '';
});
await browser.close();
server.close();
let raw = 0, gz = 0;
for (const f of threejs ? [] : ['index.html', 'index.js', 'index.wasm', 'index.data', 'page.js', 'editor.js']) {
  const bytes = fs.readFileSync(path.join(webDir, f));
  raw += bytes.length;
  gz += zlib.gzipSync(bytes, { level: 9 }).length;
}
console.log(JSON.stringify({ first_frame_ms: firstFrameMs, fps: (f1 - f0) / ((c1 - c0) / 1000), frames: f1 - f0,
                             bytes: raw, bytes_gzip: gz, renderer: unmasked || s.renderer,
                             error: s.error || errors.join('; ') || (s.ready ? '' : 'never drew a frame') }));
