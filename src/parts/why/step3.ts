import { fixed, sci } from '../../view/format.ts';
import type { WhyCell, WhyKit, WhyStep } from './kit.ts';

/** Step 3, back substitution and the closed forms: ΔQ from the bottom up, and the end multipliers. */
export function buildStep3(kit: WhyKit, sec: HTMLElement): WhyStep {
  const { M, s } = kit;
  kit.add(sec, 'p', undefined, s.s3Intro);
  kit.formula(
    sec,
    M.sub('ΔQ', 'n−1'),
    '=',
    M.frac(M.row('6', M.sub('ΔP′', 'n−1')), M.sub('a′', 'n−1,n−1')),
    ',',
    M.op('\u2003'),
    M.sub('ΔQ', 'i'),
    '=',
    M.frac(M.row('6', M.sub('ΔP′', 'i'), '−', M.sub('ΔQ', 'i+1')), M.sub('a′', 'ii')),
  );
  kit.add(sec, 'p', undefined, s.s3Closed);
  const box = kit.add(sec, 'div', 'ks-why-live');
  kit.add(sec, 'p', undefined, s.s3Ends);
  kit.formula(
    sec,
    M.table([
      [
        M.text('k = 1'),
        M.row(M.sub('m', '1'), M.op('≈'), M.frac('90', '71'), M.op('→'), '3−', M.sqrt('3')),
      ],
      [
        M.text('k = 2'),
        M.row(
          M.sub('m', '2'),
          M.op('≈'),
          M.frac('120', '71'),
          M.op('→'),
          M.sqrt('3'),
          '−(2',
          M.sqrt('3'),
          '−3)',
          M.sup(M.row('(2−', M.sqrt('3'), ')'), '2'),
        ),
      ],
    ]),
  );
  const ends = kit.add(sec, 'div', 'ks-why-live');
  return {
    draw(w) {
      box.replaceChildren();
      const e = w.elimination;
      if (!e) kit.add(box, 'p', 'ks-why-note', s.noOpen);
      else {
        if (w.curve === 'closed') kit.add(box, 'p', 'ks-why-note', s.openOfClosed(e.n, e.k));
        // The exact column is the closed-form solve (model/why.ts), never the back substitution.
        const { from, exact } = w.rows!;
        const rows: WhyCell[][] = exact.map((ex, j) => {
          const i = from + j;
          const form = w.paper ? w.paper[i]! : null;
          return [
            String(i),
            [fixed(e.back[i]!, 6), `why-back-${i}`, e.back[i]!],
            [fixed(ex, 6), `why-exact-${i}`, ex],
            form === null ? '—' : fixed(form, 6),
            form === null ? '—' : sci(form - ex),
          ];
        });
        kit.table(box, s.s3Caption, ['i', s.backCol, s.exactCol, s.formCol, s.diffCol], rows);
        if (!w.paper && w.curve === 'open') kit.add(box, 'p', 'ks-why-note', s.s3NoForm);
      }
      ends.replaceChildren();
      if (!w.ends) return;
      const { m1, m2, limit1, limit2 } = w.ends;
      kit.table(
        ends,
        s.endsCaption,
        [s.endCol, s.printedCol, s.hereCol(w.n), s.limitCol],
        [
          [
            '1',
            `90/71 = ${fixed(90 / 71, 6)}`,
            [fixed(m1, 6), 'why-end-1', m1],
            [fixed(limit1, 6), 'why-limit-1', limit1],
          ],
          [
            '2',
            `120/71 = ${fixed(120 / 71, 6)}`,
            [fixed(m2, 6), 'why-end-2', m2],
            [fixed(limit2, 6), 'why-limit-2', limit2],
          ],
        ],
      );
    },
  };
}
