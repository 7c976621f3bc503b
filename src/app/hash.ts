import { type Curve, knotRange, minKnots, nFromKnotCount } from '../spline/index.ts';
import { MAX_KNOTS, MAX_TEXT } from './limits.ts';
import { presetState, presets } from './presets.ts';
import type { AppState } from './state.ts';

/** The result of parsing a link: a state, or one clear sentence on what is wrong. */
export type Parsed =
  { ok: true; state: AppState; preset: string | null } | { ok: false; error: string };

const KEYS = ['curve', 'knots', 'k', 'd', 'preset'];

/** A finite number from text, or null (rejects '', ' ', '0x10', '1e999', 'NaN', 'Infinity'). */
function num(text: string): number | null {
  const t = text.trim();
  if (!/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/** Parses `x,y` into two finite numbers, or says which part is wrong. */
function pair(text: string, what: string): [number, number] | string {
  const parts = text.split(',');
  if (parts.length !== 2) return `${what} must be two numbers "x,y" (got "${clip(text)}")`;
  const x = num(parts[0]!);
  const y = num(parts[1]!);
  if (x === null || y === null)
    return `${what} must be two finite numbers "x,y" (got "${clip(text)}")`;
  return [x, y];
}

const clip = (s: string) => (s.length > 30 ? `${s.slice(0, 30)}…` : s);

/**
 * Parses the page's link syntax (URL hash without '#', or a query string):
 * `curve=open|closed&knots=x,y;x,y;…&k=K&d=dx,dy`, or `preset=NAME` (optionally with k and d).
 * Knots are in paper order (open P_1…P_{n−1}, closed P_0…P_n), model units.
 */
export function parseLink(text: string): Parsed {
  if (text.length > MAX_TEXT)
    return {
      ok: false,
      error: `The link is too long (${text.length} characters; at most ${MAX_TEXT}).`,
    };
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
      return { ok: false, error: `The link has a malformed %-escape in "${clip(part)}".` };
    }
    if (!KEYS.includes(key))
      return {
        ok: false,
        error: `Unknown key "${clip(key)}" in the link (known: ${KEYS.join(', ')}).`,
      };
    if (params.has(key)) return { ok: false, error: `The key "${key}" appears twice in the link.` };
    params.set(key, value);
  }
  let state: AppState;
  const presetName = params.get('preset') ?? null;
  if (presetName !== null) {
    if (params.has('curve') || params.has('knots')) {
      return { ok: false, error: 'A link gives either preset= or curve= and knots=, not both.' };
    }
    const p = presetState(presetName);
    if (!p)
      return {
        ok: false,
        error: `Unknown preset "${clip(presetName)}" (known: ${presets.map((x) => x.id).join(', ')}).`,
      };
    state = p;
  } else {
    const curve = params.get('curve') ?? 'open';
    if (curve !== 'open' && curve !== 'closed')
      return { ok: false, error: `curve must be "open" or "closed" (got "${clip(curve)}").` };
    const knotsText = params.get('knots');
    if (knotsText === undefined || knotsText.trim() === '')
      return { ok: false, error: 'The link has no knots (knots=x,y;x,y;…).' };
    const parts = knotsText.split(';').filter((s, i, a) => !(s === '' && i === a.length - 1));
    if (parts.length > MAX_KNOTS)
      return { ok: false, error: `Too many knots: ${parts.length} (at most ${MAX_KNOTS}).` };
    if (parts.length < minKnots(curve)) {
      return {
        ok: false,
        error: `${cap(article(curve))} curve needs at least ${minKnots(curve)} knots (the link has ${parts.length}).`,
      };
    }
    const knots = new Float64Array(2 * parts.length);
    for (let j = 0; j < parts.length; j++) {
      const p = pair(parts[j]!, `Knot ${j + (curve === 'open' ? 1 : 0)}`);
      if (typeof p === 'string') return { ok: false, error: `${p}.` };
      knots[2 * j] = p[0];
      knots[2 * j + 1] = p[1];
    }
    state = { curve, knots, k: null, d: [0, 0] };
  }
  const kText = params.get('k');
  const dText = params.get('d');
  if (kText !== undefined) {
    const n = nFromKnotCount(state.knots.length / 2, state.curve);
    const [lo, hi] = knotRange(n, state.curve);
    const k = num(kText);
    if (k === null || !Number.isInteger(k) || k < lo || k > hi) {
      return {
        ok: false,
        error: `k must be a whole number from ${lo} to ${hi} for this curve (got "${clip(kText)}").`,
      };
    }
    state.k = k;
    state.d = [0, 0];
    if (dText !== undefined) {
      const d = pair(dText, 'd');
      if (typeof d === 'string') return { ok: false, error: `${d}.` };
      state.d = d;
    }
  } else if (dText !== undefined) {
    // d alone moves a preset's own knot; a plain link must say which knot.
    if (state.k === null) return { ok: false, error: 'd (the move) needs k (the moved knot).' };
    const d = pair(dText, 'd');
    if (typeof d === 'string') return { ok: false, error: `${d}.` };
    state.d = d;
  }
  return { ok: true, state, preset: presetName };
}

const article = (c: Curve) => (c === 'open' ? 'an open' : 'a closed');
const cap = (s: string) => s[0]!.toUpperCase() + s.slice(1);

/** Formats a state as a link (without '#'), full precision so a reload restores it exactly. */
export function formatLink(s: AppState): string {
  const pts: string[] = [];
  for (let j = 0; j < s.knots.length; j += 2) pts.push(`${s.knots[j]},${s.knots[j + 1]}`);
  let text = `curve=${s.curve}&knots=${pts.join(';')}`;
  if (s.k !== null) text += `&k=${s.k}&d=${s.d[0]},${s.d[1]}`;
  return text;
}
