import { csvFormat } from 'd3-dsv';
import { MAX_KNOTS } from '../model/limits.ts';
import { measuredDifferences, measuredMultipliers } from '../model/measured.ts';
import type { Model } from '../model/model.ts';
import type { AppState } from '../model/state.ts';
import { knotRange, minKnots, nFromKnotCount } from '../spline/index.ts';

/** The columns of the tables' CSV, in order. */
export const CSV_COLUMNS = ['table', 'i', 'exact', 'printed', 'paper', 'measured'] as const;

type Cell = number | null | undefined;

/**
 * Tables 1 (`m`, i = 0…n) and 2 (`D`, paper segment indices) as CSV, every row (not only the
 * window the page shows), numbers in full precision, empty where there is none.
 */
export function tablesCsv(model: Model): string {
  const rows: Record<string, string | number | null>[] = [];
  const row = (table: string, i: number, exact: Cell, printed: Cell, paper: Cell, measured: Cell) =>
    rows.push({
      table,
      i,
      exact: exact ?? null,
      printed: printed ?? null,
      paper: paper ?? null,
      measured: measured ?? null,
    });
  if (model.exact) {
    const mm = measuredMultipliers(model);
    const md = measuredDifferences(model);
    model.exact.m.forEach((v, i) => {
      row('m', i, v, model.printed?.multipliers[i], model.paper?.m[i], mm?.[i]);
    });
    model.exact.D.forEach((v, j) => {
      row('D', j + model.first, v, model.printed?.segments[j], model.paper?.D[j], md?.[j]);
    });
  }
  return `${csvFormat(rows, [...CSV_COLUMNS])}\n`;
}

/** The `format` of a saved state file. */
export const STATE_FORMAT = 'knotshift-state';
/** The file version this page writes and reads. */
export const STATE_VERSION = 1;
/** The longest state file read, in characters: 10 MB (100,000 full-precision knots take 5). */
export const MAX_STATE_TEXT = 10 * 1024 * 1024;

const KEYS = ['format', 'version', 'curve', 'knots', 'k', 'd'];
const FORBIDDEN = new Set(['__proto__', 'constructor', 'prototype']);

// JSON.stringify writes −0 as 0; "-0" keeps a round trip bit-exact.
const num = (v: number) => (Object.is(v, -0) ? '-0' : JSON.stringify(v));

/** The state as a pretty JSON file, one knot per line, in paper order and full precision. */
export function stateToJson(state: AppState): string {
  const knots: string[] = [];
  for (let j = 0; j < state.knots.length; j += 2) {
    knots.push(`    [${num(state.knots[j]!)}, ${num(state.knots[j + 1]!)}]`);
  }
  const move =
    state.k === null
      ? '"k": null,\n  "d": null'
      : `"k": ${state.k},\n  "d": [${num(state.d[0])}, ${num(state.d[1])}]`;
  const head = `"format": "${STATE_FORMAT}",\n  "version": ${STATE_VERSION},\n  "curve": "${state.curve}"`;
  return `{\n  ${head},\n  "knots": [\n${knots.join(',\n')}\n  ],\n  ${move}\n}\n`;
}

/** The result of reading a state file: a state, or one sentence on what is wrong. */
export type ParsedState = { ok: true; state: AppState } | { ok: false; error: string };

class Reject extends Error {}

const show = (v: unknown) => {
  const s = JSON.stringify(v) ?? String(v);
  return s.length > 30 ? `${s.slice(0, 30)}…` : s;
};

/** A finite number, or a Reject naming `what` and, for "NaN"-like strings, why JSON has none. */
function finite(v: unknown, what: string): number {
  if (typeof v === 'number' && Number.isFinite(v)) return v;
  if (typeof v === 'number') throw new Reject(`${what} is too large to be a finite number.`);
  if (typeof v === 'string' && /^[-+]?(nan|infinity)$/i.test(v.trim()))
    throw new Reject(`${what} is the string ${show(v)}; JSON has no NaN or Infinity.`);
  throw new Reject(`${what} must be a number (got ${show(v)}).`);
}

/** Two finite numbers [x, y]. */
function pair(v: unknown, what: string): [number, number] {
  if (!Array.isArray(v) || v.length !== 2)
    throw new Reject(`${what} must be a pair [x, y] (got ${show(v)}).`);
  const of = what.toLowerCase();
  return [finite(v[0], `The x of ${of}`), finite(v[1], `The y of ${of}`)];
}

/**
 * Reads a state file written by stateToJson, checking everything (this is untrusted input):
 * format and version, known keys only, no prototype keys anywhere, shapes, finite numbers, the
 * knot count (minKnots…MAX_KNOTS), k in knotRange, and d only with k.
 */
export function parseStateJson(text: string): ParsedState {
  try {
    return { ok: true, state: read(text) };
  } catch (e) {
    if (e instanceof Reject) return { ok: false, error: e.message };
    throw e;
  }
}

function read(text: string): AppState {
  if (text.length > MAX_STATE_TEXT)
    throw new Reject(`The file is too large (over ${MAX_STATE_TEXT / 1024 / 1024} MB).`);
  let data: unknown;
  try {
    // The reviver sees every key, nested ones too; JSON.parse itself only defines own properties.
    data = JSON.parse(text, (key, value) => {
      if (FORBIDDEN.has(key)) throw new Reject(`The file contains the forbidden key "${key}".`);
      return value;
    });
  } catch (e) {
    if (e instanceof Reject) throw e;
    throw new Reject('The file is not valid JSON.');
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data))
    throw new Reject('The file must hold one JSON object.');
  const o = data as Record<string, unknown>;
  for (const key of Object.keys(o)) {
    if (!KEYS.includes(key))
      throw new Reject(`Unknown key ${show(key)} in the file (known: ${KEYS.join(', ')}).`);
  }
  if (o.format !== STATE_FORMAT)
    throw new Reject(`This is not a knotshift state file (format must be "${STATE_FORMAT}").`);
  if (o.version !== STATE_VERSION)
    throw new Reject(
      `The file is version ${show(o.version)}; this page reads version ${STATE_VERSION}.`,
    );
  const curve = o.curve;
  if (curve !== 'open' && curve !== 'closed')
    throw new Reject(`curve must be "open" or "closed" (got ${show(curve)}).`);
  if (!Array.isArray(o.knots)) throw new Reject('knots must be an array of [x, y] pairs.');
  const count = o.knots.length;
  if (count > MAX_KNOTS) throw new Reject(`Too many knots: ${count} (at most ${MAX_KNOTS}).`);
  if (count < minKnots(curve))
    throw new Reject(
      `${curve === 'open' ? 'An open' : 'A closed'} curve needs at least ${minKnots(curve)} knots ` +
        `(the file has ${count}).`,
    );
  const first = curve === 'open' ? 1 : 0;
  const knots = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) knots.set(pair(o.knots[j], `Knot ${j + first}`), 2 * j);
  const state: AppState = { curve, knots, k: null, d: [0, 0] };
  if (o.k !== undefined && o.k !== null) {
    const [lo, hi] = knotRange(nFromKnotCount(count, curve), curve);
    if (typeof o.k !== 'number' || !Number.isInteger(o.k) || o.k < lo || o.k > hi)
      throw new Reject(
        `k must be a whole number from ${lo} to ${hi} for this curve (got ${show(o.k)}).`,
      );
    state.k = o.k;
    if (o.d !== undefined && o.d !== null) state.d = pair(o.d, 'd');
  } else if (o.d !== undefined && o.d !== null) {
    throw new Reject('d (the move) needs k (the moved knot).');
  }
  return state;
}
