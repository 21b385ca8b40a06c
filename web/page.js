// The page around the program (web/shell.html loads it before index.js;
// docs/web.md): what a person reads when something is missing (no WebGL2,
// a download that failed), the course's own files fetched for ?scene=URL
// and ?exercise=URL, and the exercise's editor (web/editor/editor.js) and
// hand-in (Download / Open my shaders, the checklist as JSON). The program
// reads the page's query through LightLabPage.query(), which names the
// fetched copies.
'use strict';
var LightLabPage = (function () {
  var params = new URLSearchParams(location.search);
  var asked = (params.get('language') || '').toLowerCase();
  var lang = asked === 'hu' || asked === 'en' ? asked
    : ((navigator.language || 'en').toLowerCase().indexOf('hu') === 0 ? 'hu' : 'en');

  // Every sentence of the page in both of the program's languages.
  var text = {
    en: {
      noWebGL2: 'LightLab needs WebGL2, which this browser does not give the page now.',
      noWebGL2Fix: 'Turn on hardware acceleration, then reload this page: in Chrome and Edge, Settings › System › ' +
        '“Use graphics acceleration when available”; in Firefox, Settings › General › Performance ' +
        '(“Use recommended performance settings”). LightLab works in current Chrome, Edge, Firefox and Safari 15 or newer.',
      downloadFailed: 'The page’s files could not be downloaded.',
      downloadFix: 'Check the network connection and reload the page. If it happens again, tell your teacher which file failed:',
      startFailed: 'LightLab could not start.',
      startFix: 'Reload the page. If it happens again, tell your teacher what it said:',
      loading: 'Loading LightLab…',
      courseFiles: 'The course’s files',
      download: 'Download my shaders',
      open: 'Open my shaders…',
      checklist: 'Checklist (JSON)',
      close: 'Close',
      openWhich: 'choose the vertex shader (.vert) and the fragment shader (.frag)',
      opened: 'opened',
      saved: 'saved',
      notSaved: 'not saved',
      noReport: 'the shaders have not been checked yet',
    },
    hu: {
      noWebGL2: 'A LightLabhoz WebGL2 kell, ezt a böngésző most nem adja meg az oldalnak.',
      noWebGL2Fix: 'Kapcsold be a hardveres gyorsítást, majd töltsd újra az oldalt: Chrome-ban és Edge-ben Beállítások › ' +
        'Rendszer › „Grafikus gyorsítás használata, ha rendelkezésre áll”; Firefoxban Beállítások › Általános › ' +
        'Teljesítmény („Ajánlott teljesítménybeállítások használata”). A LightLab a Chrome, az Edge és a Firefox mai ' +
        'változatában, valamint a Safari 15-ös és újabb változataiban működik.',
      downloadFailed: 'Az oldal fájljai nem töltődtek le.',
      downloadFix: 'Ellenőrizd a hálózati kapcsolatot, és töltsd újra az oldalt. Ha újra előfordul, mondd meg a tanárodnak, melyik fájl nem jött le:',
      startFailed: 'A LightLab nem tudott elindulni.',
      startFix: 'Töltsd újra az oldalt. Ha újra előfordul, mondd meg a tanárodnak, mit írt:',
      loading: 'A LightLab betöltése…',
      courseFiles: 'A kurzus fájljai',
      download: 'Shadereim letöltése',
      open: 'Shadereim megnyitása…',
      checklist: 'Ellenőrzőlista (JSON)',
      close: 'Bezárás',
      openWhich: 'válaszd ki a vertex shadert (.vert) és a fragment shadert (.frag)',
      opened: 'megnyitva',
      saved: 'elmentve',
      notSaved: 'nincs elmentve',
      noReport: 'a shaderek még nincsenek ellenőrizve',
    },
  }[lang];

  function el(id) { return document.getElementById(id); }

  // --- What a person reads: a page-wide message, a line's notice, progress ---
  var fatalShown = false;
  function fatal(title, fix, detail) {
    if (fatalShown) return;
    fatalShown = true;
    var box = el('fatal');
    box.querySelector('h1').textContent = title;
    box.querySelector('p').textContent = fix;
    box.querySelector('code').textContent = detail || '';
    box.hidden = false;
    el('canvas').hidden = true;
    el('bar').hidden = true;
    progress(null);
  }
  // The program's own start failed (web_main.cpp): a missing OpenGL
  // context is WebGL2 missing; anything else is said as it is.
  function startFailed(message) {
    if (/OpenGL context|WebGL/i.test(message)) fatal(text.noWebGL2, text.noWebGL2Fix, message);
    else fatal(text.startFailed, text.startFix, message);
  }
  function notice(message) {
    var box = el('notice');
    box.querySelector('span').textContent = message;
    box.hidden = false;
  }
  // done of total (bytes or files), or null: hidden.
  function progress(label, done, total) {
    var box = el('progress');
    if (label === null) { box.hidden = true; return; }
    box.hidden = false;
    box.querySelector('span').textContent = label;
    box.querySelector('progress').max = total || 1;
    box.querySelector('progress').value = done || 0;
  }
  // The status for scripts (hidden; docs/web.md), when the program cannot write it.
  function statusError(message) {
    el('status').textContent = JSON.stringify({ ready: false, frames: 0, error: message, stopped: true, exit_code: 2 });
  }

  var webgl2 = !!document.createElement('canvas').getContext('webgl2');

  // --- The course's files: fetched into /course/HOST/PATH of the page's file
  // system, so that the paths inside them, relative to them, still hold ---
  var kMaxFiles = 256, kMaxBytes = 256 * 1024 * 1024;
  // (Messages name them by their URL again: page_public_text in
  // src/platform/page_services_web.cpp.)
  function localPath(url) {
    var u = new URL(url);
    return '/course/' + u.host + decodeURIComponent(u.pathname);
  }
  function relative(ref, base) {
    if (!ref || /^data:/i.test(ref)) return null;
    return new URL(ref.replace(/\\/g, '/'), base).href;
  }
  var imageKeys = ['texture', 'diffuse_map', 'specular_map', 'emission_map', 'normal_map'];
  function sceneRefs(scene, base) {
    var refs = [];
    (scene && Array.isArray(scene.objects) ? scene.objects : []).forEach(function (o) {
      if (!o || typeof o !== 'object') return;
      if (typeof o.mesh === 'string') refs.push(relative(o.mesh, base));
      var m = o.material;
      if (m && typeof m === 'object') imageKeys.forEach(function (k) { if (typeof m[k] === 'string') refs.push(relative(m[k], base)); });
    });
    return refs;
  }
  // What a downloaded file names, as URLs: a scene's meshes and textures, an
  // exercise's scenes' and its solution, an OBJ's MTL files, an MTL's
  // images, a glTF's buffers and images. Unknown kinds name nothing.
  function references(url, bytes, kind) {
    var ext = new URL(url).pathname.toLowerCase().replace(/^.*(\.[^./]*)$/, '$1');
    var textOf = function () { return new TextDecoder().decode(bytes); };
    try {
      if (kind === 'scene') return sceneRefs(JSON.parse(textOf().replace(/^\uFEFF/, '')), url);
      if (kind === 'exercise') {
        var ex = JSON.parse(textOf().replace(/^\uFEFF/, ''));
        var refs = [];
        if (ex.scenes && typeof ex.scenes === 'object')
          Object.keys(ex.scenes).forEach(function (k) { refs = refs.concat(sceneRefs(ex.scenes[k] && ex.scenes[k].scene, url)); });
        if (typeof ex.solution === 'string' && ex.files && typeof ex.files === 'object') {
          var dir = relative(ex.solution.replace(/\/?$/, '/'), url);
          ['vertex', 'fragment'].forEach(function (f) { if (typeof ex.files[f] === 'string') refs.push(relative(ex.files[f], dir)); });
        }
        return refs;
      }
      if (ext === '.obj' || ext === '.mtl') {
        var found = [];
        textOf().split(/\r?\n/).forEach(function (line) {
          var t = line.trim().split(/\s+/);
          var key = t[0].toLowerCase();
          if (ext === '.obj' && key === 'mtllib') t.slice(1).forEach(function (n) { found.push(relative(n, url)); });
          else if (ext === '.mtl' && t.length > 1 && /^(map_|bump$|disp$|decal$|norm$|refl$)/.test(key)) found.push(relative(t[t.length - 1], url));
        });
        return found;
      }
      if (ext === '.gltf' || ext === '.glb') {
        var json;
        if (ext === '.glb') {
          var view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
          if (bytes.byteLength < 20 || view.getUint32(0, true) !== 0x46546C67) return [];
          json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + view.getUint32(12, true))));
        } else {
          json = JSON.parse(textOf());
        }
        return [].concat(json.buffers || [], json.images || []).map(function (b) { return b && typeof b.uri === 'string' ? relative(decodeURIComponent(b.uri), url) : null; });
      }
    } catch (e) {
      return [];  // not what its name says: the program's loader names the problem
    }
    return [];
  }
  function describe(e) {
    return e && e.httpStatus ? 'cannot be downloaded (HTTP ' + e.httpStatus + ')'
      : 'cannot be downloaded (the server is unreachable, or refuses this page: another site’s files need CORS)';
  }
  async function fetchBytes(url) {
    var response;
    try { response = await fetch(url, { cache: 'no-cache' }); } catch (e) { throw { url: url, message: describe(null) }; }
    if (!response.ok) throw { url: url, message: describe({ httpStatus: response.status + (response.statusText ? ' ' + response.statusText : '') }) };
    return new Uint8Array(await response.arrayBuffer());
  }
  function writeFile(path, bytes) {
    var parts = path.split('/').filter(Boolean), dir = '';
    for (var i = 0; i < parts.length - 1; i++) {
      dir += '/' + parts[i];
      try { Module.FS.mkdir(dir); } catch (e) { /* there */ }
    }
    Module.FS.writeFile(path, bytes);
  }
  // The file at `url` and every file it names, breadth first; one
  // progress bar over the files. Resolves to the main file's local path.
  async function fetchCourse(url, kind) {
    var queue = [{ url: url, kind: kind }], seen = {}, done = 0, bytes = 0;
    seen[url] = true;
    while (queue.length) {
      var item = queue.shift();
      progress(text.courseFiles + ': ' + new URL(item.url).pathname.split('/').pop(), done, done + queue.length + 1);
      var data = await fetchBytes(item.url);
      bytes += data.byteLength;
      if (++done > kMaxFiles) throw { url: url, message: 'names more than ' + kMaxFiles + ' files' };
      if (bytes > kMaxBytes) throw { url: url, message: 'its files are more than 256 MiB together' };
      writeFile(localPath(item.url), data);
      references(item.url, data, item.kind).forEach(function (ref) {
        if (ref && !seen[ref] && new URL(ref).protocol.indexOf('http') === 0) { seen[ref] = true; queue.push({ url: ref }); }
      });
    }
    progress(null);
    return localPath(url);
  }

  // --- The query the program reads (web_main.cpp), once the course's files are here ---
  var query = location.search, startError = '';
  var packed = function (value) { return Module.FS.analyzePath('/lightlab/' + value.replace(/^\/+/, '')).exists; };
  // A parameter naming a file: a path of the page's data (scenes/...) or
  // of its file system (/uploads/...) stays; else a URL, fetched.
  async function resolveParameter(name, kind) {
    var value = params.get(name);
    if (!value || value[0] === '/' || (name === 'exercise' && value === '1')) return;
    if (packed(value)) return;
    var url = new URL(value, location.href).href;
    try {
      params.set(name, await fetchCourse(url, kind));
    } catch (e) {
      progress(null);
      startError = (e.url || url) + ': ' + (e.message || String(e));  // the program shows it (page_notice)
      params.delete(name);
      if (name === 'exercise') params.set('exercise', '1');
    }
    query = '?' + params.toString();
  }
  function whenDataIsHere(go) {  // index.data's files are in the file system
    if (Module.FS.analyzePath('/lightlab/scenes/default.json').exists) go();
    else setTimeout(function () { whenDataIsHere(go); }, 20);
  }

  // --- The exercise: the canvas above, the editor below ---
  var isExercise = params.has('exercise');
  function canvasHeight() {
    var size = /^(\d+)x(\d+)$/.exec(params.get('size') || '');
    return size ? +size[2] : Math.max(200, Math.round(window.innerHeight * 0.55));
  }

  // --- The exercise's editor and hand-in (the program tells which files: page_exercise_files) ---
  var exercise = null, editor = null;
  function readText(path) {
    try { return new TextDecoder().decode(Module.FS.readFile(path)); } catch (e) { return ''; }
  }
  function say(message) { el('saved').textContent = message; }
  // Unsaved text is kept in the browser (localStorage) as it is typed, so
  // a closed tab or a reload does not lose it; a save clears it.
  function draftKey(name) { return 'lightlab-draft:' + exercise.dir + '/' + name; }
  function readDraft(name) { try { return localStorage.getItem(draftKey(name)); } catch (e) { return null; } }
  function keepDraft(name, value) {
    try {
      if (value === null) localStorage.removeItem(draftKey(name));
      else localStorage.setItem(draftKey(name), value);
    } catch (e) { /* storage full or off: the editor still holds the text */ }
  }
  function store() {
    Module.FS.syncfs(false, function (err) { if (err) console.error('LightLab: the shaders were not stored in the browser: ' + err); });
  }
  // Ctrl+S in the editor, and before a download: the files whose text
  // changed, written where the check reads them (the window sees the
  // save and checks it, as a save from any other editor).
  function save(texts) {
    var written = [];
    for (var name of [exercise.vertex, exercise.fragment]) {
      if (!editor.modified(name)) continue;
      try {
        Module.FS.writeFile(exercise.dir + '/' + name, new TextEncoder().encode(texts[name]));
        editor.markSaved(name, texts[name]);
        keepDraft(name, null);
        written.push(name);
      } catch (e) {
        notice(name + ': ' + text.notSaved + ' (' + e + ')');  // the text stays in the editor
      }
    }
    if (written.length) { store(); say(written.join(', ') + ': ' + text.saved); }
  }
  function offer(name, bytes, type) {
    var a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([bytes], { type: type }));
    a.download = name;
    document.body.appendChild(a);
    a.click();
    setTimeout(function () { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
  }
  // A zip of stored (uncompressed) files: two small shaders need no
  // deflate, and every unzip reads it (PKWARE APPNOTE 4.3, 4.4).
  var crcTable = null;
  function crc32(b) {
    if (!crcTable) {
      crcTable = new Uint32Array(256);
      for (var n = 0; n < 256; n++) { var c = n; for (var k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320 ^ (c >>> 1) : c >>> 1; crcTable[n] = c >>> 0; }
    }
    var crc = 0xFFFFFFFF;
    for (var i = 0; i < b.length; i++) crc = crcTable[(crc ^ b[i]) & 0xFF] ^ (crc >>> 8);
    return (crc ^ 0xFFFFFFFF) >>> 0;
  }
  // Little-endian fields one after another, each [value, 2 or 4 bytes].
  function record(fields) {
    var view = new DataView(new ArrayBuffer(fields.reduce(function (n, f) { return n + f[1]; }, 0))), at = 0;
    fields.forEach(function (f) { if (f[1] === 4) view.setUint32(at, f[0], true); else view.setUint16(at, f[0], true); at += f[1]; });
    return new Uint8Array(view.buffer);
  }
  function zip(files) {
    var parts = [], central = [], offset = 0, now = new Date();
    var time = (now.getHours() << 11) | (now.getMinutes() << 5) | (now.getSeconds() >> 1);
    var date = ((now.getFullYear() - 1980) << 9) | ((now.getMonth() + 1) << 5) | now.getDate();
    files.forEach(function (f) {
      var name = new TextEncoder().encode(f.name), crc = crc32(f.data), n = f.data.length;
      // Version 2.0, UTF-8 names (bit 11), stored; then the sizes and the name's length.
      var common = [[0x0800, 2], [0, 2], [time, 2], [date, 2], [crc, 4], [n, 4], [n, 4], [name.length, 2], [0, 2]];
      var local = record([[0x04034B50, 4], [20, 2]].concat(common));
      var entry = record([[0x02014B50, 4], [20, 2], [20, 2]].concat(common, [[0, 2], [0, 2], [0, 2], [0, 4], [offset, 4]]));
      parts.push(local, name, f.data);
      central.push(entry, name);
      offset += local.length + name.length + n;
    });
    var size = central.reduce(function (s, p) { return s + p.length; }, 0);
    var end = record([[0x06054B50, 4], [0, 2], [0, 2], [files.length, 2], [files.length, 2], [size, 4], [offset, 4], [0, 2]]);
    return new Blob(parts.concat(central, [end]));
  }
  function downloadShaders() {
    if (!exercise) return;
    save(editor.texts());  // the editor's unsaved text first, as Ctrl+S
    var files = [exercise.vertex, exercise.fragment].map(function (n) { return { name: n, data: Module.FS.readFile(exercise.dir + '/' + n) }; });
    offer(exercise.name + '.zip', zip(files), 'application/zip');
  }
  function downloadChecklist() {
    var report = null;
    try { report = JSON.parse(el('status').textContent).report; } catch (e) { /* none */ }
    if (!report) { notice(text.noReport); return; }
    offer(exercise.name + '-checklist.json', new TextEncoder().encode(JSON.stringify(report, null, 2) + '\n'), 'application/json');
  }
  var vertexName = /\.(vert|vs|vsh|glslv)$/i, fragmentName = /\.(frag|fs|fsh|glslf)$/i;
  async function openShaders(chosen) {
    var byRole = {};
    for (var f of chosen) {
      var role = f.name === exercise.vertex || vertexName.test(f.name) ? 'vertex'
        : f.name === exercise.fragment || fragmentName.test(f.name) ? 'fragment' : null;
      if (!role || byRole[role]) { notice(f.name + ': ' + text.openWhich); return; }
      byRole[role] = new Uint8Array(await f.arrayBuffer());
    }
    var names = [];
    ['vertex', 'fragment'].forEach(function (role) {
      if (!byRole[role]) return;
      Module.FS.writeFile(exercise.dir + '/' + exercise[role], byRole[role]);  // the window sees the save and checks it
      // In the editor too, as one change (Ctrl+Z brings the text before back).
      editor.setText(exercise[role], new TextDecoder().decode(byRole[role]));
      keepDraft(exercise[role], null);
      names.push(exercise[role]);
    });
    store();
    say(names.join(', ') + ': ' + text.opened);
  }

  // --- The page's own elements, in its language ---
  function setUp() {
    document.documentElement.lang = lang;
    if (isExercise) {
      document.body.classList.add('exercise');
      document.documentElement.style.setProperty('--canvas-h', canvasHeight() + 'px');
    } else {
      el('canvas').focus();  // the window's keys work from the start
    }
    el('notice').querySelector('button').textContent = '×';
    el('notice').querySelector('button').title = text.close;
    el('notice').querySelector('button').addEventListener('click', function () { el('notice').hidden = true; });
    el('download-shaders').textContent = text.download;
    el('open-shaders-label').firstChild.textContent = text.open;
    el('checklist').textContent = text.checklist;
    el('download-shaders').addEventListener('click', downloadShaders);
    el('checklist').addEventListener('click', downloadChecklist);
    el('open-shaders').addEventListener('change', async function (ev) {
      await openShaders(Array.from(ev.target.files));
      ev.target.value = '';
      el('canvas').focus();
    });
    // A file of the page (index.js, .wasm, .data) that could not be fetched.
    window.addEventListener('error', function (e) {
      var t = e.target;
      if (t && t !== window && (t.src || t.href)) fatal(text.downloadFailed, text.downloadFix, t.src || t.href);
      else if (/NetworkError|Not Found|: https?:/.test(e.message || '')) fatal(text.downloadFailed, text.downloadFix, e.message);
    }, true);
    if (!webgl2) {
      statusError('WebGL2 is not available in this browser');  // for scripts
      fatal(text.noWebGL2, text.noWebGL2Fix, '');
    }
  }

  return {
    lang: lang, text: text, webgl2: webgl2,
    setUp: setUp, fatal: fatal, startFailed: startFailed, notice: notice, progress: progress,
    // Module.preRun: the course's files before main() (a run dependency).
    fetchParameters: function () {
      Module.addRunDependency('lightlab-course');
      whenDataIsHere(async function () {
        await resolveParameter('scene', 'scene');
        await resolveParameter('exercise', 'exercise');
        Module.removeRunDependency('lightlab-course');
      });
    },
    query: function () { return query; },
    startError: function () { return startError; },
    // The exercise's student folder and file names (page_exercise_files).
    isExercise: isExercise, canvasHeight: canvasHeight,
    setExercise: function (dir, vertex, fragment, name) {
      exercise = { dir: dir, vertex: vertex, fragment: fragment, name: name };
      document.body.classList.add('exercise');
      el('editor').hidden = false;
      editor = LightLabEditor.open(el('editor'), [vertex, fragment].map(function (n) {
        var saved = readText(dir + '/' + n), draft = readDraft(n);
        return { name: n, text: saved, draft: draft !== null && draft !== saved ? draft : undefined };
      }), save, function (n, value) { keepDraft(n, editor && !editor.modified(n) ? null : value); });
      // Leaving with unsaved text: the browser asks first (the draft is kept either way).
      window.addEventListener('beforeunload', function (e) {
        if (editor && [vertex, fragment].some(function (n) { return editor.modified(n); })) { e.preventDefault(); e.returnValue = ''; }
      });
    },
    // The check's report (page_status_report): its compile messages' lines marked.
    report: function (json) {
      if (!editor) return;
      try {
        var r = JSON.parse(json);
        editor.showMessages(r.compile && r.compile.log || [], r.warnings || []);
      } catch (e) { /* not a report */ }
    },
    editor: function () { return editor; },  // for scripts and tests
    exercise: function () { return exercise; },  // for scripts and tests
    offer: offer,  // a file handed to the user as a download (page_offer_download)
    downloadFailed: function (what) { fatal(text.downloadFailed, text.downloadFix, what); },
  };
})();
