// @vitest-environment happy-dom
import { afterEach, describe, expect, it, vi } from 'vitest';
import widget, { stateKey, type WidgetModel } from '../../src/embed/anywidget.ts';
import type { KnotShiftDemo } from '../../src/embed/index.ts';
import type { PlainState } from '../../src/formats/plainState.ts';

/** anywidget's model as far as the front end uses it: values, change events, and what was saved. */
function fakeModel(values: Record<string, unknown>) {
  const listeners = new Map<string, Set<() => void>>();
  const saved: Record<string, unknown>[] = [];
  let pending: Record<string, unknown> = {};
  const model: WidgetModel & { saved: typeof saved; kernelSets(name: string, v: unknown): void } = {
    get: (name) => values[name],
    set: (name, v) => {
      values[name] = v;
      pending[name] = v;
    },
    save_changes: () => {
      saved.push(pending);
      pending = {};
    },
    on: (event, f) => {
      if (!listeners.has(event)) listeners.set(event, new Set());
      listeners.get(event)!.add(f);
    },
    off: (event, f) => listeners.get(event)?.delete(f),
    saved,
    kernelSets(name, v) {
      values[name] = v;
      for (const f of listeners.get(`change:${name}`) ?? []) f();
    },
  };
  return model;
}

const SQUARE: PlainState = {
  curve: 'closed',
  knots: [
    [0, 0],
    [40, 0],
    [40, 40],
    [0, 40],
  ],
  k: 2,
  d: [4, -2],
};

afterEach(() => document.body.replaceChildren());

function show(values: Record<string, unknown>) {
  const model = fakeModel(values);
  const el = document.createElement('div');
  document.body.append(el);
  const cleanup = widget.render({ model, el });
  const demo = el.querySelector('knot-shift-demo') as KnotShiftDemo;
  return { model, el, demo, cleanup };
}

describe('the notebook widget front end', () => {
  it('makes the element with the attribute traits and tells the kernel the drawn state', () => {
    const { model, el, demo } = show({
      preset: 'fig3',
      panels: 'figure',
      lang: null,
      exercise: null,
    });
    expect(el.style.colorScheme).toBe('light');
    expect(demo.getAttribute('preset')).toBe('fig3');
    expect(demo.getAttribute('panels')).toBe('figure');
    expect(demo.hasAttribute('lang')).toBe(false);
    expect(model.saved).toHaveLength(1);
    expect((model.get('state') as PlainState).curve).toBe('closed');
  });

  it('draws a state given from Python, and does not send it back', () => {
    const { model, demo } = show({ state: SQUARE });
    expect(demo.state).toEqual(SQUARE);
    expect(model.saved).toEqual([]);
  });

  it('follows the kernel: a new state redraws, an attribute trait is set or removed', () => {
    const { model, demo } = show({ state: SQUARE, panels: 'figure' });
    model.kernelSets('state', { ...SQUARE, d: [10, 10] });
    expect(demo.state.d).toEqual([10, 10]);
    model.kernelSets('panels', null);
    expect(demo.hasAttribute('panels')).toBe(false);
    model.kernelSets('lang', 'ja');
    expect(demo.getAttribute('lang')).toBe('ja');
  });

  it('sends a change of the element to the kernel once, and not an echo of the same figure', () => {
    const { model, demo } = show({ state: SQUARE });
    demo.moveKnot(1, 3, 4);
    expect(model.saved).toHaveLength(1);
    expect((model.get('state') as PlainState).k).toBe(1);
    const sent = model.saved.length;
    model.kernelSets('state', { ...(model.get('state') as PlainState) });
    expect(model.saved).toHaveLength(sent);
  });

  it('answers a state the element refuses with the drawn one', () => {
    const error = vi.spyOn(console, 'error').mockImplementation(() => {});
    const { model, demo } = show({ state: SQUARE });
    model.kernelSets('state', { ...SQUARE, k: 99 });
    expect(error).toHaveBeenCalledOnce();
    expect(model.get('state')).toEqual(demo.state);
    expect(demo.state).toEqual(SQUARE);
    error.mockRestore();
  });

  it('cleans up: the element goes, the model is no longer listened to', () => {
    const { model, el, cleanup } = show({ state: SQUARE });
    cleanup();
    expect(el.querySelector('knot-shift-demo')).toBeNull();
    expect(() => model.kernelSets('state', { ...SQUARE, d: [1, 1] })).not.toThrow();
    expect(model.saved).toEqual([]);
  });

  it('compares states with their defaults written out', () => {
    expect(stateKey(SQUARE)).toBe(stateKey({ ...SQUARE, mode: 'knot', end: 'paper' }));
    expect(stateKey(SQUARE)).not.toBe(stateKey({ ...SQUARE, d: [0, 0] }));
    expect(stateKey(null)).toBe('');
  });
});
