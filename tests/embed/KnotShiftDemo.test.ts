// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { KnotShiftDemo } from '../../src/embed/index.ts';

describe('<knot-shift-demo> in a framework', () => {
  it('has no member named after one of its attributes but the properties that reflect them', () => {
    // React 19 and Vue set a prop as a property when `name in element`, else as an attribute;
    // a method called `panels` was overwritten by panels="figure" and the element never drew.
    // Each attribute is now a property that writes the attribute (attributes.ts), nothing else.
    const own = new Map<string, PropertyDescriptor>();
    for (let p = KnotShiftDemo.prototype; p !== HTMLElement.prototype; p = Object.getPrototypeOf(p))
      for (const name of Object.getOwnPropertyNames(p))
        own.set(name, Object.getOwnPropertyDescriptor(p, name)!);
    const notReflecting = KnotShiftDemo.observedAttributes.filter((name) => {
      if (name === 'lang') return false; // HTMLElement's own
      const camel = name.replace(/-(\w)/g, (_, c: string) => c.toUpperCase());
      const d = own.get(camel);
      return !d?.get || !d.set;
    });
    expect(notReflecting).toEqual([]);
    expect(KnotShiftDemo.observedAttributes).toContain('panels');
  });

  it('reflects each attribute as a property: strings and null, flags as booleans', () => {
    const el = document.createElement('knot-shift-demo');
    expect(el.panels).toBeNull();
    el.panels = 'figure,table1';
    expect(el.getAttribute('panels')).toBe('figure,table1');
    el.setAttribute('toolbar', 'none');
    expect(el.toolbar).toBe('none');
    el.toolbar = null;
    expect(el.hasAttribute('toolbar')).toBe(false);
    expect(el.readonly).toBe(false);
    el.readonly = true;
    expect(el.getAttribute('readonly')).toBe('');
    el.readonly = false;
    expect(el.hasAttribute('readonly')).toBe(false);
    // React writes a boolean prop given as "" so; the attribute would be on, and so is the property.
    (el as unknown as { present: unknown }).present = '';
    expect(el.hasAttribute('present')).toBe(true);
    el.k = '3';
    expect(el.getAttribute('k')).toBe('3');
    el.lang = 'ja';
    expect(el.getAttribute('lang')).toBe('ja');
  });

  it('draws when a framework assigns every attribute as a property before connecting it', () => {
    const el = document.createElement('knot-shift-demo');
    const props = el as unknown as Record<string, unknown>;
    for (const name of KnotShiftDemo.observedAttributes)
      if (name in el && name !== 'lang') props[name] = 'figure';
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
