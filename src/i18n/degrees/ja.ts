import { SPACING_JA } from '../ja.ts';
import type { DegreeFindingMessages } from './en.ts';

// The Japanese restated findings (./en.ts has the English ones and the shape).

/** The restated findings' sentences, in Japanese. */
export const jaDegreeFindings: DegreeFindingMessages = {
  centre: {
    about:
      'Q_{{k}} は P_{{k}} と同じ向きに m_{{k}} = {mk} 倍動きます。次数 {degree} の長い一様曲線の値 {limit} にほぼ等しくなります（差は 2% 以内。論文の3次では √3 = 1.732）。',
    off: 'Q_{{k}} は P_{{k}} の m_{{k}} = {mk} 倍動きます。次数 {degree} の長い一様曲線では {limit} で、ここでは {off}% ずれています（端、短い曲線、不均一な間隔がずらします）。',
    resolved:
      'これらは移動前のパラメータでの線形応答です。移動するとパラメータも計算し直すため、解き直した曲線の Q_{{k}} は {resolved} 倍動きました（線形応答との差 {departs}%）。',
  },
  ratio: {
    both: '一つ離れるごとに向きが反転し、変動量が小さくなります。比は右側が {right}、左側が {left} です。',
    right:
      '一つ離れるごとに向きが反転し、変動量が小さくなります。比は右側が {right} です（k は左端にあります）。',
    left: '一つ離れるごとに向きが反転し、変動量が小さくなります。比は左側が {left} です（k は右端にあります）。',
    about:
      'いずれもほぼ λ = {expected}（次数 {degree} の比、差は 2% 以内）で、3次の −(2 − √3) = −0.2679 ではありません。',
    aboutTwo:
      'いずれも長い一様曲線の同じ段の比 {long} にほぼ等しくなります（差は 2% 以内）。次数 {degree} では二つ目の根 {second} が k の近くでまだ効き、比は λ = {expected} に近づきます（3次の −(2 − √3) = −0.2679 ではありません）。',
    notAbout:
      '次数 {degree} の長い一様曲線では、この各段の比は {long} で、λ = {expected} に近づきます。端の近くや短い曲線では、ここの比は 2% 以上ずれます。',
    spacing: (spacing) =>
      `${SPACING_JA[spacing]}パラメータでは比は一つの数になりません。ここでは {lo} から {hi} まで変わります（一様パラメータの次数 {degree} ではどの段でも λ = {expected}）。`,
    none: '曲線が短すぎて、k から一つ離れた制御点がありません。',
  },
  reach: {
    here: 'Q_{{k}} から {reach} 段より離れた制御点は、どれも P_{{k}} の 1% 未満しか動きません。長い一様曲線では、次数 {degree} で {longReach} 段、論文の3次で {cubicReach} 段です。',
    all: 'この短い曲線では、どの制御点も P_{{k}} の 1% 以上動きます。長い一様曲線では、1% 以上動くのは次数 {degree} で {longReach} 段、論文の3次で {cubicReach} 段までです。',
    less: 'つまり次数 {degree} は3次より局所性が低くなります。|λ| は次数とともに大きくなり、次数 2〜5 で λ = {l2}, {l3}, {l4}, {l5} です。',
    more: 'つまり次数 {degree} は3次より局所性が高くなります。|λ| は次数とともに大きくなり、次数 2〜5 で λ = {l2}, {l3}, {l4}, {l5} です。',
    cubic:
      '次数は論文と同じ3次で、違いはパラメータの間隔です。次数 2〜5 では λ = {l2}, {l3}, {l4}, {l5} で、次数が高いほど局所性は低くなります。',
  },
};
