import type { SymmetryKind } from '../../i18n/teach/en.ts';
import { fixed, printed, sci, short } from '../../view/format.ts';
import type { WhyCell, WhyKit, WhyStep } from './kit.ts';

/** Step 4, the closed curve: the circulant matrix, Rᵢ, m_k and the symmetry m_{k+j} = m_{k−j}. */
export function buildStep4(kit: WhyKit, sec: HTMLElement, onFig3: () => void): WhyStep {
  const { M, s } = kit;
  kit.add(sec, 'p', undefined, s.s4Intro);
  kit.formula(
    sec,
    M.row(
      '(',
      M.table([
        ['4', '1', '', '1'],
        ['1', '4', M.op('⋱'), ''],
        ['', M.op('⋱'), M.op('⋱'), '1'],
        ['1', '', '1', '4'],
      ]),
      ')',
    ),
  );
  kit.add(sec, 'p', undefined, s.s4R);
  kit.formula(
    sec,
    M.sub('R', 'i'),
    '=',
    M.frac(M.sqrt('3'), '6'),
    '{',
    M.sup(M.row('(2+', M.sqrt('3'), ')'), 'i'),
    '−',
    M.sup(M.row('(2−', M.sqrt('3'), ')'), 'i'),
    '}',
  );
  const rbox = kit.add(sec, 'div', 'ks-why-live');
  kit.add(sec, 'p', undefined, s.s4Mk);
  kit.formula(
    sec,
    M.sub('m', 'k'),
    '=',
    M.frac(M.row('3', M.sub('R', 'n+1')), M.sub('c', '6')),
    ',',
    M.op('\u2003'),
    M.sub('c', '6'),
    '=2',
    M.sub('R', 'n+1'),
    '−',
    M.sub('R', 'n'),
    '+',
    M.sup('(−1)', 'n'),
  );
  kit.add(sec, 'p', undefined, s.s4Sym);
  kit.formula(sec, M.sub('m', 'k+j'), '=', M.sub('m', 'k−j'));
  const box = kit.add(sec, 'div', 'ks-why-live');
  return {
    draw(w) {
      rbox.replaceChildren();
      kit.table(
        rbox,
        'Rᵢ',
        ['i', ...w.R.map((_, j) => String(j + 1))],
        [
          [
            'Rᵢ',
            ...w.R.map((v, j): [string, string, number] => [short(v, 6), `why-R-${j + 1}`, v]),
          ],
        ],
      );
      box.replaceChildren();
      kit.head(box, w);
      const open = w.openPairs;
      const head = [s.jCol, s.plusCol, s.minusCol, s.differenceCol];
      if (open) head.push(`${s.openCol}: ${s.differenceCol}`);
      kit.table(
        box,
        `${s.symCaption} (${s.closedCol(w.n)})`,
        head,
        w.closedPairs.map((p, j) => {
          const row: WhyCell[] = [
            String(p.j),
            [fixed(p.plus, 6), `why-plus-${p.j}`, p.plus],
            [fixed(p.minus, 6), `why-minus-${p.j}`, p.minus],
            sci(p.plus - p.minus),
          ];
          const o = open?.[j];
          if (open)
            row.push(o ? [sci(o.plus - o.minus), `why-open-diff-${p.j}`, o.plus - o.minus] : '—');
          return row;
        }),
      );
      if (w.curve === 'closed') {
        const p = kit.add(box, 'p', undefined, s.s4Here(fixed(w.mk, 6)));
        p.setAttribute('data-testid', 'why-closed-mk');
        p.setAttribute('data-value', String(w.mk));
        return;
      }
      // The middle knot of an open curve: as far from Q_0 as from Q_n (2k = n), not "no pair differs"
      // (at k = 1 or n − 1 there are no pairs at all); else the findings' rule on the largest gap.
      const gap = w.openSymmetry!;
      const kind: SymmetryKind =
        2 * w.k === w.n ? 'middle' : gap.reach === 0 ? 'none' : gap.nearly ? 'nearly' : 'lopsided';
      const p = kit.add(box, 'p', undefined, s.s4Open(w.n, w.k, kind, printed(gap.asymPct, 2)));
      p.setAttribute('data-testid', 'why-open-symmetry');
      p.setAttribute('data-value', String(gap.asymPct));
      p.setAttribute('data-kind', kind);
      const b = kit.add(box, 'button', 'ks-why-fig3', s.fig3);
      b.type = 'button';
      b.setAttribute('data-testid', 'why-fig3');
      b.addEventListener('click', () => onFig3());
    },
  };
}
