import { WHY_MATRIX_MAX_N } from '../../model/why.ts';
import { R, SQRT3 } from '../../spline/constants.ts';
import { fixed, sci } from '../../view/format.ts';
import type { WhyCell, WhyKit, WhyStep } from './kit.ts';
import type { WhyMatrix } from './matrix.ts';

/** Step 2, the finite curve: the pivots a′ᵢᵢ, the bᵢ footnote, and the elimination on the matrix. */
export function buildStep2(kit: WhyKit, sec: HTMLElement, matrix: WhyMatrix): WhyStep {
  const { M, s } = kit;
  kit.add(sec, 'p', undefined, s.s2Intro);
  const a = (i: string) => M.sub('a′', i);
  const b = (i: string) => M.sub('b', i);
  kit.formula(
    sec,
    a('11'),
    '=5,',
    M.op('\u2003'),
    a('ii'),
    '=4−',
    M.frac(b('i−1'), b('i')),
    ',',
    M.op('\u2003'),
    a('n−1,n−1'),
    '=5−',
    M.frac(b('n−2'), b('n−1')),
  );
  kit.add(sec, 'p', undefined, s.s2B);
  kit.formula(sec, b('i'), '=4', b('i−1'), '−', b('i−2'));
  const box = kit.add(sec, 'div', 'ks-why-live');
  return {
    draw(w) {
      box.replaceChildren();
      kit.table(
        box,
        s.bCaption,
        ['i', ...w.b.map((_, j) => String(j + 1))],
        [['bᵢ', ...w.b.map((v, j): [string, string, number] => [String(v), `b-${j + 1}`, v])]],
      );
      kit.add(box, 'p', undefined, s.s2Footnote);
      kit.table(
        box,
        s.footnoteCaption,
        ['i', s.ratioB, s.relError],
        w.footnote.map((f) => [String(f.i), fixed(f.ratio, 6), sci(f.error)]),
        w.footnote.map((f) => [`footnote-${f.i}`, f.error]),
      );
      const f4 = w.footnote.find((f) => f.i === 4)!;
      const f5 = w.footnote.find((f) => f.i === 5)!;
      const why = kit.add(
        box,
        'p',
        undefined,
        s.s2Why(
          sci(f4.error),
          sci(Math.abs(f4.ratio - (2 - SQRT3))),
          fixed(f4.error / f5.error, 1),
        ),
      );
      why.setAttribute('data-testid', 'why-fold');
      why.setAttribute('data-value', String(f4.error / f5.error));
      const e = w.elimination;
      if (!e) {
        kit.add(box, 'p', 'ks-why-note', s.noOpen);
        return;
      }
      if (w.curve === 'closed') kit.add(box, 'p', 'ks-why-note', s.openOfClosed(e.n, e.k));
      else kit.head(box, w);
      // The pivots: the first rows and the last (a long curve's middle rows are all 2 + √3).
      const size = e.pivots.length;
      const shown = size <= 10 ? e.pivots.map((_, j) => j) : [0, 1, 2, 3, 4, 5, 6, 7, size - 1];
      const rows = shown.map((j): WhyCell[] => [
        String(j + 1),
        [fixed(e.pivots[j]!, 6), `why-pivot-${j + 1}`, e.pivots[j]!],
        fixed(e.approx[j]!, 6),
        sci(Math.abs(e.approx[j]! / e.pivots[j]! - 1)),
      ]);
      // The rows left out, said by a row of their own: "…" in every column.
      if (shown.length < size) rows.splice(shown.length - 1, 0, ['…', '…', '…', '…']);
      kit.table(box, s.pivotsCaption, ['i', s.pivotCol, s.paperCol, s.relError], rows);
      kit.add(box, 'p', undefined, s.s2Rhs);
      kit.formula(
        box,
        M.sub('ΔP′', 'i'),
        M.op('≈'),
        M.sup(M.row('(', M.sqrt('3'), '−2)'), 'i−k'),
        M.sub('ΔP', 'k'),
        M.op('\u2003'),
        M.text('(i ≥ k)'),
      );
      kit.add(box, 'p', 'ks-why-erratum', s.s2Erratum);
      const below: number[] = [];
      for (let i = e.k + 1; i <= Math.min(size, e.k + 4); i++) below.push(i);
      kit.table(
        box,
        s.s2RhsCheck,
        ['i', 'ΔP′ᵢ / ΔP′ᵢ₋₁', s.vsR],
        below.map((i) => {
          const q = e.rhs[i - 1]! / e.rhs[i - 2]!;
          return [String(i), [fixed(q, 6), `why-rhs-${i}`, q], sci(q - R)];
        }),
      );
      if (e.n > WHY_MATRIX_MAX_N) {
        kit.add(box, 'p', 'ks-why-note', s.matrixTooBig(e.n, WHY_MATRIX_MAX_N));
        return;
      }
      matrix.draw(box, e.n, e.k);
    },
  };
}
