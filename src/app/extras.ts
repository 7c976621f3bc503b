import type { Lang } from '../i18n/index.ts';
import type { AppState } from '../model/state.ts';
import type { Figure } from '../view/figure/figure.ts';
import type { Layout } from '../view/layout.ts';
import type { Controller } from './controller.ts';

/** What a mounted widget hands the page-only parts it was given (MountOptions.extras). */
export interface ExtrasHost {
  controller: Controller;
  /** The figure, when the widget shows one. */
  figure: Figure | null;
  layout: Layout;
  lang: Lang;
  win: Window;
  /** Selects knot k (control mode: control point k) as a click on it does, and redraws. */
  select(k: number): void;
  /**
   * Shows a new state, fitted, as a link or a file does (a big one in a later task); `preset` is
   * the preset it names, if any (for the Example menu).
   */
  load(state: AppState, preset?: string | null): void;
}

/** Page-only parts of a widget: drawn after each render and drag frame, removed with it. */
export interface Extras {
  /** After every full render of the widget. */
  render(): void;
  /** After a drag frame (only the measured values and the moved parts changed). */
  frame(): void;
  destroy(): void;
}

/** Builds a widget's page-only parts once it is mounted. */
export type ExtrasFactory = (host: ExtrasHost) => Extras;
