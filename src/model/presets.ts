import { en, type Messages } from '../i18n/index.ts';
import type { Curve } from '../spline/index.ts';
import type { AppState } from './state.ts';

/** A named starting figure: knots in paper order (open P_1…P_{n−1}, closed P_0…P_n) and a move. */
export interface Preset {
  id: string;
  label: string;
  curve: Curve;
  knots: Float64Array;
  /** The knot the example moves (paper index), and by how much (model units, y up). */
  k: number;
  d: [number, number];
  /** A stress test (thousands of knots): not in the Example menu, only a `#preset=` link away. */
  stress?: boolean;
}

/** The id of a preset the page offers, a key of `en.presets`. */
export type PresetId = keyof Messages['presets'];

/** Knots from a function of the knot's array index, rounded to 0.01 so links stay short. */
function build(count: number, f: (j: number) => [number, number]): Float64Array {
  const a = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const [x, y] = f(j);
    a[2 * j] = Math.round(x * 100) / 100;
    a[2 * j + 1] = Math.round(y * 100) / 100;
  }
  return a;
}

/** Many knots from a function of t ∈ [0, 1) (closed) or [0, 1] (open), kept at full precision. */
function dense(count: number, f: (t: number) => [number, number]): Float64Array {
  const a = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const [x, y] = f(j / count);
    a[2 * j] = x;
    a[2 * j + 1] = y;
  }
  return a;
}

/** The stress presets' knots, made when first asked for: not on every page load. */
const made = new Map<string, Float64Array>();
const once = (id: string, make: () => Float64Array): Float64Array => {
  const a = made.get(id) ?? make();
  made.set(id, a);
  return a;
};

/** Knots from a list of points. */
const points = (p: [number, number][]) => Float64Array.from(p.flat());

/** The paper's Fig. 2: an open curve, n = 12 (11 knots), knot 6 moved. */
export const fig2: Preset = {
  id: 'fig2',
  label: en.presets.fig2,
  curve: 'open',
  knots: build(11, (j) => [10 + 8 * j, 50 + 18 * Math.sin(0.62 * j + 0.3)]),
  k: 6,
  d: [0, 14],
};

/** The paper's Fig. 3: a closed curve, n = 11 (12 knots), knot 6 moved. */
export const fig3: Preset = {
  id: 'fig3',
  label: en.presets.fig3,
  curve: 'closed',
  knots: build(12, (j) => {
    const a = (2 * Math.PI * j) / 12;
    const rad = 34 + 5 * Math.cos(2 * a);
    return [50 + 1.2 * rad * Math.cos(a), 50 + rad * Math.sin(a)];
  }),
  k: 6,
  d: [-12, 6],
};

/** Every preset the page offers, in menu order. */
export const presets: readonly Preset[] = [
  fig2,
  fig3,
  {
    id: 'circle',
    label: en.presets.circle,
    curve: 'closed',
    knots: build(8, (j) => [
      50 + 35 * Math.cos((Math.PI * j) / 4),
      50 + 35 * Math.sin((Math.PI * j) / 4),
    ]),
    k: 2,
    d: [0, 12],
  },
  {
    id: 'zigzag',
    label: en.presets.zigzag,
    curve: 'open',
    knots: build(9, (j) => [10 + 10 * j, j % 2 === 0 ? 35 : 65]),
    k: 5,
    d: [0, -15],
  },
  {
    id: 'letter-s',
    label: en.presets['letter-s'],
    curve: 'open',
    knots: points([
      [72, 84],
      [52, 90],
      [32, 80],
      [34, 62],
      [52, 52],
      [70, 42],
      [70, 22],
      [48, 12],
      [26, 18],
    ]),
    k: 5,
    d: [10, 6],
  },
  {
    id: 'letter-d',
    label: en.presets['letter-d'],
    curve: 'closed',
    knots: points([
      [25, 10],
      [25, 35],
      [25, 65],
      [25, 90],
      [50, 88],
      [72, 75],
      [80, 50],
      [72, 25],
      [50, 12],
      [36, 10],
    ]),
    k: 6,
    d: [12, 0],
  },
  // Long curves: the tables and plots show a window around k; the drag stays O(1) in the model.
  {
    id: 'wave-1000',
    label: en.presets['wave-1000'],
    curve: 'open',
    get knots() {
      return once('wave-1000', () =>
        dense(1000, (t) => [100 * t, 50 + 18 * Math.sin(40 * t) * Math.cos(3 * t)]),
      );
    },
    k: 500,
    d: [0, 6],
    stress: true,
  },
  {
    id: 'loop-10000',
    label: en.presets['loop-10000'],
    curve: 'closed',
    get knots() {
      return once('loop-10000', () =>
        dense(10000, (t) => {
          const a = 2 * Math.PI * t;
          const r = 38 + 4 * Math.sin(7 * a);
          return [50 + r * Math.cos(a), 50 + r * Math.sin(a)];
        }),
      );
    },
    k: 2500,
    d: [4, 4],
    stress: true,
  },
];

/** The state a preset starts in (a copy), or null for an unknown id. */
export function presetState(id: string): AppState | null {
  const p = presets.find((x) => x.id === id);
  return p ? { curve: p.curve, knots: p.knots.slice(), k: p.k, d: [p.d[0], p.d[1]] } : null;
}
