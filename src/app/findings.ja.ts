import type { FindingStrings } from './findings.ts';

/**
 * The findings' sentence templates in Japanese: the twin of `STRINGS` in findings.ts, with the same
 * `{name}` and `_{…}` placeholders (tests/app/i18n.test.ts checks that they match).
 */
export const STRINGS_JA: FindingStrings = {
  centre: {
    interior:
      'Q_{{k}} は P_{{k}} と同じ向きに m_{{k}} = {mk} 倍動きます。ほぼ √3 = {sqrt3} 倍です。',
    endStart:
      'Q_{{k}} は P_{{k}} と同じ向きに動きますが、開曲線の端に近いため m_{{k}} = {mk} 倍にとどまります。論文は k = {j} の値を {printed} と印刷していますが、n が大きいときの厳密値は {limit} です。',
    endMirror:
      'Q_{{k}} は P_{{k}} と同じ向きに動きますが、開曲線の端に近いため m_{{k}} = {mk} 倍にとどまります。k = {k} は k = {j} と左右対称の位置にあり、論文はその値を {printed} と印刷していますが、n が大きいときの厳密値は {limit} です。',
  },
  symmetry: {
    closed: '閉曲線の変化は k に関して厳密に対称です。|m_{k−i} − m_{k+i}| の最大値は {asym} です。',
    middle:
      'k = {k} はこの開曲線の中央の節点なので、変化は厳密に対称です。|m_{k−i} − m_{k+i}| の最大値は {asym} です。',
    open: '開曲線の変化は k に関してほぼ対称です。|m_{k−i} − m_{k+i}| の最大値は {asym} です（厳密に 0 になるのは中央の節点だけです）。',
    end: 'k = {k} はこの開曲線の端の節点なので、反対側に比べる制御点がありません。',
    erratum:
      '論文の概要ではここの「開曲線」と「閉曲線」が入れ替わっています。本文は正しく書かれています。',
  },
  ratio: {
    both: '一つ離れるごとに約 −(2 − √3) = {expected} 倍になり、向きが反転します。右側は {right}、左側は {left} です。',
    right:
      '一つ離れるごとに約 −(2 − √3) = {expected} 倍になり、向きが反転します。右側は {right} です（k は左端にあります）。',
    left: '一つ離れるごとに約 −(2 − √3) = {expected} 倍になり、向きが反転します。左側は {left} です（k は右端にあります）。',
    none: '曲線が短すぎて、k から一つ離れた制御点がありません。',
  },
  falloff: {
    both: 'D_{i} は指数関数的に小さくなります。三つ目の曲線セグメントでは D_{{sleft}} = {dleft}、D_{{sright}} = {dright} です。',
    left: 'D_{i} は指数関数的に小さくなります。三つ目の曲線セグメントでは D_{{sleft}} = {dleft} です（右側にはありません）。',
    right:
      'D_{i} は指数関数的に小さくなります。三つ目の曲線セグメントでは D_{{sright}} = {dright} です（左側にはありません）。',
    below: '論文のとおり 4% 未満です。',
    notBelow: 'ここでは 4% 未満になっていません。',
    none: '曲線が短すぎて、k から三つ目の曲線セグメントがありません。',
    overshoot:
      'D_{{smax}} = 1 + {overshoot} は 1 を超えています。P_{{smax}} から P_{{snext}} までの曲線セグメントが節点そのものより大きく動き、曲線が行き過ぎています（オーバーシュート）。',
  },
};
