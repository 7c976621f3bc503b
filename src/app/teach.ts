import type { TeachLink } from '../formats/teachLink.ts';
import { TEACH_CATALOGUES } from '../i18n/index.ts';
import { STEP_KNOTS } from '../model/limits.ts';
import type { Model } from '../model/model.ts';
import { createInfluencePart } from '../view/teach/influenceMap.ts';
import { createDecayPart } from './decayPart.ts';
import { createExercisePart } from './exercisePart.ts';
import type { Extras, ExtrasFactory, ExtrasHost } from './extras.ts';
import { later } from './steps.ts';
import { createWhyPart } from './teachWhy.ts';

/** The teaching page's parts of one mounting, and how they reach the link. */
export interface Teach {
  /** Builds the parts into a mounted widget (MountOptions.extras). */
  factory: ExtrasFactory;
  /** Where the parts stand now (for the page's link). */
  link(): TeachLink;
  /** Moves the parts to a link's step and exercise set (a hashchange). */
  set(link: TeachLink): void;
}

/** One teaching part: an Extras that also follows the link's keys. */
export interface TeachPart extends Extras {
  /** The link's keys changed from outside (a hashchange). */
  follow?(link: TeachLink): void;
  /** Draws into the figure, after each of its renders (step false) and drag steps (step true). */
  drawn?(model: Model, step: boolean): void;
}

/**
 * The teaching page's parts (issue 12), under the plots and above the findings, each in a
 * section of its own: why √3 and 2 − √3, the influence matrix, the exercises, and the decay
 * drawn in the figure itself. Only the page builds them, so the element does not carry them.
 * `onLink` hears every change of the step or the exercise set (the page writes it to the URL).
 */
export function createTeach(initial: TeachLink, onLink: (link: TeachLink) => void): Teach {
  const current: TeachLink = { ...initial };
  let parts: TeachPart[] = [];
  const change = (patch: Partial<TeachLink>) => {
    Object.assign(current, patch);
    onLink({ ...current });
  };
  const factory = (host: ExtrasHost): Extras => {
    const T = TEACH_CATALOGUES[host.lang];
    const doc = host.layout.lower.ownerDocument;
    const box = doc.createElement('div');
    box.className = 'ks-teach';
    const plots = host.layout.lower.querySelector('.ks-plots');
    if (plots) plots.after(box);
    else host.layout.lower.prepend(box);
    /** A section of its own for one part, in the order the parts are listed below. */
    const slot = (name: string): HTMLElement => {
      const s = doc.createElement('section');
      s.className = `ks-teach-slot ks-teach-${name}`;
      s.setAttribute('part', name);
      box.append(s);
      return s;
    };
    parts = [];
    // The exercises first, nearest the figure they are answered on; then why, then the matrix.
    parts.push(
      createExercisePart(host, slot('exercise'), T.exercise, current, (exercise) =>
        change({ exercise }),
      ),
    );
    parts.push(createWhyPart(host, slot('why'), T.why, current, (step) => change({ step })));
    parts.push(createInfluencePart(host, slot('influence'), T.influence));
    parts.push(createDecayPart(host, T.decay));
    // The figure's one callback slot, shared by the parts that draw in it.
    if (host.figure)
      host.figure.drawn = (model, step) => {
        for (const p of parts) p.drawn?.(model, step);
      };
    let cancel: (() => void) | null = null;
    return {
      render: () => {
        cancel?.();
        cancel = null;
        if (host.controller.model.knotsBefore.length / 2 < STEP_KNOTS) {
          for (const p of parts) p.render();
          return;
        }
        // A big curve: each part in a task of its own after the widget's, so none adds to the
        // task that drew the figure (issue 15: no task of a 100,000-knot load over one second).
        let i = 0;
        const next = () => {
          cancel = null;
          parts[i++]?.render();
          if (i < parts.length) cancel = later(host.win, next);
        };
        cancel = later(host.win, next);
      },
      frame: () => {
        for (const p of parts) p.frame();
      },
      destroy: () => {
        cancel?.();
        if (host.figure) host.figure.drawn = null;
        for (const p of parts) p.destroy();
        parts = [];
        box.remove();
      },
    };
  };
  return {
    factory,
    link: () => ({ ...current }),
    set(link) {
      Object.assign(current, link);
      for (const p of parts) p.follow?.({ ...current });
    },
  };
}
