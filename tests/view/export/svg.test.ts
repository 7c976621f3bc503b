// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { formatLink, parseLink } from '../../../src/formats/link.ts';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import type { AppState } from '../../../src/model/state.ts';
import { CLASSES, classOf } from '../../../src/view/encoding.ts';
import { exportSvg, normalise, round3 } from '../../../src/view/export/svg.ts';
import { Figure } from '../../../src/view/figure/figure.ts';
import { isCross, isPlus } from '../../marks.ts';
import { NO_HANDLERS } from '../handlers.ts';

/** A live figure of a state (720 px wide) and its export, parsed back by DOMParser. */
function exported(state: AppState, arrows = true) {
  const box = document.createElement('div');
  document.body.append(box);
  const figure = new Figure(box, NO_HANDLERS);
  figure.resize(720);
  figure.render(buildModel(state), state.k, { arrows, labels: true });
  const text = exportSvg(figure.element, state);
  const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
  return { live: figure.element, text, doc, root: doc.documentElement };
}

const fig2 = () => presetState('fig2')!;
/** A presentation attribute's value as the element gets it: its own or its nearest ancestor's. */
const inherited = (el: Element, name: string) => el.closest(`[${name}]`)?.getAttribute(name);
const paths = (root: Element, d: string | ((d: string | null) => boolean)) =>
  [...root.querySelectorAll('path')].filter((p) =>
    typeof d === 'string' ? p.getAttribute('d') === d : d(p.getAttribute('d')),
  );

describe('exportSvg', () => {
  for (const id of ['fig2', 'fig3']) {
    it(`${id}: parses as a standalone SVG document with the live curves`, () => {
      const { live, text, doc, root } = exported(presetState(id)!);
      expect(doc.querySelector('parsererror')).toBeNull();
      expect(text.startsWith('<?xml version="1.0" encoding="UTF-8"?>\n<svg ')).toBe(true);
      expect(root.localName).toBe('svg');
      expect(root.getAttribute('xmlns')).toBe('http://www.w3.org/2000/svg');
      const [w, h] = [live.getAttribute('width'), live.getAttribute('height')];
      expect([root.getAttribute('width'), root.getAttribute('height')]).toEqual([w, h]);
      expect(root.getAttribute('viewBox')).toBe(`0 0 ${w} ${h}`);
      const bg = root.querySelector('rect')!;
      expect([bg.getAttribute('width'), bg.getAttribute('fill')]).toEqual([w, '#ffffff']);
      for (const name of ['curve-before', 'curve-after']) {
        const d = live.querySelector(`[data-testid=${name}]`)!.getAttribute('d')!;
        expect(d).toMatch(/^M/);
        expect(paths(root, d), name).toHaveLength(1);
      }
    });
  }

  it('keeps every mark where the live figure has it (rounded to 3 decimals)', () => {
    const { live, root } = exported(fig2());
    const placed = (svg: Element, shape: (d: string | null) => boolean) =>
      paths(svg, shape).map((p) => round3(p.getAttribute('d')!));
    expect(placed(root, isCross)).toEqual(placed(live, isCross));
    expect(placed(root, isPlus)).toEqual(placed(live, isPlus));
    expect(placed(root, isPlus)).toHaveLength(13);
    const at = (c: Element) => round3(`${c.getAttribute('cx')},${c.getAttribute('cy')}`);
    const dots = [...live.querySelectorAll('.ks-knot-dot')];
    expect(dots).toHaveLength(11);
    const exportedAt = new Set([...root.querySelectorAll('circle')].map(at));
    for (const dot of dots) expect(exportedAt.has(at(dot)), at(dot)).toBe(true);
  });

  it('inlines the styles: no classes, custom properties, test hooks or <style> left', () => {
    const { text, root } = exported(fig2());
    expect(text).not.toMatch(/\bclass=|var\(|data-|tabindex|role=|aria-|<style|style=/);
    const curve = (dash: string | null) =>
      [...root.querySelectorAll('path')].filter(
        (p) =>
          p.getAttribute('stroke-width') === '2' && p.getAttribute('stroke-dasharray') === dash,
      );
    expect(curve(null)[0]!.getAttribute('stroke')).toBe('#1d1d1f'); // before: solid ink
    expect(curve('7 5')[0]!.getAttribute('stroke')).toBe('#0a5bb5'); // after: dashed blue
    // Each + mark is exported in its |m_i|'s encoding class (issue 10: every + was the after-blue).
    const m = buildModel(fig2()).exact!.m;
    const plus = paths(root, isPlus);
    const sorted = (a: (string | null)[]) => [...a].sort();
    expect(sorted(plus.map((p) => p.getAttribute('stroke')))).toEqual(
      sorted(Array.from(m, (v) => classOf(v).colour)),
    );
    expect(sorted(plus.map((p) => p.getAttribute('stroke-width')))).toEqual(
      sorted(Array.from(m, (v) => String(classOf(v).mark))),
    );
    // The bands are opaque, each in its D_i's class colour and width.
    const D = buildModel(fig2()).exact!.D;
    const colours = new Set(CLASSES.map((c) => c.colour));
    const bands = [...root.querySelectorAll('path')].filter(
      (p) => colours.has(p.getAttribute('stroke') ?? '') && !isPlus(p.getAttribute('d')),
    );
    expect(sorted(bands.map((b) => b.getAttribute('stroke')))).toEqual(
      sorted(Array.from(D, (v) => classOf(v).colour).filter((_, j) => D[j]! > 2e-3)),
    );
    for (const b of bands) expect(b.getAttribute('opacity')).toBeNull();
    expect(root.getAttribute('font-family')).toContain('system-ui');
  });

  it('copies the markers it uses, with their paint resolved (no context-stroke)', () => {
    const { text, root } = exported(fig2(), true);
    const ids = new Set([...root.querySelectorAll('[id]')].map((e) => e.id));
    const users = [...root.querySelectorAll('[marker-end]')];
    expect(users.length).toBeGreaterThan(2); // ΔP arrow and ΔQ arrows
    for (const u of users) {
      const id = /^url\(#(.+)\)$/.exec(u.getAttribute('marker-end')!)![1]!;
      expect(ids.has(id), id).toBe(true);
      const head = root.querySelector(`marker[id="${id}"] path`)!;
      expect(head.getAttribute('fill')).toBe(inherited(u, 'stroke'));
    }
    expect(text).not.toContain('context-');
    expect(root.querySelectorAll('marker')).toHaveLength(2); // one per colour, not per arrow
  });

  it('drops hidden elements, touch targets and focus rings', () => {
    const still: AppState = { ...fig2(), k: null, d: [0, 0] };
    const { live, root } = exported(still, false);
    expect(live.querySelectorAll('.ks-knot-hit')).toHaveLength(11);
    expect(root.querySelectorAll('circle')).toHaveLength(11); // the knots' dots only
    expect(paths(root, isPlus)).toHaveLength(0); // after-marks are hidden with no move
    // With no move the after-curve (hidden) has the before-curve's d: only one is drawn.
    const d = live.querySelector('[data-testid=curve-after]')!.getAttribute('d')!;
    expect(paths(root, d)).toHaveLength(1);
    expect(root.querySelectorAll('line')).toHaveLength(0); // no ΔP arrow without a move
    expect(root.querySelectorAll('g:empty')).toHaveLength(0);
  });

  it('names the figure and holds the state link, which reads back to the same state', () => {
    const state = presetState('fig3')!;
    const { root } = exported(state);
    expect(root.querySelector('title')!.textContent).toBe(
      'knotshift — closed curve, n = 11, knot P6 moved by (-12, 6)',
    );
    const desc = root.querySelector('desc')!.textContent!;
    const link = desc.slice(desc.indexOf('#') + 1);
    expect(link).toBe(formatLink(state));
    const back = parseLink(link);
    expect(back.ok && [...back.state.knots]).toEqual([...state.knots]);
  });
});

describe('normalise and round3', () => {
  it('writes colours as hex and lengths without px, so browser and table agree', () => {
    expect(normalise('stroke', 'rgb(29, 29, 31)')).toBe('#1d1d1f');
    expect(normalise('fill', 'rgba(0, 0, 0, 0)')).toBe('none');
    expect(normalise('fill', 'transparent')).toBe('none');
    expect(normalise('stroke-dasharray', '7px, 5px')).toBe('7 5');
    expect(normalise('stroke-width', '2.2px')).toBe('2.2');
    expect(normalise('font-weight', 'bold')).toBe('700');
    expect(normalise('font-family', '"STIX Two Math", serif')).toBe("'STIX Two Math', serif");
  });

  it('rounds to 3 decimals and never writes −0', () => {
    expect(round3('translate(41.46312345,-0.0001)')).toBe('translate(41.463,0)');
    expect(round3('M1e-7,2.5L-3.14159,10')).toBe('M0,2.5L-3.142,10');
  });
});
