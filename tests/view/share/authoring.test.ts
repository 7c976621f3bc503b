// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { SHARE_CATALOGUES } from '../../../src/i18n/all.ts';
import { enAuthor } from '../../../src/i18n/author/en.ts';
import {
  type AuthoringActions,
  type AuthoringModel,
  createAuthoringView,
} from '../../../src/view/share/authoring.ts';

// The authoring view's drawing (src/view/share/authoring.ts): what it shows for a model, what its
// controls ask for, and where the focus goes after a move or a removal. The rules are not here
// (tests/formats/authoring.test.ts).

const A = enAuthor;
const model = (questions: string[], extra: Partial<AuthoringModel> = {}): AuthoringModel => ({
  title: 'Lesson',
  mastery: '',
  current: { ok: true, text: 'Now on the figure: …' },
  questions,
  texts: questions.length ? { link: 'L', element: 'E', iframe: 'I' } : { none: A.none },
  ...extra,
});

function view() {
  const asked: unknown[][] = [];
  const record =
    (name: string) =>
    (...args: unknown[]) =>
      void asked.push([name, ...args]);
  const act: AuthoringActions = {
    add: record('add'),
    move: record('move'),
    remove: record('remove'),
    title: record('title'),
    mastery: record('mastery'),
    preview: record('preview'),
    json: record('json'),
    scorm: record('scorm'),
  };
  const host = document.createElement('section');
  document.body.append(host);
  const ui = createAuthoringView(host, A, SHARE_CATALOGUES.en, act);
  const q = <T extends HTMLElement>(id: string) => host.querySelector<T>(`[data-testid="${id}"]`)!;
  return { ui, asked, q, host };
}

describe('the authoring view', () => {
  it('offers every kind a set may ask, issue 27’s degree and spacing too, each in words', () => {
    const { ui, q } = view();
    const options = [...q<HTMLSelectElement>('author-kind').options];
    expect(options.map((o) => o.value)).toEqual([
      'where',
      'sign',
      'segment',
      'distance',
      'degree',
      'spacing',
    ]);
    for (const o of options) expect(o.textContent).toBe(A.kinds[o.value as keyof typeof A.kinds]);
    q<HTMLSelectElement>('author-kind').value = 'spacing';
    ui.destroy();
  });

  it('with no question: the outputs say why, their buttons are off, the preview hidden', () => {
    const { ui, q } = view();
    ui.render(model([]));
    expect(q<HTMLTextAreaElement>('author-element').value).toBe(A.none);
    for (const id of ['author-copy-link', 'author-json', 'author-scorm', 'author-preview-open'])
      expect(q<HTMLButtonElement>(id).disabled, id).toBe(true);
    expect(q('author-preview').hidden).toBe(true);
    expect(q('author-empty').hidden).toBe(false);
    ui.destroy();
  });

  it('lists the questions with Up, Down and Remove (Up off on the first, Down on the last), each labelled', () => {
    const { ui, q, asked } = view();
    ui.render(model(['one', 'two', 'three']));
    expect(q('author-list').querySelectorAll('li')).toHaveLength(3);
    expect(q<HTMLButtonElement>('author-up-1').disabled).toBe(true);
    expect(q<HTMLButtonElement>('author-down-3').disabled).toBe(true);
    expect(q('author-remove-2').getAttribute('aria-label')).toBe('Remove question 2');
    q('author-down-1').click();
    q('author-remove-3').click();
    q<HTMLSelectElement>('author-kind').value = 'segment';
    q<HTMLInputElement>('author-words').value = 'Look.';
    q('author-add').click();
    expect(asked).toEqual([
      ['move', 0, 1],
      ['remove', 2],
      ['add', 'segment', 'Look.'],
    ]);
    ui.destroy();
  });

  it('puts the focus where it is asked after a redraw, else on the nearest question’s button', () => {
    const { ui, q } = view();
    ui.render(model(['one', 'two', 'three']));
    ui.render(model(['two', 'one', 'three']), 'author-down-2');
    expect(document.activeElement).toBe(q('author-down-2'));
    // The last question removed: its Remove is gone, the focus goes to the list's first button.
    ui.render(model(['two', 'one']), 'author-remove-3');
    expect(document.activeElement).toBe(q('author-down-1'));
    ui.render(model([]), 'author-remove-1');
    expect(document.activeElement).toBe(q('author-add'));
    ui.destroy();
  });

  it('a figure without a move: its sentence, and Add off', () => {
    const { ui, q } = view();
    ui.render(model([], { current: { ok: false, text: A.noMove } }));
    expect(q('author-current').textContent).toBe(A.noMove);
    expect(q<HTMLButtonElement>('author-add').disabled).toBe(true);
    ui.say(A.noMove, true);
    expect(q('author-status').classList.contains('author-problem')).toBe(true);
    ui.destroy();
  });
});
