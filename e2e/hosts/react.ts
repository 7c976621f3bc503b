// The React test app (react.html), without JSX: <knot-shift-demo> elements rendered by React 19,
// which sets `preset`, `panels` and `lang` as attributes, `state` as the element's property, and
// listens for knotshift-change through an `onknotshift-change` prop. The app shows the last change
// it received. window.host.render(props) renders synchronously, for the test to drive.
import { createElement as h, useCallback, useState } from 'react';
import { flushSync } from 'react-dom';
import { createRoot } from 'react-dom/client';
import type { KnotShiftChangeDetail, PlainState } from '../../src/embed/index.ts';
import '../../src/embed/index.ts';

/** What the test sets: which elements are mounted (in this order), their preset and A's state. */
export interface HostProps {
  ids: string[];
  preset: string;
  state?: PlainState;
}

function Demo(props: {
  id: string;
  preset: string;
  state: PlainState | undefined;
  onChange: (id: string, e: Event) => void;
}) {
  return h('knot-shift-demo', {
    id: props.id,
    preset: props.preset,
    panels: 'figure',
    lang: 'en',
    // Only when given: React would assign undefined, which the element refuses with a TypeError.
    ...(props.state ? { state: props.state } : {}),
    'onknotshift-change': (e: Event) => props.onChange(props.id, e),
  });
}

function App({ ids, preset, state }: HostProps) {
  const [changes, setChanges] = useState<string[]>([]);
  const onChange = useCallback((id: string, e: Event) => {
    const s = (e as CustomEvent<KnotShiftChangeDetail>).detail.state;
    setChanges((c) => [...c, `${id}: k=${s.k} d=${s.d.join(',')}`]);
  }, []);
  return h(
    'main',
    null,
    h('output', { 'data-testid': 'react-last' }, changes.at(-1) ?? 'none'),
    h('span', { 'data-testid': 'react-count' }, String(changes.length)),
    ids.map((id) =>
      h(Demo, { key: id, id, preset, state: id === 'a' ? state : undefined, onChange }),
    ),
  );
}

const root = createRoot(document.getElementById('root')!);
(window as unknown as { host: { render(props: HostProps): void } }).host = {
  render: (props) => flushSync(() => root.render(h(App, props))),
};
document.body.dataset.ready = 'true';
