// The notebook widget's front end (python/, anywidget): one ES module with the element and every
// part inside (vite.lib.config.ts mode `widget`), since anywidget imports it from a blob URL, where
// the element's lazy chunks (./chunks/*.js) would not resolve.
import type { PlainState } from '../formats/plainState.ts';
import './index.ts';
import type { KnotShiftChangeDetail, KnotShiftDemo } from './KnotShiftDemo.ts';

/** The part of anywidget's model this front end uses (AFM: the anywidget front-end module). */
export interface WidgetModel {
  get(name: string): unknown;
  set(name: string, value: unknown): void;
  save_changes(): void;
  on(event: string, callback: () => void): void;
  off(event: string, callback: () => void): void;
}

/** The Python traits that are attributes of the element, by the same names. */
export const ATTRIBUTE_TRAITS = ['preset', 'panels', 'lang', 'exercise'] as const;

/** One text for a state, defaults written out, so two states of the same figure compare equal. */
export function stateKey(s: Partial<PlainState> | null | undefined): string {
  if (!s || typeof s !== 'object' || !('curve' in s)) return '';
  return JSON.stringify([
    s.curve,
    s.knots,
    s.k ?? null,
    s.d ?? [0, 0],
    s.mode ?? 'knot',
    s.end ?? 'paper',
    s.compare ?? 'none',
  ]);
}

/**
 * Draws the widget into `el`: a `<knot-shift-demo>` whose attributes follow the attribute traits
 * and whose state follows the `state` trait both ways. Returns the cleanup anywidget calls.
 */
export function render({ model, el }: { model: WidgetModel; el: HTMLElement }): () => void {
  const demo = document.createElement('knot-shift-demo') as KnotShiftDemo;
  const attribute = (name: (typeof ATTRIBUTE_TRAITS)[number]) => {
    const v = model.get(name);
    if (typeof v === 'string' && v !== '') demo.setAttribute(name, v);
    else demo.removeAttribute(name);
  };
  for (const name of ATTRIBUTE_TRAITS) attribute(name);
  /** Sends the drawn state to the kernel unless it already holds that figure. */
  const send = (s: PlainState) => {
    if (stateKey(s) === stateKey(model.get('state') as PlainState)) return;
    model.set('state', s);
    model.save_changes();
  };
  /** The kernel's state, drawn; one the element refuses is answered with the drawn one. */
  const fromKernel = () => {
    const s = model.get('state') as PlainState | null;
    if (!stateKey(s) || stateKey(s) === stateKey(demo.state)) return;
    try {
      demo.state = s;
    } catch (e) {
      console.error(`knotshift: ${(e as Error).message}`);
      send(demo.state);
    }
  };
  fromKernel();
  const changed = (e: Event) => send((e as CustomEvent<KnotShiftChangeDetail>).detail.state);
  demo.addEventListener('knotshift-change', changed);
  const watchers = ATTRIBUTE_TRAITS.map(
    (name) => [`change:${name}`, () => attribute(name)] as const,
  );
  for (const [event, f] of watchers) model.on(event, f);
  model.on('change:state', fromKernel);
  el.classList.add('knotshift-widget');
  // The element draws on its own light paper: its form controls too, in a dark notebook theme
  // (JupyterLab Dark sets color-scheme: dark, which the shadow tree inherits).
  el.style.colorScheme = 'light';
  el.append(demo);
  // A widget made without a state (a preset, or nothing): the kernel learns the drawn one.
  send(demo.state);
  return () => {
    model.off('change:state', fromKernel);
    for (const [event, f] of watchers) model.off(event, f);
    demo.removeEventListener('knotshift-change', changed);
    demo.remove();
  };
}

export default { render };
