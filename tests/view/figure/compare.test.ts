// @vitest-environment happy-dom
import { curveCatmullRom, curveCatmullRomClosed, line } from 'd3-shape';
import { beforeAll, describe, expect, it } from 'vitest';
import { buildModel, type Model, resolveAfter, shiftKnot } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { type Curve, catmullRomBezier, toTuples } from '../../../src/spline/index.ts';
import { exportSvg } from '../../../src/view/export/svg.ts';
import { loadCompare } from '../../../src/view/figure/figure.ts';
import { expectClose } from '../../helpers.ts';
import { mountFigure } from './mount.ts';

/** The numbers of an SVG path string. */
const numbers = (d: string) => (d.match(/-?\d*\.?\d+(?:e[-+]?\d+)?/gi) ?? []).map(Number);

/** The knots' drawn centres in px, knot slot order. */
function centres(box: Element, model: Model): Float64Array {
  const count = model.knotsBefore.length / 2;
  const out = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const dot = box.querySelector(`[data-testid="knot-${j + model.first}"] .ks-knot-dot`)!;
    out[2 * j] = Number(dot.getAttribute('cx'));
    out[2 * j + 1] = Number(dot.getAttribute('cy'));
  }
  return out;
}

/** A path's Bézier segments in our order (d3's closed path starts at P_1: rotated back). */
function segments(d: string, curve: Curve): number[] {
  const n = numbers(d);
  const segs: number[][] = [];
  for (let s = 2; s + 5 < n.length; s += 6)
    segs.push([s === 2 ? n[0]! : n[s - 2]!, s === 2 ? n[1]! : n[s - 1]!, ...n.slice(s, s + 6)]);
  if (curve === 'closed') segs.unshift(segs.pop()!);
  return segs.flat();
}

const on = { arrows: false, labels: true, compare: 'catmull-rom' } as const;

describe('the Catmull–Rom comparison in the figure', () => {
  // The comparison's drawing is a chunk of its own: here before the first render asks for it.
  beforeAll(() => loadCompare());

  it('is not drawn unless asked for', () => {
    const { box, figure } = mountFigure();
    figure.render(buildModel(presetState('fig2')!), 6, { arrows: false, labels: true });
    expect(box.querySelector('[data-testid="cr-before"], [data-testid="cr-after"]')).toBeNull();
  });

  for (const id of ['fig2', 'fig3']) {
    it(`${id}: draws d3's Catmull–Rom through the drawn knots, before and after the move`, () => {
      const state = presetState(id)!;
      const model = buildModel(state);
      const { box, figure } = mountFigure();
      figure.render(model, state.k, on);
      const before = box.querySelector('[data-testid="cr-before"]')!;
      const after = box.querySelector('[data-testid="cr-after"]')!;
      expect(after.getAttribute('visibility')).toBe('visible');
      // Both through the knots as drawn (px), with the handles the math computes (3 decimals):
      // after through the knot dots, before through them with the moved one at its ghost.
      const px = centres(box, model);
      const closeTo = (el: Element, knots: Float64Array) =>
        expectClose(
          segments(el.getAttribute('d')!, model.curve),
          catmullRomBezier(knots, model.curve),
          2e-3,
        );
      closeTo(after, px);
      const ghost = box.querySelector('[data-testid="ghost"]')!;
      const j = state.k! - model.first;
      px[2 * j] = Number(ghost.getAttribute('cx'));
      px[2 * j + 1] = Number(ghost.getAttribute('cy'));
      closeTo(before, px);
      expect(after.getAttribute('d')).not.toBe(before.getAttribute('d'));
      // Off again: gone.
      figure.render(model, state.k, { arrows: false, labels: true, compare: 'none' });
      expect(box.querySelector('.ks-cr')).toBeNull();
    });
  }

  it('is d3-shape’s curveCatmullRom.alpha(0) path of the drawn knots, number for number', () => {
    for (const id of ['fig2', 'fig3', 'letter-d']) {
      const state = presetState(id)!;
      const model = buildModel(state);
      const { box, figure } = mountFigure();
      figure.render(model, state.k, on);
      const px = toTuples(centres(box, model));
      const shape = model.curve === 'closed' ? curveCatmullRomClosed : curveCatmullRom;
      const d3 = line().digits(3).curve(shape.alpha(0))(
        px.map(([x, y]) => [Number(x.toFixed(3)), Number(y.toFixed(3))]),
      );
      // The dots' centres are rounded to 3 decimals: the path through them, to the path drawn.
      const drawn = box.querySelector('[data-testid="cr-after"]')!.getAttribute('d')!;
      expectClose(numbers(drawn), numbers(d3!), 2e-3);
    }
  });

  it('hides the after-curve with no move, as the B-spline’s', () => {
    const s = presetState('fig2')!;
    const { box, figure } = mountFigure();
    figure.render(buildModel({ ...s, k: null, d: [0, 0] }), null, on);
    expect(box.querySelector('[data-testid="cr-after"]')!.getAttribute('visibility')).toBe(
      'hidden',
    );
    expect(box.querySelector('[data-testid="cr-before"]')!.getAttribute('d')).toMatch(/^M/);
  });

  /** Each Bézier segment of path data d as text "x0,y0 C…" (its start point from the path). */
  const pieces = (d: string): string[] => {
    const out: string[] = [];
    let at = '';
    for (const [, cmd, args] of d.matchAll(/([MC])([^MCZ]*)/g)) {
      const n = args!.split(',');
      if (cmd === 'M') at = args!;
      else {
        out.push(`${at} C${args}`);
        at = `${n[4]},${n[5]}`;
      }
    }
    return out.sort();
  };

  // The paper's moves, and knots at and next to the ends (where the run stops at the end knot).
  for (const [id, at] of [
    ['fig2', null],
    ['fig2', 1],
    ['fig2', 2],
    ['fig2', 10],
    ['fig3', null],
    ['fig3', 0],
    ['letter-d', 9],
  ] as const)
    it(`follows a drag frame by frame (figure.update), ${id} knot ${at ?? 'moved'}: the segments the knot reaches only`, () => {
      const state = presetState(id)!;
      const k = at ?? state.k!;
      const model = buildModel({ ...state, k, d: [0, 0] });
      const { box, figure } = mountFigure();
      figure.render(model, k, on);
      const d = (id: string) => box.querySelector(`[data-testid="${id}"]`)!.getAttribute('d')!;
      const [b0, a0] = [d('cr-before'), d('cr-after')];
      const drawn = () =>
        [...box.querySelectorAll('.ks-cr-after')].filter(
          (p) => p.getAttribute('visibility') !== 'hidden',
        );
      for (const step of [1, 2, 3]) {
        const { from, count } = shiftKnot(model, 0.7 * step, -0.4);
        figure.update(model, from, count);
        expect(d('cr-before')).toBe(b0);
        // The hooked curve waits, hidden, for the gesture's end; the rest and the moved knot's
        // four segments are drawn instead (rest written once, on the first frame).
        if (step === 1) expect(d('cr-after')).toBe(a0);
        const shown = drawn();
        expect(shown).toHaveLength(2);
        const local = pieces(shown[1]!.getAttribute('d')!);
        expect(local.length).toBeLessThanOrEqual(4);
        // Together they are, segment for segment and digit for digit, what a full render draws.
        const frame = pieces(shown.map((p) => p.getAttribute('d')).join(''));
        // The same knots after, drawn whole by a render at the same scales.
        figure.render(model, k, on);
        expect(frame).toEqual(pieces(d('cr-after')));
        expect(drawn()).toHaveLength(1);
      }
      // The gesture's end draws the whole curve in the hooked path again.
      resolveAfter(model);
      figure.render(model, k, on);
      expect(drawn()).toHaveLength(1);
      expect(drawn()[0]!.getAttribute('data-testid')).toBe('cr-after');
      expect(d('cr-after')).not.toBe(a0);
    });

  it('goes into the exported SVG when on, and not when off', () => {
    const state = presetState('fig2')!;
    const model = buildModel(state);
    const { figure } = mountFigure();
    figure.render(model, state.k, on);
    const live = figure.element.querySelector('[data-testid="cr-after"]')!.getAttribute('d')!;
    const text = exportSvg(figure.element, state);
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const drawn = [...doc.querySelectorAll('path')].filter((p) => p.getAttribute('d') === live);
    expect(drawn).toHaveLength(1);
    expect(drawn[0]!.getAttribute('stroke')).toBe('#a3457f');
    expect(drawn[0]!.getAttribute('stroke-dasharray')).toBe('1 4');
    figure.render(model, state.k, { arrows: false, labels: true });
    expect(exportSvg(figure.element, state)).not.toContain('#a3457f');
  });
});
