import { formatLink, parseLink } from '../formats/link.ts';
import { formatTeachLink, splitTeachLink } from '../formats/teachLink.ts';
import { type Lang, langOf, messages, PAGE_CATALOGUES, provideAllLangs } from '../i18n/all.ts';
import { EXERCISE_SET_IDS } from '../model/exerciseIds.ts';
import { isBig, MAX_LINK } from '../model/limits.ts';
import { presetState, presets } from '../model/presets.ts';
import { type AppState, sameState } from '../model/state.ts';
import { WHY_STEPS } from '../model/why.ts';
import type { PartParams } from '../parts/part.ts';
import { PANEL_IDS } from '../parts/registry.ts';
import { idleWriter } from '../view/idleWrite.ts';
import { later, measure } from '../view/steps.ts';
import { adoptStyles } from '../view/styles/index.ts';
import { replaceUrl, writeAddress } from './address.ts';
import { pickLang } from './lang.ts';
import { handOverLongLink, takeLongLink } from './longLink.ts';
import { type Mounted, mountApp } from './mount.ts';
import { sectionNav } from './sectionNav.ts';
import { addShareButton, type ShareButton } from './share.ts';
import {
  loadCheckPaper,
  loadDrawTime,
  loadState,
  markOpening,
  type RestorePlan,
  restorePlan,
  saveCheckPaper,
  saveDrawTime,
  saveState,
  unfinishedOpening,
} from './storage.ts';

/** The preset a state still is (unedited), so a language switch keeps the menu's choice. */
function presetOf(state: AppState): string | null {
  return presets.find((p) => sameState(presetState(p.id)!, state))?.id ?? null;
}

/** What the link's teaching keys may name (src/formats/teachLink.ts). */
const TEACH_CHOICES = { steps: WHY_STEPS, sets: EXERCISE_SET_IDS };

/** A link's teaching keys (step=, exercise=) apart from the figure's, read in `lang`. */
function splitHash(hash: string, lang: Lang) {
  return splitTeachLink(hash, TEACH_CHOICES, messages(lang).partParams);
}

/**
 * The teaching page: the widget, its state in the URL hash (a link reproduces the figure) and
 * in local storage where allowed (a visit without a link continues the last figure), and a
 * language switch. The language comes from `?lang=`, else `<html lang>`; switching sets both and
 * mounts the widget again in the other language with the same figure.
 */
export function startPage(doc: Document): void {
  const win = doc.defaultView!;
  // A live classroom's student (#room=CODE, docs/classroom.md): the room's code, a chunk of its
  // own, fetched only here.
  if (/^#room=/.test(win.location.hash)) {
    void import('./room/student.ts').then((m) => m.startStudent(doc, win.location.hash));
    return;
  }
  // A very long link is first handed over to a short navigation (longLink.ts), then read back.
  if (handOverLongLink(win)) return;
  const handed = takeLongLink(win);
  const startHash = handed ?? win.location.hash;
  const root = doc.getElementById('app')!;
  // The page carries both languages: nothing to fetch on a switch.
  provideAllLangs();
  adoptStyles(doc);
  const query = langOf(new URLSearchParams(win.location.search).get('lang'));
  let lang: Lang = pickLang(query, doc);
  // Presentation mode (a projector) from `?present`; the header's button and Escape toggle it,
  // and keep the query in step (a reload or a copied link keeps it).
  let present = new URLSearchParams(win.location.search).has('present');
  const presentButton = doc.querySelector<HTMLButtonElement>('[data-testid="present"]');
  const markPresent = () => {
    doc.documentElement.classList.toggle('ks-presenting', present);
    presentButton?.setAttribute('aria-pressed', String(present));
  };
  markPresent();
  const onPresent = (on: boolean) => {
    present = on;
    markPresent();
    const url = new URL(win.location.href);
    if (on) url.searchParams.set('present', '');
    else url.searchParams.delete('present');
    // `?present=` reads as `?present`: the key alone is what a teacher types.
    replaceUrl(win, url.href.replace(/([?&]present)=(?=&|#|$)/, '$1'));
  };
  let checkPaper = loadCheckPaper(win);
  let app: Mounted | null = null;
  /** Cancels an opening or a save still waiting for its task. */
  let cancelOpen: (() => void) | null = null;
  let share: ShareButton | null = null;
  // The link's teaching keys (issue 12: the why panel's step, the exercise set), beside the
  // figure's: the teaching parts keep them, and every address the page writes carries them.
  const hashStart = startHash.length > 1 ? splitHash(startHash, lang) : null;
  // Where the parts stand (the link's step= and exercise=), across mountings (a language switch).
  let params: PartParams = hashStart?.teach ?? { step: null, exercise: null };
  // What the parts keep across mountings (an exercise set's score).
  const keep = new Map<string, unknown>();
  const allPanels = new Set(PANEL_IDS);

  /** The figure into the address bar; when it cannot go there, says so (the hash is dropped). */
  const address = (link: string): void => {
    const r = writeAddress(win, link + formatTeachLink(app?.params ?? params));
    if (r.ok || !app) return;
    const S = PAGE_CATALOGUES[lang];
    const text = r.why === 'tooLong' ? S.addressTooLong(r.length, MAX_LINK) : S.addressRefused;
    app.controller.notify('status', text);
  };

  const show = (state: AppState, preset: string | null): Mounted => {
    const S = PAGE_CATALOGUES[lang];
    doc.documentElement.lang = lang;
    doc.title = S.title;
    const intro = doc.getElementById('page-intro');
    if (intro) intro.textContent = S.intro;
    const knot = doc.getElementById('page-knot');
    if (knot) knot.textContent = S.knot;
    // The section nav beside the title, in this language (a switch builds it again): in the
    // title's row, so it pushes nothing down.
    doc.querySelector('.page-sections')?.remove();
    doc.querySelector('.page-title h1')?.after(sectionNav(doc, root, S.sections));
    if (presentButton) {
      presentButton.textContent = messages(lang).present.button;
      presentButton.title = messages(lang).present.help;
    }
    const legend = doc.querySelector('.lang-switch legend');
    if (legend) legend.textContent = S.languages;
    for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]'))
      b.setAttribute('aria-pressed', String(b.dataset.lang === lang));
    share?.setLang(lang);
    app?.destroy();
    root.replaceChildren(); // a "Loading…" or restore question in its place
    return mountApp(root, state, {
      preset,
      page: true,
      panels: allPanels,
      lang,
      onState: persist,
      params,
      keep,
      onParams: (p) => {
        params = p;
        if (app) address(app.link());
      },
      onDrawn: (ms, knots) => {
        saveDrawTime(win, { ms, knots });
        markOpening(win, null); // drawn (a big figure draws in a later task than its mount)
      },
      present,
      onPresent,
      checkPaper,
      onCheckPaper: (on) => {
        checkPaper = on;
        saveCheckPaper(win, on);
      },
    });
  };

  // Storage (and a big figure's address) is written when the page is idle, never in a frame or
  // a gesture, and only the newest state: each write formats the whole figure.
  const writer = idleWriter(win, () => (app?.controller.shifting ?? null) !== null);
  /** Whether the page has said that storage refused a figure (said once, not on every edit). */
  let saidFull = false;
  /** Storage and address bar, after a change (a gesture's end, an edit, a load). */
  function persist(s: AppState): void {
    // A question's figure (an exercise set runs) never replaces the student's own.
    const p = app?.params ?? params;
    const own = p.exercise === null && !p.set;
    const save = () => {
      if (!own) return;
      const r = saveState(win, s);
      if (r === 'full' && !saidFull && app) {
        saidFull = true;
        app.controller.notify('status', PAGE_CATALOGUES[lang].notKept);
      }
      if (r === 'saved') saidFull = false;
    };
    // A small figure's link goes into the address bar at once (it costs microseconds, and a
    // person may copy the address right after a drag); a big one's waits with the save.
    if (isBig(s.knots.length / 2)) {
      writer.schedule(() => {
        save();
        address(formatLink(s));
      });
    } else {
      address(formatLink(s));
      writer.schedule(save);
    }
  }
  // A write still waiting is done before the page goes away.
  win.addEventListener('pagehide', () => writer.flush());
  win.addEventListener('visibilitychange', () => {
    if (doc.visibilityState === 'hidden') writer.flush();
  });

  /** A quiet line in the widget's place while nothing is mounted yet. */
  const placeholder = (text: string): HTMLElement => {
    root.replaceChildren();
    const p = doc.createElement('p');
    p.className = 'ks-status';
    p.setAttribute('role', 'status');
    p.setAttribute('data-testid', 'status');
    p.textContent = text;
    root.append(p);
    return p;
  };

  /** While the page's own script runs (its first figure waits for a task of its own). */
  let starting = true;
  /**
   * Mounts `state`, then `then()`; a big one (STEP_KNOTS knots or more) in a later task, after a
   * "Loading n knots…" line, and marked in storage until it is drawn, so that a visit after a
   * page that froze or was closed meanwhile asks before opening it again. The page's first
   * figure, small, comes in the task after the one that runs the page's script.
   */
  const open = (state: AppState, preset: string | null, then?: () => void): void => {
    cancelOpen?.();
    cancelOpen = null;
    const knots = state.knots.length / 2;
    const go = () => {
      cancelOpen = null;
      if (isBig(knots)) markOpening(win, knots);
      app = show(state, preset); // the mark goes when it is drawn (onDrawn)
      then?.();
    };
    if (!isBig(knots) && !starting) go();
    else if (!isBig(knots)) {
      // The page's first figure in a task after the one that evaluated the page's modules, so
      // the two never make one long task (issue 23: a 100-knot link's opening, 286 ms).
      const timer = win.setTimeout(go, 0);
      cancelOpen = () => win.clearTimeout(timer);
    } else {
      app?.destroy();
      app = null;
      placeholder(messages(lang).app.loading(knots));
      cancelOpen = later(win, go);
    }
  };

  /** The stored figure is not drawn unasked: says why, and offers to open it or start over. */
  const ask = (saved: AppState, plan: RestorePlan & { ask: true }, linkError: string | null) => {
    const S = PAGE_CATALOGUES[lang];
    const knots = saved.knots.length / 2;
    root.replaceChildren();
    const box = doc.createElement('section');
    box.className = 'ks-restore';
    box.setAttribute('data-testid', 'restore');
    if (linkError) {
      const p = doc.createElement('p');
      p.className = 'ks-alert';
      p.setAttribute('role', 'alert');
      p.textContent = S.unread(linkError);
      box.append(p);
    }
    const why = doc.createElement('p');
    why.className = 'ks-status';
    why.setAttribute('role', 'status');
    why.setAttribute('data-testid', 'status');
    why.textContent =
      plan.why === 'unfinished'
        ? S.restoreUnfinished(knots)
        : plan.why === 'slow'
          ? S.restoreSlow(knots, plan.ms / 1000)
          : S.restoreBig(knots);
    const button = (testid: string, text: string, fn: () => void) => {
      const b = doc.createElement('button');
      b.type = 'button';
      b.className = 'ks-restore-button';
      b.setAttribute('data-testid', testid);
      b.textContent = text;
      b.addEventListener('click', fn);
      return b;
    };
    const buttons = doc.createElement('p');
    buttons.append(
      button('restore-open', S.openAnyway, () => {
        // Asked for; the mark is set again while it opens, so a freeze is not repeated unasked.
        open(saved, presetOf(saved), () => {
          if (linkError) app?.alert(S.fallbackSaved(linkError));
          address(app!.link());
        });
      }),
      button('restore-start-over', S.startOver, () => {
        open(presetState('fig2')!, 'fig2', () => {
          if (linkError) app?.alert(S.fallback(linkError));
          address(app!.link());
        });
      }),
    );
    box.append(why, buttons);
    root.append(box);
    box.querySelector('button')?.focus();
  };

  // The Share button, in the header beside the language switch: the link and the snippets.
  const title = doc.querySelector<HTMLElement>('.page-title');
  if (title)
    share = addShareButton(
      title,
      () => app?.controller.state ?? null,
      () => lang,
      () => app?.params ?? params,
    );

  const D = messages(lang);
  const S = PAGE_CATALOGUES[lang];
  // A link wins; without one (or with a bad one) the last figure saved here, else Fig. 2.
  const parseStart = win.performance.now();
  const first = hashStart?.rest ? parseLink(hashStart.rest, D.link) : null;
  if (first) measure(win, 'parse', parseStart);
  const savedStart = win.performance.now();
  const saved = first?.ok ? null : loadState(win);
  if (saved) measure(win, 'parse', savedStart);
  const linkError = first && !first.ok ? first.error : (hashStart?.error ?? null);
  // The URL then says what is shown, so a reload does not repeat the error.
  const noticed = () => {
    if (!app) return;
    if (linkError) app.alert(saved ? S.fallbackSaved(linkError) : S.fallback(linkError));
    else if (saved) app.controller.notify('status', S.restored);
    if (linkError || saved) address(app.link());
  };
  const plan = saved
    ? restorePlan(saved.knots.length / 2, loadDrawTime(win), unfinishedOpening(win))
    : null;
  if (first?.ok)
    open(first.state, first.preset, () => {
      // The figure's keys were read; a bad teaching key is said, and goes from the address.
      if (hashStart?.error) {
        app?.alert(S.unread(hashStart.error));
        address(app!.link());
      }
    });
  else if (saved && plan?.ask) ask(saved, plan, linkError);
  else if (saved) open(saved, presetOf(saved), noticed);
  else open(presetState('fig2')!, 'fig2', noticed);
  starting = false;

  for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]')) {
    b.addEventListener('click', () => {
      const next = langOf(b.dataset.lang ?? null);
      if (!next || next === lang || !app) return;
      lang = next;
      const state = app.controller.state;
      // The choice goes into the query, so a reload or a copied link keeps the language.
      const url = new URL(win.location.href);
      url.searchParams.set('lang', lang);
      replaceUrl(win, url);
      open(state, presetOf(state));
    });
  }

  presentButton?.addEventListener('click', () => {
    app?.setPresent(!present);
    onPresent(!present);
  });

  win.addEventListener('hashchange', () => {
    if (!app) return;
    const split = splitHash(win.location.hash, lang);
    const shown = app.link();
    // A bad teaching key leaves the parts where they are (it is said below); the figure's keys
    // are still read, as when the page opens.
    if (!split.error) {
      // A link without the lesson's keys starts the lesson afresh (every step, the first).
      params = { lesson: null, lessonSteps: null, ...split.teach };
      app.follow(params); // an exercise set may load its first question here
    }
    // Only the teaching keys changed: the figure stays. A question just loaded stays too, but
    // the figure's keys are still read, so that broken ones are said.
    const question = app.link() !== shown;
    const figure = split.rest !== '' && split.rest !== shown;
    const parsed = figure ? parseLink(split.rest, messages(lang).link) : null;
    if (parsed?.ok && !question) app.load(parsed.state, parsed.preset);
    // After the load, which clears the alert line when it says what it opened.
    const P = PAGE_CATALOGUES[lang];
    if (parsed && !parsed.ok)
      app.alert(question ? P.questionShown(parsed.error) : P.unchanged(parsed.error));
    else if (split.error) app.alert(P.unread(split.error));
  });
}
