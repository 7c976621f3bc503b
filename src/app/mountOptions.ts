import type { Toolbar } from '../formats/toolbar.ts';
import type { Lang } from '../i18n/index.ts';
import type { Controller } from '../model/controller.ts';
import type { KnotShiftExerciseDetail } from '../model/exerciseEvent.ts';
import type { AppState } from '../model/state.ts';
import type { PartParams } from '../parts/part.ts';

/** Options of a mounted widget. */
export interface MountOptions {
  /** Called after every completed change with the new state (the page writes it to the URL). */
  onState?(state: AppState): void;
  /** The widget is the page (the teaching page): its shortcuts work with nothing focused, and a part may arrange the page. */
  page?: boolean;
  /** The preset the state came from, if any (shown in the menu until the first edit). */
  preset?: string | null;
  /** Which panels to show, by id (default: DEFAULT_PANELS). */
  panels?: ReadonlySet<string>;
  /** Show the state only: no dragging, no keys, no toolbar (whatever `toolbar` says). */
  readonly?: boolean;
  /**
   * How much toolbar: every control (`full`), Reset, Undo, Redo and ΔQ arrows (`minimal`), or none.
   * Default: `minimal` when the figure is the only panel, else `full`.
   */
  toolbar?: Toolbar;
  /** Offer "Copy link" (the page, whose URL holds the state; default true). */
  copyLink?: boolean;
  /** The language of every string, label and announcement (default English; loaded already). */
  lang?: Lang;
  /** Called after every full render with its time in ms and the knot count (the page keeps it). */
  onDrawn?(ms: number, knots: number): void;
  /** Start in presentation mode: the figure full width and larger, large text, compact toolbar. */
  present?: boolean;
  /** Called when the person turns presentation mode on or off (button, Escape). */
  onPresent?(on: boolean): void;
  /** Show the tables' paper columns (printed, from printed Table 1, formula); default off. */
  checkPaper?: boolean;
  /** Called when the person turns "check the paper" on or off (the page remembers it). */
  onCheckPaper?(on: boolean): void;
  /** Where the parts stand at first: the why section's step, the exercise set. */
  params?: PartParams;
  /** A part moved (a step chosen, a set started): the page writes its link, the element its attributes. */
  onParams?(params: PartParams): void;
  /** An exercise was revealed or a set ended (the element fires `knotshift-exercise`). */
  onExercise?(detail: KnotShiftExerciseDetail): void;
  /** Memory the parts keep across mountings of the same widget (an exercise set's score). */
  keep?: Map<string, unknown>;
}

/** A mounted knotshift widget: the figure, its toolbar and its parts. */
export interface Mounted {
  controller: Controller;
  /** Shows an error in the widget's alert region (empty text clears it). */
  alert(text: string): void;
  /** The current state as a link (without '#'). */
  link(): string;
  /**
   * Sets a valid state from outside (a link, a file, a message): at once, or, from STEP_KNOTS
   * knots, in a later task after a "Loading n knots…" status, so the task that read the input
   * does not also solve and draw it. A newer load replaces one still waiting. `preset` is the
   * preset it names (for the Example menu); `note` a sentence said once it is shown.
   */
  load(state: AppState, preset?: string | null, note?: string | null): void;
  /** The state a load is waiting to show, else null. */
  readonly loading: AppState | null;
  /** Turns presentation mode on or off (from outside: an attribute, the URL). */
  setPresent(on: boolean): void;
  /** Moves the parts to new params (a hashchange, an attribute). */
  follow(params: Partial<PartParams>): void;
  /** Where the parts stand now. */
  readonly params: PartParams;
  /** Resolves once every chosen part is built (parts in chunks load after the mount). */
  readonly ready: Promise<void>;
  /** Removes the widget and every listener it added outside its root. */
  destroy(): void;
}
