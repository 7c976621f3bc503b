import { Window } from 'happy-dom';
import { tablesCsv } from '../formats/csv.ts';
import { parseLink } from '../formats/link.ts';
import { stateToJson } from '../formats/stateFile.ts';
import { doubledEnds } from '../model/doubledEnds.ts';
import { buildModel } from '../model/model.ts';
import type { AppState } from '../model/state.ts';
import { exportSvg } from '../view/export/svg.ts';
import { xmlForbidden } from '../view/export/xmlText.ts';
import { Figure, NO_HANDLERS } from '../view/figure/figure.ts';
import { legendEntries } from '../view/panels/legendEntries.ts';
import { integerFlag, parseFlags, UsageError } from './args.ts';

/** The usage lines of the figure command. */
export const FIGURE_USAGE = `usage: knotshift figure --preset NAME | --link LINK | --curve open|closed --knots 'x,y;…'
                [--k K] [--d dx,dy] [--width PX] [--format svg|csv|json] [--legend] [--caption TEXT]
  Writes the figure (csv: Tables 1 and 2; json: the state file); --legend adds the key under it
  and --caption a caption under that, as the page's "Save SVG" does.`;

/** The figure's width when none is given, in px (the page's is its column's width). */
export const DEFAULT_WIDTH = 720;

const FLAGS = [
  'preset',
  'link',
  'curve',
  'knots',
  'k',
  'd',
  'width',
  'format',
  'legend',
  'caption',
];
const FORMATS = ['svg', 'csv', 'json'];

/**
 * Draws a state with the page's own Figure inside a happy-dom Window and exports it as the page
 * does, styled from FIGURE_STYLE (happy-dom has no layout, hence the fixed width).
 */
export function figureSvg(
  state: AppState,
  width = DEFAULT_WIDTH,
  key: { legend?: boolean; caption?: string } = {},
): string {
  const win = new Window({ width: width + 40, height: 800 });
  try {
    // The figure draws into its container's document: this window's, not a global one.
    const box = win.document.createElement('div');
    win.document.body.append(box);
    const figure = new Figure(box as unknown as HTMLElement, NO_HANDLERS);
    figure.resize(width);
    const model = buildModel(state);
    figure.render(model, null, { arrows: false, labels: true });
    return exportSvg(figure.element, state, {
      styles: 'table',
      ...(key.legend
        ? {
            legend: legendEntries(undefined, 'none', doubledEnds(model)),
            caption: key.caption ?? '',
          }
        : {}),
    });
  } finally {
    void win.happyDOM.close();
  }
}

/** The state the flags describe, read by the page's own link parser (same rules, same messages). */
export function stateFromFlags(flags: Map<string, string>): AppState {
  const link = flags.get('link');
  const own = ['preset', 'curve', 'knots', 'k', 'd'].filter((f) => flags.has(f));
  if (link !== undefined && own.length)
    throw new UsageError(`--link already holds the state; drop --${own[0]}`);
  if (link === undefined) {
    if (!flags.has('preset') && !flags.has('knots'))
      throw new UsageError('figure needs --preset NAME, --link LINK or --curve and --knots');
    if (flags.has('preset') && (flags.has('curve') || flags.has('knots')))
      throw new UsageError('give either --preset or --curve and --knots, not both');
  }
  const text = link ?? own.map((f) => `${f}=${encodeURIComponent(flags.get(f)!.trim())}`).join('&');
  const parsed = parseLink(text.trim());
  if (!parsed.ok) throw new UsageError(parsed.error);
  return parsed.state;
}

/** Runs `knotshift figure …`: returns the file's text, or throws a UsageError. */
export function figureCommand(argv: string[]): string {
  const flags = parseFlags(argv, FLAGS, ['legend']);
  const format = flags.get('format') ?? 'svg';
  if (!FORMATS.includes(format)) {
    const hint = format === 'png' ? '; PNG needs a browser: use the page' : '';
    throw new UsageError(
      `--format must be svg, csv or json (got ${JSON.stringify(format)})${hint}`,
    );
  }
  const width = flags.has('width') ? integerFlag(flags, 'width') : DEFAULT_WIDTH;
  if (width < 240 || width > 4000)
    throw new UsageError(`--width must be from 240 to 4000 px (got ${width})`);
  const state = stateFromFlags(flags);
  if (format === 'json') return stateToJson(state);
  if (format === 'csv') return tablesCsv(buildModel(state));
  const caption = flags.get('caption');
  if (caption !== undefined && !flags.has('legend'))
    throw new UsageError('--caption goes under the key: add --legend');
  const code = caption === undefined ? null : xmlForbidden(caption);
  if (code !== null)
    throw new UsageError(
      `--caption cannot hold the character ${code}: XML forbids it, so the SVG would not open`,
    );
  return figureSvg(state, width, { legend: flags.has('legend'), caption });
}
