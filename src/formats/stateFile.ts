import { enParts, type PartMessages } from '../i18n/parts/en.ts';
import { MAX_KNOTS } from '../model/limits.ts';
import { type AppState, choices, degreeOf, endOf, spacingOf } from '../model/state.ts';
import { firstIndex, knotRange, minKnots, nFromKnotCount } from '../spline/index.ts';
import { CHOICE_KEYS, DEGREE_KEYS, degreeProblem, endTooFew, readChoices } from './choices.ts';

/** The `format` of a saved state file. */
export const STATE_FORMAT = 'knotshift-state';
/** The file version this page writes (2: mode, end and compare; 3: degree and spacing); it reads 1–3. */
export const STATE_VERSION = 3;
/** The longest state file read, in characters: 10 MB (100,000 full-precision knots take 5). */
export const MAX_STATE_TEXT = 10 * 1024 * 1024;

const KEYS = ['format', 'version', 'curve', 'knots', 'k', 'd', ...CHOICE_KEYS];
const FORBIDDEN = new Set(['__proto__', 'constructor', 'prototype']);

// JSON.stringify writes −0 as 0; "-0" keeps a round trip bit-exact.
const num = (v: number) => (Object.is(v, -0) ? '-0' : JSON.stringify(v));

/**
 * A knot list's lines in a state file, kept while its array lives: a state's knots are never
 * written once the state is made, so saving each change of a 100,000-knot figure (the page does,
 * to storage) formats the list once, not on every change.
 */
const knotTexts = new WeakMap<Float64Array, string>();

function knotLines(knots: Float64Array): string {
  let text = knotTexts.get(knots);
  if (text === undefined) {
    const lines: string[] = [];
    for (let j = 0; j < knots.length; j += 2)
      lines.push(`    [${num(knots[j]!)}, ${num(knots[j + 1]!)}]`);
    text = lines.join(',\n');
    knotTexts.set(knots, text);
  }
  return text;
}

/** The state as a pretty JSON file, one knot per line, in paper order and full precision. */
export function stateToJson(state: AppState): string {
  const knots = knotLines(state.knots);
  const move =
    state.k === null
      ? '"k": null,\n  "d": null'
      : `"k": ${state.k},\n  "d": [${num(state.d[0])}, ${num(state.d[1])}]`;
  const head = `"format": "${STATE_FORMAT}",\n  "version": ${STATE_VERSION},\n  "curve": "${state.curve}"`;
  // The choices, each always written: a file says what it shows without defaults to know.
  // The end in force: a closed curve has none (the paper's is written), whatever an open curve
  // of the same knots would have.
  const c = { mode: 'knot', compare: 'none', ...choices(state), end: endOf(state) };
  const chosen =
    `"mode": "${c.mode}",\n  "end": "${c.end}",\n  "compare": "${c.compare}",\n  ` +
    `"degree": ${degreeOf(state)},\n  "spacing": "${spacingOf(state)}"`;
  return `{\n  ${head},\n  ${chosen},\n  "knots": [\n${knots}\n  ],\n  ${move}\n}\n`;
}

/**
 * The result of reading a state file: a state (with `note`, one sentence on a key it read and
 * left out, or null), or one sentence on what is wrong.
 */
export type ParsedState =
  { ok: true; state: AppState; note: string | null } | { ok: false; error: string };

class Reject extends Error {}

type S = PartMessages['stateFile'];

const show = (v: unknown) => {
  const s = JSON.stringify(v) ?? String(v);
  return s.length > 30 ? `${s.slice(0, 30)}…` : s;
};

/** A finite number, or a Reject naming `what` and, for "NaN"-like strings, why JSON has none. */
function finite(v: unknown, what: string, S: S): number {
  if (typeof v === 'number' && Number.isFinite(v)) return v;
  if (typeof v === 'number') throw new Reject(S.tooLargeNumber(what));
  if (typeof v === 'string' && /^[-+]?(nan|infinity)$/i.test(v.trim()))
    throw new Reject(S.nanString(what, show(v)));
  throw new Reject(S.notNumber(what, show(v)));
}

/** Two finite numbers [x, y]; `what` names them, asked only for a sentence. */
function pair(v: unknown, what: () => string, S: S): [number, number] {
  if (!Array.isArray(v) || v.length !== 2) throw new Reject(S.notPair(what(), show(v)));
  const [x, y] = v as unknown[];
  // The names are built only for a sentence: 200,000 of them cost more than the parse.
  if (typeof x !== 'number' || !Number.isFinite(x)) finite(x, S.x(what()), S);
  if (typeof y !== 'number' || !Number.isFinite(y)) finite(y, S.y(what()), S);
  return [x as number, y as number];
}

/**
 * Reads a state file written by stateToJson, checking everything (this is untrusted input):
 * format and version, known keys only, no prototype keys anywhere, shapes, finite numbers, the
 * knot count (minKnots…MAX_KNOTS), k in knotRange, and d only with k.
 */
export function parseStateJson(text: string, strings: S = enParts.stateFile): ParsedState {
  try {
    return { ok: true, ...read(text, strings) };
  } catch (e) {
    if (e instanceof Reject) return { ok: false, error: e.message };
    throw e;
  }
}

/** The deepest nesting read; a state file has 3 (object, knots, pair). */
const MAX_DEPTH = 32;
/** The most keys read, counted over every object in the file; a state file has at most 11. */
export const MAX_KEYS = 64;

/** A top-level key read by prescan, its escapes (if any) decoded: refused unless a state file's. */
function checkKey(raw: string, escaped: boolean, S: S): string {
  let key = raw;
  if (escaped) {
    try {
      key = JSON.parse(`"${raw}"`) as string;
    } catch {
      throw new Reject(S.notJson);
    }
  }
  if (FORBIDDEN.has(key)) throw new Reject(S.forbidden(key));
  if (!KEYS.includes(key)) throw new Reject(S.unknownKey(show(key), KEYS.join(', ')));
  return key;
}

/**
 * One char-code pass over `text` (a few ms at 10 MB) that refuses, before JSON.parse, what the
 * parse and the walk after it would take seconds to refuse: nesting deeper than MAX_DEPTH
 * (JSON.parse of 10 MB of "[" takes seconds), a top-level key that is not a state file's (a
 * 9.5 MB file of 800,000 distinct keys blocked the page for 1.7 s before "Unknown key"; the scan
 * stops at its first key), and more than MAX_KEYS keys in all (one key a million times, or a
 * nested object of many). Whatever comes first in the text is said; the rest is JSON.parse's.
 */
function prescan(text: string, S: S): void {
  let depth = 0;
  let inString = false;
  let first = true;
  let topObject = false;
  // The next string at depth 1 is a key of the top-level object (after its "{" or a ",").
  let expectKey = false;
  let keyStart = -1;
  let escaped = false;
  let keys = 0;
  // The top-level key whose value is being read, and the commas between the knots' elements
  // (a 10 MB file of 1,400,000 knots took 590 ms of CPU to parse before "Too many knots").
  let topKey: string | null = null;
  let knotCommas = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      // A backslash escapes the next character; a quote ends the string.
      if (c === 92) {
        i++;
        escaped = true;
      } else if (c === 34) {
        inString = false;
        if (keyStart >= 0) {
          topKey = checkKey(text.slice(keyStart, i), escaped, S);
          if (topKey === 'knots') knotCommas = 0; // a repeated key: JSON.parse keeps the last
        }
        keyStart = -1;
      }
      continue;
    }
    // Digits (most of a file) and JSON's whitespace (space, tab, line feed, carriage return)
    // change nothing here.
    if ((c >= 48 && c <= 57) || c === 32 || c === 10 || c === 13 || c === 9) continue;
    if (first) topObject = c === 123;
    first = false;
    if (c === 34) {
      inString = true;
      escaped = false;
      if (expectKey) keyStart = i + 1;
    } else if (c === 91 || c === 123) {
      if (++depth > MAX_DEPTH) throw new Reject(S.tooDeep(MAX_DEPTH));
    } else if (c === 93 || c === 125) depth--;
    // Outside strings a colon follows each key of each object.
    else if (c === 58 && ++keys > MAX_KEYS)
      throw new Reject(S.tooManyKeys(MAX_KEYS, KEYS.join(', ')));
    else if (c === 44 && depth === 2 && topKey === 'knots') knotCommas++;
    expectKey = topObject && depth === 1 && (c === 123 || c === 44);
  }
  if (knotCommas + 1 > MAX_KNOTS) throw new Reject(S.tooMany(knotCommas + 1, MAX_KNOTS));
}

/**
 * A prototype key of any object inside `v`, or null. Iterative, so a file nested a million
 * levels deep (which JSON.parse reads) is refused with a sentence, not a stack overflow.
 */
function forbiddenKey(v: unknown): string | null {
  const stack: unknown[] = [v];
  while (stack.length > 0) {
    const item = stack.pop();
    if (typeof item !== 'object' || item === null) continue;
    if (Array.isArray(item)) {
      // A knot [x, y] holds numbers only: nothing to push.
      for (const x of item) if (typeof x === 'object' && x !== null) stack.push(x);
      continue;
    }
    for (const [key, x] of Object.entries(item)) {
      if (FORBIDDEN.has(key)) return key;
      stack.push(x);
    }
  }
  return null;
}

function read(text: string, S: S): { state: AppState; note: string | null } {
  if (text.length > MAX_STATE_TEXT) throw new Reject(S.tooLarge(MAX_STATE_TEXT / 1024 / 1024));
  prescan(text, S);
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    throw new Reject(S.notJson);
  }
  // JSON.parse only defines own properties; a prototype key anywhere is still refused. A walk
  // after the parse, not a reviver: a reviver is called for each of 300,000 values of a
  // 100,000-knot file and tripled its parse time (~470 ms in Chromium).
  const key = forbiddenKey(data);
  if (key !== null) throw new Reject(S.forbidden(key));
  if (typeof data !== 'object' || data === null || Array.isArray(data))
    throw new Reject(S.notObject);
  // Its keys are a state file's: prescan read them all.
  const o = data as Record<string, unknown>;
  if (o.format !== STATE_FORMAT) throw new Reject(S.notState(STATE_FORMAT));
  if (o.version !== 1 && o.version !== 2 && o.version !== STATE_VERSION)
    throw new Reject(S.version(show(o.version), STATE_VERSION));
  // Version 1 had no choices, version 2 no degree and spacing: such a file loads with the
  // defaults, and a key its version did not have is refused as unknown to it.
  const unknown: readonly string[] =
    o.version === 1 ? CHOICE_KEYS : o.version === 2 ? DEGREE_KEYS : [];
  const versionKeys = KEYS.filter((key) => !unknown.includes(key));
  for (const key of unknown)
    if (key in o) throw new Reject(S.unknownKey(show(key), versionKeys.join(', ')));
  const curve = o.curve;
  if (curve !== 'open' && curve !== 'closed') throw new Reject(S.badCurve(show(curve)));
  if (!Array.isArray(o.knots)) throw new Reject(S.knotsArray);
  const count = o.knots.length;
  if (count > MAX_KNOTS) throw new Reject(S.tooMany(count, MAX_KNOTS));
  if (count < minKnots(curve)) throw new Reject(S.tooFew(curve, minKnots(curve), count));
  const first = firstIndex(curve);
  const knots = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const [x, y] = pair(o.knots[j], () => S.knot(j + first), S);
    knots[2 * j] = x;
    knots[2 * j + 1] = y;
  }
  const state: AppState = { curve, knots, k: null, d: [0, 0] };
  const chosen = readChoices((key) => o[key], S.choice);
  if (typeof chosen === 'string') throw new Reject(chosen);
  // An end condition other than the paper's on a closed curve means nothing: said, and dropped.
  let note: string | null = null;
  if (curve === 'closed' && chosen.end !== undefined && chosen.end !== 'paper') {
    note = S.endOpenOnly(chosen.end);
    delete chosen.end;
  }
  // Written at their defaults, kept out of the state (as a link leaves them out).
  Object.assign(state, choices({ ...state, ...chosen }));
  const few = endTooFew(curve, state.end, count, S.choice);
  if (few) throw new Reject(few);
  const beyond = degreeProblem(state, S.choice);
  if (beyond) throw new Reject(beyond);
  if (o.k !== undefined && o.k !== null) {
    const [lo, hi] = knotRange(nFromKnotCount(count, curve), curve);
    if (typeof o.k !== 'number' || !Number.isInteger(o.k) || o.k < lo || o.k > hi)
      throw new Reject(S.badK(lo, hi, show(o.k)));
    state.k = o.k;
    if (o.d !== undefined && o.d !== null) state.d = pair(o.d, () => S.move, S);
  } else if (o.d !== undefined && o.d !== null) {
    throw new Reject(S.dNeedsK);
  }
  return { state, note };
}
