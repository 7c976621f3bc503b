// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { Figure, NO_HANDLERS } from '../../../src/view/figure/figure.ts';
import { nearestKnot, pickKnot, placeAt } from '../../../src/view/figure/knots.ts';
import { Scene } from '../../../src/view/figure/scene.ts';
import { TOUCH_RADIUS } from '../../../src/view/figure/touch.ts';

describe('knot handles', () => {
  const model = buildModel(presetState('fig2')!);
  const scene = new Scene();
  scene.resize(720);
  scene.fit(model);
  const px = (k: number) => {
    const j = k - model.first;
    return [scene.sx(model.knotsAfter[2 * j]!), scene.sy(model.knotsAfter[2 * j + 1]!)] as const;
  };

  it('the pick takes the nearest knot within the touch radius, else none', () => {
    const [x, y] = px(4);
    expect(nearestKnot(model, scene, x + 3, y - 2)).toBe(4);
    expect(nearestKnot(model, scene, x, y + TOUCH_RADIUS)).not.toBeNull();
    expect(nearestKnot(model, scene, -TOUCH_RADIUS - 1, -TOUCH_RADIUS - 1)).toBeNull();
    // Halfway between two knots, nudged towards the second: the second.
    const [x2, y2] = px(5);
    const mid = [(x + x2) / 2 + (x2 - x) * 0.01, (y + y2) / 2 + (y2 - y) * 0.01] as const;
    if (Math.hypot(mid[0] - x2, mid[1] - y2) <= TOUCH_RADIUS)
      expect(nearestKnot(model, scene, mid[0], mid[1])).toBe(5);
  });

  it('places circles and label in absolute coordinates, with no transform', () => {
    const svg = document.createElementNS('http://www.w3.org/2000/svg', 'g');
    svg.innerHTML = '<circle/><circle/><text/>';
    placeAt(svg, 12.5, 40);
    const [c0, c1, text] = [...svg.children];
    expect([c0!.getAttribute('cx'), c1!.getAttribute('cy')]).toEqual(['12.5', '40']);
    expect([text!.getAttribute('x'), text!.getAttribute('y')]).toEqual(['12.5', '40']);
    expect(svg.getAttribute('transform')).toBeNull();
  });

  it("a redraw keeps the drag's touch listeners, so a touch drag started before it continues", () => {
    // d3-drag keeps a touch gesture in its behaviour and hears its touchmove on the element it is
    // on: a behaviour per draw, on handles the drag's start redrew, dropped the gesture (issue 10).
    // The one behaviour is on the figure's svg, which no draw replaces.
    const box = document.createElement('div');
    document.body.append(box);
    const figure = new Figure(box, NO_HANDLERS);
    figure.render(model, null, { arrows: false, labels: true });
    type On = { __on?: { type: string; value: unknown }[] };
    const listener = () =>
      (figure.element as unknown as On).__on?.find((l) => l.type === 'touchmove')?.value;
    const before = listener();
    const svg = figure.element;
    expect(before).toBeTypeOf('function');
    figure.render(model, 3, { arrows: false, labels: true });
    figure.render(buildModel({ ...presetState('fig2')!, k: 3 }), 3, {
      arrows: false,
      labels: true,
    });
    expect(listener()).toBe(before);
    expect(box.querySelector('svg.ks-figure')).toBe(svg);
    figure.destroy();
  });
});

describe('pickKnot', () => {
  it('takes the moved knot, then the selected one, on its dot; else the nearest knot', () => {
    const model = buildModel({ ...presetState('fig2')!, k: 6 });
    const scene = new Scene();
    scene.resize(720);
    scene.fit(model);
    const px = (k: number) =>
      [
        scene.sx(model.knotsAfter[2 * (k - 1)]!),
        scene.sy(model.knotsAfter[2 * (k - 1) + 1]!),
      ] as const;
    // Between knots 6 and 7, 5 px from 6 towards 7 but nearer to neither's dot... on 6's dot.
    const [x6, y6] = px(6);
    const [x7, y7] = px(7);
    const u = [(x7 - x6) / Math.hypot(x7 - x6, y7 - y6), (y7 - y6) / Math.hypot(x7 - x6, y7 - y6)];
    const along = (k: number, d: number) => [px(k)[0] + u[0]! * d, px(k)[1] + u[1]! * d] as const;
    expect(pickKnot(model, scene, ...along(6, 5), null)).toBe(6);
    // On knot 7's dot, knot 7 is nearest; selected 7 takes it over the moved knot 6 only within 6 px.
    expect(pickKnot(model, scene, ...along(7, -2), 7)).toBe(7);
    expect(pickKnot(model, scene, ...along(6, 5), 7)).toBe(6);
    // Far from both dots: the nearest.
    expect(pickKnot(model, scene, ...px(3), 7)).toBe(3);
    expect(pickKnot(model, scene, -100, -100, 7)).toBeNull();
  });

  it('on a dense curve the moved knot is taken on its dot though another is nearer', () => {
    const count = 50_000;
    const knots = new Float64Array(2 * count);
    for (let j = 0; j < count; j++)
      [knots[2 * j], knots[2 * j + 1]] = [j / 500, Math.sin(j / 5000)];
    const model = buildModel({ curve: 'open', knots, k: 25_000, d: [0, 0] });
    const scene = new Scene();
    scene.resize(900);
    scene.fit(model);
    const [x, y] = [scene.sx(knots[2 * 24_999]!), scene.sy(knots[2 * 24_999 + 1]!)];
    expect(nearestKnot(model, scene, x + 3, y)).not.toBe(25_000);
    expect(pickKnot(model, scene, x + 3, y, null)).toBe(25_000);
  });
});
