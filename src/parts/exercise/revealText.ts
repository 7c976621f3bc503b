import type { TeachMessages } from '../../i18n/index.ts';
import type { ExerciseGrade } from '../../model/exerciseGrade.ts';
import { fixed, percent } from '../../view/format.ts';

/**
 * The three lines a reveal shows (right or wrong, the answer and the error in numbers, the why),
 * in the strings' language: the panel prints exactly these, and the sets' test reads them to
 * check that no reveal answers a later question. `label` names the point asked about ("Q₇′").
 */
export function revealLines(
  grade: ExerciseGrade,
  label: string,
  S: TeachMessages['exercise'],
): [string, string, string] {
  const a = grade.answer;
  const verdict = grade.correct ? S.right : S.wrong;
  if (a.kind === 'where')
    return [
      verdict,
      S.whereResult(
        label,
        fixed(a.after[0], 2),
        fixed(a.after[1], 2),
        fixed(grade.error, 2),
        fixed(100 * grade.relative!, 1),
      ),
      S.whereWhy(a.k, a.i, fixed(a.m, 4), a.m < 0),
    ];
  if (a.kind === 'sign') return [verdict, S.signResult(a.i, fixed(a.m, 4)), S.signWhy];
  if (a.kind === 'segment') {
    const p = a.path;
    return [
      verdict,
      S.segmentResult(
        a.segment,
        fixed(100 * a.D, 2),
        fixed(100 * a.previous, 2),
        fixed(100 * a.limit, 0),
      ),
      S.segmentWhy(
        p.map((v) => percent(v, 1)).join(S.separator),
        fixed(p[1]! / p[0]!, 3),
        fixed(a.D / a.previous, 3),
        fixed(100 * a.limit, 0),
      ),
    ];
  }
  if (a.kind === 'degree')
    return [
      verdict,
      S.degreeResult(
        a.choice,
        a.local,
        a.degrees.map((d) => S.degreeCount(d.degree, d.changed)).join(S.separator),
        a.segments,
      ),
      S.degreeWhy(
        a.degrees.map((d) => S.degreeRatio(d.degree, fixed(d.ratio, 3))).join(S.separator),
      ),
    ];
  if (a.kind === 'spacing')
    return [
      verdict,
      S.spacingResult(
        a.k,
        a.choice === 'stays',
        a.ratios.map((r) => S.ratioItem(r.to, r.from, fixed(r.ratio, 3))).join(S.separator),
        fixed(a.worst, 3),
        fixed(a.tolerance, 2),
      ),
      S.spacingWhy(a.choice === 'stays', a.end),
    ];
  const w = a.why;
  const D = S.distanceWhy;
  return [
    verdict,
    S.distanceResult(a.k, fixed(a.ratio, 4), fixed(grade.error, 4)),
    w.place === 'paperEnd'
      ? D.paperEnd(a.k, w.end, w.other)
      : w.place === 'otherEnd'
        ? D.otherEnd(a.k)
        : D.inner(a.k, w.before, w.after),
  ];
}
