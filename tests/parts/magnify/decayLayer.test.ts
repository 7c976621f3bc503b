// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { parseLink } from '../../../src/formats/link.ts';
import { enTeach } from '../../../src/i18n/all.ts';
import { magnifyMove } from '../../../src/model/magnify.ts';
import { buildModel, type Model, shiftKnot } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import type { AppState } from '../../../src/model/state.ts';
import { DecayLayer, MAGNIFY_WINDOW, SEG_SIZE } from '../../../src/parts/magnify/decayLayer.ts';
import { evaluate } from '../../../src/spline/index.ts';
import { type Box, boxAt, overlapArea, textSize } from '../../../src/view/figure/labels.ts';
import { mountFigure } from '../../view/figure/mount.ts';

const OPTIONS = { arrows: false, labels: true };

/** A figure with the decay layer wired to its drawn callback, as createTeach does. */
function setup(state: AppState, width = 720) {
  const { box, figure } = mountFigure(undefined, width);
  const layer = new DecayLayer(figure, enTeach.decay);
  figure.drawn = (model, step) => layer.draw(model, step);
  const model = buildModel(state);
  figure.render(model, state.k, OPTIONS);
  const q = (sel: string) => [...box.querySelectorAll<SVGElement>(sel)];
  return { box, figure, layer, model, q };
}

/** The box of a drawn segment label, as the placement sized it (x, y: its centre and baseline). */
function labelBox(el: Element): Box {
  const { w, h } = textSize(el.textContent!, SEG_SIZE);
  const cx = Number(el.getAttribute('x'));
  const cy = Number(el.getAttribute('y')) - 0.3 * SEG_SIZE;
  return { x0: cx - w / 2, y0: cy - h / 2, x1: cx + w / 2, y1: cy + h / 2 };
}

describe('the segment labels', () => {
  it("Fig. 2: each shows Dᵢ / D_max of the model's exact D, data-value the full Dᵢ", () => {
    const { model, q } = setup(presetState('fig2')!);
    const labels = q('.ks-seg-label');
    expect(labels.map((l) => l.getAttribute('data-testid')).sort()).toEqual(
      Array.from({ length: 10 }, (_, j) => `segment-label-${j + 1}`).sort(),
    );
    const D = model.exact!.D;
    const max = Math.max(...D);
    for (const el of labels) {
      const i = Number(el.getAttribute('data-testid')!.slice('segment-label-'.length));
      expect(Number(el.getAttribute('data-value'))).toBe(D[i - 1]);
      // Two significant figures of the percentage, with the catalogue's " %".
      const pct = Number((100 * (D[i - 1]! / max)).toPrecision(2));
      expect(el.textContent).toBe(`${pct} %`);
    }
    // The paper's Table 2(a), in percent: 100, 14, 3.7, 0.99, 0.28 from k outwards.
    const text = (i: number) => q(`[data-testid="segment-label-${i}"]`)[0]!.textContent;
    expect([5, 7, 8, 9, 10].map(text)).toEqual(['100 %', '14 %', '3.7 %', '0.99 %', '0.28 %']);
  });

  for (const preset of ['fig2', 'fig3', 'letter-s'])
    for (const width of [720, 360])
      it(`${preset} at ${width} px: no shown label covers a P/Q label, a mark or another one`, () => {
        const { figure, q } = setup(presetState(preset)!, width);
        const scene = figure.labelScene!;
        const pq = scene.labels.flatMap((l, j) =>
          scene.placed[j]!.shown ? [boxAt(l, scene.placed[j]!.cx, scene.placed[j]!.cy)] : [],
        );
        const hard = scene.obstacles.filter((o) => o.hard);
        const shown = q('.ks-seg-label').filter((el) => el.getAttribute('data-shown') === 'true');
        // The nearest segments are labelled, not dropped (at least the knot's own two and two more).
        expect(shown.length).toBeGreaterThanOrEqual(4);
        const boxes = shown.map(labelBox);
        for (const b of boxes) {
          for (const o of [...pq, ...hard]) expect(overlapArea(b, o)).toBe(0);
          expect(b.x0 >= 0 && b.y0 >= 0 && b.x1 <= width).toBe(true);
        }
        for (let a = 0; a < boxes.length; a++)
          for (let b = a + 1; b < boxes.length; b++)
            expect(overlapArea(boxes[a]!, boxes[b]!)).toBe(0);
        figure.destroy();
      });

  it('follow a drag frame: the moved segments keep their Dᵢ and move with the curve', () => {
    const { figure, model, q } = setup(presetState('fig2')!);
    const at = () => q('[data-testid="segment-label-7"]')[0]!.getAttribute('y');
    const y0 = at();
    const { from, count } = shiftKnot(model, 0, -4);
    figure.update(model, from, count);
    expect(at()).not.toBe(y0);
    expect(Number(q('[data-testid="segment-label-7"]')[0]!.getAttribute('data-value'))).toBe(
      model.exact!.D[6],
    );
  });
});

describe('magnify the change', () => {
  it('×10 draws Q_{k±1} and Q_k true, the rest before + 10·(after − before); the true curve and marks keep their data', () => {
    const { box, figure, layer, model, q } = setup(presetState('fig2')!);
    const trueD = q('[data-testid="curve-after"]')[0]!.getAttribute('d');
    const hooks = () =>
      q('[data-testid^="ctrl-after-"]').map((e) => [
        e.getAttribute('data-x'),
        e.getAttribute('data-y'),
      ]);
    const before = hooks();
    layer.setFactor(10);
    expect(box.classList.contains('ks-magnified')).toBe(true);
    // The oracle, from the model's arrays: Q + 10·ΔQ, ΔQ = after − before, each coordinate, but
    // Q_5, Q_6, Q_7 (k ± 1) true. At ×10 no point passes |ΔQ_6|: 10 × 0.124 < √3.
    const q0 = model.controlBefore;
    const expected = model.controlAfter.map((a, c) =>
      Math.abs((c >> 1) - 6) <= 1 ? a : q0[c]! + 10 * (a - q0[c]!),
    );
    expect(
      Math.max(...expected.map((v, c) => Math.abs(v - model.controlAfter[c]!))),
    ).toBeGreaterThan(1);
    const got = layer.magnified!;
    for (let c = 0; c < expected.length; c++) expect(got[c]).toBeCloseTo(expected[c]!, 12);
    // n = 12: the window is the whole curve. Its path, one C per segment 1 … 10, is the
    // B-spline of Q + 10·ΔQ: each Bézier at t is evaluate() of that segment at t, in pixels.
    const d = q('.ks-mag-curve')[0]!.getAttribute('d')!;
    const nums = (d.match(/-?\d+(\.\d+)?(e-?\d+)?/g) ?? []).map(Number);
    expect(d.match(/C/g)).toHaveLength(10);
    const { sx, sy } = figure.scene;
    for (let s = 1; s <= 10; s++) {
      // Start point: the previous C's end (or the M); then the three points of this C.
      const at = 2 + 6 * (s - 1);
      const p = [nums.slice(at - 2, at), nums.slice(at, at + 2), nums.slice(at + 2, at + 4)];
      p.push(nums.slice(at + 4, at + 6));
      for (const t of [0, 0.25, 0.5, 0.8, 1]) {
        const w = [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3];
        const bx = w.reduce((sum, wj, j) => sum + wj * p[j]![0]!, 0);
        const by = w.reduce((sum, wj, j) => sum + wj * p[j]![1]!, 0);
        const e = evaluate(expected, 'open', s, t);
        expect(Math.abs(bx - sx(e.x))).toBeLessThan(0.01);
        expect(Math.abs(by - sy(e.y))).toBeLessThan(0.01);
      }
    }
    expect(q('[data-testid="magnify-badge"]')[0]!.textContent).toBe('change ×10');
    expect(q('[data-testid="curve-after"]')[0]!.getAttribute('d')).toBe(trueD);
    expect(hooks()).toEqual(before);
    expect(hooks()[6]).toEqual([String(model.controlAfter[12]), String(model.controlAfter[13])]);
    // ×1: the true figure again.
    layer.setFactor(1);
    expect(box.classList.contains('ks-magnified')).toBe(false);
    expect(q('.ks-mag-curve')[0]!.getAttribute('d')).toBeNull();
    expect(q('.ks-mag-mark')).toHaveLength(0);
  });

  it('a drag frame on a 400-knot curve redraws only the window, which stays exact', () => {
    const knots = Array.from({ length: 400 }, (_, j) => `${j},${(j * 7) % 5}`).join(';');
    const r = parseLink(`knots=${knots}&k=200&d=0,1`);
    if (!r.ok) throw new Error(r.error);
    const { figure, layer, model, q } = setup(r.state);
    layer.setFactor(100);
    const rest = q('.ks-mag-rest')[0]!.getAttribute('d');
    const { from, count } = shiftKnot(model as Model, 0.5, 0.25);
    figure.update(model, from, count);
    const full = magnifyMove(model, 100);
    const got = layer.magnified!;
    for (let i = 200 - MAGNIFY_WINDOW; i <= 200 + MAGNIFY_WINDOW; i++) {
      expect(got[2 * i]).toBe(full[2 * i]);
      expect(got[2 * i + 1]).toBe(full[2 * i + 1]);
    }
    // Outside the window (not redrawn) the true change is below (2 − √3)^24 ≈ 1.9·10⁻¹⁴ of ΔP
    // (MAGNIFY_WINDOW's comment), so the magnified one is far below a pixel.
    expect((2 - Math.sqrt(3)) ** MAGNIFY_WINDOW).toBeCloseTo(1.876e-14, 16);
    const dP = Math.hypot(...model.d);
    for (let i = 0; i < full.length / 2; i++)
      if (Math.abs(i - 200) > MAGNIFY_WINDOW)
        for (const c of [2 * i, 2 * i + 1])
          expect(Math.abs(model.controlAfter[c]! - model.controlBefore[c]!)).toBeLessThan(
            1.9e-14 * dP,
          );
    const px = figure.scene.sx(1) - figure.scene.sx(0);
    let worst = 0;
    for (let c = 0; c < full.length; c++) worst = Math.max(worst, Math.abs(got[c]! - full[c]!));
    expect(worst * px).toBeLessThan(1e-3);
    // The frame's path is the window's segments only; the rest is the one drawn at render.
    const segments = (q('.ks-mag-curve')[0]!.getAttribute('d')!.match(/C/g) ?? []).length;
    expect(segments).toBeLessThanOrEqual(2 * MAGNIFY_WINDOW + 4);
    expect(q('.ks-mag-rest')[0]!.getAttribute('d')).toBe(rest);
  });

  it("control mode: the dragged Q_k's handle stays shown, the other + marks are magnified", () => {
    const s = presetState('fig2')!;
    const { layer, q } = setup({ ...s, mode: 'control', k: 6, d: [0, 5] });
    layer.setFactor(10);
    const handle = q('[data-testid="ctrl-after-6"]')[0]!;
    expect(handle.style.getPropertyValue('visibility')).toBe('visible');
    expect(q('[data-testid="ctrl-after-5"]')[0]!.style.getPropertyValue('visibility')).toBe('');
    layer.setFactor(1);
    expect(handle.style.getPropertyValue('visibility')).toBe('');
  });
});

/** The Béziers of a path d3's curveBasisOpen wrote (M, then one C per segment): [p0, p1, p2, p3] each. */
function beziers(d: string): [number, number][][] {
  const nums = (d.match(/-?\d+(\.\d+)?(e-?\d+)?/g) ?? []).map(Number);
  const out: [number, number][][] = [];
  for (let at = 2; at + 6 <= nums.length; at += 6) {
    const p: [number, number][] = [];
    for (const o of [-2, 0, 2, 4]) p.push([nums[at + o]!, nums[at + o + 1]!]);
    out.push(p);
  }
  return out;
}

/** A Bézier's point at t. */
function bezierAt(p: [number, number][], t: number): [number, number] {
  const w = [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3];
  return [0, 1].map((c) => w.reduce((sum, wj, j) => sum + wj * p[j]![c]!, 0)) as [number, number];
}

describe('looking is not moving; the magnified curve stays in the figure (issue 25)', () => {
  it('with ΔP = 0 the segment labels are placed but none is shown; the first drag frame shows them', () => {
    const { box, figure, model, q } = setup({ ...presetState('fig2')!, d: [0, 0] });
    const group = box.querySelector('.ks-seg-labels')!;
    expect(q('.ks-seg-label').length).toBeGreaterThan(0);
    expect(group.getAttribute('visibility')).toBe('hidden');
    expect(box.querySelectorAll('.ks-figure path.ks-band')).toHaveLength(0);
    const { from, count } = shiftKnot(model, 0, 3);
    figure.update(model, from, count);
    expect(group.getAttribute('visibility')).toBeNull();
    expect(box.querySelectorAll('.ks-figure-underlay path.ks-band').length).toBeGreaterThan(0);
  });

  for (const preset of ['fig2', 'zigzag'])
    it(`${preset} ×100: every drawn segment meets the figure, each label sits on its own drawn segment`, () => {
      const { figure, layer, model, q } = setup(presetState(preset)!, 390);
      layer.setFactor(100);
      const { width, height } = figure.scene;
      // n + 1 control points: the window is the whole curve, one C per segment 1 … n − 2.
      const drawn = beziers(q('.ks-mag-curve')[0]!.getAttribute('d')!);
      expect(drawn).toHaveLength(model.n - 2);
      drawn.forEach((p, j) => {
        const pts = Array.from({ length: 41 }, (_, s) => bezierAt(p, s / 40));
        const xs = pts.map((v) => v[0]);
        const ys = pts.map((v) => v[1]);
        const meets =
          Math.max(...xs) >= 0 &&
          Math.min(...xs) <= width &&
          Math.max(...ys) >= 0 &&
          Math.min(...ys) <= height;
        expect(meets, `segment ${j + 1}`).toBe(true);
      });
      const labels = q('.ks-seg-label');
      expect(labels.length).toBeGreaterThan(4);
      for (const el of labels) {
        const i = Number(el.getAttribute('data-testid')!.slice('segment-label-'.length));
        const anchor = [
          Number(el.getAttribute('data-anchor-x')),
          Number(el.getAttribute('data-anchor-y')),
        ];
        const mid = bezierAt(drawn[i - 1]!, 0.5);
        expect(Math.hypot(anchor[0]! - mid[0], anchor[1]! - mid[1]), `label ${i}`).toBeLessThan(
          0.05,
        );
      }
      figure.destroy();
    });
});
