// The share dialog's authoring view, wired: a lazily loaded chunk (src/app/share.ts imports it
// when the teacher first asks to make a question), with its words, the draft rules
// (src/formats/authoring.ts) and the SCORM package, whose zip code (fflate) is a chunk of its own,
// loaded when the package is asked for.
import {
  addQuestion,
  checkDraft,
  type Draft,
  fileName,
  moveQuestion,
  questionFromState,
  removeQuestion,
} from '../formats/authoring.ts';
import { encodeSetLink } from '../formats/exerciseSet.ts';
import {
  elementSnippet,
  iframeSnippet,
  iframeSrc,
  type ShareChoices,
  shareLink,
} from '../formats/snippets.ts';
import { formatTeachLink, type TeachLink } from '../formats/teachLink.ts';
import { type Lang, SHARE_CATALOGUES, TEACH_CATALOGUES } from '../i18n/all.ts';
import { type AuthorMessages, enAuthor } from '../i18n/author/en.ts';
import { jaAuthor } from '../i18n/author/ja.ts';
import type { ExerciseSetFile } from '../model/exercises.ts';
import { MAX_LINK } from '../model/limits.ts';
import type { AppState } from '../model/state.ts';
import { DEFAULT_PANELS, PANEL_IDS } from '../parts/registry.ts';
import { download } from '../view/export/menu.ts';
import { createAuthoringView } from '../view/share/authoring.ts';

const AUTHOR: Record<Lang, AuthorMessages> = { en: enAuthor, ja: jaAuthor };

/** Where the draft lives between openings of the dialog (the figure is moved with it closed). */
export interface DraftStore {
  draft: Draft | null;
}

/** What the view needs from the page: the figure shown, the base of the snippets, its integrity. */
export interface AuthoringContext {
  lang: Lang;
  state: () => AppState | null;
  base: string;
  integrity: string | null;
  store: DraftStore;
}

/** The mounted view's handle: refresh() when the dialog opens again on another move. */
export interface Authoring {
  lang: Lang;
  refresh(): void;
  destroy(): void;
}

const num = (v: number) => String(Math.round(v * 100) / 100);

/** The authoring view in `host`, on the draft in `ctx.store` (a new one when there is none). */
export function mountAuthoring(host: HTMLElement, ctx: AuthoringContext): Authoring {
  const A = AUTHOR[ctx.lang];
  const F = TEACH_CATALOGUES[ctx.lang].exercise.file;
  const S = SHARE_CATALOGUES[ctx.lang];
  const doc = host.ownerDocument;
  const win = doc.defaultView!;
  ctx.store.draft ??= { title: A.defaultTitle, mastery: null, questions: [] };
  let masteryText = ctx.store.draft.mastery === null ? '' : String(ctx.store.draft.mastery);
  const draft = () => ctx.store.draft!;

  /** The set's choices for the snippets: the figure and the exercises, in the dialog's language. */
  const choices = (set: string): ShareChoices => {
    const params: TeachLink = { step: null, exercise: null, set };
    return {
      panels: new Set(['figure', 'exercise']),
      defaults: DEFAULT_PANELS,
      all: PANEL_IDS,
      params,
      toolbar: 'full',
      readonly: false,
      lang: ctx.lang,
      title: draft().title.trim() || A.defaultTitle,
    };
  };
  /** The checked set and its link value, or the sentence why there is none. */
  const checked = (): { none: string } | { file: ExerciseSetFile; set: string } => {
    const d = draft();
    if (d.questions.length === 0) return { none: A.none };
    if (masteryText.trim() !== '' && d.mastery === null)
      return { none: F.badMastery(JSON.stringify(masteryText.trim())) };
    const r = checkDraft(d, F);
    if (!r.ok) return { none: r.error };
    return { file: r.file, set: encodeSetLink(r.file) };
  };

  const model = () => {
    const s = ctx.state();
    const d = draft();
    let current: { ok: boolean; text: string };
    if (!s) current = { ok: false, text: A.noMove };
    else {
      const q = questionFromState(s, 'where', '', A);
      current = q.ok
        ? {
            ok: true,
            text: A.current(s.curve, s.knots.length / 2, s.k!, num(s.d[0]), num(s.d[1])),
          }
        : { ok: false, text: q.error };
    }
    const questions = d.questions.map((q) => {
      const f = q.figure as { curve: 'open' | 'closed'; knots: [number, number][] };
      return A.summary(
        A.shortKinds[q.kind],
        f.curve,
        f.knots.length,
        q.k!,
        num(q.d![0]),
        num(q.d![1]),
      );
    });
    const c = checked();
    let texts: { link: string; element: string; iframe: string } | { none: string };
    if ('none' in c || !s) texts = { none: 'none' in c ? c.none : A.noMove };
    else {
      const ch = choices(c.set);
      const fits = (t: string) => (t.length > MAX_LINK ? S.tooLong(t.length, MAX_LINK) : t);
      const src = iframeSrc(ctx.base, s, ch);
      texts = {
        link: fits(shareLink(win.location.href, s, ctx.lang, formatTeachLink(ch.params))),
        element: elementSnippet(ctx.base, s, ch, ctx.integrity),
        iframe: src.length <= MAX_LINK ? iframeSnippet(ctx.base, s, ch) : fits(src),
      };
    }
    return {
      title: d.title,
      mastery: masteryText,
      current: current as { ok: true; text: string },
      questions,
      texts,
    };
  };

  const view = createAuthoringView(host, A, S, {
    add(kind, words) {
      const s = ctx.state();
      if (!s) return view.say(A.noMove, true);
      const q = questionFromState(s, kind, words, A);
      if (!q.ok) return view.say(q.error, true);
      const r = addQuestion(draft(), q.question, F, A);
      if (!r.ok) return view.say(r.error, true);
      ctx.store.draft = r.draft;
      view.render(model());
      view.say(A.added(r.draft.questions.length));
    },
    move(i, by) {
      ctx.store.draft = moveQuestion(draft(), i, by);
      view.render(model(), `author-${by < 0 ? 'up' : 'down'}-${i + by + 1}`);
      view.say(A.moved(i + 1, i + by + 1));
    },
    remove(i) {
      ctx.store.draft = removeQuestion(draft(), i);
      view.render(model(), `author-remove-${Math.min(i + 1, draft().questions.length)}`);
      view.say(A.removed(i + 1));
    },
    title(text) {
      ctx.store.draft = { ...draft(), title: text };
      view.render(model());
    },
    mastery(text) {
      masteryText = text;
      const t = text.trim();
      const n = t === '' ? Number.NaN : Number(t);
      ctx.store.draft = {
        ...draft(),
        mastery: Number.isFinite(n) && n >= 0 && n <= 100 ? n : null,
      };
      view.render(model());
    },
    preview() {
      const c = checked();
      const s = ctx.state();
      if ('none' in c || !s) return view.say('none' in c ? c.none : A.noMove, true);
      view.showPreview(iframeSrc(ctx.base, s, choices(c.set)));
    },
    json() {
      const c = checked();
      if ('none' in c) return view.say(c.none, true);
      const name = `${fileName(c.file.title, 'knotshift-exercises')}.json`;
      const text = `${JSON.stringify(c.file, null, 2)}\n`;
      download(doc, new Blob([text], { type: 'application/json' }), name);
      view.say(A.saved(name));
    },
    async scorm() {
      const c = checked();
      if ('none' in c) return view.say(c.none, true);
      view.say(A.building);
      try {
        const response = await win.fetch(new URL('embed.html', ctx.base).href);
        if (!response.ok) throw new Error(`embed.html: HTTP ${response.status}`);
        const embed = new Uint8Array(await response.arrayBuffer());
        // The dev server's embed.html loads its script from a file: the package needs the built one.
        if (new TextDecoder().decode(embed).includes('src="knotshift-frame.js"'))
          return view.say(A.needsBuild, true);
        const [{ scormPackage }, { default: runtime }] = await Promise.all([
          import('../formats/scormPackage.ts'),
          import('virtual:knotshift-scorm-runtime'),
        ]);
        const set = { text: JSON.stringify(c.file) };
        const { zip } = scormPackage(embed, { set, mastery: null, lang: ctx.lang }, runtime);
        const name = `${fileName(c.file.title, 'knotshift')}-scorm.zip`;
        download(doc, new Blob([zip as BlobPart], { type: 'application/zip' }), name);
        view.say(A.saved(name));
      } catch (e) {
        view.say(A.scormFailed((e as Error).message), true);
      }
    },
  });
  view.render(model());
  view.focus();
  return {
    lang: ctx.lang,
    refresh() {
      view.render(model());
      view.say('');
    },
    destroy: () => view.destroy(),
  };
}
