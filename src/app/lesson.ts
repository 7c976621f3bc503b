import { loadTeach } from '../i18n/index.ts';
import {
  LESSON_STEPS,
  type LessonStep,
  lessonSequence,
  lessonView,
  parseLessonSteps,
} from '../model/lesson.ts';
import type { PartHost, PartParams } from '../parts/part.ts';
import { adoptPartStyles } from '../view/styles/index.ts';
import css from '../view/styles/lesson.css?inline';
import { jumpTo } from './jumpTo.ts';
import type { Listeners } from './listeners.ts';

/** The lesson's controls while presenting. */
export interface Lesson {
  /** Presentation mode went on or off: the bar comes or goes, and the step is shown. */
  present(on: boolean): void;
  /** The host's params changed from outside (`lesson=`, `lesson-steps=`). */
  follow(params: PartParams): void;
}

/** A text field, a list or a menu: its keys are its own (a clicker's too). */
const TYPING = 'input, textarea, select, [contenteditable], dialog, details';

/**
 * Presentation mode's lesson (issue 22 §3): PageDown, → and Space step forward through the
 * sequence, PageUp and ← back — what a presenter's clicker sends — with nothing focused (or a
 * button: the one just clicked), never in a text field or list, and never on the figure, where
 * the arrows move a knot. F, and a button, toggle full screen (Escape leaves it, as always). The
 * step shown has the hook `lesson-step` (`data-step` from 0, `data-of`); `lesson=N` opens one and
 * `lesson-steps=` picks the sequence, left out the steps whose part the widget does not show.
 * `follow` tells the parts where they stand now (the why panel's step, the magnifier).
 */
export async function createLesson(
  host: PartHost,
  root: HTMLElement,
  page: boolean,
  follow: (patch: Partial<PartParams>) => void,
  on: Listeners,
): Promise<Lesson> {
  const S = (await loadTeach(host.lang)).lesson;
  const doc = root.ownerDocument;
  // Full screen takes the whole page, or the element (the root's shadow host) on a course page.
  const screen = page
    ? doc.documentElement
    : (((root.getRootNode() as ShadowRoot).host as Element | undefined) ?? root);
  let presenting = false;
  let steps: LessonStep[] = [];
  let index = 0;
  let bar: HTMLElement | null = null;

  const has = (panel: string) => host.layout.chosen.has(panel);
  /** The steps asked for (`lesson-steps=`; a bad list is said, and every step kept). */
  let said: string | null = null;
  const sequence = (params: PartParams) => {
    const text = params.lessonSteps ?? null;
    const r = text === null ? null : parseLessonSteps(text);
    if (r?.error != null && said !== text) {
      said = text;
      host.alert(S.badSteps(r.error.slice(0, 30), LESSON_STEPS.join(', ')));
    }
    const s = lessonSequence(r?.steps.length ? r.steps : null, has);
    return s.length ? s : lessonSequence(null, has);
  };

  const button = (testid: string, text: string, title: string, act: () => void) => {
    const b = doc.createElement('button');
    b.type = 'button';
    b.className = 'ks-lesson-button';
    b.dataset.testid = testid;
    b.textContent = text;
    b.title = title;
    b.setAttribute('aria-label', title);
    b.addEventListener('click', act);
    return b;
  };

  const build = () => {
    const nav = doc.createElement('div');
    nav.className = 'ks-lesson';
    nav.setAttribute('role', 'group');
    nav.setAttribute('aria-label', S.lesson);
    const where = doc.createElement('p');
    where.className = 'ks-lesson-step';
    where.dataset.testid = 'lesson-step';
    where.setAttribute('aria-live', 'polite');
    const full = button('lesson-fullscreen', S.fullscreen, S.fullscreenHelp, () =>
      toggleFullscreen(),
    );
    full.setAttribute('aria-pressed', 'false');
    nav.title = S.keys;
    nav.append(
      button('lesson-prev', '←', S.prev, () => go(index - 1)),
      where,
      button('lesson-next', '→', S.next, () => go(index + 1)),
      full,
    );
    return nav;
  };

  const show = () => {
    if (!bar) return;
    const where = bar.querySelector<HTMLElement>('[data-testid="lesson-step"]')!;
    const s = steps[index]!;
    where.dataset.step = String(index);
    where.dataset.of = String(steps.length);
    where.dataset.name = s;
    where.textContent = S.position(index + 1, steps.length, S.steps[s] ?? s);
    bar.querySelector<HTMLButtonElement>('[data-testid="lesson-prev"]')!.disabled = index === 0;
    bar.querySelector<HTMLButtonElement>('[data-testid="lesson-next"]')!.disabled =
      index === steps.length - 1;
  };

  /** Shows step i (clamped): the magnifier's factor, the why panel's step, its part in view. */
  const go = (i: number, scroll = true, write = true) => {
    if (!steps.length) return;
    index = Math.max(0, Math.min(steps.length - 1, i));
    const v = lessonView(steps[index]!);
    const patch: Partial<PartParams> = { magnify: v.magnify ?? undefined };
    if (v.why !== null) patch.step = v.why;
    follow(patch);
    // The link and the element's attribute follow each step taken (not the first one shown).
    if (write) host.setParams({ lesson: index, ...(v.why !== null ? { step: v.why } : {}) });
    show();
    if (!scroll) return;
    const target = v.panel === 'figure' ? root : host.layout.slots.get(v.panel);
    if (target) jumpTo(target);
  };

  const toggleFullscreen = () => {
    if (doc.fullscreenElement) void doc.exitFullscreen?.().catch(() => {});
    else void screen.requestFullscreen?.().catch(() => {});
  };
  on.listen(doc, 'fullscreenchange', () => {
    bar
      ?.querySelector('[data-testid="lesson-fullscreen"]')
      ?.setAttribute('aria-pressed', String(doc.fullscreenElement !== null));
  });

  // On the document: a clicker's key comes with nothing focused (the body), or with the focus
  // in this widget; another widget's focus is that widget's.
  on.listen(doc, 'keydown', (e) => {
    const key = e as KeyboardEvent;
    if (!presenting || key.defaultPrevented || key.ctrlKey || key.metaKey || key.altKey) return;
    const from = key.target as Element | null;
    const inRoot = from !== null && root.contains(from);
    const nothing = from === null || from === doc.body || from === doc.documentElement;
    if (!inRoot && !nothing) return;
    if (from?.closest?.(TYPING)) return;
    // The figure's own keys: the arrows move a focused knot, Space selects.
    if (from?.closest?.('svg')) return;
    const onButton = from?.closest?.('button, a, [role="tab"]') != null;
    const forward = key.key === 'PageDown' || key.key === 'ArrowRight' || key.key === ' ';
    const back = key.key === 'PageUp' || key.key === 'ArrowLeft';
    // A focused button's Space clicks it (the lesson's own buttons too: one step, not two), and
    // another button's arrows are its panel's (the why steps).
    if (onButton && key.key !== 'PageDown' && key.key !== 'PageUp') {
      if (key.key === ' ' || !from?.closest?.('.ks-lesson')) return;
    }
    if (!onButton && inRoot && (key.key === 'ArrowRight' || key.key === 'ArrowLeft')) {
      if (from !== root && from?.closest?.('[tabindex]')) return;
    }
    if (forward || back) {
      key.preventDefault();
      go(index + (forward ? 1 : -1));
    } else if ((key.key === 'f' || key.key === 'F') && !onButton) {
      key.preventDefault();
      toggleFullscreen();
    }
  });

  const present = (value: boolean) => {
    presenting = value;
    if (!value) {
      bar?.remove();
      bar = null;
      return;
    }
    steps = sequence(host.params);
    if (!bar) {
      bar = build();
      adoptPartStyles(root, css, 0);
      root.append(bar);
    }
    const asked = host.params.lesson;
    if (asked !== undefined && asked !== null && !(asked >= 0)) host.alert(S.badStep);
    const at = asked != null && asked >= 0 ? asked : 0;
    go(at, at > 0, false);
  };

  return {
    present,
    follow(params) {
      if (!presenting) return;
      const next = sequence(params);
      const changed = next.join() !== steps.join();
      steps = next;
      const at = params.lesson != null && params.lesson >= 0 ? params.lesson : null;
      if (at !== null && (changed || at !== index)) go(at);
      else if (changed) go(at ?? 0);
    },
  };
}
