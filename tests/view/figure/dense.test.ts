// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { buildModel, type Model, setMovedKnot, shiftKnot } from '../../../src/model/model.ts';
import type { AppState } from '../../../src/model/state.ts';
import { type Curve, shiftMultipliers, WINDOW } from '../../../src/spline/index.ts';
import { controlWindow, DENSE, hookedControls } from '../../../src/view/figure/dense.ts';
import type { FigureHandlers } from '../../../src/view/figure/figure.ts';
import { CHUNK } from '../../../src/view/figure/pieces.ts';
import { NO_HANDLERS } from '../handlers.ts';
import { mountFigure } from './mount.ts';

/** `count` knots on a wave, open or closed (a closed one on a circle). */
function wave(count: number, curve: Curve = 'open', k: number | null = null): AppState {
  const knots = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const t = j / count;
    knots[2 * j] = curve === 'open' ? 100 * t : 50 + 40 * Math.cos(2 * Math.PI * t);
    knots[2 * j + 1] =
      curve === 'open' ? 50 + 18 * Math.sin(t * 60) : 50 + 40 * Math.sin(2 * Math.PI * t);
  }
  return { curve, knots, k, d: [0, 0] };
}

const mount = (handlers: FigureHandlers = NO_HANDLERS) => mountFigure(handlers, 900);

const ids = (box: Element, prefix: string) =>
  [...box.querySelectorAll(`[data-testid^="${prefix}"]`)].map((el) =>
    Number(el.getAttribute('data-testid')!.slice(prefix.length)),
  );

/** Sub-paths (M commands) of a path's data. */
const subpaths = (el: Element | null) => (el?.getAttribute('d')?.match(/M/g) ?? []).length;

describe('a dense figure (over DENSE knots)', () => {
  it('keeps the same number of elements at 3,000, 30,000 and 100,000 knots', () => {
    const sizes = [3000, 30_000, 100_000].map((count) => {
      const { box, figure } = mount();
      const model = buildModel(wave(count, 'open', count >> 1));
      figure.render(model, count >> 1, { arrows: true, labels: true });
      const n = box.querySelectorAll('*').length;
      figure.destroy();
      return n;
    });
    // Only the curves' pieces of CHUNK segments (four curves and polygons) grow, a few dozen.
    expect(sizes[1]! - sizes[0]!).toBeLessThanOrEqual(4 * Math.ceil(30_000 / CHUNK));
    // From 10,000 to 100,000 knots (issue 23's bench:load steps) at most +100 elements: pieces of
    // 2,048 segments gave +176.
    expect(sizes[2]! - sizes[0]!).toBeLessThanOrEqual(100);
    expect(Math.max(...sizes)).toBeLessThan(300);
  });

  it('gives handles to the moved and selected knots and their neighbours, and dots to the rest', () => {
    const count = 5000;
    const { box, figure } = mount();
    const model = buildModel(wave(count, 'open', 2000));
    figure.render(model, 3000, { arrows: false, labels: true });
    expect(ids(box, 'knot-')).toEqual([1999, 2000, 2001, 2999, 3000, 3001]);
    // Tab order is the knots' order.
    const order = [...box.querySelectorAll('g.ks-knot')].map((g) => g.getAttribute('data-testid'));
    expect(order).toEqual([
      'knot-1999',
      'knot-2000',
      'knot-2001',
      'knot-2999',
      'knot-3000',
      'knot-3001',
    ]);
    // Every other knot is a dot of the dots path, unless it lands within half a pixel of the last.
    const dots = subpaths(box.querySelector('.ks-knot-dots'));
    expect(dots).toBeGreaterThan(1000);
    expect(dots).toBeLessThanOrEqual(count - 6);
    figure.destroy();
  });

  it("hooks exactly moveKnot's window and the handled knots' control points, the rest in one path", () => {
    const count = 5000;
    const k = 2000;
    const { box, figure } = mount();
    const model = buildModel(wave(count, 'open', k));
    shiftKnot(model, 3, -2);
    figure.render(model, k, { arrows: false, labels: true });
    const expected = hookedControls(model, k, [k - 1, k, k + 1]);
    expect(expected).toEqual(controlWindow(model, k));
    expect(expected).toHaveLength(2 * WINDOW + 1);
    for (const which of ['before', 'after'] as const) {
      expect(ids(box, `ctrl-${which}-`)).toEqual(expected);
      const bulk = box.querySelector(`.ks-marks-${which} .ks-ctrl-bulk`);
      expect(subpaths(bulk)).toBeGreaterThan(1000);
    }
    // The hooks carry the model's values: every one moved by m_i ΔP.
    const m = shiftMultipliers(model.n, k, 'open');
    for (const i of expected) {
      const at = (w: string) => box.querySelector(`[data-testid="ctrl-${w}-${i}"]`)!;
      const dx =
        Number(at('after').getAttribute('data-x')) - Number(at('before').getAttribute('data-x'));
      expect(dx).toBeCloseTo(m[i]! * 3, 12);
    }
    figure.destroy();
  });

  it('wraps the window around a closed curve', () => {
    const model = buildModel(wave(4000, 'closed', 3));
    const w = controlWindow(model, 3);
    expect(w).toHaveLength(2 * WINDOW + 1);
    expect(w).toContain(model.n); // 3 − 32 wraps to the end
    expect(new Set(w).size).toBe(w.length);
  });

  it('a drag takes the nearest knot, with or without a handle, and gives it one', () => {
    const log: string[] = [];
    let active: number | null = null;
    const { box, figure } = mount({
      ...NO_HANDLERS,
      shifting: () => active,
      shiftStart: (k) => {
        active = k;
        log.push(`start ${k}`);
      },
    });
    const model: Model = buildModel(wave(5000, 'open', null));
    figure.render(model, null, { arrows: false, labels: true });
    expect(box.querySelector('[data-testid="knot-1234"]')).toBeNull();
    // Knot 1234's place on screen, from the dots' scale (knot 1 and the figure's fit).
    const svg = figure.element;
    const knot = (k: number) => [
      model.knotsAfter[2 * (k - 1)]!,
      model.knotsAfter[2 * (k - 1) + 1]!,
    ];
    // The figure's scales map model to px; read them from a handle drawn for a selected knot.
    figure.render(model, 1234, { arrows: false, labels: true });
    const dot = box.querySelector('[data-testid="knot-1234"] .ks-knot-dot')!;
    const at = [Number(dot.getAttribute('cx')), Number(dot.getAttribute('cy'))] as const;
    figure.render(model, null, { arrows: false, labels: true });
    expect(box.querySelector('[data-testid="knot-1234"]')).toBeNull();
    svg.dispatchEvent(
      new MouseEvent('mousedown', {
        bubbles: true,
        cancelable: true,
        clientX: at[0],
        clientY: at[1],
        view: window,
      }),
    );
    expect(log).toHaveLength(1);
    const taken = Number(log[0]!.split(' ')[1]);
    // The nearest knot to that point: 1234 itself, or a neighbour drawn on the same pixel.
    const [x, y] = knot(1234);
    const [tx, ty] = knot(taken);
    expect(Math.hypot(tx! - x!, ty! - y!)).toBeLessThan(0.05);
    expect(box.querySelector(`[data-testid="knot-${taken}"]`)).not.toBeNull();
    window.dispatchEvent(new MouseEvent('mouseup', { bubbles: true, view: window }));
    figure.destroy();
  });

  it('up to DENSE knots, every knot and control point has its hooks', () => {
    const { box, figure } = mount();
    const model = buildModel(wave(DENSE, 'open', 10));
    setMovedKnot(model, 10);
    figure.render(model, 10, { arrows: false, labels: false });
    expect(box.querySelectorAll('g.ks-knot')).toHaveLength(DENSE);
    expect(ids(box, 'ctrl-after-')).toHaveLength(model.n + 1);
    expect(box.querySelector('.ks-ctrl-bulk')).toBeNull();
    expect(box.querySelector('.ks-knot-dots')!.getAttribute('d')).toBeNull();
    figure.destroy();
  }, 30_000); // 2,000 handles in happy-dom
});
