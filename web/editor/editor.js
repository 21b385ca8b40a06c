// The exercise page's shader editor (docs/web.md): CodeMirror 6, one view
// per file (the vertex shader beside the fragment shader), with line
// numbers, undo and redo, search (Ctrl+F), GLSL highlighting, the browser's
// own clipboard and keyboard (any layout: AltGr, the numeric keypad), and
// each compile error's line marked with its message. Ctrl+S (Cmd+S) saves
// through web/page.js, which writes the files where the program's check
// reads them, as a save from any editor. scripts/web-editor.sh bundles this
// file into the web build's editor.js (window.LightLabEditor).
import { EditorState, Prec, StateEffect, StateField, RangeSetBuilder } from '@codemirror/state';
import {
  EditorView, Decoration, keymap, lineNumbers, highlightActiveLine, highlightActiveLineGutter,
  drawSelection, highlightSpecialChars,
} from '@codemirror/view';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { searchKeymap, highlightSelectionMatches } from '@codemirror/search';
import {
  StreamLanguage, bracketMatching, indentOnInput, syntaxHighlighting,
} from '@codemirror/language';
import { setDiagnostics, lintGutter } from '@codemirror/lint';
import { clike } from '@codemirror/legacy-modes/mode/clike';
import { oneDarkHighlightStyle } from '@codemirror/theme-one-dark';

const words = (s) => Object.fromEntries(s.split(' ').map((w) => [w, true]));

// GLSL 3.30 (the exercise's version) and what the course's older files
// use: its keywords, types, built-in functions and variables.
const glsl = StreamLanguage.define(clike({
  name: 'glsl',
  keywords: words('attribute const uniform varying layout centroid flat smooth noperspective break continue do ' +
    'for while switch case default if else in out inout discard return struct precision highp mediump lowp invariant'),
  types: words('float int uint bool void vec2 vec3 vec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4 bvec2 bvec3 bvec4 ' +
    'mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 sampler1D sampler2D sampler3D ' +
    'samplerCube sampler2DShadow samplerCubeShadow sampler2DArray isampler2D usampler2D samplerBuffer'),
  blockKeywords: words('for while do if else struct switch'),
  builtin: words('radians degrees sin cos tan asin acos atan sinh cosh tanh pow exp log exp2 log2 sqrt inversesqrt ' +
    'abs sign floor trunc round ceil fract mod modf min max clamp mix step smoothstep isnan isinf length distance ' +
    'dot cross normalize faceforward reflect refract matrixCompMult outerProduct transpose determinant inverse ' +
    'lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any all not texture textureLod textureSize ' +
    'texelFetch texture2D dFdx dFdy fwidth'),
  atoms: words('true false gl_Position gl_PointSize gl_FragCoord gl_FrontFacing gl_FragDepth gl_VertexID ' +
    'gl_InstanceID gl_FragColor'),
  indentSwitch: false,
  hooks: { '#': (stream) => { stream.skipToEnd(); return 'meta'; } },
}));

// The lines of the last check's compile messages: a class on each line
// (its background) and the message as the line's title.
const setErrorLines = StateEffect.define();
const errorLines = StateField.define({
  create: () => Decoration.none,
  update(lines, tr) {
    for (const e of tr.effects) if (e.is(setErrorLines)) return e.value;
    return lines.map(tr.changes);
  },
  provide: (f) => EditorView.decorations.from(f),
});
function lineMarks(doc, messages) {
  const builder = new RangeSetBuilder();
  const byLine = new Map();
  for (const m of messages) if (m.line >= 1 && m.line <= doc.lines) byLine.set(m.line, (byLine.get(m.line) || []).concat(m));
  for (const line of [...byLine.keys()].sort((a, b) => a - b)) {
    const ms = byLine.get(line);
    const severity = ms.some((m) => m.severity === 'error') ? 'error' : 'warning';
    builder.add(doc.line(line).from, doc.line(line).from, Decoration.line({
      class: `cm-${severity}-line`, attributes: { title: ms.map((m) => m.message).join('\n') },
    }));
  }
  return builder.finish();
}

// AltGr, as Windows reports it: Ctrl and Alt held with the character it
// types ({ } [ ] \ | & on a Hungarian keyboard). Before the key bindings:
// CodeMirror's Ctrl-Alt-\ (indent) would take AltGr+Q's backslash, and
// off Windows it maps the chord to the key's own letter (AltGr+G's ] to
// Ctrl-Alt-g, go to line). The browser inserts the character on Windows
// but not elsewhere (Chromium on Linux drops any typed with Ctrl held),
// so the editor types it itself, once, everywhere. Letters and digits
// are left to the bindings (Ctrl-Alt-h deletes a word): AltGr types
// symbols and letters beyond ASCII.
function altGrCharacter(event, view) {
  if (!event.ctrlKey || !event.altKey || event.metaKey || [...event.key].length !== 1 || event.key < ' ' ||
      /^[A-Za-z0-9]$/.test(event.key)) return false;
  event.preventDefault();  // Windows' own insertion: the character once
  view.dispatch(view.state.replaceSelection(event.key), { scrollIntoView: true, userEvent: 'input.type' });
  return true;
}

const theme = EditorView.theme({
  '&': { height: '100%', fontSize: '13px', backgroundColor: '#1e1e1e', color: '#ddd' },
  '.cm-scroller': { fontFamily: '"DejaVu Sans Mono", Menlo, Consolas, monospace', lineHeight: '1.45' },
  '.cm-gutters': { backgroundColor: '#252525', color: '#888', border: 'none' },
  '.cm-activeLine': { backgroundColor: '#2a2a2a' },
  '.cm-activeLineGutter': { backgroundColor: '#333' },
  '&.cm-focused .cm-cursor': { borderLeftColor: '#fff' },
  '&.cm-focused .cm-selectionBackground, ::selection': { backgroundColor: '#264f78' },
  '.cm-selectionBackground': { backgroundColor: '#3a3d41' },
  '.cm-error-line': { backgroundColor: '#5a1d1d' },
  '.cm-warning-line': { backgroundColor: '#4a3f10' },
  '.cm-panels': { backgroundColor: '#252525', color: '#ddd' },
}, { dark: true });

// One editor per file. files: [{name, text, draft}]: text is the file as
// saved, draft (if any) the unsaved text to show instead; save(texts) is
// called with {name: text} of every file on Ctrl+S; edited(name, text)
// after each change.
export function open(parent, files, save, edited = () => {}) {
  parent.replaceChildren();
  const views = new Map();
  const saved = new Map();
  const onChange = [];
  for (const f of files) {
    const pane = document.createElement('section');
    pane.className = 'editor-pane';
    pane.dataset.file = f.name;
    const head = document.createElement('header');
    head.textContent = f.name;
    const list = document.createElement('ul');
    list.className = 'editor-messages';
    const host = document.createElement('div');
    host.className = 'editor-host';
    pane.append(head, host, list);
    parent.append(pane);
    const view = new EditorView({
      parent: host,
      state: EditorState.create({
        doc: f.draft !== undefined ? f.draft : f.text,
        extensions: [
          lineNumbers(), highlightActiveLineGutter(), highlightSpecialChars(), history(), drawSelection(),
          indentOnInput(), bracketMatching(), highlightActiveLine(), highlightSelectionMatches(),
          syntaxHighlighting(oneDarkHighlightStyle), glsl, lintGutter(), errorLines, theme,
          Prec.highest(EditorView.domEventHandlers({ keydown: altGrCharacter })),
          keymap.of([
            { key: 'Mod-s', preventDefault: true, run: () => { save(texts()); return true; } },
            ...searchKeymap, ...historyKeymap, indentWithTab, ...defaultKeymap,
          ]),
          EditorView.updateListener.of((u) => {
            if (!u.docChanged) return;
            onChange.forEach((fn) => fn());
            edited(f.name, u.state.doc.toString());
          }),
          EditorView.contentAttributes.of({ 'aria-label': f.name, spellcheck: 'false', autocorrect: 'off', autocapitalize: 'off' }),
        ],
      }),
    });
    views.set(f.name, { view, head, list });
    saved.set(f.name, f.text);
  }
  const marked = () => {
    for (const [name, { view, head }] of views) head.classList.toggle('modified', view.state.doc.toString() !== saved.get(name));
  };
  onChange.push(marked);
  marked();
  function texts() {
    const out = {};
    for (const [name, { view }] of views) out[name] = view.state.doc.toString();
    return out;
  }
  return {
    texts,
    // What is on disk now: the editor's text is that file's.
    markSaved(name, text) { saved.set(name, text); marked(); },
    modified(name) { return views.get(name).view.state.doc.toString() !== saved.get(name); },
    // A file opened from the student's disk: the editor's text becomes it,
    // as one change (Ctrl+Z brings the text before back).
    setText(name, text) {
      const { view } = views.get(name);
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
      saved.set(name, text);
      marked();
    },
    // The check's compile messages ({file, line, message}) and warnings:
    // each file's lines marked, the messages listed under it.
    showMessages(errors, warnings) {
      for (const [name, { view, list }] of views) {
        const mine = [...errors.map((m) => ({ ...m, severity: 'error' })), ...warnings.map((m) => ({ ...m, severity: 'warning' }))]
          .filter((m) => m.file === name);
        const doc = view.state.doc;
        const diagnostics = mine.filter((m) => m.line >= 1 && m.line <= doc.lines).map((m) => ({
          from: doc.line(m.line).from, to: doc.line(m.line).to, severity: m.severity, message: m.message,
        }));
        view.dispatch(setDiagnostics(view.state, diagnostics));
        view.dispatch({ effects: setErrorLines.of(lineMarks(doc, mine)) });
        list.replaceChildren(...mine.map((m) => {
          const li = document.createElement('li');
          li.className = m.severity;
          li.textContent = (m.line ? `${m.line}: ` : '') + m.message;
          if (m.line >= 1 && m.line <= doc.lines)
            li.addEventListener('click', () => {
              view.dispatch({ selection: { anchor: doc.line(m.line).from }, scrollIntoView: true });
              view.focus();
            });
          return li;
        }));
      }
    },
    focus(name) { views.get(name).view.focus(); },
  };
}
