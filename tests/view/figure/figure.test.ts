// @vitest-environment happy-dom
import { Window } from 'happy-dom';
import { describe, expect, it } from 'vitest';
import { buildModel, type Model } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import type { AppState } from '../../../src/model/state.ts';
import { evaluate } from '../../../src/spline/index.ts';
import type { FigureHandlers } from '../../../src/view/figure/figure.ts';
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
    const p = evaluate(model.controlAfter, 'open', 4, 0.6);
    const on: [number, number] = [x0 + s * p.x, y0 - s * p.y];
    figure.element.dispatchEvent(mouse('dblclick', on));
    figure.element.dispatchEvent(mouse('dblclick', [-50, -50]));
    box.querySelector('[data-testid="knot-4"]')!.dispatchEvent(mouse('dblclick', on));
    figure.render(model, null, { arrows: false, labels: true, readonly: true });
    figure.element.dispatchEvent(mouse('dblclick', on));
    expect(h.log).toEqual(['insert 4 0.6']);
  });
});
