// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { CATALOGUES, TEACH_CATALOGUES } from '../../src/i18n/all.ts';
import type { Lang } from '../../src/i18n/index.ts';
import { doubledEnds } from '../../src/model/doubledEnds.ts';
import { buildModel, type Model } from '../../src/model/model.ts';
import type { AppState } from '../../src/model/state.ts';
import { createInfluencePart } from '../../src/parts/influence/influenceMap.ts';
import type { Part, PartHost } from '../../src/parts/part.ts';
import { WhyPanel } from '../../src/parts/why/whyPanel.ts';
import { type Curve, type End, minKnots, nFromKnotCount } from '../../src/spline/index.ts';
import { Legend } from '../../src/view/panels/legend.ts';
import { denseMatrix, denseSolve, rng } from '../helpers.ts';
import { denseControl, denseMultipliers } from '../spline/dense.ts';

// "How to make it stay true" (issue 25): every sentence with a number or a claim in the why
// steps, the influence caption, its live line and readout, and the legend's Qᵢ entry, for open
// and closed curves with n ≤ 40 (every n to 12, then 17, 24, 40; every k to n = 10, then the ends and the middle), every k and every end condition,
// in both languages — each number against a dense solve, each claim by a rule restated here from
// the sentence's own words (not taken from src).

const S3 = Math.sqrt(3);
const NS = [...Array.from({ length: 11 }, (_, j) => j + 2), 17, 24, 40];

interface Case {
  curve: Curve;
  end: End;
  n: number;
}
const CASES: Case[] = [];
for (const curve of ['open', 'closed'] as const)
  for (const end of curve === 'open'
    ? (['paper', 'natural', 'not-a-knot'] as const)
    : (['paper'] as const))
    for (const n of NS)
      if (n >= nFromKnotCount(minKnots(curve, end), curve)) CASES.push({ curve, end, n });

const knotsOf = (c: Case) => (c.curve === 'open' ? c.n - 1 : c.n + 1);
const lo = (c: Case) => (c.curve === 'open' ? 1 : 0);
const hi = (c: Case) => (c.curve === 'open' ? c.n - 1 : c.n);
/** Every k up to n = 10; beyond, the three at each end (the end cases), the middle and one off it. */
function ksOf(c: Case): number[] {
  const all = Array.from({ length: hi(c) - lo(c) + 1 }, (_, j) => lo(c) + j);
  if (c.n <= 10) return all;
  const mid = Math.round((lo(c) + hi(c)) / 2);
  return all.filter((k) => k - lo(c) < 3 || hi(c) - k < 3 || Math.abs(k - mid) <= 1);
}

/** Every row of the dense inverse: m[k][i] (k a knot, i = 0 … n). */
function dense(c: Case): number[][] {
  const rows: number[][] = [];
  for (let k = lo(c); k <= hi(c); k++) {
    if (c.curve === 'open') rows[k] = [...denseMultipliers(c.n, k, c.end)!];
    else {
      const rhs = new Array<number>(c.n + 1).fill(0);
      rhs[k] = 6;
      rows[k] = denseSolve(denseMatrix(c.n, 'closed'), rhs);
    }
  }
  return rows;
}

/** A state of the case: seeded knots, knot k moved by (3, 4). */
function stateOf(c: Case, k: number | null, seed = 25): AppState {
  const r = rng(seed + c.n);
  const knots = Float64Array.from({ length: 2 * knotsOf(c) }, (_, j) =>
    j % 2 ? 40 * (r() - 0.5) : 30 * (j >> 1) + 5 * r(),
  );
  return { curve: c.curve, knots, k, d: k === null ? [0, 0] : [3, 4], end: c.end };
}

const SUP = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** "1.28 × 10⁻³" (the why section's printed form) as "1.28e−3". */
const plainExp = (text: string) =>
  text.replace(
    / × 10(⁻?)([⁰¹²³⁴⁵⁶⁷⁸⁹]+)/,
    (_, minus: string, digits: string) =>
      `e${minus ? '−' : ''}${[...digits].map((c) => SUP.indexOf(c)).join('')}`,
  );
/** "3.44e-4" (toExponential) as the why section prints it: "3.44 × 10⁻⁴". */
const printedExp = (text: string) =>
  text
    .replace(
      /e([-+]?)(\d+)$/,
      (_, sign: string, digits: string) =>
        ` × 10${sign === '-' ? '⁻' : ''}${[...digits].map((d) => SUP[Number(d)]).join('')}`,
    )
    .replace('-', '−');

/** A shown number back to a value, and half a unit in its last digit (U+2212, "1.2e−3"). */
function shown(text: string): { v: number; half: number } {
  const t = plainExp(text).replace(/\u2212/g, '-');
  const [mant, exp] = t.split('e');
  const decimals = mant!.includes('.') ? mant!.split('.')[1]!.length : 0;
  return { v: Number(t), half: 0.5 * 10 ** (-decimals + (exp ? Number(exp) : 0)) };
}
const NUM = '(−?[0-9]+(?:\\.[0-9]+)?(?:e−?[0-9]+| × 10⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)?)';
/** Does the text `s` show the value `v`, to the digits it shows? */
function shows(s: string, v: number, where: string): void {
  const { v: read, half } = shown(s);
  expect(Number.isFinite(read), `${where}: "${s}" is a number`).toBe(true);
  expect(Math.abs(read - v), `${where}: "${s}" against ${v}`).toBeLessThanOrEqual(
    half * 1.0001 + 1e-15,
  );
}
const SUB = '₀₁₂₃₄₅₆₇₈₉';
const sub = (t: string) => Number([...t].map((ch) => SUB.indexOf(ch)).join(''));

/** The influence part on a test host whose select() redraws it, in `lang`. */
function influence(lang: Lang) {
  const slot = document.createElement('section');
  document.body.append(slot);
  const host = {
    // The paper's cubic: the cubic-only line stays hidden.
    controller: {
      model: null as unknown as Model,
      selected: null as number | null,
      state: { curve: 'open', knots: new Float64Array(4), k: null, d: [0, 0] },
    },
    select(k: number) {
      host.controller.selected = k;
      part.render();
    },
  };
  const part = createInfluencePart(
    host as unknown as PartHost,
    new Map([['influence', slot]]),
    TEACH_CATALOGUES[lang].influence,
  ) as Required<Pick<Part, 'render'>> & Part;
  const text = (id: string) => slot.querySelector(`[data-testid="${id}"]`)!.textContent!;
  return { slot, host, part, text };
}

const counts = { cases: 0, sentences: 0, numbers: 0 };

describe('the teaching parts’ words, for every curve with n ≤ 40 (sampled), every k and end, EN and JA', () => {
  it('the influence caption, live line and readout say only what the dense inverse has', {
    timeout: 300_000,
  }, () => {
    const en = influence('en');
    const ja = influence('ja');
    for (const c of CASES) {
      const m = dense(c);
      const cells: [number, number, number][] = [];
      for (let k = lo(c); k <= hi(c); k++)
        for (let i = 0; i <= c.n; i++) cells.push([k, i, m[k]![i]!]);
      // The dense solve rounds: an exact zero of the end condition comes out below 1e-14, and up
      // to n = 14 every true value is far above it (0.27¹⁴ ≈ 1e-8), so there the dense solve tells
      // every zero; beyond, tiny true values are below its rounding, and the cells drawn (each
      // checked against the dense solve in influenceMap.test.ts) tell them.
      const drawn = new Map<string, number>();
      const values = () => {
        drawn.clear();
        for (const el of en.slot.querySelectorAll<SVGElement>('rect.ks-influence-cell'))
          drawn.set(el.dataset.testid!, Number(el.getAttribute('data-value')));
      };
      const small = c.n <= 14;
      const isZero = ([k, i, v]: [number, number, number]) =>
        small ? Math.abs(v) < 1e-14 : drawn.get(`influence-${k}-${i}`) === 0;
      let zero: [number, number, number][] = [];
      let smallest = 0;
      const top = Math.max(...cells.map(([, , v]) => Math.abs(v)));
      for (const k of ksOf(c)) {
        counts.cases++;
        const where = `${c.curve} ${c.end} n=${c.n} k=${k}`;
        const model = buildModel(stateOf(c, k));
        for (const w of [en, ja]) {
          w.host.controller.model = model;
          w.host.controller.selected = k;
          w.part.render();
        }
        if (k === lo(c)) {
          values();
          zero = cells.filter(isZero);
          const sizes = small
            ? cells.filter((cell) => !isZero(cell)).map(([, , v]) => Math.abs(v))
            : [...drawn.values()].filter((v) => v !== 0).map(Math.abs);
          smallest = Math.min(...sizes);
          // Every zero is a true one: the dense solve's value there is below its rounding.
          for (const [k2, i, v] of zero)
            expect(Math.abs(v), `${where} P${k2} Q${i}`).toBeLessThan(1e-14);
        }
        const capEn = en.text('influence-caption');
        const capJa = ja.text('influence-caption');
        counts.sentences += 2;
        // Zeros: none, or exactly the end condition's, counted and placed.
        if (zero.length === 0) {
          const full = /^None of the (\d+) cells is zero \(the smallest \|mᵢ\| is ([^)]+)\)/.exec(
            capEn,
          );
          expect(full, `${where}: ${capEn}`).not.toBeNull();
          expect(Number(full![1])).toBe(cells.length);
          shows(full![2]!, smallest, where);
          expect(capJa).toContain(`${cells.length} 個のセルのどれも 0 ではありません`);
          expect(capJa).toContain(`|mᵢ| の最小は ${full![2]}`);
        } else {
          const exact =
            /^(\d+) of the (\d+) cells are exactly zero, not rounded: the (\S+) end condition makes (.+?), so no other knot moves (.+?)\./.exec(
              capEn,
            );
          expect(exact, `${where}: ${capEn}`).not.toBeNull();
          expect(Number(exact![1]), where).toBe(zero.length);
          expect(Number(exact![2]), where).toBe(cells.length);
          expect(exact![3], where).toBe(c.end);
          // The columns named are the columns of the zeros; each pin is the end condition's row.
          const cols = [...new Set(zero.map(([, i]) => i))].sort((a, b) => a - b);
          const named = [...exact![5]!.matchAll(/Q([₀-₉]+)/g)].map((g) => sub(g[1]!));
          expect(named, where).toEqual(cols);
          for (const i of cols) {
            // "no other knot moves Q_i": its non-zero rows are the pin's own knots.
            const movers = cells
              .filter(([, j, v]) => j === i && Math.abs(v) >= 1e-14)
              .map(([k2]) => k2);
            expect(movers, `${where} Q${i}`).toEqual(
              c.end === 'natural' ? [i] : [i - 1, i, i + 1].filter((j) => j >= lo(c) && j <= hi(c)),
            );
          }
          expect(capEn).toContain(`Every other cell is non-zero (the smallest |mᵢ| is `);
          const rest = /Every other cell is non-zero \(the smallest \|mᵢ\| is ([^)]+)\)/.exec(
            capEn,
          )!;
          shows(rest[1]!, smallest, where);
          expect(capJa).toContain(
            `${cells.length} 個のセルのうち ${zero.length} 個は丸めではなく厳密に 0 です`,
          );
          expect(capEn).not.toContain('to double precision');
        }
        if (c.end === 'paper') expect(zero, where).toHaveLength(0);
        // The band: one step from the diagonal, towards the row's longer side.
        const band =
          /Along row P([₀-₉]+) one step away from the diagonal multiplies m by ([^ ]+) /.exec(
            capEn,
          )!;
        expect(sub(band[1]!)).toBe(k);
        const next = k > c.n - k ? k - 1 : k + 1;
        shows(band[2]!, m[k]![next]! / m[k]![k]!, `${where} band`);
        expect(capJa).toContain(`m が ${band[2]} 倍`);
        counts.numbers += 3;
        // The live line: k ± 3, then the rest by its largest in size.
        const liveEn = en.text('influence-live');
        const liveJa = ja.text('influence-live');
        const shownCells = [...liveEn.matchAll(new RegExp(`m([₀-₉]+) = ${NUM}`, 'g'))];
        const read = new Set<number>();
        for (const g of shownCells) {
          const i = sub(g[1]!);
          read.add(i);
          expect(Math.abs(i - k), where).toBeLessThanOrEqual(3);
          shows(g[2]!, m[k]![i]!, `${where} live m${i}`);
          counts.numbers++;
        }
        expect(read.size, where).toBe(Math.min(c.n, k + 3) - Math.max(0, k - 3) + 1);
        const hidden = m[k]!.map((v, i) => [i, v] as const).filter(([i]) => !read.has(i));
        const more = /; (\d+) more cells?, (.*)\.$/.exec(liveEn);
        if (hidden.length === 0) expect(more, where).toBeNull();
        else {
          expect(Number(more![1]), where).toBe(hidden.length);
          const big = Math.max(...hidden.map(([, v]) => Math.abs(v)));
          if (big < 1e-14) expect(more![2], where).toMatch(/^(all )?zero$/);
          else {
            const largest = new RegExp(`^the largest in size \\|m([₀-₉]+)\\| = ${NUM}$`).exec(
              more![2]!,
            )!;
            expect(largest, `${where}: ${liveEn}`).not.toBeNull();
            const j = sub(largest[1]!);
            expect(Math.abs(Math.abs(m[k]![j]!) - big), where).toBeLessThan(
              1e-12 * Math.max(1, big),
            );
            shows(largest[2]!, big, `${where} hidden`);
            // No hidden cell larger in size than said (within the digits shown).
            for (const [, v] of hidden) expect(Math.abs(v), where).toBeLessThanOrEqual(big + 1e-12);
            expect(liveJa).toContain(
              `ほかに ${hidden.length} 個のセルがあり、絶対値の最大は |m${largest[1]}| = ${largest[2]} です`,
            );
          }
        }
        // The readout starts on the diagonal; the legend's top is the largest |m|.
        const readout = en.slot.querySelector<HTMLElement>('[data-testid="cell-readout"]')!;
        expect(Number(readout.dataset.value), where).toBeCloseTo(m[k]![k]!, 12);
        const title = en.slot.querySelector('.ks-influence-bar-title')!.textContent!;
        const topShown = /10⁻⁴ … ([^,]+),/.exec(title)![1]!;
        if (topShown !== '√3') shows(topShown, top, `${where} top`);
        else expect(top).toBeCloseTo(S3, 12);
        counts.sentences += 4;
      }
    }
    console.info(
      `words property (influence): ${counts.cases} cases, ${counts.sentences} sentences, ${counts.numbers} numbers`,
    );
  });

  it('the why steps: m_k labelled by its ends, the move by the curve’s own, the pairs by the findings’ rule', {
    timeout: 300_000,
  }, () => {
    const panels = (['en', 'ja'] as const).map((lang) => {
      const box = document.createElement('section');
      const panel = new WhyPanel(box, {
        strings: TEACH_CATALOGUES[lang].why,
        step: 1,
        onStep() {},
        onFig3() {},
        reducedMotion: () => true,
      });
      const hook = (id: string) => box.querySelector<HTMLElement>(`[data-testid="${id}"]`);
      return { lang, panel, hook };
    });
    let checked = 0;
    for (const c of CASES) {
      const own = dense(c);
      const paper = c.end === 'paper' ? own : dense({ ...c, end: 'paper' });
      for (const k of ksOf(c)) {
        const where = `${c.curve} ${c.end} n=${c.n} k=${k}`;
        const model = buildModel(stateOf(c, k));
        for (const { lang, panel, hook } of panels) {
          panel.render(model);
          // Step 1: m_k is the paper ends' (the derivation's), and says so under other ends.
          const mk = hook('why-mk')!;
          expect(Number(mk.dataset.value), where).toBeCloseTo(paper[k]![k]!, 12);
          const mkText = mk.textContent!;
          const labelled =
            lang === 'en'
              ? mkText.startsWith('With the paper’s ends')
              : mkText.startsWith('論文の端点条件');
          expect(labelled, `${where} ${lang}`).toBe(c.end !== 'paper');
          shows(new RegExp(`mₖ = ${NUM}`).exec(mkText)![1]!, paper[k]![k]!, where);
          // The move line: the curve's own m_k times |ΔP| = 5, named when it is not the paper's.
          const move = hook('why-move')!;
          expect(Number(move.dataset.value), where).toBeCloseTo(Math.abs(own[k]![k]!) * 5, 10);
          const ownShown = new RegExp(`(?:whose mₖ is|での mₖ =) ${NUM}`).exec(move.textContent!);
          expect(ownShown !== null, `${where} ${lang}: ${move.textContent}`).toBe(
            c.end !== 'paper',
          );
          if (ownShown) shows(ownShown[1]!, own[k]![k]!, where);
          // Step 1's ratios, the paper ends': m_i over its neighbour towards k (round the loop).
          const N = c.n + 1;
          const away = (i: number) =>
            c.curve === 'open' ? Math.abs(i - k) : Math.min((i - k + N) % N, (k - i + N) % N);
          for (const r of hook('why-step-1')!.querySelectorAll<HTMLElement>(
            '[data-testid^="why-ratio-"]',
          )) {
            const i = Number(r.dataset.testid!.slice(10));
            const from = [(i - 1 + N) % N, (i + 1) % N].find((j) => away(j) === away(i) - 1)!;
            expect(Number(r.dataset.value), `${where} ratio ${i}`).toBeCloseTo(
              paper[k]![i]! / paper[k]![from]!,
              9,
            );
            counts.numbers++;
          }
          // Step 2: the distance and the relative error of b₃/b₄ against 2 − √3, each named.
          const fold = hook('why-fold')!.textContent!;
          const dist = Math.abs(19 / 71 - (2 - S3));
          expect(fold, where).toContain(printedExp(dist.toExponential(2)));
          expect(fold, where).toContain(printedExp((dist / (2 - S3)).toExponential(2)));
          if (lang === 'en') {
            expect(fold).toMatch(
              /within 3\.44 × 10⁻⁴ of 2 − √3 \(a relative error of 1\.28 × 10⁻³\)/,
            );
            expect(hook('why-step-1')!.textContent).toContain('0.268 times');
          }
          // Step 4, an open curve: the kind by the rule restated — exact in the middle, none
          // without pairs, "nearly" where the largest gap is within 2 % of m_k.
          const sym = hook('why-open-symmetry');
          if (c.curve === 'closed') expect(sym, where).toBeNull();
          else {
            const reach = Math.min(k - 1, c.n - 1 - k);
            let gap = 0;
            for (let j = 1; j <= reach; j++)
              gap = Math.max(gap, Math.abs(paper[k]![k - j]! - paper[k]![k + j]!));
            const pct = (gap / paper[k]![k]!) * 100;
            const kind =
              2 * k === c.n ? 'middle' : reach === 0 ? 'none' : pct <= 2 ? 'nearly' : 'lopsided';
            expect(sym!.dataset.kind, where).toBe(kind);
            const t = sym!.textContent!;
            if (lang === 'en') {
              expect(t.includes('not nearly symmetric'), where).toBe(kind === 'lopsided');
              expect(t.includes('nearly symmetric'), where).toBe(
                kind === 'lopsided' || kind === 'nearly',
              );
              expect(t.includes('no pair to compare'), where).toBe(kind === 'none');
              expect(t, where).not.toContain('a little');
            } else {
              expect(t.includes('ほぼ対称とはいえません'), where).toBe(kind === 'lopsided');
              expect(t.includes('比べる対はありません'), where).toBe(kind === 'none');
              expect(t, where).not.toContain('わずかに');
            }
            if (kind === 'nearly' || kind === 'lopsided') {
              const said = new RegExp(`${NUM} %`).exec(t)![1]!;
              // Two significant digits (readable): within half a unit of the second one.
              const { v } = shown(said);
              expect(Math.abs(v - pct) / pct, `${where} ${said} vs ${pct}`).toBeLessThanOrEqual(
                0.05,
              );
            }
          }
          checked++;
        }
      }
    }
    console.info(`words property (why): ${checked} renders`);
  });

  it('the legend names Q₀ = Q₁ (and Qₙ = Qₙ₋₁) exactly where the control points are one', () => {
    for (const c of CASES)
      for (const seed of [1, 2]) {
        const where = `${c.curve} ${c.end} n=${c.n} seed ${seed}`;
        const model = buildModel(stateOf(c, lo(c), seed));
        // The oracle: the dense solve's control points; "one place" to its rounding.
        const q =
          c.curve === 'open'
            ? denseControl(model.knotsBefore, c.end)!
            : (() => {
                const a = denseMatrix(c.n, 'closed');
                const [xs, ys] = [0, 1].map((o) =>
                  denseSolve(
                    a,
                    Array.from({ length: c.n + 1 }, (_, j) => 6 * model.knotsBefore[2 * j + o]!),
                  ),
                );
                return Float64Array.from({ length: 2 * (c.n + 1) }, (_, j) =>
                  j % 2 ? ys![j >> 1]! : xs![j >> 1]!,
                );
              })();
        const one = (a: number, b: number) =>
          Math.hypot(q[2 * a]! - q[2 * b]!, q[2 * a + 1]! - q[2 * b + 1]!) < 1e-9;
        const expected = [one(0, 1), one(c.n, c.n - 1)];
        const pairs = doubledEnds(model);
        expect(
          pairs.some(([a]) => a === 0),
          where,
        ).toBe(expected[0]);
        expect(
          pairs.some(([a]) => a === c.n),
          where,
        ).toBe(expected[1]);
        for (const lang of ['en', 'ja'] as const) {
          const box = document.createElement('div');
          new Legend(box, CATALOGUES[lang].legend).setSame(pairs);
          const text = box.textContent!;
          expect(text.includes('Q₀ = Q₁'), `${where} ${lang}`).toBe(expected[0]);
          expect(
            text.includes(lang === 'en' ? 'two in one place' : '同じ位置の2点'),
            `${where} ${lang}`,
          ).toBe(expected[0] || expected[1]);
        }
      }
  });
});
