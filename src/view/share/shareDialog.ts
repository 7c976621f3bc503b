import type { Panel } from '../../formats/panels.ts';
import { type ShareChoices, SNIPPET_PANELS, SNIPPET_TOOLBAR } from '../../formats/snippets.ts';
import type { TeachLink } from '../../formats/teachLink.ts';
import { TOOLBARS, type Toolbar } from '../../formats/toolbar.ts';
import { AUTHOR_OPEN, type AuthorOpenMessages } from '../../i18n/author/open.ts';
import type { Lang, ShareMessages } from '../../i18n/index.ts';
import { LESSON_STEPS, parseLessonSteps } from '../../model/lesson.ts';
import { el, windowOf } from '../dom.ts';
import { uniqueId } from '../marks.ts';

/** The three things the dialog offers, each with its test hook. */
export type ShareKind = 'link' | 'element' | 'iframe';

/** What the dialog shows for some choices: each text, or a reason it has none; the preview's URL. */
export interface ShareTexts {
  link: string | { none: string };
  element: string | { none: string };
  iframe: string | { none: string };
  /** embed.html with the choices (the iframe snippet's src), or null when there is none. */
  preview: string | null;
}

/** The open share dialog's handle. */
export interface ShareDialog {
  element: HTMLDialogElement;
  /** The authoring view's place (its heading and the button that opens it), below the snippets. */
  author: { host: HTMLElement; button: HTMLButtonElement };
  /** Shows it as a modal for the current figure, in the page's language. */
  open(texts: (c: ShareChoices) => ShareTexts, lang: Lang): void;
  destroy(): void;
}

/** How long the preview waits for the choices to settle before it reloads. */
const PREVIEW_DELAY_MS = 250;

/**
 * The share dialog: a modal `<dialog>` with choices (parts, toolbar, read-only, language, the
 * iframe's title), the link and the two snippets (each read-only, with a Copy button and a
 * status), a live preview of the iframe snippet, and the place of the authoring view (`onAuthor`
 * is called with it when its button is pressed). It draws into `doc`; what it shows comes
 * from the `texts` function given to open().
 */
export function createShareDialog(
  doc: Document,
  S: ShareMessages,
  panels: {
    all: readonly Panel[];
    defaults: readonly Panel[];
    params: () => TeachLink;
    /** The lesson's steps' names, in the dialog's language (the teaching parts' words). */
    steps?: Readonly<Record<string, string>>;
    /** Whether the page is in presentation mode now (the choice starts so). */
    present?: () => boolean;
  },
  onAuthor: (host: HTMLElement) => void = () => {},
  W: AuthorOpenMessages = AUTHOR_OPEN.en,
): ShareDialog {
  const win = windowOf(doc);
  const dialog = el(doc, 'dialog', { class: 'share-dialog', 'data-testid': 'share-dialog' });
  const headingId = uniqueId('share-title');
  dialog.setAttribute('aria-labelledby', headingId);
  const head = el(doc, 'div', { class: 'share-head' });
  const close = el(doc, 'button', { type: 'button', 'data-testid': 'share-close' }, S.close);
  close.addEventListener('click', () => dialog.close());
  head.append(el(doc, 'h2', { id: headingId }, S.title), close);
  dialog.append(head, el(doc, 'p', { class: 'share-intro' }, S.intro));

  const body = el(doc, 'div', { class: 'share-body' });
  const left = el(doc, 'div', { class: 'share-main' });
  body.append(left);
  dialog.append(body);

  // The choices.
  const form = el(doc, 'form', { class: 'share-choices', method: 'dialog' });
  form.addEventListener('submit', (e) => e.preventDefault());
  const group = (legend: string) => {
    const fs = el(doc, 'fieldset');
    fs.append(el(doc, 'legend', {}, legend));
    form.append(fs);
    return fs;
  };
  const check = (
    parent: HTMLElement,
    type: 'checkbox' | 'radio',
    name: string,
    value: string,
    text: string,
  ) => {
    const label = el(doc, 'label');
    const input = el(doc, 'input', { type, name, value, 'data-testid': `share-${name}-${value}` });
    label.append(input, el(doc, 'span', {}, text));
    parent.append(label);
    return input;
  };
  const panelsBox = group(S.panels);
  const panelInputs = panels.all.map((p) =>
    check(panelsBox, 'checkbox', 'panel', p, S.panelNames[p] ?? p),
  );
  const panelNote = el(doc, 'p', { class: 'share-note', role: 'status' });
  panelsBox.append(panelNote);
  const toolbarBox = group(S.toolbar);
  const toolbarName = uniqueId('share-toolbar');
  const toolbarInputs = [...TOOLBARS].reverse().map((t) => {
    const input = check(toolbarBox, 'radio', 'toolbar', t, S.toolbarNames[t] ?? t);
    input.name = toolbarName;
    return input;
  });
  const readonlyLabel = el(doc, 'label', { class: 'share-check' });
  const readonlyInput = el(doc, 'input', { type: 'checkbox', 'data-testid': 'share-readonly' });
  readonlyLabel.append(readonlyInput, el(doc, 'span', {}, S.readonly));
  toolbarBox.append(readonlyLabel);
  const langBox = group(S.language);
  const langName = uniqueId('share-lang');
  const langInputs = (['en', 'ja'] as const).map((l) => {
    const input = check(langBox, 'radio', 'lang', l, l === 'en' ? 'English' : '日本語');
    input.name = langName;
    input.parentElement!.lang = l;
    return input;
  });
  // Presentation mode's lesson (issue 22 §3): open in it, and which steps a clicker goes through.
  const lessonBox = group(S.lesson);
  const presentLabel = el(doc, 'label', { class: 'share-check' });
  const presentInput = el(doc, 'input', { type: 'checkbox', 'data-testid': 'share-present' });
  presentLabel.append(presentInput, el(doc, 'span', {}, S.present));
  lessonBox.append(presentLabel, el(doc, 'p', { class: 'share-note' }, S.lessonNote));
  const stepInputs = LESSON_STEPS.map((s) =>
    check(lessonBox, 'checkbox', 'step', s, panels.steps?.[s] ?? s),
  );
  const stepNote = el(doc, 'p', { class: 'share-note', role: 'status' });
  lessonBox.append(stepNote);
  const titleLabel = el(doc, 'label', { class: 'share-title-field' });
  const titleInput = el(doc, 'input', { type: 'text', 'data-testid': 'share-title' });
  titleLabel.append(el(doc, 'span', {}, S.frameTitle), titleInput);
  form.append(titleLabel);
  left.append(el(doc, 'h3', {}, S.choices), form);

  // The three texts, each with Copy and a status.
  const outputs = new Map<
    ShareKind,
    { area: HTMLTextAreaElement; copy: HTMLButtonElement; status: HTMLElement }
  >();
  for (const [kind, label, note] of [
    ['link', S.link, S.linkNote],
    ['element', S.element, ''],
    ['iframe', S.iframe, ''],
  ] as const) {
    const section = el(doc, 'section', { class: 'share-output' });
    const id = uniqueId(`share-${kind}`);
    const row = el(doc, 'div', { class: 'share-output-head' });
    row.append(el(doc, 'label', { for: id }, label));
    const copy = el(doc, 'button', { type: 'button', 'data-testid': `share-copy-${kind}` }, S.copy);
    const status = el(doc, 'span', {
      class: 'share-status',
      role: 'status',
      'data-testid': `share-${kind}-status`,
    });
    row.append(copy, status);
    const area = el(doc, 'textarea', {
      id,
      readonly: '',
      spellcheck: 'false',
      rows: kind === 'link' ? '2' : '4',
      'data-testid': `share-${kind}`,
    });
    section.append(row, area);
    if (note) section.append(el(doc, 'p', { class: 'share-note' }, note));
    left.append(section);
    copy.addEventListener('click', async () => {
      const text = area.value;
      try {
        await win.navigator.clipboard.writeText(text);
        status.textContent = S.copied;
      } catch {
        // No clipboard here (an insecure origin, a denied permission): select it for Ctrl+C.
        area.focus();
        area.select();
        status.textContent = S.selected;
      }
    });
    outputs.set(kind, { area, copy, status });
  }

  // Questions of the teacher's own: the authoring view, a chunk loaded when first asked for.
  const authorHost = el(doc, 'section', { class: 'share-author', 'data-testid': 'share-author' });
  const authorButton = el(
    doc,
    'button',
    { type: 'button', class: 'share-author-open', 'data-testid': 'author-open' },
    W.open,
  );
  authorHost.append(el(doc, 'h3', {}, W.heading), authorButton);
  authorButton.addEventListener('click', () => onAuthor(authorHost));
  left.append(authorHost);

  // The live preview: the iframe snippet itself, sized by the height it reports.
  const side = el(doc, 'div', { class: 'share-preview' });
  const frame = el(doc, 'iframe', {
    sandbox: 'allow-scripts',
    title: S.preview,
    'data-testid': 'share-preview',
  });
  side.append(
    el(doc, 'h3', {}, S.preview),
    el(doc, 'p', { class: 'share-note' }, S.previewNote),
    frame,
  );
  body.append(side);
  doc.body.append(dialog);

  let texts: ((c: ShareChoices) => ShareTexts) | null = null;
  let timer = 0;
  let shown = '';
  const choices = (): ShareChoices => ({
    panels: new Set(panels.all.filter((_, j) => panelInputs[j]!.checked)),
    defaults: panels.defaults,
    all: panels.all,
    params: panels.params(),
    toolbar: (toolbarInputs.find((i) => i.checked)?.value ?? 'full') as Toolbar,
    readonly: readonlyInput.checked,
    lang: (langInputs.find((i) => i.checked)?.value ?? 'en') as Lang,
    title: titleInput.value,
    present: presentInput.checked,
    lessonSteps: stepInputs.every((i) => i.checked)
      ? null
      : stepInputs.filter((i) => i.checked).map((i) => i.value),
  });
  const update = (now = false) => {
    if (!texts) return;
    // A snippet needs one part at least: the last one stays checked.
    if (!panelInputs.some((i) => i.checked)) {
      panelInputs[0]!.checked = true;
      panelNote.textContent = S.onePanel;
    }
    // A lesson needs one step at least: the first stays checked.
    if (!stepInputs.some((i) => i.checked)) {
      stepInputs[0]!.checked = true;
      stepNote.textContent = S.oneStep;
    }
    for (const i of toolbarInputs) i.disabled = readonlyInput.checked;
    const t = texts(choices());
    for (const [kind, o] of outputs) {
      const v = t[kind];
      o.area.value = typeof v === 'string' ? v : v.none;
      o.copy.disabled = typeof v !== 'string';
      o.status.textContent = '';
    }
    win.clearTimeout(timer);
    const show = () => {
      if (t.preview !== null && t.preview !== shown) {
        shown = t.preview;
        frame.src = t.preview;
      }
    };
    if (now) show();
    else timer = win.setTimeout(show, PREVIEW_DELAY_MS);
  };
  form.addEventListener('input', () => {
    panelNote.textContent = '';
    stepNote.textContent = '';
    update();
  });
  form.addEventListener('change', () => update());
  const onMessage = (e: MessageEvent) => {
    const data = e.data as { type?: unknown; height?: unknown } | null;
    if (e.source !== frame.contentWindow || data?.type !== 'knotshift:resize') return;
    if (typeof data.height === 'number' && Number.isFinite(data.height))
      frame.style.height = `${Math.ceil(data.height) + 2}px`;
  };
  win.addEventListener('message', onMessage);
  dialog.addEventListener('close', () => {
    win.clearTimeout(timer);
  });

  return {
    element: dialog,
    author: { host: authorHost, button: authorButton },
    open(fn, lang) {
      texts = fn;
      // A snippet a course page's column holds: the figure and Table 1 with the minimal toolbar,
      // and the part the page is on (the why section at its step, the exercises of its set).
      const at = panels.params();
      const start = new Set<Panel>(SNIPPET_PANELS);
      if (at.step !== null) start.add('why');
      if (at.exercise !== null || at.set) start.add('exercise');
      for (const i of panelInputs) i.checked = start.has(i.value as Panel);
      for (const i of toolbarInputs) i.checked = i.value === SNIPPET_TOOLBAR;
      readonlyInput.checked = false;
      // The page's lesson as it stands: in presentation mode, with the steps its link keeps.
      const kept = at.lessonSteps ? parseLessonSteps(at.lessonSteps).steps : [];
      presentInput.checked = panels.present?.() ?? false;
      for (const i of stepInputs)
        i.checked = kept.length === 0 || kept.includes(i.value as (typeof kept)[number]);
      stepNote.textContent = '';
      for (const i of langInputs) i.checked = i.value === lang;
      titleInput.value = S.defaultFrameTitle;
      panelNote.textContent = '';
      // The preview keeps its page when it would show the same URL again.
      update(true);
      dialog.showModal();
      close.focus();
    },
    destroy() {
      win.clearTimeout(timer);
      win.removeEventListener('message', onMessage);
      dialog.remove();
    },
  };
}
