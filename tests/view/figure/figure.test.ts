// @vitest-environment happy-dom
import { Window } from 'happy-dom';
import { describe, expect, it } from 'vitest';
import { buildModel, type Model } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import type { AppState } from '../../../src/model/state.ts';
import { evaluate } from '../../../src/spline/index.ts';
import { type FigureHandlers, loadEdgeMarkers } from '../../../src/view/figure/figure.ts';
import { NO_HANDLERS } from '../handlers.ts';
import { mountFigure } from './mount.ts';

const mount = (handlers: FigureHandlers, doc: Document = document) =>
  mountFigure(handlers, 720, doc);

/** Knot k's drawn centre in px. */
function centre(box: Element, k: number): [number, number] {
  const dot = box.querySelector(`[data-testid="knot-${k}"] .ks-knot-dot`)!;
  return [Number(dot.getAttribute('cx')), Number(dot.getAttribute('cy'))];
}

/** Handlers that keep the gesture like the controller does, and log what the figure reported. */
function controllerLike() {
  const log: string[] = [];
  const gesture = { active: null as number | null };
  const handlers: FigureHandlers = {
    ...NO_HANDLERS,
    shifting: () => gesture.active,
    shiftStart: (k) => {
      gesture.active = k;
      log.push(`start ${k}`);
    },
    shift: (k, dx, dy) => log.push(`shift ${k} ${dx.toFixed(3)} ${dy}`),
    shiftEnd: (k) => {
      gesture.active = null;
      log.push(`end ${k}`);
    },
    insert: (segment, t) => log.push(`insert ${segment} ${t}`),
  };
  return { gesture, log, handlers };
}

const mouse = (type: string, [x, y]: [number, number], view: Window | typeof window = window) =>
  new MouseEvent(type, {
    bubbles: true,
    cancelable: true,
    clientX: x,
    clientY: y,
    view: view as typeof window,
  });

const fig2 = (): AppState => presetState('fig2')!;

describe('Figure', () => {
  it('draws into its container’s own document, not the global one', () => {
    const other = new Window();
    const { box, figure } = mount(NO_HANDLERS, other.document as unknown as Document);
    figure.render(buildModel(fig2()), null, { arrows: true, labels: true });
    const drawn = [...box.querySelectorAll('*')];
    expect(box.querySelectorAll('.ks-ctrl-before, .ks-ctrl-after')).toHaveLength(2 * 13);
    expect(drawn.every((el) => el.ownerDocument === (other.document as unknown))).toBe(true);
    expect(document.querySelector('.ks-figure')).toBeNull();
    void other.happyDOM.close();
  });

  it('reports a drag as shiftStart, shift (model units, y up) and shiftEnd of the nearest knot', () => {
    const h = controllerLike();
    const { box, figure } = mount(h.handlers);
    figure.render(buildModel(fig2()), null, { arrows: false, labels: true });
    const [x, y] = centre(box, 3);
    const knot = box.querySelector('[data-testid="knot-3"]')!;
    knot.dispatchEvent(mouse('mousedown', [x + 2, y]));
    window.dispatchEvent(mouse('mousemove', [x + 12, y + 5]));
    window.dispatchEvent(mouse('mouseup', [x + 12, y + 5]));
    expect(h.log[0]).toBe('start 3');
    expect(h.log[1]).toMatch(/^shift 3 \d+\.\d{3} -\d/);
    expect(h.log[2]).toBe('end 3');
    expect(h.log).toHaveLength(3);
  });

  it('leaves the gesture to the controller: late events after it ended are ignored, and no second drag starts', () => {
    const h = controllerLike();
    const { box, figure } = mount(h.handlers);
    figure.render(buildModel(fig2()), null, { arrows: false, labels: true });
    const at = centre(box, 5);
    const knot = box.querySelector('[data-testid="knot-5"]')!;
    knot.dispatchEvent(mouse('mousedown', at));
    h.gesture.active = null; // the controller ended the shift (pointercancel, blur)
    window.dispatchEvent(mouse('mousemove', [at[0] + 10, at[1]]));
    window.dispatchEvent(mouse('mouseup', [at[0] + 10, at[1]]));
    expect(h.log).toEqual(['start 5']);
    h.gesture.active = 7; // another shift in progress (a key move, another pointer)
    knot.dispatchEvent(mouse('mousedown', at));
    window.dispatchEvent(mouse('mousemove', [at[0] + 10, at[1]]));
    window.dispatchEvent(mouse('mouseup', [at[0] + 10, at[1]]));
    expect(h.log).toEqual(['start 5']);
  });

  it('keeps its scales during and after a shift, however far it went; refits on fitView only', () => {
    const h = controllerLike();
    const { box, figure } = mount(h.handlers);
    figure.render(buildModel(fig2()), 6, { arrows: false, labels: true });
    const before = centre(box, 1);
    const far: Model = buildModel({ ...fig2(), d: [0, 400] });
    h.gesture.active = 6;
    figure.render(far, 6, { arrows: false, labels: true });
    expect(centre(box, 1)).toEqual(before);
    h.gesture.active = null;
    figure.render(far, 6, { arrows: false, labels: true });
    expect(centre(box, 1)).toEqual(before); // issue 10, defect 2: the view never jumps
    figure.fitView();
    expect(centre(box, 1)).not.toEqual(before);
  });

  it('a double click near the curve asks to insert there; on a knot, far away or read-only, not', () => {
    const h = controllerLike();
    const { box, figure } = mount(h.handlers);
    const model = buildModel(fig2());
    figure.render(model, null, { arrows: false, labels: true });
    const dots = [...box.querySelectorAll('.ks-knot-dot')];
    const s =
      (Number(dots[1]!.getAttribute('cx')) - Number(dots[0]!.getAttribute('cx'))) /
      (model.knotsAfter[2]! - model.knotsAfter[0]!);
    const x0 = Number(dots[0]!.getAttribute('cx')) - s * model.knotsAfter[0]!;
    const y0 = Number(dots[0]!.getAttribute('cy')) + s * model.knotsAfter[1]!;
    // Mid-segment: beyond the touch radius of either knot (a fit leaves room: knots ~50 px apart).
    const p = evaluate(model.controlAfter, 'open', 4, 0.5);
    const on: [number, number] = [x0 + s * p.x, y0 - s * p.y];
    figure.element.dispatchEvent(mouse('dblclick', on));
    figure.element.dispatchEvent(mouse('dblclick', [-50, -50]));
    box.querySelector('[data-testid="knot-4"]')!.dispatchEvent(mouse('dblclick', on));
    figure.render(model, null, { arrows: false, labels: true, readonly: true });
    figure.element.dispatchEvent(mouse('dblclick', on));
    expect(h.log).toEqual(['insert 4 0.5']);
  });
});

describe('Figure: looking is not moving, moved control points stay findable (issue 25)', () => {
  it('a press that wanders within the slop reports no shift; past it, the held steps at once', () => {
    const h = controllerLike();
    const { box, figure } = mount(h.handlers);
    figure.render(buildModel(fig2()), null, { arrows: false, labels: true });
    const [x, y] = centre(box, 3);
    const knot = box.querySelector('[data-testid="knot-3"]')!;
    knot.dispatchEvent(mouse('mousedown', [x, y]));
    window.dispatchEvent(mouse('mousemove', [x + 1, y + 1])); // a click's wobble
    window.dispatchEvent(mouse('mouseup', [x + 1, y + 1]));
    expect(h.log).toEqual(['start 3', 'end 3']);
    h.log.length = 0;
    knot.dispatchEvent(mouse('mousedown', [x, y]));
    window.dispatchEvent(mouse('mousemove', [x + 2, y]));
    window.dispatchEvent(mouse('mousemove', [x + 8, y]));
    window.dispatchEvent(mouse('mouseup', [x + 8, y]));
    const s = figure.scene.sx(1) - figure.scene.sx(0);
    expect(h.log).toEqual(['start 3', `shift 3 ${(8 / s).toFixed(3)} 0`, 'end 3']);
  });

  it('with ΔP = 0 (a knot selected, nothing moved) no band is drawn; with a move they are', () => {
    const { box, figure } = mount(NO_HANDLERS);
    figure.render(buildModel({ ...fig2(), d: [0, 0] }), 6, { arrows: true, labels: true });
    expect(box.querySelectorAll('path.ks-band')).toHaveLength(0);
    expect(box.querySelectorAll('.ks-dq-arrow')).toHaveLength(0);
    figure.render(buildModel(fig2()), 6, { arrows: true, labels: true });
    expect(box.querySelectorAll('path.ks-band').length).toBeGreaterThan(4);
  });

  it('a moved control point out of view gets an edge marker and Fit view on the figure, which brings it back', async () => {
    const h = controllerLike();
    const { box, figure } = mount(h.handlers, document);
    figure.render(buildModel(fig2()), 6, { arrows: false, labels: true });
    // Nothing out of view: no markers, no button (their drawing is not even fetched).
    expect(box.querySelector('[data-testid="fit-figure"]')).toBeNull();
    expect(box.querySelector('[data-testid^="edge-marker-"]')).toBeNull();
    // A drag far up: the view stays, Q_6 (and its neighbours) leave it.
    h.gesture.active = 6;
    const far = buildModel({ ...fig2(), d: [0, 120] });
    figure.render(far, 6, { arrows: false, labels: true });
    h.gesture.active = null;
    figure.render(far, 6, { arrows: false, labels: true });
    // The first marker fetches the markers' chunk, then draws.
    await loadEdgeMarkers();
    const button = box.querySelector<HTMLButtonElement>('[data-testid="fit-figure"]')!;
    const { sx, sy, width, height } = figure.scene;
    const q6 = [sx(far.controlAfter[12]!), sy(far.controlAfter[13]!)] as const;
    expect(q6[1]).toBeLessThan(0);
    const marker = box.querySelector('[data-testid="edge-marker-6"]')!;
    expect(marker).not.toBeNull();
    expect(marker.getAttribute('visibility')).toBeNull();
    // Its tip inside the figure, pointing at Q_6.
    const tip = (
      marker
        .querySelector('path')!
        .getAttribute('d')!
        .match(/-?[\d.]+/g) ?? []
    ).map(Number);
    expect(tip[0]).toBeGreaterThanOrEqual(0);
    expect(tip[0]).toBeLessThanOrEqual(width);
    expect(tip[1]).toBeGreaterThanOrEqual(0);
    expect(tip[1]).toBeLessThanOrEqual(height);
    const [ux, uy] = [
      Number(marker.getAttribute('data-dx')),
      Number(marker.getAttribute('data-dy')),
    ];
    const to = [q6[0] - tip[0]!, q6[1] - tip[1]!];
    expect((ux * to[0]! + uy * to[1]!) / Math.hypot(to[0]!, to[1]!)).toBeGreaterThan(0.99);
    expect(box.querySelectorAll('[data-testid^="edge-marker-"]').length).toBeLessThanOrEqual(5);
    expect(button.hidden).toBe(false);
    // d3-drag swallows the click that ends a drag (an earlier test's) until a timeout of 0.
    await new Promise((r) => setTimeout(r, 0));
    button.click();
    const after = [figure.scene.sx(far.controlAfter[12]!), figure.scene.sy(far.controlAfter[13]!)];
    expect(after[1]).toBeGreaterThanOrEqual(0);
    expect(after[0]).toBeLessThanOrEqual(figure.scene.width);
    expect(box.querySelector('[data-testid^="edge-marker-"]')).toBeNull();
    expect(button.hidden).toBe(true);
    figure.destroy();
    expect(box.querySelector('[data-testid="fit-figure"]')).toBeNull();
  });
});
