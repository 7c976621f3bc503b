import { elementSnippet, iframeSnippet, iframeSrc, shareLink } from '../formats/snippets.ts';
import { formatTeachLink, type TeachLink } from '../formats/teachLink.ts';
import { type Lang, SHARE_CATALOGUES, TEACH_CATALOGUES } from '../i18n/all.ts';
import { AUTHOR_OPEN } from '../i18n/author/open.ts';
import { MAX_LINK } from '../model/limits.ts';
import type { AppState } from '../model/state.ts';
import { DEFAULT_PANELS, PANEL_IDS } from '../parts/registry.ts';
import { createShareDialog, type ShareDialog } from '../view/share/shareDialog.ts';
import type { Authoring, DraftStore } from './authoring.ts';

/** The teaching page's Share button, which the page renames when its language changes. */
export interface ShareButton {
  button: HTMLButtonElement;
  /** Relabels the button in `lang` (a new dialog is built in that language when next opened). */
  setLang(lang: Lang): void;
}

/**
 * The base URL the snippets load knotshift-embed.js and embed.html from: the page's own folder,
 * where `npm run build` puts them next to index.html (and where the dev server serves them).
 */
export function shareBase(win: Window): string {
  return new URL('.', win.location.href).href;
}

/** The name of the meta element in which the build gives knotshift-embed.js's SRI hash. */
export const INTEGRITY_META = 'knotshift-embed-integrity';

/**
 * knotshift-embed.js's integrity (`sha384-…`) as `npm run build` wrote it into the built page
 * (scripts/integrity.ts), or null on the dev server, whose bundle is not a file of its own.
 */
export function embedIntegrity(doc: Document): string | null {
  return doc.querySelector<HTMLMetaElement>(`meta[name="${INTEGRITY_META}"]`)?.content ?? null;
}

/**
 * Adds the Share button to the teaching page's header (`where`, before its language switch). It opens the share dialog for the
 * figure shown at that moment (`state()`), in the page's language (`lang()`). The dialog's code
 * lives here, on the page: the element (knotshift-embed.js) never loads it. The link and the
 * snippets carry where the parts stand (`params()`: the why section's step, the exercise set);
 * a snippet writes each only when its part is chosen.
 */
export function addShareButton(
  where: HTMLElement,
  state: () => AppState | null,
  lang: () => Lang,
  params: () => TeachLink = () => ({ step: null, exercise: null }),
): ShareButton {
  const doc = where.ownerDocument;
  const win = doc.defaultView!;
  const button = doc.createElement('button');
  button.type = 'button';
  button.className = 'page-share';
  button.setAttribute('data-testid', 'share');
  button.setAttribute('aria-haspopup', 'dialog');
  let dialog: { lang: Lang; ui: ShareDialog } | null = null;
  // The teacher's set in the making outlives the dialog: they close it to move a knot, then add.
  const store: DraftStore = { draft: null };
  let authoring: Authoring | null = null;
  /** Loads the authoring view's chunk (the first time) and mounts it in the dialog's place for it. */
  const author = async (host: HTMLElement, l: Lang, ui: ShareDialog) => {
    ui.author.button.disabled = true;
    try {
      const { mountAuthoring } = await import('./authoring.ts');
      authoring?.destroy();
      ui.author.button.hidden = true;
      authoring = mountAuthoring(host, {
        lang: l,
        state,
        base: shareBase(win),
        integrity: embedIntegrity(doc),
        store,
      });
    } catch {
      ui.author.button.disabled = false;
      host.append(Object.assign(doc.createElement('p'), { textContent: AUTHOR_OPEN[l].failed }));
    }
  };
  const setLang = (l: Lang) => {
    const S = SHARE_CATALOGUES[l];
    button.textContent = S.open;
    button.title = S.openHelp;
  };
  setLang(lang());
  button.addEventListener('click', () => {
    const s = state();
    if (!s) return;
    const l = lang();
    if (dialog?.lang !== l) {
      dialog?.ui.destroy();
      authoring?.destroy();
      authoring = null;
      const ui: ShareDialog = createShareDialog(
        doc,
        SHARE_CATALOGUES[l],
        {
          all: PANEL_IDS,
          defaults: DEFAULT_PANELS,
          params,
          steps: TEACH_CATALOGUES[l].lesson.steps,
          present: () => new URLSearchParams(win.location.search).has('present'),
        },
        (host) => void author(host, l, ui),
        AUTHOR_OPEN[l],
      );
      // Focus goes back to the button that opened it (Escape, Close or the backdrop).
      ui.element.addEventListener('close', () => button.focus());
      // A click on the backdrop (outside the dialog's box; its target is the dialog) closes it.
      ui.element.addEventListener('click', (e) => {
        const r = ui.element.getBoundingClientRect();
        const inside =
          e.clientX >= r.left &&
          e.clientX <= r.right &&
          e.clientY >= r.top &&
          e.clientY <= r.bottom;
        if (e.target === ui.element && !inside) ui.element.close();
      });
      dialog = { lang: l, ui };
    }
    const S = SHARE_CATALOGUES[l];
    const base = shareBase(win);
    const integrity = embedIntegrity(doc);
    const tooLong = (text: string) =>
      text.length > MAX_LINK ? { none: S.tooLong(text.length, MAX_LINK) } : text;
    dialog.ui.open((c) => {
      const src = iframeSrc(base, s, c);
      const fits = src.length <= MAX_LINK;
      return {
        link: tooLong(
          shareLink(
            win.location.href,
            s,
            c.lang,
            formatTeachLink({ ...params(), lessonSteps: c.lessonSteps?.join(',') ?? null }),
            c.present,
          ),
        ),
        element: elementSnippet(base, s, c, integrity),
        iframe: fits ? iframeSnippet(base, s, c) : tooLong(src),
        preview: fits ? src : null,
      };
    }, l);
    // Back from moving a knot: the authoring view shows the new move (a set in the making reopens it).
    if (authoring) authoring.refresh();
    else if (store.draft?.questions.length) void author(dialog.ui.author.host, l, dialog.ui);
  });
  // Before the language switch, which keeps its place at the header's end.
  where.insertBefore(button, where.querySelector('.lang-switch'));
  return { button, setLang };
}
