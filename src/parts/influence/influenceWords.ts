import { subscript } from '../../i18n/en.ts';
import type { TeachMessages } from '../../i18n/index.ts';
import { type InfluenceMatrix, influenceSummary, rowReadout } from '../../model/influenceMatrix.ts';
import { R } from '../../spline/constants.ts';
import { readable } from '../../view/format.ts';

type Strings = TeachMessages['influence'];

/** Cells either side of the diagonal that the live line reads out. */
export const READ = 3;

/** A number shown, to 4 significant figures unless told. */
export const num = (v: number, digits = 4) => readable(v, digits);

/**
 * The caption's sentences, from the cells (influenceSummary): which are zero and why (none; the
 * end condition's exact zeros; values too small for a double), the band's ratio along `row`, and
 * the end rows' own m (an open curve) or the loop's diagonal (a closed one).
 */
export function captionLines(m: InfluenceMatrix, row: number, S: Strings): string[] {
  const s = influenceSummary(m, row);
  const underflow = s.zeros - s.exact;
  const zeros =
    s.zeros === 0
      ? [S.full(s.cells, num(s.smallest, 2))]
      : [
          ...(s.exact > 0 ? [S.exactZeros(s.exact, s.cells, m.end, s.pinned)] : []),
          ...(underflow > 0 ? [S.zeros(underflow, s.cells)] : []),
          S.others(num(s.smallest, 2)),
        ];
  return [
    ...zeros,
    S.band(s.row, num(s.ratio), num(R)),
    s.ends
      ? S.endsOpen(
          s.ends.first && [s.ends.first[0], num(s.ends.first[1])],
          s.ends.last && [s.ends.last[0], num(s.ends.last[1])],
          s.row,
          num(s.diagonal),
        )
      : S.endsClosed(num(s.diagonal)),
  ];
}

/** The live line of row k: m_{k−READ} … m_{k+READ}, then the other cells by their largest in size. */
export function liveLine(m: InfluenceMatrix, k: number, S: Strings): string {
  const r = rowReadout(m, k, READ);
  const shown = r.shown.map(([i, v]) => `m${subscript(i)} = ${num(v)}`);
  const largest: [number, string] | null = r.largest && [r.largest[0], num(Math.abs(r.largest[1]))];
  return S.live(k, shown.join(S.separator), r.more, largest);
}
