import { en, type Messages } from '../i18n/index.ts';
import { MAX_KNOTS, MAX_TEXT } from '../model/limits.ts';
import { unsolvable } from '../model/model.ts';
import { presetState, presets } from '../model/presets.ts';
import { type AppState, choices } from '../model/state.ts';
import { type Curve, firstIndex, knotRange, minKnots, nFromKnotCount } from '../spline/index.ts';
import { CHOICE_KEYS, degreeProblem, endTooFew, readChoices } from './choices.ts';

/** The result of parsing a link: a state, or one clear sentence on what is wrong. */
export type Parsed =
  { ok: true; state: AppState; preset: string | null } | { ok: false; error: string };

/** The keys that describe the figure (the element's state attributes, embed.html's query). */
export const STATE_KEYS = ['curve', 'knots', 'k', 'd', 'preset', ...CHOICE_KEYS] as const;
const KEYS: readonly string[] = STATE_KEYS;

/** The link's error sentences of one language: `en.link` or its twin. */
export type LinkStrings = Messages['link'];

// A decimal number. No two quantifiers may compete for the same digits: `\d+\.?\d*` (the old
// form) splits a run of n digits n ways and backtracks in O(n²) when the match fails, so a
// 2 MB link of "1"s and an "x" froze the page; this form fails in one pass.
const DECIMAL = /^[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[-+]?\d+)?$/i;

/** A finite number from text, or null (rejects '', ' ', '0x10', '1e999', 'NaN', 'Infinity'). */
function num(text: string): number | null {
  const t = text.trim();
  if (!DECIMAL.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/** Parses `x,y` into two finite numbers, or says in one sentence which part is wrong. */
function pair(text: string, what: string, S: LinkStrings): [number, number] | string {
  const parts = text.split(',');
  if (parts.length !== 2) return S.notPair(what, clip(text));
  const x = num(parts[0]!);
  const y = num(parts[1]!);
  if (x === null || y === null) return S.notFinite(what, clip(text));
  return [x, y];
}

const clip = (s: string) => (s.length > 30 ? `${s.slice(0, 30)}…` : s);

/**
 * Reads `x,y;x,y;…` (a trailing ';' allowed) into interleaved knots, or one sentence on what is
 * wrong: too many or too few knots (counted before any is read), else the first bad one. One
 * pass with indexOf, no split: splitting 100,000 knots into 300,000 strings and arrays took most
 * of a 3.7 M-character link's parse, which must stay within one task (TASK_BUDGET).
 */
function readKnots(text: string, curve: Curve, S: LinkStrings): Float64Array | string {
  let count = 1;
  for (let i = text.indexOf(';'); i >= 0; i = text.indexOf(';', i + 1)) count++;
  if (text.endsWith(';')) count--;
  if (count > MAX_KNOTS) return S.tooMany(count, MAX_KNOTS);
  if (count < minKnots(curve)) return S.tooFew(curve, minKnots(curve), count);
  const knots = new Float64Array(2 * count);
  let start = 0;
  for (let j = 0; j < count; j++) {
    let end = text.indexOf(';', start);
    if (end < 0) end = text.length;
    const comma = text.indexOf(',', start);
    if (comma < 0 || comma >= end || text.lastIndexOf(',', end - 1) !== comma)
      return S.notPair(S.knot(j + firstIndex(curve)), clip(text.slice(start, end)));
    const x = numAt(text, start, comma);
    const y = numAt(text, comma + 1, end);
    if (x === null || y === null)
      return S.notFinite(S.knot(j + firstIndex(curve)), clip(text.slice(start, end)));
    knots[2 * j] = x;
    knots[2 * j + 1] = y;
    start = end + 1;
  }
  return knots;
}

const digit = (c: number) => c >= 48 && c <= 57;

/**
 * num(text.slice(a, b)), without the slice, trim and regex where the text is a plain decimal
 * (what formatLink writes): DECIMAL checked by char codes; anything else (spaces, say) goes to num.
 */
function numAt(text: string, a: number, b: number): number | null {
  let i = a;
  let c = text.charCodeAt(i);
  if (c === 43 || c === 45) c = text.charCodeAt(++i); // + -
  let digits = 0;
  while (i < b && digit(c)) {
    digits++;
    c = text.charCodeAt(++i);
  }
  if (i < b && c === 46) {
    // .
    c = text.charCodeAt(++i);
    while (i < b && digit(c)) {
      digits++;
      c = text.charCodeAt(++i);
    }
  }
  if (digits > 0 && i < b && (c === 101 || c === 69)) {
    // e E
    c = text.charCodeAt(++i);
    if (c === 43 || c === 45) c = text.charCodeAt(++i);
    let exponent = 0;
    while (i < b && digit(c)) {
      exponent++;
      c = text.charCodeAt(++i);
    }
    if (exponent === 0) return null;
  }
  if (i < b || digits === 0) return num(text.slice(a, b));
  const v = Number(text.slice(a, b));
  return Number.isFinite(v) ? v : null;
}

/**
 * Parses the page's link syntax (URL hash without '#', or a query string):
 * `curve=open|closed&knots=x,y;x,y;…&k=K&d=dx,dy`, or `preset=NAME` (optionally with k and d),
 * and optionally `mode=knot|control`, `end=paper|natural|not-a-knot`, `compare=none|catmull-rom`,
 * `degree=2|3|4|5` and `spacing=uniform|chord|centripetal` (issue 27; absent: 3 and uniform).
 * Knots are in paper order (open P_1…P_{n−1}, closed P_0…P_n), model units. Errors are in the
 * language of `strings` (English by default).
 */
export function parseLink(text: string, strings: LinkStrings = en.link): Parsed {
  const S = strings;
  if (text.length > MAX_TEXT) return { ok: false, error: S.tooLong(text.length, MAX_TEXT) };
  const params = new Map<string, string>();
  for (const part of text.replace(/^[#?]/, '').split('&')) {
    if (part === '') continue;
    const eq = part.indexOf('=');
    let key: string;
    let value: string;
    try {
      key = decodeURIComponent(eq < 0 ? part : part.slice(0, eq));
      value = decodeURIComponent(eq < 0 ? '' : part.slice(eq + 1));
    } catch {
      return { ok: false, error: S.badEscape(clip(part)) };
    }
    if (!KEYS.includes(key)) return { ok: false, error: S.unknownKey(clip(key), KEYS.join(', ')) };
    if (params.has(key)) return { ok: false, error: S.twice(key) };
    params.set(key, value);
  }
  return parseLinkParams(params, S);
}

/**
 * Reads a link's keys, already decoded (`curve`, `knots`, `k`, `d`, `preset`, `mode`, `end`,
 * `compare`, `degree`, `spacing`; any other is refused): what parseLink does after splitting and decoding. The element reads its attributes
 * with it directly: %-encoding them for parseLink would make a 3.7 M-character knots attribute
 * 4.1 M characters long (every ',' and ';' three), over MAX_TEXT.
 */
export function parseLinkParams(
  params: ReadonlyMap<string, string>,
  strings: LinkStrings = en.link,
): Parsed {
  const S = strings;
  let length = 0;
  for (const [key, value] of params) {
    if (!KEYS.includes(key)) return { ok: false, error: S.unknownKey(clip(key), KEYS.join(', ')) };
    length += key.length + value.length + 2;
  }
  if (length > MAX_TEXT) return { ok: false, error: S.tooLong(length, MAX_TEXT) };
  let state: AppState;
  const presetName = params.get('preset') ?? null;
  if (presetName !== null) {
    if (params.has('curve') || params.has('knots')) {
      return { ok: false, error: S.presetAndKnots };
    }
    const p = presetState(presetName);
    if (!p) {
      const known = presets.map((x) => x.id).join(', ');
      return { ok: false, error: S.unknownPreset(clip(presetName), known) };
    }
    state = p;
  } else {
    const curve = params.get('curve') ?? 'open';
    if (curve !== 'open' && curve !== 'closed')
      return { ok: false, error: S.badCurve(clip(curve)) };
    const knotsText = params.get('knots');
    if (knotsText === undefined || knotsText.trim() === '') return { ok: false, error: S.noKnots };
    const knots = readKnots(knotsText, curve, S);
    if (typeof knots === 'string') return { ok: false, error: knots };
    state = { curve, knots, k: null, d: [0, 0] };
  }
  const chosen = readChoices((key) => params.get(key), S.choice);
  if (typeof chosen === 'string') return { ok: false, error: chosen };
  Object.assign(state, chosen);
  const few = endTooFew(state.curve, state.end, state.knots.length / 2, S.choice);
  if (few) return { ok: false, error: few };
  const beyond = degreeProblem(state, S.choice);
  if (beyond) return { ok: false, error: beyond };
  const kText = params.get('k');
  const dText = params.get('d');
  if (kText !== undefined) {
    const n = nFromKnotCount(state.knots.length / 2, state.curve);
    const [lo, hi] = knotRange(n, state.curve);
    const k = num(kText);
    if (k === null || !Number.isInteger(k) || k < lo || k > hi) {
      return { ok: false, error: S.badK(lo, hi, clip(kText)) };
    }
    state.k = k;
    state.d = [0, 0];
    if (dText !== undefined) {
      const d = pair(dText, 'd', S);
      if (typeof d === 'string') return { ok: false, error: d };
      state.d = d;
    }
  } else if (dText !== undefined) {
    // d alone moves a preset's own knot; a plain link must say which knot.
    if (state.k === null) return { ok: false, error: S.dNeedsK };
    const d = pair(dText, 'd', S);
    if (typeof d === 'string') return { ok: false, error: d };
    state.d = d;
  }
  // Readable is not enough: the figure must also solve (huge magnitudes overflow).
  const problem = unsolvable(state);
  if (problem) return { ok: false, error: S.unsolvable(problem) };
  return { ok: true, state, preset: presetName };
}

/**
 * Each knot list's text, kept while its array lives. A state's knots are never written once the
 * state is made (a drag changes only k and d; an edit makes a new array), so the link of each
 * change during a 100,000-knot session formats a few numbers instead of 200,000.
 */
const knotTexts = new WeakMap<Float64Array, string>();

function knotList(knots: Float64Array): string {
  let text = knotTexts.get(knots);
  if (text === undefined) {
    const pts: string[] = [];
    for (let j = 0; j < knots.length; j += 2) pts.push(`${knots[j]},${knots[j + 1]}`);
    text = pts.join(';');
    knotTexts.set(knots, text);
  }
  return text;
}

/** Formats a state as a link (without '#'), full precision so a reload restores it exactly. */
export function formatLink(s: AppState): string {
  let text = `curve=${s.curve}&knots=${knotList(s.knots)}`;
  if (s.k !== null) text += `&k=${s.k}&d=${s.d[0]},${s.d[1]}`;
  for (const [key, value] of Object.entries(choices(s))) text += `&${key}=${value}`;
  return text;
}
