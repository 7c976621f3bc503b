/**
 * What the figure asks of the page: the gestures it saw, in model units (y up). The controller
 * owns a gesture; the figure asks it through `shifting()` and keeps no copy of its own.
 */
export interface FigureHandlers {
  /** The knot whose shift is in progress (the controller owns the gesture), or null. */
  shifting(): number | null;
  /** A drag took knot k (the nearest to the pointer). */
  shiftStart(k: number): void;
  /** The drag of knot k moved by (dx, dy) model units, y up. */
  shift(k: number, dx: number, dy: number): void;
  /** The drag of knot k ended (the pointer was released). */
  shiftEnd(k: number): void;
  /** Knot k got the keyboard focus. */
  focusKnot(k: number): void;
  /** A key was pressed on knot k. */
  keydown(k: number, event: KeyboardEvent): void;
  /** A double click on the curve asks for a new knot on segment `segment` at parameter t. */
  insert(segment: number, t: number): void;
}

const ignore = () => {};

/** Handlers that ignore every gesture: for a figure that is only drawn (the CLI, tests). */
export const NO_HANDLERS: FigureHandlers = {
  shifting: () => null,
  shiftStart: ignore,
  shift: ignore,
  shiftEnd: ignore,
  focusKnot: ignore,
  keydown: ignore,
  insert: ignore,
};
