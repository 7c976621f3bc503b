import type { TeachMessages } from '../../i18n/index.ts';
import {
  CHANGED,
  compareDegrees,
  comparedStretch,
  type DegreeComparison,
  type DegreePanel,
  hasPanel,
  LONG,
} from '../../model/degreeCompare.ts';
import type { Model } from '../../model/model.ts';
import { knotRange } from '../../spline/index.ts';
import { fixed } from '../../view/format.ts';
import type { Part, PartHost } from '../part.ts';

type Strings = TeachMessages['degrees'];

const SVG = 'http://www.w3.org/2000/svg';
/** Room round the curves, as a fraction of the larger side. */
const PAD = 0.06;
let serial = 0;

/** The path through interleaved points `from … to` (point indices), model y up drawn up. */
function pathOf(p: ArrayLike<number>, from = 0, to = p.length / 2 - 1): string {
  let s = '';
  for (let j = from; j <= to; j++)
    s += `${j === from ? 'M' : 'L'}${round(p[2 * j]!)},${round(-p[2 * j + 1]!)}`;
  return s;
}
const round = (v: number) => Math.round(v * 1000) / 1000;

/**
 * The box round every panel's curves, so the three share one scale. Not the control points: a
 * quintic's swing far out (not-a-knot ends) and would shrink the curves; the svg clips them.
 */
function boundsOf(c: DegreeComparison): [number, number, number, number] {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (const p of c.panels.filter(hasPanel))
    for (const a of [p.before, p.after])
      for (let j = 0; j < a.length; j += 2) {
        x0 = Math.min(x0, a[j]!);
        x1 = Math.max(x1, a[j]!);
        y0 = Math.min(y0, a[j + 1]!);
        y1 = Math.max(y1, a[j + 1]!);
      }
  return [x0, y0, x1, y1];
}

/**
 * Builds the "Compare degrees" view into its slot: the page's knots and move at degree 2, 3 and 5
 * (uniform spacing, from knotshift/spline/degrees), each a small figure with its curve before
 * and after, its control polygon after, the segments that changed by more than 1 % shaded, its
 * ratio per step and the count. Drawn when the move settles (no frame: O(n) per degree).
 */
export function createDegreesPart(
  host: PartHost,
  slots: ReadonlyMap<string, HTMLElement>,
  S: Strings,
): Part {
  const slot = slots.get('degrees')!;
  const doc = slot.ownerDocument;
  const h = doc.createElement('h2');
  h.id = `ks-degrees-${++serial}-title`;
  h.textContent = S.title;
  const intro = doc.createElement('p');
  intro.className = 'ks-degrees-intro';
  intro.textContent = S.intro;
  const note = doc.createElement('p');
  note.className = 'ks-degrees-note';
  note.dataset.testid = 'degrees-note';
  note.setAttribute('aria-live', 'polite');
  const stretchNote = doc.createElement('p');
  stretchNote.className = 'ks-degrees-note';
  stretchNote.dataset.testid = 'degrees-stretch';
  const grid = doc.createElement('div');
  grid.className = 'ks-degrees-grid';
  const key = doc.createElement('p');
  key.className = 'ks-degrees-key';
  key.textContent = S.key;
  slot.append(h, intro, note, stretchNote, grid, key);
  slot.setAttribute('aria-labelledby', h.id);

  let shown = '';
  let knotsOf: Float64Array | null = null;

  const el = <K extends keyof SVGElementTagNameMap>(tag: K, cls: string, parent: Element) => {
    const e = doc.createElementNS(SVG, tag);
    e.setAttribute('class', cls);
    parent.append(e);
    return e;
  };

  function panelFigure(p: DegreePanel, c: DegreeComparison, box: number[]): HTMLElement {
    const fig = doc.createElement('figure');
    fig.className = 'ks-degrees-panel';
    fig.dataset.testid = `degrees-${p.degree}`;
    fig.dataset.degree = String(p.degree);
    const [x0, y0, x1, y1] = box as [number, number, number, number];
    const pad = PAD * Math.max(x1 - x0, y1 - y0, 1e-9);
    const svg = doc.createElementNS(SVG, 'svg');
    svg.setAttribute('class', 'ks-degrees-svg');
    svg.setAttribute(
      'viewBox',
      `${round(x0 - pad)} ${round(-y1 - pad)} ${round(x1 - x0 + 2 * pad)} ${round(y1 - y0 + 2 * pad)}`,
    );
    svg.setAttribute('role', 'img');
    const changedText = p.changed === null ? '' : S.changed(p.changed, c.segments);
    svg.setAttribute('aria-label', S.label(p.degree, changedText));
    // The changed segments' bands in one path, a subpath each: the DOM stays a few elements a
    // panel whatever the knots (e2e/dense.spec.ts bounds the teaching parts' elements).
    if (p.D && p.perSegment > 0) {
      let bands = '';
      let count = 0;
      for (let i = 0; i < p.D.length; i++)
        if (p.D[i]! > CHANGED) {
          bands += pathOf(p.after, i * p.perSegment, (i + 1) * p.perSegment);
          count++;
        }
      if (count > 0) {
        const band = el('path', 'ks-degrees-changed', svg);
        band.setAttribute('d', bands);
        band.dataset.count = String(count);
      }
    }
    if (c.k !== null) {
      const poly = c.curve === 'closed' ? 'Z' : '';
      el('path', 'ks-degrees-polygon', svg).setAttribute('d', pathOf(p.controlAfter) + poly);
    }
    const before = el('path', 'ks-degrees-before', svg);
    before.setAttribute('d', pathOf(p.before));
    before.dataset.testid = `degrees-${p.degree}-before`;
    if (c.k !== null) {
      const after = el('path', 'ks-degrees-after', svg);
      after.setAttribute('d', pathOf(p.after));
      after.dataset.testid = `degrees-${p.degree}-after`;
    }
    const r = round(0.012 * Math.max(x1 - x0, y1 - y0));
    const step = p.perSegment;
    if (step > 0) {
      // The knots as one path of round dots (a zero-length subpath each, round caps).
      const knots = c.curve === 'open' ? c.segments + 1 : c.segments;
      let dots = '';
      for (let j = 0; j < knots; j++)
        dots += `M${round(p.before[2 * j * step]!)},${round(-p.before[2 * j * step + 1]!)}h0`;
      const all = el('path', 'ks-degrees-knots', svg);
      all.setAttribute('d', dots);
      all.dataset.count = String(knots);
      if (c.k !== null) {
        const j = c.curve === 'open' ? c.k - 1 : c.k;
        const dot = el('circle', 'ks-degrees-moved', svg);
        dot.setAttribute('cx', String(round(p.after[2 * j * step]!)));
        dot.setAttribute('cy', String(round(-p.after[2 * j * step + 1]!)));
        dot.setAttribute('r', String(1.6 * r));
      }
    }
    const cap = doc.createElement('figcaption');
    const title = doc.createElement('strong');
    title.textContent = S.panel(p.degree);
    const ratio = doc.createElement('span');
    ratio.className = 'ks-degrees-sub';
    ratio.textContent = S.ratio(fixed(p.ratio, 3));
    cap.append(title, ratio);
    if (c.curve === 'open') {
      const ends = doc.createElement('span');
      ends.className = 'ks-degrees-sub';
      ends.textContent = S.ends(p.end);
      cap.append(ends);
    }
    if (p.changed !== null) {
      const count = doc.createElement('span');
      count.className = 'ks-degrees-count';
      count.dataset.testid = `degrees-${p.degree}-changed`;
      count.dataset.value = String(p.changed);
      count.textContent = changedText;
      cap.append(count);
    }
    fig.append(svg, cap);
    return fig;
  }

  /** The knot a long curve's stretch is centred on with no move: the selected, else the middle. */
  function centreOf(model: Model): number {
    const [lo, hi] = knotRange(model.n, model.curve);
    const s = host.controller.selected;
    return s !== null && s >= lo && s <= hi ? s : Math.round((lo + hi) / 2);
  }

  function draw(model: Model, centre: number): void {
    const knot = model.mode === 'knot';
    const k = knot ? model.k : null;
    const st = comparedStretch(model.knotsBefore, model.curve, model.end, k, centre);
    const c = compareDegrees(st.knots, st.curve, st.end, st.k, model.d);
    stretchNote.hidden = st.shown === null;
    stretchNote.textContent = st.shown ? S.stretch(st.shown.from, st.shown.to, st.shown.of) : '';
    note.textContent = !knot ? S.control : k === null ? S.none : '';
    note.hidden = note.textContent === '';
    const box = boundsOf(c);
    grid.replaceChildren(
      ...c.panels.map((p) => {
        if (hasPanel(p)) return panelFigure(p, c, box);
        const fig = doc.createElement('figure');
        fig.className = 'ks-degrees-panel ks-degrees-panel-empty';
        fig.dataset.testid = `degrees-${p.degree}`;
        fig.textContent = S.tooFew(p.degree, p.fewest);
        return fig;
      }),
    );
  }

  return {
    render() {
      const m = host.controller.model;
      // The knots array is never written once made (state.ts): with k, d, the curve, the end and
      // the mode it says whether anything this view shows changed (a selection does not).
      // A long curve's stretch with no move follows the selection too.
      const moved = m.mode === 'knot' ? m.k : null;
      const centre = m.knotsBefore.length / 2 >= LONG && moved === null ? centreOf(m) : 0;
      const next = [m.curve, m.end, m.mode, m.k, m.d[0], m.d[1], m.knotsBefore.length, centre];
      if (next.join(' ') === shown && knotsOf === m.knotsBefore) return;
      shown = next.join(' ');
      knotsOf = m.knotsBefore;
      draw(m, centre);
    },
    destroy: () => slot.replaceChildren(),
  };
}
