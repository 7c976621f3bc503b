import type { AuthorMessages } from '../../i18n/author/en.ts';
import { EXERCISE_KINDS, type ExerciseKind } from '../../model/exercises.ts';
import { el, windowOf } from '../dom.ts';
import { uniqueId } from '../marks.ts';

/** What the authoring view shows: drawn again whole by render() after every change. */
export interface AuthoringModel {
  title: string;
  /** The pass mark's text as typed ('' when none). */
  mastery: string;
  /** The figure and move shown now, or why no question can be made of it. */
  current: { ok: true; text: string } | { ok: false; text: string };
  /** One line per question, in order. */
  questions: readonly string[];
  /** The three texts, or the sentence why there are none (no question yet, a bad title…). */
  texts: { link: string; element: string; iframe: string } | { none: string };
}

/** What the teacher's buttons ask of the wiring (src/app/authoring.ts). */
export interface AuthoringActions {
  add(kind: ExerciseKind, words: string): void;
  move(i: number, by: -1 | 1): void;
  remove(i: number): void;
  title(text: string): void;
  mastery(text: string): void;
  preview(): void;
  json(): void;
  scorm(): void;
}

/** The open authoring view's handle. */
export interface AuthoringView {
  element: HTMLElement;
  /** Draws `m`; `focus` is the test id of the control to focus after (a moved question's button). */
  render(m: AuthoringModel, focus?: string): void;
  /** Says `text` in the view's status line (an alert when `problem`). */
  say(text: string, problem?: boolean): void;
  /** Shows the student preview (embed.html running the set) at `src`. */
  showPreview(src: string): void;
  /** Puts the focus on the first control (where the teacher starts). */
  focus(): void;
  destroy(): void;
}

// Every kind a set may ask (issue 27 added degree and spacing; their questions' checks are the reader's).
const KINDS: readonly ExerciseKind[] = EXERCISE_KINDS;

/**
 * The share dialog's authoring view, drawn into `host`: the figure's move, a kind and words, Add;
 * the questions with Up, Down and Remove; the set's title and pass mark; Preview as a student; the
 * link and the two snippets (each with Copy), the JSON file and the SCORM package. Every control is
 * a native button, input or select, so it works by keyboard; one status line says what happened.
 */
export function createAuthoringView(
  host: HTMLElement,
  A: AuthorMessages,
  copyWords: { copy: string; copied: string; selected: string },
  act: AuthoringActions,
): AuthoringView {
  const doc = host.ownerDocument;
  const win = windowOf(doc);
  const root = el(doc, 'div', { class: 'author', 'data-testid': 'author' });
  root.append(el(doc, 'p', { class: 'share-note' }, A.intro));
  const current = el(doc, 'p', { class: 'author-current', 'data-testid': 'author-current' });
  root.append(current);

  const field = (label: string, control: HTMLElement) => {
    const l = el(doc, 'label', { class: 'author-field' });
    l.append(el(doc, 'span', {}, label), control);
    return l;
  };
  const kind = el(doc, 'select', { 'data-testid': 'author-kind' });
  for (const k of KINDS) kind.append(el(doc, 'option', { value: k }, A.kinds[k]));
  const words = el(doc, 'input', { type: 'text', 'data-testid': 'author-words' });
  words.maxLength = 1000;
  const add = el(doc, 'button', { type: 'button', 'data-testid': 'author-add' }, A.add);
  const make = el(doc, 'div', { class: 'author-make' });
  make.append(field(A.kind, kind), field(A.words, words), add);
  root.append(make);
  const status = el(doc, 'p', {
    class: 'author-status',
    role: 'status',
    'data-testid': 'author-status',
  });
  root.append(status);

  const listId = uniqueId('author-list');
  root.append(el(doc, 'h4', { id: listId }, A.list));
  const list = el(doc, 'ol', {
    class: 'author-list',
    'aria-labelledby': listId,
    'data-testid': 'author-list',
  });
  const empty = el(doc, 'p', { class: 'share-note', 'data-testid': 'author-empty' }, A.empty);
  root.append(list, empty);

  const title = el(doc, 'input', { type: 'text', 'data-testid': 'author-title' });
  title.maxLength = 200;
  const mastery = el(doc, 'input', {
    type: 'number',
    min: '0',
    max: '100',
    step: 'any',
    inputmode: 'decimal',
    'data-testid': 'author-mastery',
  });
  const setBox = el(doc, 'div', { class: 'author-make' });
  setBox.append(field(A.setTitle, title), field(A.mastery, mastery));
  root.append(setBox);
  title.addEventListener('input', () => act.title(title.value));
  mastery.addEventListener('input', () => act.mastery(mastery.value));

  const previewButton = el(
    doc,
    'button',
    { type: 'button', class: 'author-preview-open', 'data-testid': 'author-preview-open' },
    A.preview,
  );
  previewButton.addEventListener('click', () => act.preview());
  const frame = el(doc, 'iframe', {
    sandbox: 'allow-scripts',
    title: A.previewTitle,
    class: 'author-preview',
    'data-testid': 'author-preview',
  });
  frame.hidden = true;
  root.append(previewButton, frame);

  root.append(el(doc, 'h4', {}, A.copyAs));
  const outputs = (['link', 'element', 'iframe'] as const).map((name) => {
    const section = el(doc, 'section', { class: 'share-output' });
    const id = uniqueId(`author-${name}`);
    const row = el(doc, 'div', { class: 'share-output-head' });
    const copy = el(
      doc,
      'button',
      { type: 'button', 'data-testid': `author-copy-${name}` },
      copyWords.copy,
    );
    const said = el(doc, 'span', { class: 'share-status', role: 'status' });
    row.append(el(doc, 'label', { for: id }, A[name]), copy, said);
    const area = el(doc, 'textarea', {
      id,
      readonly: '',
      spellcheck: 'false',
      rows: name === 'link' ? '2' : '3',
      'data-testid': `author-${name}`,
    });
    section.append(row, area);
    root.append(section);
    copy.addEventListener('click', async () => {
      try {
        await win.navigator.clipboard.writeText(area.value);
        said.textContent = copyWords.copied;
      } catch {
        area.focus();
        area.select();
        said.textContent = copyWords.selected;
      }
    });
    return { name, area, copy, said };
  });
  const files = el(doc, 'div', { class: 'author-files' });
  const json = el(doc, 'button', { type: 'button', 'data-testid': 'author-json' }, A.json);
  const scorm = el(doc, 'button', { type: 'button', 'data-testid': 'author-scorm' }, A.scorm);
  json.addEventListener('click', () => act.json());
  scorm.addEventListener('click', () => act.scorm());
  files.append(json, scorm);
  root.append(files);
  host.append(root);

  add.addEventListener('click', () => act.add(kind.value as ExerciseKind, words.value));

  const onMessage = (e: MessageEvent) => {
    const data = e.data as { type?: unknown; height?: unknown } | null;
    if (e.source !== frame.contentWindow || data?.type !== 'knotshift:resize') return;
    if (typeof data.height === 'number' && Number.isFinite(data.height))
      frame.style.height = `${Math.ceil(data.height) + 2}px`;
  };
  win.addEventListener('message', onMessage);

  const row = (text: string, i: number, count: number) => {
    const li = el(doc, 'li', { 'data-testid': `author-question-${i + 1}` });
    li.append(el(doc, 'span', { class: 'author-question' }, text));
    const buttons = el(doc, 'span', { class: 'author-buttons' });
    const button = (label: string, help: string, id: string, on: () => void, off: boolean) => {
      const b = el(doc, 'button', { type: 'button', 'aria-label': help, 'data-testid': id }, label);
      b.disabled = off;
      b.addEventListener('click', on);
      buttons.append(b);
    };
    button(A.up, A.upHelp(i + 1), `author-up-${i + 1}`, () => act.move(i, -1), i === 0);
    button(
      A.down,
      A.downHelp(i + 1),
      `author-down-${i + 1}`,
      () => act.move(i, 1),
      i === count - 1,
    );
    button(A.remove, A.removeHelp(i + 1), `author-remove-${i + 1}`, () => act.remove(i), false);
    li.append(buttons);
    return li;
  };

  return {
    element: root,
    render(m, focus) {
      current.textContent = m.current.text;
      current.classList.toggle('author-problem', !m.current.ok);
      add.disabled = !m.current.ok;
      if (title.value !== m.title) title.value = m.title;
      if (mastery.value !== m.mastery) mastery.value = m.mastery;
      list.replaceChildren(...m.questions.map((q, i) => row(q, i, m.questions.length)));
      empty.hidden = m.questions.length > 0;
      for (const o of outputs) {
        o.area.value = 'none' in m.texts ? m.texts.none : m.texts[o.name];
        o.copy.disabled = 'none' in m.texts;
        o.said.textContent = '';
      }
      const none = 'none' in m.texts;
      json.disabled = none;
      scorm.disabled = none;
      previewButton.disabled = none;
      if (none) frame.hidden = true;
      if (focus) {
        // The control asked for, else (at an end, or the last question removed) the nearest one.
        const want = root.querySelector<HTMLButtonElement>(`[data-testid="${focus}"]`);
        const next =
          want && !want.disabled
            ? want
            : list.querySelector<HTMLButtonElement>('button:not(:disabled)');
        (next ?? (add.disabled ? title : add)).focus();
      }
    },
    say(text, problem = false) {
      status.textContent = text;
      status.classList.toggle('author-problem', problem);
    },
    showPreview(src) {
      frame.hidden = false;
      if (frame.src !== src) frame.src = src;
    },
    focus() {
      (add.disabled ? title : kind).focus();
    },
    destroy() {
      win.removeEventListener('message', onMessage);
      root.remove();
    },
  };
}
