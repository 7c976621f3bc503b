// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { KnotShiftDemo } from '../../src/embed/index.ts';

describe('<knot-shift-demo> in a framework', () => {
  it('has no member named after one of its attributes, beyond what HTMLElement reflects', () => {
    // React 19 and Vue set a prop as a property when `name in element`, else as an attribute;
    // a method called `panels` was overwritten by panels="figure" and the element never drew.
    const own = new Set<string>();
    for (let p = KnotShiftDemo.prototype; p !== HTMLElement.prototype; p = Object.getPrototypeOf(p))
      for (const name of Object.getOwnPropertyNames(p)) own.add(name);
    const clashes = KnotShiftDemo.observedAttributes.filter(
      (name) => own.has(name) && !(name in HTMLElement.prototype),
    );
    expect(clashes).toEqual([]);
    expect(KnotShiftDemo.observedAttributes).toContain('panels');
  });

  it('draws when a framework assigns every attribute as a property before connecting it', () => {
    const el = document.createElement('knot-shift-demo') as KnotShiftDemo & Record<string, unknown>;
    for (const name of KnotShiftDemo.observedAttributes)
      if (name in el && name !== 'lang') el[name] = 'figure';
    el.setAttribute('panels', 'figure');
    document.body.append(el);
    expect(el.shadowRoot!.querySelector('[data-testid="knot-6"]')).not.toBeNull();
    el.remove();
  });
});

describe('<knot-shift-demo> moved in the document', () => {
  it('keeps its state and one container, however often it is moved', () => {
    const a = document.createElement('div');
    const b = document.createElement('div');
    document.body.append(a, b);
    const el = document.createElement('knot-shift-demo') as KnotShiftDemo;
    el.setAttribute('panels', 'figure');
    a.append(el);
    el.moveKnot(6, 2, 0);
    const state = el.state;
    for (let i = 0; i < 5; i++) (i % 2 ? a : b).append(el);
    expect(el.state).toEqual(state);
    expect(el.shadowRoot!.children).toHaveLength(1);
    expect(el.shadowRoot!.querySelectorAll('[data-testid="knot-6"]')).toHaveLength(1);
    a.remove();
    b.remove();
  });
});
