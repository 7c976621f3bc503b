// @vitest-environment happy-dom
import { beforeAll, describe, expect, it } from 'vitest';
import { mountApp } from '../../../src/app/mount.ts';
import type { TeachLink } from '../../../src/formats/teachLink.ts';
import { enTeach, type Lang, provideAllLangs } from '../../../src/i18n/all.ts';
import { presetState } from '../../../src/model/presets.ts';
import { PANEL_IDS, preloadParts } from '../../../src/parts/registry.ts';

// Every part's chunk loaded first, so each mounting below builds its parts at once.
beforeAll(async () => {
  provideAllLangs();
  await preloadParts('en');
  await preloadParts('ja');
});

// The exercises in a mounted widget (issue 12 §4): a language switch mounts the widget anew with
// the same teaching parts, and the set goes on where it stood; the score counts each question once.

/** What a host keeps across mountings of one widget: where the parts stand, and their memory. */
interface Teach {
  params: TeachLink;
  keep: Map<string, unknown>;
}
const createTeach = (params: TeachLink): Teach => ({ params: { ...params }, keep: new Map() });

function mount(teach: Teach, lang: Lang = 'en') {
  const root = document.createElement('div');
  document.body.append(root);
  const app = mountApp(root, presetState('fig2')!, {
    lang,
    panels: new Set(PANEL_IDS),
    params: teach.params,
    keep: teach.keep,
    onParams: (p) => {
      teach.params = p;
    },
  });
  const get = (id: string) => root.querySelector<HTMLElement>(`[data-testid="${id}"]`);
  const click = (id: string) => get(id)!.click();
  const score = () => [
    get('exercise-score')?.dataset.correct,
    get('exercise-score')?.dataset.total,
  ];
  const type = (text: string) => {
    (get('exercise-answer') as HTMLInputElement).value = text;
    click('exercise-reveal');
  };
  /** Moves the guess ring by one arrow key (a reveal grades only a moved guess). */
  const nudge = (key = 'ArrowRight') =>
    get('exercise-answer')!.dispatchEvent(
      new KeyboardEvent('keydown', { key, bubbles: true, cancelable: true }),
    );
  const destroy = () => {
    app.destroy();
    root.remove();
  };
  return { root, app, get, click, score, type, nudge, destroy };
}

/** A fresh set (Start from the idle section). */
function started(link: TeachLink = { step: null, exercise: null }) {
  const teach = createTeach(link);
  const w = mount(teach);
  if (w.get('exercise-leave')) w.click('exercise-leave');
  (w.get('exercise-set') as HTMLSelectElement).value = 'basics';
  w.click('exercise-start');
  return { teach, w };
}

/** Answers the basics set's questions in turn: the guess nudged, +, 5, 1.27, the guess nudged, 3. */
function answer(w: ReturnType<typeof mount>, index: number): void {
  if (index === 1) w.click('exercise-sign-plus');
  if (index === 2) w.type('5');
  else if (index === 3) w.type('1.27');
  else if (index === 5) w.type('3');
  else {
    if (index === 0 || index === 4) w.nudge();
    w.click('exercise-reveal');
  }
}

describe('the exercise part', { timeout: 30_000 }, () => {
  it('a question revealed before a language switch stays revealed and is not counted again', () => {
    const { teach, w } = started();
    expect(w.get('exercise')!.textContent).toContain('question 1 of 6');
    // The guess a quarter unit from where Q₇ was: Q₇′ moved further than 20 % of its move, so wrong.
    w.nudge();
    w.click('exercise-reveal');
    expect(w.score()).toEqual(['0', '1']);
    w.destroy();
    const ja = mount(teach, 'ja');
    expect(ja.get('exercise-verdict')?.dataset.correct).toBe('false');
    expect((ja.get('exercise-reveal') as HTMLButtonElement).disabled).toBe(true);
    expect(ja.get('exercise-true')).not.toBeNull(); // the true point on the figure again
    expect(ja.score()).toEqual(['0', '1']);
    ja.click('exercise-reveal');
    expect(ja.score()).toEqual(['0', '1']);
    ja.click('exercise-next');
    expect(ja.get('exercise')!.textContent).toContain('全6問中の第2問');
    expect(ja.score()).toEqual(['0', '1']);
    ja.destroy();
  });

  it('a finished set resumes into its score after a language switch, not into question 1', () => {
    const { teach, w } = started();
    for (let i = 0; i < 6; i++) {
      answer(w, i);
      expect(w.score()[1], `question ${i + 1}`).toBe(String(i + 1));
      w.click('exercise-next');
    }
    expect(w.get('exercise-again')).not.toBeNull();
    // Q₇′ and Q₅′ near their old places are wrong; +, 5, 1.27 (m₁ = 1.2679) and 3 are right.
    expect(w.score()).toEqual(['4', '6']);
    w.destroy();
    const ja = mount(teach, 'ja');
    expect(ja.get('exercise-again')).not.toBeNull();
    expect(ja.get('exercise-reveal')).toBeNull();
    expect(ja.score()).toEqual(['4', '6']);
    ja.destroy();
  });

  it('takes a Japanese IME’s full-width digits: ５ and １．２７', () => {
    const { w } = started();
    answer(w, 0);
    w.click('exercise-next');
    answer(w, 1);
    w.click('exercise-next');
    w.type('５');
    expect(w.get('exercise-alert')!.textContent).toBe('');
    expect(w.get('exercise-verdict')?.dataset.correct).toBe('true');
    w.click('exercise-next');
    w.type('１．２７');
    expect(w.get('exercise-alert')!.textContent).toBe('');
    expect(w.get('exercise-verdict')?.dataset.correct).toBe('true');
    expect(Number(w.get('exercise-error')!.dataset.error)).toBeCloseTo(Math.abs(1.27 - 90 / 71), 3);
    w.destroy();
  });

  it('turns Save tables off while a question is open, and back on at the reveal and on leaving', () => {
    const { w } = started();
    const csv = () => (w.get('export-csv') as HTMLButtonElement).disabled;
    expect(csv()).toBe(true);
    w.nudge();
    w.click('exercise-reveal');
    expect(csv()).toBe(false);
    w.click('exercise-next');
    expect(csv()).toBe(true);
    w.click('exercise-leave');
    expect(csv()).toBe(false);
    w.click('exercise-start');
    expect(csv()).toBe(true);
    w.destroy();
  });

  it('holds the move while a question is open: the toolbar says why, keys and gestures are refused', () => {
    const { w } = started();
    const c = w.app.controller;
    const locked = enTeach.exercise.locked;
    const snapshot = () =>
      JSON.stringify([...c.state.knots, c.state.k, ...c.state.d, c.state.curve]);
    const before = snapshot();
    expect(c.held).toBe(locked);
    const note = w.get('toolbar-locked')!;
    expect(note.hidden).toBe(false);
    expect(note.textContent).toBe(locked);
    for (const id of [
      'commit',
      'reset',
      'undo',
      'mode-control',
      'curve-closed',
      'count-knots',
      'add-knot',
      'remove-knot',
      'preset',
      'copy-link',
      'export-svg',
      'export-png',
      'export-json',
      'import-json',
    ]) {
      const e = w.get(id) as HTMLButtonElement;
      expect(e.disabled, id).toBe(true);
      expect(e.title, id).toBe(locked);
      expect(e.getAttribute('aria-describedby'), id).toBe(note.id);
    }
    // Enter on the moved knot (Keep this move), Escape (Reset), Ctrl+Z and Ctrl+Y on the widget.
    const press = (el: Element, key: string, ctrlKey = false) =>
      el.dispatchEvent(
        new KeyboardEvent('keydown', { key, ctrlKey, bubbles: true, cancelable: true }),
      );
    const knot = w.get('knot-6')!;
    for (const key of ['Enter', 'Escape', 'ArrowUp']) press(knot, key);
    press(w.root, 'z', true);
    press(w.root, 'y', true);
    expect(snapshot()).toBe(before);
    expect(w.get('alert')!.textContent).toBe(locked);
    // Revealing gives the toolbar back (Keep this move is then the student's to use).
    w.nudge();
    w.click('exercise-reveal');
    expect(c.held).toBeNull();
    expect(note.hidden).toBe(true);
    expect((w.get('commit') as HTMLButtonElement).disabled).toBe(false);
    expect((w.get('mode-control') as HTMLButtonElement).disabled).toBe(false);
    expect(w.get('commit')!.title).not.toBe(locked);
    // The next question holds it again; leaving lets it go.
    w.click('exercise-next');
    expect(c.held).toBe(locked);
    w.click('exercise-leave');
    expect(c.held).toBeNull();
    expect((w.get('undo') as HTMLButtonElement).disabled).toBe(false);
    w.destroy();
  });

  it('Reveal with the ring where it started says to move it first, and grades nothing', () => {
    const { w } = started();
    w.click('exercise-reveal');
    expect(w.get('exercise-alert')!.textContent).toBe(enTeach.exercise.moveFirst);
    expect(w.score()).toEqual(['0', '0']);
    expect(w.get('exercise-verdict')).toBeNull();
    w.nudge();
    w.nudge('ArrowLeft'); // moved and back: the student's own guess "it stays"
    w.click('exercise-reveal');
    expect(w.get('exercise-verdict')?.dataset.correct).toBe('false');
    expect(w.score()).toEqual(['0', '1']);
    w.destroy();
  });

  it('a set from the link is not loaded into a widget destroyed before its first microtask', async () => {
    const clear = started();
    clear.w.click('exercise-leave'); // no progress kept: the link's set starts anew
    clear.w.destroy();
    const teach = createTeach({ step: null, exercise: 'basics' });
    const w = mount(teach);
    const section = w.root.querySelector<HTMLElement>('[data-testid="exercise"]')!;
    expect(section.querySelector('[data-testid="exercise-start"]')).not.toBeNull();
    const elements = [w.root, ...w.root.querySelectorAll('*')];
    w.destroy();
    await new Promise((r) => setTimeout(r, 0));
    // A question loaded late would mark the torn-down widget open and running, and fill the section.
    for (const c of ['ks-exercise-open', 'ks-exercise-run'])
      expect(elements.filter((e) => e.classList.contains(c))).toEqual([]);
    expect(section.childNodes).toHaveLength(0);
    // And the set did not start behind the page's back: a new mounting opens it at question 1.
    const again = mount(teach);
    await new Promise((r) => setTimeout(r, 0));
    expect(again.get('exercise')!.textContent).toContain('question 1 of 6');
    expect(again.score()).toEqual(['0', '0']);
    again.destroy();
  });
});

describe('a teacher’s set (exercise-set)', () => {
  const knots: [number, number][] = [
    [10, 30],
    [25, 55],
    [40, 35],
    [55, 60],
    [70, 38],
    [85, 52],
  ];
  const set = {
    version: 1,
    id: 'wave',
    title: 'A wave of six',
    questions: [
      { kind: 'where', figure: { curve: 'open', knots }, k: 3, d: [0, 10], words: 'Look at Q₄.' },
      { kind: 'sign', figure: { curve: 'open', knots }, k: 2, d: [5, 5] },
    ],
  };
  const tick = () => new Promise((r) => setTimeout(r, 0));

  it('starts at once on its own figure, with the words; the link keeps no exercise=', async () => {
    const teach = createTeach({ step: null, exercise: null, set: JSON.stringify(set) });
    const w = mount(teach);
    await tick();
    expect(w.get('exercise')!.textContent).toContain('A wave of six: question 1 of 2');
    expect(w.get('exercise-words')!.textContent).toBe('Look at Q₄.');
    expect(w.app.controller.state.knots).toEqual(Float64Array.from(knots.flat()));
    expect(w.app.controller.state.k).toBe(3);
    w.nudge();
    w.click('exercise-reveal');
    expect(w.score()).toEqual(['0', '1']);
    expect(teach.params.exercise).toBe(null);
    w.destroy();
  });

  it('a bad set: one sentence in the section’s alert line, the figure as it was, the built-in sets still offered', async () => {
    const bad = { ...set, questions: [{ ...set.questions[0], k: 14 }] };
    const w = mount(createTeach({ step: null, exercise: null, set: JSON.stringify(bad) }));
    await tick();
    expect(w.get('exercise-alert')!.textContent).toBe(
      'question 1: k must be a knot of the curve, 1…6 (got 14).',
    );
    expect(w.app.controller.state.knots).toEqual(presetState('fig2')!.knots);
    expect(w.get('curve-after')!.getAttribute('d')).toMatch(/^M/);
    expect([...(w.get('exercise-set') as HTMLSelectElement).options].map((o) => o.value)).toEqual([
      'basics',
      'closed',
      'beyond',
    ]);
    w.destroy();
  });
});
