// npm run size (part of npm test, after the build): gzip sizes of what each kind of host fetches,
// against its budget. A file counts with every chunk it imports statically, since a page must
// load them all; a part's chunk (dist/chunks/<part>-<hash>.js) counts where that part is shown.
// - a figure-only element (panels="figure", English): the entry and its static imports;
// - the default element: that, the default parts' chunks and the full toolbar's export menu;
// - embed.html: one self-contained file (a sandboxed iframe cannot fetch chunks), every part inline;
// - the math (./spline), and the degrees beyond it (./spline/degrees).
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { gzipSync } from 'node:zlib';

const ENTRY = 'dist/knotshift-embed.js';
/** The default element's parts with a chunk of their own (registry.ts, byDefault), and the export menu. */
const DEFAULT_CHUNKS = [
  'tables',
  'decay',
  'differences',
  'findings',
  'errata',
  'toolbar-exportMenu',
];

for (const f of [ENTRY, 'dist/spline/index.js', 'dist/spline/degrees.js', 'dist/embed.html']) {
  if (!existsSync(f)) {
    console.error(`size: ${f} is missing — run npm run build first`);
    process.exit(2);
  }
}

/** The file and the chunks it imports statically (`from"./x.js"` / `import"./x.js"`), transitively. */
function closure(file, seen = new Set()) {
  if (seen.has(file)) return seen;
  seen.add(file);
  const text = readFileSync(file, 'utf8');
  for (const m of text.matchAll(/(?:from|import)\s*["'](\.{1,2}\/[^"']+\.js)["']/g))
    closure(join(dirname(file), m[1]), seen);
  return seen;
}

const gz = (f) => gzipSync(readFileSync(f), { level: 9 }).length / 1000;
const sum = (files) => [...files].reduce((s, f) => s + gz(f), 0);
const chunks = readdirSync('dist/chunks').map((f) => join('dist/chunks', f));
// A part's chunk: its name, then the hash (8 characters of [\w-]) alone.
const chunkOf = (name) =>
  chunks.find((f) => new RegExp(`^dist/chunks/${name}-[\\w-]{8}\\.js$`).test(f));

const figureOnly = closure(ENTRY);
const byDefault = new Set(figureOnly);
for (const name of DEFAULT_CHUNKS) {
  const c = chunkOf(name);
  if (!c) {
    console.error(`size: no chunk for the ${name} part in dist/chunks`);
    process.exit(2);
  }
  closure(c, byDefault);
}

const budgets = [
  {
    what: 'a figure-only element (entry + static chunks)',
    files: figureOnly,
    kB: 64,
    // The brief's ceiling, which holds: issue 22 took the full toolbar's controls, the
    // derivation's model and the export's figure style out of the core (63.96 → 61.85 kB),
    // so issue 27's Compare degrees entry and slot fit under it.
  },
  {
    what: 'the default element (with its parts and export menu)',
    files: byDefault,
    // 96 until issue 25, whose fixes are in the figure and the toolbar every element shows: the
    // toolbar's lock during a question, the fit's room and the press slop, the state file's scan
    // before parsing, the caption's check. The comparison's and edge markers' drawings and the
    // exercise sets left the core for it; the figure-only ceiling (64) is the one that holds.
    // 98.5 from issues 26 and 28 (+0.37 kB together): every attribute a property that reflects
    // it, the exercise event and the teacher's set, lock and source attributes, all needed when
    // the element is defined; the lock's parser and the set's reader are chunks of their own.
    // 99 from issue 22 (+0.5 kB): the figure kept in view beside or above the parts (the
    // layout's rules), the lesson's attributes and the loader of its chunk (the lesson itself,
    // its strings and styles are a chunk of their own, fetched when presentation mode goes on).
    // 99.5 then (99.02): the errata, a default part, start collapsed, and print and a finding's
    // link open them.
    // 100 from issue 22's first screen (99.70): the line that says what to do, the bar on the
    // figure (Reset, Undo, Redo, Fit view and the magnifier's switch, drawn before its part
    // comes so the bar keeps its size), the two menus. The full toolbar's controls left the core
    // for the export menu's chunk, and the derivation's model and the export's figure style
    // left it too: the figure-only element went from 63.96 to 61.84 kB.
    // 100.5 with issue 27 (100.20): the decay plot's Other degrees switch and the loader of
    // its lines' chunk (the lines, their colours and the degrees' math are that chunk).
    // 102.55 with issue 27's degree and spacing as state (102.53, +2.13 kB): in every format a
    // link, a file and an attribute are read by (link, state file v3, el.state, their refusals'
    // sentences in the core's catalogue), the controller's setDegree / setSpacing and their
    // sentences, the toolbar's two menus (the export menu's chunk, +0.18), the figure's loader of
    // its beyond layer, the line above Table 1 (+0.21) and the one line each part that is only
    // about the uniform cubic shows then (+0.24). The layer itself (curves, control
    // points, the note under the figure, its styles) and the degree library are chunks fetched
    // when a state first asks for another degree or spacing; state.ts keeps its own lists of
    // degrees and spacings so that the core does not carry the library's modules.
    // 103 with issue 23's load fixes in the core (102.97, +0.44 kB): label placement's grid of
    // obstacles (Fig. 2's placeLabels halved), the formulas' tab stops read by a ResizeObserver
    // instead of a forced layout, a drag's copied dots as one path.
    // 103.7 with issue 27's findings and caption at the degree (103.65, +0.73 kB): the Ends
    // menu's options that a degree has not, disabled with the reason (two sentences in the core's
    // catalogue); the findings panel's restated heading and list and the part's loader of its
    // restatement; the caption's loader of its words beyond the cubic. The restatement (its
    // model, its sentences in both languages) and the caption's describer are chunks fetched when
    // a state first leaves the paper's cubic. The full toolbar's own words (13 entries) and the
    // "Ends compared" view's left the core's catalogue for the parts' (which come with their
    // chunks), so the figure-only element went from 63.86 to 63.69.
    // 103.8 with issue 23's opening (103.71, +0.06 kB; the figure-only element 63.73): the
    // figure's first width read before the parts fill the page (no forced layout of their DOM).
    // 103.9 with issue 23's ordered opening (103.83, +0.12 kB; the figure-only element 63.85):
    // the parts below the figure drawn one to a task, top to bottom, their chunks asked for once
    // the figure could paint, and the widget's data-parts-drawn once they all are.
    // 104 with issue 23's long-curve opening (103.96, +0.13 kB; the figure-only element 63.98):
    // a long curve's labels placed in the task after its figure's first drawing (core), and the
    // influence map's 3,600 cells written straight to the DOM, not through a d3 join (its chunk).
    kB: 104,
  },
  // 170 until issue 27's degree and spacing as state (174.82): the default element's +2.13 kB
  // and, inline here as every part is, the beyond layer's chunk (2.4 kB).
  // 175.3 with issue 23's load fixes (175.25): the default element's +0.44 kB.
  // 179.9 with issue 27's findings and caption at the degree (179.87): the default element's
  // +0.73 kB and, inline here, the restatement's chunk (3.47 kB: its model and both languages'
  // sentences) and the caption's describer (0.79 kB).
  // 180 with issue 23's opening (179.90): the default element's +0.06 kB.
  // 180.3 with issue 23's ordered opening (180.18): the default element's +0.12 kB.
  // 180.4 with issue 23's long-curve opening (180.38): the default element's +0.13 kB and the
  // influence map's.
  // 180.5 with jumpTo's end at the person's input (180.45): inline here with the lesson's jumps.
  { what: 'embed.html, every part inline', files: new Set(['dist/embed.html']), kB: 180.5 },
  { what: 'the math (./spline)', files: closure('dist/spline/index.js'), kB: 6.1 },
  // Issue 27's degrees and spacings, one self-contained file (8.1 kB when it came in).
  {
    what: 'degree 2–5 and spacings (./spline/degrees)',
    files: closure('dist/spline/degrees.js'),
    kB: 9,
  },
];

let failed = false;
for (const b of budgets) {
  const kB = sum(b.files);
  const ok = kB <= b.kB;
  failed ||= !ok;
  const target =
    b.target === undefined
      ? ''
      : kB <= b.target
        ? `; target ${b.target} kB met`
        : `; target ${b.target} kB NOT met`;
  console.log(
    `${ok ? 'ok  ' : 'OVER'} ${b.what}: ${kB.toFixed(2)} kB gzip (ceiling ${b.kB} kB${target})`,
  );
}
console.log('each file of the element, gzip kB:');
for (const f of [ENTRY, ...chunks].sort((a, b) => gz(b) - gz(a)))
  console.log(`  ${gz(f).toFixed(2).padStart(6)}  ${f}${figureOnly.has(f) ? '' : '  (lazy)'}`);
process.exit(failed ? 1 : 0);
