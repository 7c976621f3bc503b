import type { ScormMessages } from './en.ts';

/** The launch page's strings, in Japanese. */
export const jaScorm: ScormMessages = {
  title: (set) => `knotshift 演習：${set}`,
  recorded: '得点は1問ごとにコースに記録されます。',
  notRecorded: '学習管理システムが見つかりません。演習はできますが、得点は記録されません。',
  noConnection: '学習管理システムがこの回を開始しませんでした。得点は記録されません。',
};
