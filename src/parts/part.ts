import type { TeachLink } from '../formats/teachLink.ts';
import type { Toolbar } from '../formats/toolbar.ts';
import type { Lang, Messages } from '../i18n/index.ts';
import type { Controller } from '../model/controller.ts';
import type { KnotShiftExerciseDetail } from '../model/exerciseEvent.ts';
import type { Model } from '../model/model.ts';
import type { AppState } from '../model/state.ts';
import type { Figure } from '../view/figure/figure.ts';
import type { Layout } from '../view/layout.ts';

/** A part's options from outside: the why section's step and the exercise set. */
export type PartParams = TeachLink;

/** Everything a part is handed when the widget creates it; the same object for every part. */
export interface PartHost {
  readonly controller: Controller;
  /** The figure's drawing: set by the figure part (first in the list), read by parts drawn in it. */
  figure: Figure | null;
  /** The widget's containers: every chosen part's slot, the live line, the status line. */
  readonly layout: Layout;
  readonly lang: Lang;
  /** The widget's strings in `lang` (read-only wording when the widget is read-only). */
  readonly strings: Messages;
  readonly readonly: boolean;
  readonly win: Window;
  /** Where the parts stand (the page's link keys, the element's attributes). */
  readonly params: PartParams;
  /** A part moved: the page writes it to its link, the element to its attribute. */
  setParams(patch: Partial<PartParams>): void;
  /** Selects knot k (control mode: control point k) as a click on it does, and redraws. */
  select(k: number): void;
  /**
   * Shows a new state, fitted, as a link or a file does; `preset` is the preset it names, `note` a
   * sentence said once it is shown (what the file's reader left out).
   */
  load(state: AppState, preset?: string | null, note?: string | null): void;
  /** Memory that outlives one mounting of this widget (a language switch, a new attribute). */
  readonly keep: Map<string, unknown>;
  /** The widget is the whole page (the teaching page): a part may arrange the page around it. */
  readonly page: boolean;
  /** How much toolbar the host asked for. */
  readonly toolbar: Toolbar;
  /** What the person toggles in the Layers menu, read by the figure on every render. */
  readonly display: Display;
  /** The preset the shown state still is (the Example menu), or null once edited. */
  preset: string | null;
  /** Draws every part again (a choice that changed no state: a layer, the selection). */
  render(): void;
  /** Shows an error in the widget's alert line; '' clears it. */
  alert(text: string): void;
  /** An exercise was revealed, or a set ended: the element fires `knotshift-exercise` with it. */
  exercised(detail: KnotShiftExerciseDetail): void;
  /** A key pressed on knot k (the arrows move it, Escape resets). */
  knotKey(k: number, event: KeyboardEvent): void;
  /** Copies the state's link (the page), or says why it cannot. */
  copyLink(): void;
  /** Offer "Copy link" (the page, whose URL holds the state). */
  readonly canCopyLink: boolean;
  /** Tables' paper columns on at first; the person's later choice goes to `onCheckPaper`. */
  readonly checkPaper: boolean;
  onCheckPaper(on: boolean): void;
}

/** The figure's layers the person can hide (the toolbar's Layers menu) and the ΔP arrows. */
export interface Display {
  arrows: boolean;
  layers: {
    polygons: boolean;
    labels: boolean;
    'q-labels': boolean;
    band: boolean;
    before: boolean;
  };
}

/**
 * One visible piece of the widget. `render` follows every settled change (a release, a key, an
 * edit); `frame` follows each drag frame and must do work bounded by a constant, not by n;
 * `drawn` draws into the figure after each of its renders (`step` false) and drag steps (true).
 */
export interface Part {
  render?(): void;
  /** A drag frame: control points from…from+count−1 (cyclic) changed, and the moved knot. */
  frame?(from: number, count: number): void;
  drawn?(model: Model, step: boolean): void;
  /** The host's params changed from outside (a hashchange, an attribute). */
  follow?(params: PartParams): void;
  destroy(): void;
}

/** Builds a part into its slots (one per panel id it serves, when chosen). */
export type PartFactory = (host: PartHost, slots: ReadonlyMap<string, HTMLElement>) => Part;

/**
 * One entry of the part list: the panel ids it serves (`panels=`), and its factory — at once
 * for the element's own parts, or as a chunk loaded the first time a widget shows the part.
 */
export interface PartDef {
  /** The part's name (its folder under src/parts/). */
  readonly id: string;
  /** The ids a host names in `panels=` to show it (none: it comes with the figure). */
  readonly panels: readonly string[];
  /** Shown when the host names no panels (the element's default). */
  readonly byDefault?: boolean;
  /** Also needs the figure (a part drawn in it): left out when the figure is not shown. */
  readonly needsFigure?: boolean;
  /** From STEP_KNOTS knots on, rendered in a task of its own after the widget's. */
  readonly later?: boolean;
  /**
   * Drawn in the task that opens the widget (the figure and its toolbar: what a person sees
   * first). Every other part's first render comes in the tasks after it, top to bottom (issue 23:
   * no task of Fig. 2's opening over 200 ms); later renders draw every part in one task.
   */
  readonly firstScreen?: boolean;
  /** Its factory in `lang`: synchronously when loaded, else a promise of it. */
  load(lang: Lang): PartFactory | Promise<PartFactory>;
  /**
   * Whether `load(lang)` returns the factory at once (its chunk and strings came); asks for
   * nothing. Absent: a part in the core bundle, always here.
   */
  here?(lang: Lang): boolean;
}
