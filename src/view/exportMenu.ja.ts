import type { STRINGS } from './exportMenu.ts';

/** The export menu's strings in Japanese. */
export const STRINGS_JA: typeof STRINGS = {
  group: '書き出しと読み込み',
  svg: 'SVG で保存',
  svgHelp: '図を単独の SVG ファイルとして保存します（ブラウザーや Inkscape で開けます）。',
  png: 'PNG で保存',
  pngHelp: '図を 2 倍の大きさの PNG 画像として保存します。',
  csv: '表を保存',
  csvHelp: '表 1 と表 2 を CSV で保存します（全行、全桁）。',
  json: '状態を保存',
  jsonHelp: '曲線、節点と移動を JSON ファイルに保存します。あとで読み込めます。',
  load: '状態を読み込む…',
  loadHelp: '「状態を保存」で保存したファイルを開きます。',
  pngFailed: (why: string) => `PNG を作れませんでした: ${why}`,
  readFailed: 'ファイルを読めませんでした。',
  loadFailed: (why: string) => `このファイルは読み込めません: ${why} 図は変わっていません。`,
};
