// @vitest-environment happy-dom
import { describe, expect, it, vi } from 'vitest';
import { presetState } from '../../../src/model/presets.ts';
import { GUESS_STEP, GuessMarker, TOUCH_LIFT } from '../../../src/parts/exercise/guessMarker.ts';
import { exportSvg } from '../../../src/view/export/svg.ts';
import { Scene } from '../../../src/view/figure/scene.ts';

function setup() {
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  document.body.append(svg);
  const scene = new Scene();
  scene.sx.domain([0, 100]).range([0, 600]);
  scene.sy.domain([0, 100]).range([600, 0]); // y up
  const submit = vi.fn();
  const strings = {
    marker: (l: string, x: string, y: string) => `guess ${l} ${x} ${y}`,
    truth: (l: string, x: string, y: string) => `true ${l} ${x} ${y}`,
  };
  const marker = new GuessMarker(svg, scene, strings, { submit });
  return { svg, scene, marker, submit };
}

const key = (el: Element, k: string, shiftKey = false) => {
  const e = new KeyboardEvent('keydown', { key: k, shiftKey, bubbles: true, cancelable: true });
  el.dispatchEvent(e);
  return e;
};

describe('the guess marker', () => {
  it('is drawn at its model point with the figure’s scales, on top of the figure', () => {
    const { svg, marker } = setup();
    expect(svg.querySelector('[data-testid="exercise-answer"]')).toBeNull();
    svg.append(document.createElementNS('http://www.w3.org/2000/svg', 'g'));
    marker.show([10, 20], 'Q₇′');
    const h = svg.querySelector('[data-testid="exercise-answer"]')!;
    expect(h.getAttribute('transform')).toBe('translate(60,480)');
    expect(svg.lastElementChild).toBe(h.parentElement);
    expect(h.getAttribute('aria-label')).toBe('guess Q₇′ 10.00 20.00');
    expect(h.getAttribute('tabindex')).toBe('0');
  });

  it('moves by the arrow keys (y up), Shift ×10, Enter submits; the page does not hear them', () => {
    const { svg, marker, submit } = setup();
    const page = vi.fn();
    svg.addEventListener('keydown', page);
    marker.show([10, 20], 'Q₇′');
    const h = marker.element;
    expect(key(h, 'ArrowRight').defaultPrevented).toBe(true);
    key(h, 'ArrowUp', true);
    expect(marker.value()).toEqual([10 + GUESS_STEP, 20 + 10 * GUESS_STEP]);
    key(h, 'ArrowLeft');
    key(h, 'ArrowDown', true);
    expect(marker.value()).toEqual([10, 20]);
    expect(h.getAttribute('data-y')).toBe('20');
    key(h, 'Enter');
    expect(submit).toHaveBeenCalledTimes(1);
    expect(page).not.toHaveBeenCalled();
    // Other keys are the page's (Tab, shortcuts).
    expect(key(h, 'Tab').defaultPrevented).toBe(false);
    expect(page).toHaveBeenCalledTimes(1);
  });

  it('reveals the true point and a line to it, and then keeps the guess where it was', () => {
    const { svg, marker } = setup();
    marker.show([10, 20], 'Q₇′');
    marker.reveal([15, 20]);
    const t = svg.querySelector('[data-testid="exercise-true"]')!;
    expect([t.getAttribute('cx'), t.getAttribute('cy')]).toEqual(['90', '480']);
    expect([t.getAttribute('data-x'), t.getAttribute('data-y')]).toEqual(['15', '20']);
    const line = svg.querySelector('.ks-guess-line')!;
    expect(['x1', 'y1', 'x2', 'y2'].map((a) => line.getAttribute(a))).toEqual([
      '60',
      '480',
      '90',
      '480',
    ]);
    key(marker.element, 'ArrowRight');
    expect(marker.value()).toEqual([10, 20]);
  });

  it('follows a zoom: a new scale moves it at the next draw', () => {
    const { scene, marker } = setup();
    marker.show([10, 20], 'Q₇′');
    scene.sx.range([0, 1200]);
    marker.draw();
    expect(marker.element.getAttribute('transform')).toBe('translate(120,480)');
  });

  it('leaves the figure when hidden (its hook is then no one’s), and with destroy', () => {
    const { svg, marker } = setup();
    marker.show([10, 20], 'Q₇′');
    marker.hide();
    expect(svg.querySelector('[data-testid="exercise-answer"]')).toBeNull();
    expect(marker.value()).toBeNull();
    marker.show([1, 2], 'Q₁′');
    marker.destroy();
    expect(svg.querySelector('.ks-guess-layer')).toBeNull();
  });

  it('is left out of Save SVG as the knots’ touch targets are: no 22 px hit circle', () => {
    const { svg, marker } = setup();
    svg.setAttribute('viewBox', '0 0 600 600');
    marker.show([10, 20], 'Q₇′');
    expect(svg.querySelector('circle[r="22"]')).not.toBeNull();
    const text = exportSvg(svg, presetState('fig2')!, { styles: 'table' });
    const root = new DOMParser().parseFromString(text, 'image/svg+xml').documentElement;
    expect(root.querySelectorAll('circle[r="22"]')).toHaveLength(0);
    expect(root.querySelectorAll('circle[r="9"]')).toHaveLength(1); // the ring is drawn
  });

  it('knows whether the student moved it since it was shown (a reveal needs a move)', () => {
    const { marker } = setup();
    marker.show([10, 20], 'Q₇′');
    expect(marker.moved).toBe(false);
    key(marker.element, 'Enter'); // Enter alone moves nothing
    expect(marker.moved).toBe(false);
    key(marker.element, 'ArrowRight');
    key(marker.element, 'ArrowLeft');
    expect(marker.moved).toBe(true); // moved and back: a guess "it stays" the student made
    marker.show([10, 20], 'Q₈′');
    expect(marker.moved).toBe(false);
  });

  /** The svg drawn at `scale` times its viewBox size, its top left corner at (0, 0). */
  const drawnAt = (svg: SVGSVGElement, scene: Scene, scale: number) => {
    svg.getBoundingClientRect = () =>
      ({ left: 0, top: 0, width: scene.width * scale, height: scene.height * scale }) as DOMRect;
  };

  it('gives the figure’s scale in screen pixels per unit, as drawn', () => {
    const { svg, scene, marker } = setup();
    drawnAt(svg, scene, 1);
    expect(marker.pxPerUnit()).toBeCloseTo(6, 12); // 600 px over 100 units
    drawnAt(svg, scene, 0.5);
    expect(marker.pxPerUnit()).toBeCloseTo(3, 12);
    scene.sx.range([0, 1200]); // a zoom
    expect(marker.pxPerUnit()).toBeCloseTo(6, 12);
  });

  it('on touch holds the ring above the finger, from the first touch to the last move', () => {
    const { svg, scene, marker } = setup();
    drawnAt(svg, scene, 1);
    marker.show([10, 20], 'Q₇′'); // at (60, 480) on screen
    const h = marker.element;
    const pointer = (type: string, x: number, y: number, pointerType: string) =>
      h.dispatchEvent(
        new PointerEvent(type, {
          clientX: x,
          clientY: y,
          pointerId: 1,
          pointerType,
          bubbles: true,
        }),
      );
    const at = () => [scene.sx(marker.value()![0]), scene.sy(marker.value()![1])];
    pointer('pointerdown', 62, 484, 'touch');
    expect(at()[0]).toBeCloseTo(62, 9);
    expect(at()[1]).toBeCloseTo(484 - TOUCH_LIFT, 9);
    pointer('pointermove', 100, 400, 'touch');
    expect(at()[0]).toBeCloseTo(100, 9);
    expect(at()[1]).toBeCloseTo(400 - TOUCH_LIFT, 9);
    pointer('pointerup', 100, 400, 'touch');
    // A mouse is not in the way: the ring goes where the pointer is.
    pointer('pointerdown', 100, 356, 'mouse');
    pointer('pointermove', 120, 300, 'mouse');
    expect(at()[0]).toBeCloseTo(120, 9);
    expect(at()[1]).toBeCloseTo(300, 9);
  });
});
