import { en, type Messages } from '../i18n/index.ts';
import { joinSentences } from '../i18n/lang.ts';
import { type Curve, type End, firstIndex, knotRange } from '../spline/index.ts';
import { insertAfter, insertAtStart, removeAt, resample } from './edit.ts';
import { History } from './history.ts';
import { MAX_KNOTS } from './limits.ts';
import { buildModel, hasMove, type Model, resolveAfter, setMovedKnot, shiftKnot } from './model.ts';
import { presetState } from './presets.ts';
import {
  type AppState,
  type Choices,
  type Compare,
  choices,
  cloneState,
  type Degree,
  degreeOf,
  equalNeighbours,
  fewestKnots,
  fewestKnotsAt,
  isPaperCubic,
  knotSlot,
  knotsAfter,
  type Mode,
  type Spacing,
  sameState,
  spacingOf,
} from './state.ts';

/** What changed, so the view can redraw only that: everything, or a drag step's control points. */
export type Change = { kind: 'full' } | { kind: 'shift'; from: number; count: number };

/** A message for the person: an error (role="alert") or a quiet status (empty text: nothing to say). */
export interface Notice {
  kind: 'error' | 'status';
  text: string;
}

/** A shift in progress: its knot, the state before it, and whether it is still only a press. */
interface Gesture {
  k: number;
  start: AppState;
  pending: boolean;
}

/** A displacement for a sentence: at most two decimals, a real minus sign ("−12.5", "14"). */
const amount = (v: number) => String(Math.round(v * 100) / 100 + 0).replace('-', '−');

/**
 * The page's state machine: one move at a time (the paper's setting), with undo and redo.
 * "Before" is the state when the move began; dragging the same knot again continues the move;
 * starting on another knot first commits the move in progress, and says so.
 *
 * Every action the person takes posts one status (its own sentence, or an empty one), so an
 * earlier action's words never outlive it; the status is posted before the state is replaced, so
 * what the redraw reports (e.g. the page's address bar) comes after it and stays.
 */
export class Controller {
  /** The figure: the state and everything derived from it. The one owner of the curve, k and ΔP. */
  model: Model;
  /** The knot the person last touched or focused (paper index), for add / remove. */
  selected: number | null;
  private readonly history = new History();
  /**
   * The shift in progress (a drag or a key press): its knot, the state before it (for undo), and
   * whether it is still only a press on another knot than the moved one (nothing changed yet).
   */
  private gesture: Gesture | null = null;
  private readonly listeners = new Set<(c: Change) => void>();
  private readonly noticeListeners = new Set<(n: Notice) => void>();
  /** The state's mode, end condition, comparison, degree and spacing (left out at their defaults); edits keep them. */
  private chosen: Choices;
  /** While set, why the person's edits are refused (an exercise's question is open); else null. */
  private heldFor: string | null = null;

  /** `strings` are the messages of `notify`, in the widget's language (English by default). */
  constructor(
    initial: AppState,
    private readonly strings: Messages['controller'] = en.controller,
  ) {
    this.model = buildModel(cloneState(initial));
    this.chosen = choices(initial);
    this.selected = initial.k;
  }

  /** Calls `fn` after every change. */
  onChange(fn: (c: Change) => void): void {
    this.listeners.add(fn);
  }

  /** Calls `fn` with every message for the person. */
  onNotice(fn: (n: Notice) => void): void {
    this.noticeListeners.add(fn);
  }

  get canUndo(): boolean {
    return this.history.canUndo;
  }

  get canRedo(): boolean {
    return this.history.canRedo;
  }

  /** The page's state, read from the model (a new object each time; its knots are not copied). */
  get state(): AppState {
    const m = this.model;
    return { curve: m.curve, knots: m.knotsBefore, k: m.k, d: [m.d[0], m.d[1]], ...this.chosen };
  }

  /** The fewest knots the current curve takes (its kind, its end condition and its degree). */
  get fewest(): number {
    const { curve } = this.state;
    return fewestKnotsAt(curve, this.chosen.end, degreeOf(this.chosen), spacingOf(this.chosen));
  }

  /**
   * Holds the state: until `hold(null)` every edit of the person (a shift, commit, reset, undo,
   * redo, the curve, mode, end condition, knot count, adding or removing a knot, a preset) is
   * refused with `reason` as its one sentence and changes nothing; a state set from outside
   * (`setState`: the question's own load) still goes through.
   */
  hold(reason: string | null): void {
    this.heldFor = reason;
  }

  /** Why the person's edits are refused now, or null when they are not. */
  get held(): string | null {
    return this.heldFor;
  }

  /** True, after saying why, when the state is held (see `hold`). */
  private refused(): boolean {
    if (this.heldFor === null) return false;
    this.notify('error', this.heldFor);
    return true;
  }

  /** The knot whose shift is in progress (between beginShift and endShift), or null. */
  get shifting(): number | null {
    return this.gesture?.k ?? null;
  }

  private emit(c: Change): void {
    for (const fn of this.listeners) fn(c);
  }

  /** Tells the person something; returns false so a failed action can `return this.notify(…)`. */
  notify(kind: Notice['kind'], text: string): false {
    for (const fn of this.noticeListeners) fn({ kind, text });
    return false;
  }

  /** The status line: this action's sentences (none clears what an earlier action said). */
  private say(...parts: (string | null)[]): void {
    this.notify('status', joinSentences(parts.filter((p): p is string => p !== null)));
  }

  /** The sentence for a move in progress that an edit is about to keep, or null when none moved. */
  private keptNote(): string | null {
    const m = this.model;
    if (m.k === null || !hasMove(m)) return null;
    if (m.mode === 'control') return this.strings.keptControl(m.k, amount(m.d[0]), amount(m.d[1]));
    return this.strings.kept(m.k, amount(m.d[0]), amount(m.d[1]));
  }

  /** Replaces the state (already valid) and redraws; records the old one for undo. */
  private replace(next: AppState, record = true, model?: Model): void {
    const previous = this.state;
    if (record && !sameState(next, previous)) this.history.push(previous);
    this.model = model ?? buildModel(next);
    this.chosen = choices(next);
    if (this.selected !== null) {
      const [lo, hi] = knotRange(this.model.n, next.curve);
      if (this.selected < lo || this.selected > hi) this.selected = next.k;
    }
    this.emit({ kind: 'full' });
  }

  /** Sets a whole new state from outside (a link, a file); says why and changes nothing if invalid. */
  setState(next: AppState, record = true): boolean {
    // One solve: the model that proves the state valid is the one shown (100,000 knots: ~150 ms).
    const copy = cloneState(next);
    let model: Model;
    try {
      model = buildModel(copy);
    } catch (e) {
      this.notify('error', this.strings.invalid((e as Error).message));
      return false;
    }
    this.endShift();
    this.say();
    this.selected = next.k;
    this.replace(copy, record, model);
    return true;
  }

  /**
   * Starts shifting knot k (a drag or a key press). Nothing changes until the knot really moves
   * (shiftBy with a non-zero step): a press, click or tap that never moves only selects k, so
   * the move shown stays as it is and no undo step is recorded. On the first real step another
   * knot's move is committed and the status says so; it is one undo step with this shift, so
   * Undo brings that move back as it was.
   */
  beginShift(k: number): void {
    if (this.refused()) return;
    if (this.gesture) this.endShift();
    const other = this.model.k !== k;
    this.gesture = { k, start: this.state, pending: other };
    this.selected = k;
    // Only the selection and the words change ("Moving knot k…"): a redraw, no new state.
    if (other) this.emit({ kind: 'full' });
  }

  /**
   * The first real step of a shift of another knot than the moved one: the move in progress is
   * kept (in words), and k becomes the moved knot with ΔP = 0, so only its multipliers change.
   */
  private startMove(gesture: Gesture): void {
    gesture.pending = false;
    const kept = this.keptNote();
    this.say(kept);
    if (kept !== null)
      this.replace(
        {
          ...this.chosen,
          curve: gesture.start.curve,
          knots: this.committedKnots(),
          k: null,
          d: [0, 0],
        },
        false,
      );
    setMovedKnot(this.model, gesture.k);
    this.model.d = [0, 0];
    this.emit({ kind: 'full' });
  }

  /** Shifts the knot of the gesture in progress further by (dx, dy) model units: O(1) with moveKnot. */
  shiftBy(dx: number, dy: number): void {
    const gesture = this.gesture;
    if (!gesture || !Number.isFinite(dx) || !Number.isFinite(dy)) return;
    // A step of nothing is no move: it must not start one (a press that never moves).
    if (dx === 0 && dy === 0) return;
    if (gesture.pending) this.startMove(gesture);
    this.emit({ kind: 'shift', ...shiftKnot(this.model, dx, dy) });
  }

  /** Ends the shift: re-solves the after-curve exactly (no drift) and records it for undo. */
  endShift(): void {
    const gesture = this.gesture;
    if (!gesture) return;
    this.gesture = null;
    // A press that never moved changed nothing: no re-solve, no undo step; a redraw for the words.
    if (!gesture.pending) {
      resolveAfter(this.model);
      if (!sameState(gesture.start, this.state)) this.history.push(gesture.start);
    }
    this.emit({ kind: 'full' });
  }

  /** A whole shift at once (a key press): begin, shift by (dx, dy), end. */
  shiftOnce(k: number, dx: number, dy: number): void {
    this.beginShift(k);
    this.shiftBy(dx, dy);
    this.endShift();
  }

  /** Makes the moved curve the new "before" (no move in progress). */
  commit(): void {
    if (this.refused()) return;
    // Nothing moved: nothing to commit (and no empty step in the undo history).
    if (!hasMove(this.model)) return;
    this.say();
    this.replace({
      ...this.chosen,
      curve: this.model.curve,
      knots: this.committedKnots(),
      k: null,
      d: [0, 0],
    });
  }

  /** Back to "before": the move is undone, the knot stays selected. */
  reset(): void {
    if (this.refused()) return;
    if (this.model.k === null) return;
    this.endShift();
    this.say();
    this.replace({ ...cloneState(this.state), d: [0, 0] });
  }

  undo(): void {
    if (this.refused()) return;
    this.endShift();
    const s = this.history.undo(this.state);
    if (!s) return;
    this.say();
    this.replace(s, false);
  }

  redo(): void {
    if (this.refused()) return;
    this.endShift();
    const s = this.history.redo(this.state);
    if (!s) return;
    this.say();
    this.replace(s, false);
  }

  /**
   * Loads a preset by id; an unknown id is reported and changes nothing. The toolbar's end
   * condition, comparison, degree and spacing stay as chosen (a preset is a figure and a knot
   * move, so the drag mode goes back to knots); a degree the preset has too few knots for goes
   * back to 3.
   */
  loadPreset(id: string): boolean {
    if (this.refused()) return false;
    const s = presetState(id);
    if (!s) return this.notify('error', this.strings.unknownPreset(id));
    const { end, compare, degree, spacing } = this.chosen;
    const kept = choices({ ...s, end, compare, degree, spacing });
    if (s.curve === 'open' && s.knots.length / 2 < fewestKnots('open', end)) delete kept.end;
    const count = s.knots.length / 2;
    if (count < fewestKnotsAt(s.curve, kept.end, degreeOf(kept), spacingOf(kept)))
      delete kept.degree;
    return this.setState({ ...s, ...kept });
  }

  /** The visible curve (after the move) as the new base, with no move: for edits that renumber knots. */
  private committedKnots(): Float64Array {
    return knotsAfter(this.state);
  }

  /**
   * Switches open / closed with the same knots, keeping the same knot selected: an open curve
   * numbers them P_1…, a closed one P_0…, so its number changes with the kind.
   */
  setCurve(curve: Curve): boolean {
    if (this.refused()) return false;
    const from = this.state.curve;
    if (curve === from) return false;
    const knots = this.committedKnots();
    if (knots.length / 2 < fewestKnots(curve, undefined))
      return this.notify('error', this.strings.closedNeeds(fewestKnots(curve, undefined)));
    const atDegree = fewestKnotsAt(curve, undefined, degreeOf(this.chosen), spacingOf(this.chosen));
    if (knots.length / 2 < atDegree)
      return this.notify('error', this.strings.degreeNeeds(degreeOf(this.chosen), atDegree));
    // An open curve too short for the end condition kept from before gets the paper's ends
    // (a closed curve's Ends menu is hidden, so that condition could not be changed there).
    let chosen = this.chosen;
    let endNote: string | null = null;
    if (curve === 'open' && knots.length / 2 < fewestKnots('open', chosen.end)) {
      chosen = choices({ ...this.state, end: 'paper' });
      endNote = this.strings.endSet('paper');
    }
    this.endShift();
    if (this.selected !== null) this.selected = knotSlot(from, this.selected) + firstIndex(curve);
    this.say(this.keptNote(), this.strings.switched(curve), endNote);
    this.replace({ ...chosen, curve, knots, k: null, d: [0, 0] });
    return true;
  }

  /**
   * Switches what a drag moves: knot points or control points. The move in progress is kept
   * (committed, and said so), as switching open / closed does; the knot selected stays selected.
   */
  setMode(mode: Mode): boolean {
    if (this.refused()) return false;
    if (mode === this.model.mode) return false;
    if (mode === 'control' && !isPaperCubic(this.chosen))
      return this.notify('error', this.strings.controlCubicOnly);
    this.endShift();
    this.say(this.keptNote(), this.strings.modeSwitched(mode));
    const { curve } = this.state;
    this.replace({
      ...choices({ ...this.state, mode }),
      curve,
      knots: this.committedKnots(),
      k: null,
      d: [0, 0],
    });
    return true;
  }

  /** Resamples the visible curve with `count` knots. */
  setKnotCount(count: number): boolean {
    if (this.refused()) return false;
    const min = this.fewest;
    if (!Number.isInteger(count) || count < min || count > MAX_KNOTS) {
      return this.notify('error', this.strings.countRange(min, MAX_KNOTS));
    }
    if (count === this.state.knots.length / 2) return false;
    this.endShift();
    this.say(this.keptNote(), this.strings.resampled(count));
    this.replace({
      ...this.chosen,
      curve: this.state.curve,
      knots: resample(this.committedKnots(), this.state.curve, count),
      k: null,
      d: [0, 0],
    });
    return true;
  }

  /** Adds a knot on the segment after the selected knot (or at the end of an open curve). */
  addKnot(where: 'after-selected' | 'start' | 'end' = 'after-selected'): boolean {
    if (this.refused()) return false;
    const knots = this.committedKnots();
    const count = knots.length / 2;
    if (count >= MAX_KNOTS) return this.notify('error', this.strings.atMost(MAX_KNOTS));
    const { curve } = this.state;
    let next: Float64Array;
    let added: number;
    if (where === 'start' && curve === 'open') {
      next = insertAtStart(knots);
      added = 1;
    } else {
      const slot =
        where === 'end' || this.selected === null ? count - 1 : knotSlot(curve, this.selected);
      next = insertAfter(knots, curve, slot);
      added = slot + 1 + firstIndex(curve);
    }
    this.endShift();
    this.say(this.keptNote(), this.strings.added(added));
    this.selected = added;
    this.replace({ ...this.chosen, curve, knots: next, k: null, d: [0, 0] });
    return true;
  }

  /** Inserts a knot on segment `segment` (paper index) at parameter t, e.g. from a double click. */
  insertOnSegment(segment: number, t: number): void {
    if (this.refused()) return;
    const knots = this.committedKnots();
    const { curve } = this.state;
    const slot = curve === 'open' ? segment - 1 : segment;
    this.endShift();
    const added = slot + 1 + firstIndex(curve);
    this.say(this.keptNote(), this.strings.addedOnSegment(added, segment));
    this.selected = added;
    this.replace({
      ...this.chosen,
      curve,
      knots: insertAfter(knots, curve, slot, t),
      k: null,
      d: [0, 0],
    });
  }

  /** Removes the selected knot, keeping the fewest a curve needs. */
  removeSelected(): boolean {
    if (this.refused()) return false;
    if (this.selected === null) return this.notify('error', this.strings.selectFirst);
    const { curve } = this.state;
    const knots = this.committedKnots();
    if (knots.length / 2 <= this.fewest)
      return this.notify('error', this.strings.cannotRemove(curve, this.fewest));
    const result = removeAt(knots, knotSlot(curve, this.selected));
    const removed = this.selected;
    this.endShift();
    this.say(this.keptNote(), this.strings.removed(removed));
    this.selected = null;
    this.replace({ ...this.chosen, curve, knots: result, k: null, d: [0, 0] });
    return true;
  }

  /**
   * Sets the open curve's end condition, keeping the knots and the move: the same move under
   * another condition, so the two can be compared. Refused (with a sentence) when the curve has
   * too few knots for it.
   */
  setEnd(end: End): boolean {
    if (this.refused()) return false;
    if ((this.chosen.end ?? 'paper') === end) return false;
    const count = this.state.knots.length / 2;
    const fewest = fewestKnots('open', end);
    if (this.state.curve === 'open' && count < fewest)
      return this.notify('error', this.strings.endNeeds(end, fewest));
    this.endShift();
    this.say(this.strings.endSet(end));
    this.replace(this.withChoice({ end }));
    return true;
  }

  /** The current state with one choice changed (a default one left out, as everywhere). */
  private withChoice(patch: Choices): AppState {
    const { curve, knots, k, d } = this.state;
    return { curve, knots: knots.slice(), k, d, ...choices({ ...this.state, ...patch }) };
  }

  /** Shows or hides the comparison curve (the figure and the move stay as they are). */
  setCompare(compare: Compare): boolean {
    if ((this.chosen.compare ?? 'none') === compare) return false;
    this.endShift();
    this.say();
    this.replace(this.withChoice({ compare }));
    return true;
  }

  /**
   * Sets the B-spline's degree (issue 27), keeping the knots and the move: the same move at
   * another degree. Refused (with a sentence) when the curve has too few knots for it.
   */
  setDegree(degree: Degree): boolean {
    if (this.refused()) return false;
    if (degreeOf(this.chosen) === degree) return false;
    if (degree !== 3 && this.model.mode === 'control')
      return this.notify('error', this.strings.controlCubicOnly);
    const { curve, knots } = this.state;
    const fewest = fewestKnotsAt(curve, this.chosen.end, degree, spacingOf(this.chosen));
    if (knots.length / 2 < fewest)
      return this.notify('error', this.strings.degreeNeeds(degree, fewest));
    this.endShift();
    this.say(this.strings.degreeSet(degree));
    this.replace(this.withChoice({ degree }));
    return true;
  }

  /**
   * Sets the knots' parameter spacing (issue 27), keeping the knots and the move. Refused (with
   * a sentence) when two neighbouring knots are one point, which chord lengths cannot measure.
   */
  setSpacing(spacing: Spacing): boolean {
    if (this.refused()) return false;
    if (spacingOf(this.chosen) === spacing) return false;
    if (spacing !== 'uniform' && this.model.mode === 'control')
      return this.notify('error', this.strings.controlCubicOnly);
    const { curve, knots } = this.state;
    const same = spacing === 'uniform' ? null : equalNeighbours(knots, curve);
    if (same) {
      const first = curve === 'open' ? 1 : 0;
      return this.notify(
        'error',
        this.strings.spacingNeeds(spacing, same[0] + first, same[1] + first),
      );
    }
    const fewest = fewestKnotsAt(curve, this.chosen.end, degreeOf(this.chosen), spacing);
    if (knots.length / 2 < fewest)
      return this.notify('error', this.strings.degreeNeeds(degreeOf(this.chosen), fewest));
    this.endShift();
    this.say(this.strings.spacingSet(spacing));
    this.replace(this.withChoice({ spacing }));
    return true;
  }
}
