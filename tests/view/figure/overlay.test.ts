// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { parseLink } from '../../../src/formats/link.ts';
import { buildModel, shiftKnot } from '../../../src/model/model.ts';
import { Figure } from '../../../src/view/figure/figure.ts';
import { NO_HANDLERS } from '../handlers.ts';

/** An open curve of `count` knots with knot count/2 moved, drawn by a Figure 720 px wide. */
function setup(count = 100) {
  const knots = Array.from({ length: count }, (_, j) => `${j},${(j * 7) % 5}`).join(';');
  const r = parseLink(`knots=${knots}&k=${count / 2}&d=0,1`);
  if (!r.ok) throw new Error(r.error);
  const model = buildModel(r.state);
  const box = document.createElement('div');
  document.body.append(box);
  const figure = new Figure(box, NO_HANDLERS);
  figure.resize(720);
  figure.render(model, count / 2, { arrows: true, labels: true });
  const q = (sel: string) => [...box.querySelectorAll(sel)];
  return { model, figure, q };
}

describe('a drag frame in the overlays', () => {
  it('lifts only the window, once per window, and render puts everything back', () => {
    const { model, figure, q } = setup();
    const { from, count } = shiftKnot(model, 0.5, 0.25);
    figure.update(model, from, count);
    // The window's + marks, one path per encoding class: every control point of it once.
    const marks = q('.ks-figure-overlay .ks-ctrl-after');
    expect(marks.length).toBeLessThanOrEqual(5);
    const drawn = marks.map((e) => (e.getAttribute('d') ?? '').split('M').length - 1);
    expect(drawn.reduce((a, b) => a + b, 0)).toBe(2 * count);
    expect(marks.map((e) => 2 * Number(e.getAttribute('data-marks')))).toEqual(drawn);
    expect(q('.ks-figure-overlay .ks-knot.ks-moved')).toHaveLength(1);
    expect(q('.ks-figure .ks-knot.ks-lifted')).toHaveLength(1);
    expect(q('.ks-figure .ks-rest').every((e) => e.getAttribute('visibility') === 'visible')).toBe(
      true,
    );
    const hidden = () =>
      q('.ks-figure .ks-marks-after path').filter((e) => e.getAttribute('visibility') === 'hidden');
    expect(hidden()).toHaveLength(count);
    // Another window in the same gesture: lifted afresh, not on top of the first.
    figure.update(model, from + 3, count);
    expect(q('.ks-figure-overlay .ks-knot.ks-moved')).toHaveLength(1);
    expect(q('.ks-figure-overlay .ks-lifted')).toHaveLength(0);
    expect(hidden()).toHaveLength(count);
    expect(hidden()[0]!.getAttribute('data-testid')).toBe(`ctrl-after-${from + 3}`);
    figure.render(model, 50, { arrows: true, labels: true });
    // The overlays are emptied (the ghost, which keeps its two elements, is hidden).
    expect(q('.ks-figure-overlay .ks-ghost-layer')[0]!.getAttribute('visibility')).toBe('hidden');
    expect(q('.ks-figure-overlay .ks-marks *, .ks-figure-overlay .ks-dq-arrows *')).toHaveLength(0);
    expect(q('.ks-figure-overlay .ks-knot, .ks-figure-underlay path')).toHaveLength(0);
    expect(q('.ks-figure .ks-lifted')).toHaveLength(0);
    expect(hidden()).toHaveLength(0);
    expect(q('.ks-figure .ks-rest').every((e) => e.getAttribute('visibility') === 'hidden')).toBe(
      true,
    );
  });

  it("copies a dense figure's dots as one path of dots, with no halo of their own", () => {
    const { model, figure, q } = setup(400);
    const { from, count } = shiftKnot(model, 0.5, 0.25);
    figure.update(model, from, count);
    // The knots the local curve passes (three past the window on each side): the handled ones
    // (the moved knot and its neighbours) as copies of their handles, the rest as dots.
    const dots = q('.ks-figure-overlay .ks-knots > path.ks-knot-dots');
    expect(dots).toHaveLength(1);
    const handled = q('.ks-figure-overlay .ks-knot');
    expect(handled).toHaveLength(3);
    const drawn = (dots[0]!.getAttribute('d') ?? '').split('M').length - 1;
    expect(drawn + handled.length).toBe(count + 6);
    // A dot drawn on its own would paint its white stroke over its neighbours: a white patch on
    // a dense curve's band of dots.
    expect(q('.ks-figure-overlay .ks-knots > circle')).toHaveLength(0);
    figure.render(model, 200, { arrows: true, labels: true });
    expect(q('.ks-figure-overlay .ks-knots > *')).toHaveLength(0);
  });
});
