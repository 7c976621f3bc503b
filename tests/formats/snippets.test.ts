// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { parseLink } from '../../src/formats/link.ts';
import {
  elementSnippet,
  escapeHtml,
  iframeSnippet,
  iframeSrc,
  type ShareChoices,
  shareAttributes,
  shareLink,
} from '../../src/formats/snippets.ts';
import { presetState } from '../../src/model/presets.ts';
import type { AppState } from '../../src/model/state.ts';
import { DEFAULT_PANELS, PANEL_IDS } from '../../src/parts/registry.ts';

const all: ShareChoices = {
  panels: new Set(DEFAULT_PANELS),
  defaults: DEFAULT_PANELS,
  all: PANEL_IDS,
  params: { step: null, exercise: null },
  toolbar: 'full',
  readonly: false,
  lang: 'en',
  title: 'knotshift',
};
// Knots whose shortest decimal forms are long, tiny, huge and negative: each must come back exact.
const odd: AppState = {
  curve: 'closed',
  knots: new Float64Array([0.1 + 0.2, -1 / 3, 1e21, 5e-324, 123.456789012345, -0, 7, 2 ** 0.5]),
  k: 2,
  d: [Math.PI, -Math.E],
};

describe('share snippets', () => {
  it('escape every character that could end an attribute or start a tag', () => {
    expect(escapeHtml(`"'<>&`)).toBe('&quot;&#39;&lt;&gt;&amp;');
  });

  it('write the state exactly: the link, the attributes and the iframe query read back to the same numbers', () => {
    const back = (text: string) => {
      const r = parseLink(text);
      if (!r.ok) throw new Error(r.error);
      return r.state;
    };
    const link = shareLink('https://school.example/ks/index.html?lang=ja&present#old', odd, 'en');
    // The page's presentation mode is the teacher's view, not the figure: the link leaves it out.
    expect(
      link.startsWith('https://school.example/ks/index.html?lang=en#curve=closed&knots='),
    ).toBe(true);
    const fromLink = back(link.slice(link.indexOf('#')));
    expect([...fromLink.knots]).toEqual([...odd.knots].map((v) => (Object.is(v, -0) ? 0 : v)));
    expect([fromLink.k, fromLink.d]).toEqual([odd.k, odd.d]);
    // The page's teaching keys ride after the figure's, and leave the figure's as they were.
    const page = 'https://school.example/ks/index.html?lang=ja&present#old';
    const taught = shareLink(page, odd, 'en', '&step=3');
    expect(taught).toBe(`${link}&step=3`);
    const attrs = new Map(shareAttributes(odd, all));
    const fromAttrs = back(
      ['curve', 'knots', 'k', 'd'].map((k) => `${k}=${attrs.get(k)}`).join('&'),
    );
    expect([...fromAttrs.knots]).toEqual([...fromLink.knots]);
    // The iframe's query as embed.html reads it (URLSearchParams: '+' would be a space there).
    const query = new URL(iframeSrc('https://school.example/ks/', odd, all)).searchParams;
    expect(query.get('knots')).toBe(attrs.get('knots'));
    expect(query.get('knots')).toContain('1e+21');
  });

  it('carry the degree, spacing and ends (issue 27) in the link, the attributes and the iframe', () => {
    const s: AppState = { ...presetState('fig2')!, degree: 5, spacing: 'chord', end: 'natural' };
    const want = { degree: 5, spacing: 'chord', end: 'natural' };
    const read = (text: string) => {
      const r = parseLink(text);
      if (!r.ok) throw new Error(r.error);
      return { degree: r.state.degree, spacing: r.state.spacing, end: r.state.end };
    };
    const link = shareLink('https://school.example/ks/', s, 'en');
    expect(read(link.slice(link.indexOf('#')))).toEqual(want);
    const attrs = shareAttributes(s, all);
    const figureKeys = attrs.filter(([k]) => k !== 'lang');
    expect(read(figureKeys.map(([k, v]) => `${k}=${v}`).join('&'))).toEqual(want);
    expect(elementSnippet('https://school.example/ks/', s, all)).toMatch(
      /degree="5"[^>]*spacing="chord"/,
    );
    const query = new URL(iframeSrc('https://school.example/ks/', s, all)).searchParams;
    expect([query.get('degree'), query.get('spacing'), query.get('end')]).toEqual([
      '5',
      'chord',
      'natural',
    ]);
    // The paper's cubic leaves them out, as an old link never had them.
    const paper = shareAttributes(presetState('fig2')!, all).map(([k]) => k);
    expect(paper).not.toContain('degree');
    expect(paper).not.toContain('spacing');
  });

  it('carry a teacher’s set (with the exercise panel) and the lock (not when read-only)', () => {
    const fig2 = presetState('fig2')!;
    const params = { step: null, exercise: null, set: 'eyJ2ZXJzaW9uIjoxfQ', lock: 'mode,end' };
    const attrs = (c: Partial<ShareChoices>) =>
      new Map(shareAttributes(fig2, { ...all, params, ...c }));
    const shown = attrs({ panels: new Set(['figure', 'exercise']) });
    expect(shown.get('exercise-set')).toBe('eyJ2ZXJzaW9uIjoxfQ');
    expect(shown.get('lock')).toBe('mode,end');
    expect(attrs({}).has('exercise-set')).toBe(false);
    expect(attrs({ readonly: true }).has('lock')).toBe(false);
  });

  it('leave out defaults and say what differs: panels, toolbar, readonly, lang', () => {
    const fig2 = presetState('fig2')!;
    const names = (c: Partial<ShareChoices>) =>
      shareAttributes(fig2, { ...all, ...c })
        .map(([k, v]) => (v === null ? k : `${k}=${v}`))
        .slice(4);
    expect(names({})).toEqual(['lang=en']);
    expect(names({ panels: new Set(['figure']), toolbar: 'minimal' })).toEqual([
      'panels=figure',
      'lang=en',
    ]);
    expect(names({ panels: new Set(['figure']), toolbar: 'full' })).toEqual([
      'panels=figure',
      'toolbar=full',
      'lang=en',
    ]);
    expect(names({ panels: new Set(['errata', 'figure']), toolbar: 'none', lang: 'ja' })).toEqual([
      'panels=figure,errata',
      'toolbar=none',
      'lang=ja',
    ]);
    expect(names({ readonly: true, toolbar: 'minimal' })).toEqual(['readonly', 'lang=en']);
  });

  it('load the element with CORS, and with the build’s integrity when there is one', () => {
    const base = 'https://school.example/knotshift/';
    const script = (html: string) => html.split('\n')[0];
    expect(script(elementSnippet(base, odd, all))).toBe(
      '<script type="module" src="https://school.example/knotshift/knotshift-embed.js" crossorigin></script>',
    );
    const sri = `sha384-${'Ab+/'.repeat(16)}`;
    expect(script(elementSnippet(base, odd, all, sri))).toBe(
      `<script type="module" src="https://school.example/knotshift/knotshift-embed.js" crossorigin integrity="${sri}"></script>`,
    );
    // A value that is not an SRI hash is refused, not written into the snippet.
    expect(() => elementSnippet(base, odd, all, 'sha384-x" onload="alert(1)')).toThrow(
      /integrity must be sha384-/,
    );
    expect(() => elementSnippet(base, odd, all, `sha256-${'A'.repeat(43)}=`)).toThrow(
      /integrity must be sha384-/,
    );
  });

  it('stay inert whatever the base URL and the title hold', () => {
    const base = 'https://x.example/a"b<c>&d/';
    const title = `"><script>alert(1)</script><img src=x onerror=alert(2)>&'`;
    const html = `${elementSnippet(base, odd, { ...all, title })}\n${iframeSnippet(base, odd, { ...all, title })}`;
    // A template's content is parsed as HTML but inert (nothing loads, nothing runs).
    const template = document.createElement('template');
    template.innerHTML = html;
    const doc = template.content;
    expect([...doc.querySelectorAll('*')].map((e) => e.localName)).toEqual([
      'script',
      'knot-shift-demo',
      'iframe',
      'script',
    ]);
    // The iframe's script is ours, character for character: the title never reaches it.
    const sizing = doc.querySelectorAll('script')[1]!;
    expect(sizing.textContent).not.toContain('alert');
    expect(sizing.textContent).toMatch(
      /^\(function\(\)\{var f=document\.querySelector\('iframe\[data-knotshift-frame="ks-[0-9a-f]{8}"\]'\);/,
    );
    const frame = doc.querySelector('iframe')!;
    expect(frame.getAttribute('title')).toBe(title);
    expect(frame.getAttribute('sandbox')).toBe('allow-scripts allow-downloads');
    expect(new URL(frame.getAttribute('src')!).pathname).toBe('/a%22b%3Cc%3E&d/embed.html');
    expect(doc.querySelector('script')!.getAttribute('src')).toBe(
      'https://x.example/a%22b%3Cc%3E&d/knotshift-embed.js',
    );
    expect(doc.querySelector('knot-shift-demo')!.getAttribute('knots')).toBe(
      new Map(shareAttributes(odd, all)).get('knots'),
    );
  });
});

describe('the share dialog’s lesson (issue 22 §3)', () => {
  const fig2 = presetState('fig2')!;
  it('writes present and the steps kept on the element and in the iframe’s query', () => {
    const c: ShareChoices = { ...all, present: true, lessonSteps: ['move', 'why2', 'exercise'] };
    const attrs = new Map(shareAttributes(fig2, c));
    expect(attrs.get('present')).toBeNull();
    expect(attrs.get('lesson-steps')).toBe('move,why2,exercise');
    expect(elementSnippet('https://s.example/ks/', fig2, c)).toMatch(
      / present lesson-steps="move,why2,exercise"/,
    );
    const q = new URL(iframeSrc('https://s.example/ks/', fig2, c)).searchParams;
    expect(q.has('present')).toBe(true);
    expect(q.get('lesson-steps')).toBe('move,why2,exercise');
  });
  it('leaves both out when the lesson is the whole one and not asked for', () => {
    const attrs = new Map(shareAttributes(fig2, { ...all, present: false, lessonSteps: null }));
    expect(attrs.has('present')).toBe(false);
    expect(attrs.has('lesson-steps')).toBe(false);
  });
  it('opens the link in presentation mode only when asked', () => {
    const page = 'https://school.example/ks/index.html?present';
    expect(new URL(shareLink(page, fig2, 'en')).searchParams.has('present')).toBe(false);
    const on = new URL(shareLink(page, fig2, 'en', '&lesson-steps=move%2Cx10', true));
    expect(on.searchParams.has('present')).toBe(true);
    expect(on.hash).toContain('&lesson-steps=move%2Cx10');
  });
});
