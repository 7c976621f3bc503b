// @vitest-environment happy-dom
import { describe, expect, it, vi } from 'vitest';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { NUMBER_OFFSET, SegmentNumbers } from '../../../src/parts/exercise/segmentNumbers.ts';
import { evaluate, segmentCount } from '../../../src/spline/index.ts';
import { Scene } from '../../../src/view/figure/scene.ts';

// Issue 25 §4: the segment question numbers the segments on the figure (the paper's i, P_i → P_{i+1}),
// each at the middle of its segment of the before-curve, set off from it; a tap picks one.

function setup() {
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  document.body.append(svg);
  const scene = new Scene();
  scene.sx.domain([0, 100]).range([0, 600]);
  scene.sy.domain([0, 100]).range([600, 0]);
  const pick = vi.fn();
  return { svg, scene, pick, numbers: new SegmentNumbers(svg, scene, { pick }) };
}

describe('the segment numbers', () => {
  for (const id of ['fig2', 'fig3'] as const)
    it(`number every segment of ${id} in the paper's order, beside the middle of each`, () => {
      const { svg, scene, numbers } = setup();
      const model = buildModel(presetState(id)!);
      numbers.show(model);
      const count = segmentCount(model.n, model.curve);
      const gs = [...svg.querySelectorAll<SVGGElement>('[data-segment]')];
      expect(gs).toHaveLength(count);
      expect(gs.map((g) => g.textContent)).toEqual(
        Array.from({ length: count }, (_, s) => String(model.first + s)),
      );
      for (const g of gs) {
        const i = Number(g.getAttribute('data-segment'));
        // The before-curve's own point P_i(½), by the library's evaluate (not the layer's sum).
        const { x, y } = evaluate(model.controlBefore, model.curve, i, 0.5);
        const [tx, ty] = /translate\(([^,]+),([^)]+)\)/
          .exec(g.getAttribute('transform')!)!
          .slice(1)
          .map(Number);
        expect(Math.hypot(tx! - scene.sx(x), ty! - scene.sy(y)), `segment ${i}`).toBeCloseTo(
          NUMBER_OFFSET,
          6,
        );
      }
      expect(svg.lastElementChild?.getAttribute('data-testid')).toBe('segment-numbers');
    });

  it('a click on a number picks its segment; hide takes them all away', () => {
    const { svg, numbers, pick } = setup();
    numbers.show(buildModel(presetState('fig2')!));
    svg
      .querySelector('[data-segment="7"] text')!
      .dispatchEvent(new MouseEvent('click', { bubbles: true }));
    expect(pick).toHaveBeenCalledWith(7);
    numbers.hide();
    expect(svg.querySelector('[data-segment]')).toBeNull();
    expect(svg.querySelector('[data-testid="segment-numbers"]')).toBeNull();
    numbers.draw(); // nothing to draw
    expect(svg.querySelector('[data-segment]')).toBeNull();
  });

  it('a curve with fewer segments drops the extra numbers', () => {
    const { svg, numbers } = setup();
    numbers.show(buildModel(presetState('fig2')!));
    numbers.show(buildModel(presetState('circle')!));
    const c = buildModel(presetState('circle')!);
    expect(svg.querySelectorAll('[data-segment]')).toHaveLength(segmentCount(c.n, c.curve));
  });
});
