import type { ClassFrame, RoomTruth } from '../../formats/classroom.ts';
import type { ClassroomMessages } from '../../i18n/classroom/en.ts';
import { el } from '../dom.ts';
import { fixed } from '../format.ts';

/** Bins of the number question's histogram. */
export const BINS = 10;

/** One bar: its key (data-key), label, count, and whether it is the answer (after the reveal). */
export interface Bar {
  key: string;
  label: string;
  count: number;
  truth: boolean;
}

/**
 * The class's answers as bars: the two signs, the segments answered (and the true one), a choice
 * question's choices (every one, in the server's order), or a histogram of the numbers in BINS equal bins over their range (and the truth's). A point
 * question has none: its guesses are a cloud on the figure.
 */
export function classBars(
  frame: ClassFrame,
  truth: RoomTruth | null,
  C: ClassroomMessages['chart'],
): Bar[] {
  if (frame.kind === 'sign') {
    const t = truth?.kind === 'sign' ? truth.sign : 0;
    return [
      { key: '+', label: C.plus, count: frame.signs[0], truth: t === 1 },
      { key: '-', label: C.minus, count: frame.signs[1], truth: t === -1 },
    ];
  }
  if (frame.kind === 'segment') {
    const t = truth?.kind === 'segment' ? truth.segment : null;
    const keys = new Set(Object.keys(frame.segments).map(Number));
    if (t !== null) keys.add(t);
    return [...keys]
      .sort((a, b) => a - b)
      .map((i) => ({
        key: String(i),
        label: C.segment(i),
        count: frame.segments[i] ?? 0,
        truth: i === t,
      }));
  }
  if (frame.kind === 'degree' || frame.kind === 'spacing') {
    const kind = frame.kind;
    const t = truth && 'choice' in truth ? truth.choice : null;
    return Object.entries(frame.choices).map(([key, count]) => ({
      key,
      label: kind === 'degree' ? C.degree(key) : C.spacing(key),
      count,
      truth: key === t,
    }));
  }
  if (frame.kind === 'distance') {
    const t = truth?.kind === 'distance' ? truth.value : null;
    const all = t === null ? frame.values : [...frame.values, t];
    if (all.length === 0) return [];
    let lo = Math.min(...all);
    let hi = Math.max(...all);
    if (hi - lo < 1e-9) {
      lo -= 0.05;
      hi += 0.05;
    }
    const w = (hi - lo) / BINS;
    const bin = (v: number) => Math.min(BINS - 1, Math.floor((v - lo) / w));
    const counts = new Array<number>(BINS).fill(0);
    for (const v of frame.values) counts[bin(v)]!++;
    return counts.map((count, j) => ({
      key: String(j),
      label: C.bin(fixed(lo + j * w, 2), fixed(lo + (j + 1) * w, 2)),
      count,
      truth: t !== null && bin(t) === j,
    }));
  }
  return [];
}

/** Draws the bars into `box` (text for every count: the projector and a screen reader read the same). */
export function drawBars(
  box: HTMLElement,
  bars: readonly Bar[],
  C: ClassroomMessages['chart'],
): void {
  const doc = box.ownerDocument;
  const most = Math.max(1, ...bars.map((b) => b.count));
  const rows = bars.map((b) => {
    const row = el(doc, 'li', b.truth ? 'room-bar-row room-bar-true' : 'room-bar-row');
    row.setAttribute('data-key', b.key);
    row.setAttribute('data-count', String(b.count));
    row.setAttribute('data-truth', String(b.truth));
    const name = el(doc, 'span', 'room-bar-label', b.truth ? `${b.label} (${C.truth})` : b.label);
    const track = el(doc, 'span', 'room-bar-track');
    const fill = el(doc, 'span', 'room-bar-fill');
    fill.style.width = `${(100 * b.count) / most}%`;
    track.append(fill);
    const n = el(doc, 'span', 'room-bar-count', String(b.count));
    row.append(name, track, n);
    return row;
  });
  box.replaceChildren(...rows);
}
