import { formatLink } from '../../formats/link.ts';
import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import type { AppState } from '../../model/state.ts';
import { nFromKnotCount } from '../../spline/index.ts';
import type { LegendData } from '../panels/legendEntries.ts';
import { FIGURE_STYLE, TOKENS } from './figureStyle.ts';
import { legendBlock } from './legendSvg.ts';
import { dropXmlForbidden } from './xmlText.ts';

/** Resolved presentation properties of one element, by SVG property name. */
export type Style = Readonly<Record<string, string>>;

export { FIGURE_STYLE } from './figureStyle.ts';

/** The export's background: the widget's paper. */
const PAPER = TOKENS['--ks-paper']!;

/** Initial values of the inherited properties written out (what a bare SVG viewer assumes). */
const INHERITED: Style = {
  fill: '#000000',
  'fill-opacity': '1',
  stroke: 'none',
  'stroke-width': '1',
  'stroke-dasharray': 'none',
  'stroke-linecap': 'butt',
  'stroke-linejoin': 'miter',
  'stroke-opacity': '1',
  'paint-order': 'normal',
  'font-family': '',
  'font-size': '16',
  'font-style': 'normal',
  'font-weight': '400',
  'text-anchor': 'start',
  visibility: 'visible',
};
const INITIAL: Style = { ...INHERITED, opacity: '1', display: 'inline' };
const PROPS = Object.keys(INITIAL);
const GEOMETRY = [
  'd',
  'transform',
  'x',
  'y',
  'width',
  'height',
  'x1',
  'y1',
  'x2',
  'y2',
  'cx',
  'cy',
  'r',
  'dx',
  'dy',
];
const MARKER = ['viewBox', 'refX', 'refY', 'markerWidth', 'markerHeight', 'markerUnits', 'orient'];
const MARKER_REFS = ['marker-start', 'marker-mid', 'marker-end'];
const SKIP_TAGS = new Set('defs desc title metadata script style foreignObject'.split(' '));
// Touch targets and focus/selection rings are interaction aids, not part of the figure.
const SKIP_CLASSES = ['ks-knot-hit', 'ks-knot-ring'];
const SVG_NS = 'http://www.w3.org/2000/svg';
const NUMBER = /-?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?/gi;

/** Rounds every number in an attribute to 3 decimals (d3-path already draws with 3). */
export function round3(text: string): string {
  return text.replace(NUMBER, (m) => String(Math.round(Number(m) * 1000) / 1000 || 0));
}

const hex = (c: string) => Number(c).toString(16).padStart(2, '0');

/** One property value in the form both resolvers agree on: hex colours, unitless px lengths. */
export function normalise(prop: string, value: string): string {
  const v = value.trim();
  const rgb = /^rgba?\(\s*(\d+)[,\s]+(\d+)[,\s]+(\d+)(?:[,/\s]+([\d.]+))?\s*\)$/.exec(v);
  if (rgb)
    return rgb[4] !== undefined && Number(rgb[4]) === 0
      ? 'none'
      : `#${rgb.slice(1, 4).map(hex).join('')}`;
  if (v === 'transparent') return 'none';
  // Single quotes inside family names keep the attribute readable (no &quot;).
  if (prop === 'font-family') return v.replace(/"/g, "'");
  if (prop === 'font-weight') return v === 'normal' ? '400' : v === 'bold' ? '700' : v;
  if (/^(stroke-width|stroke-dasharray|font-size)$/.test(prop)) {
    return v
      .replace(/px/g, '')
      .split(/[\s,]+/)
      .join(' ');
  }
  return v;
}

/** Computes an element's style from its parent's (SVG has no layout-dependent values here). */
export type StyleResolver = (el: Element, parent: Style) => Style;

/** The browser's cascade: getComputedStyle of the live element, normalised. */
export const computedStyles: StyleResolver = (el) => {
  const cs = el.ownerDocument.defaultView!.getComputedStyle(el);
  return Object.fromEntries(PROPS.map((p) => [p, normalise(p, cs.getPropertyValue(p))]));
};

/** The cascade of FIGURE_STYLE over presentation attributes and inheritance (no CSS engine). */
export const tableStyles: StyleResolver = (el, parent) => {
  const s: Record<string, string> = {};
  for (const p of PROPS) s[p] = p in INHERITED ? parent[p]! : INITIAL[p]!;
  for (const p of PROPS) {
    const a = el.getAttribute(p);
    if (a !== null) s[p] = normalise(p, a);
  }
  for (const [selector, style] of FIGURE_STYLE) {
    if (el.matches(selector)) for (const [p, v] of Object.entries(style)) s[p] = normalise(p, v);
  }
  return s;
};

interface Node {
  name: string;
  attrs: [string, string][];
  children: (Node | string)[];
}

/** Options of exportSvg. */
export interface ExportSvgOptions {
  /**
   * Where styles come from: the live page's computed style, FIGURE_STYLE, or (default) computed
   * where the engine computes SVG properties at all (browsers do; happy-dom returns '').
   */
  styles?: 'computed' | 'table' | 'auto';
  /** The title and description, in the widget's language (English by default). */
  strings?: PartMessages['exportSvg'];
  /** The figure's key to draw under it (legendEntries, in the widget's language); none by default. */
  legend?: LegendData;
  /** A caption under the key (plain text; newlines break lines, long lines wrap); needs `legend`. */
  caption?: string;
}

/**
 * A standalone SVG document of the live figure: styles inlined as presentation attributes,
 * markers copied (context-stroke resolved, for Inkscape), hidden elements, touch targets and test
 * hooks dropped, a white background, and the state link in its <desc>.
 */
export function exportSvg(
  svg: SVGSVGElement,
  state: AppState,
  options: ExportSvgOptions = {},
): string {
  const styles = options.styles ?? 'auto';
  const S = options.strings ?? enParts.exportSvg;
  const win = svg.ownerDocument.defaultView;
  const computes = !!win && win.getComputedStyle(svg).getPropertyValue('stroke') !== '';
  const resolve =
    styles === 'table' || (styles === 'auto' && !computes) ? tableStyles : computedStyles;
  const box = (svg.getAttribute('viewBox') ?? '').split(/[\s,]+/).map(Number);
  const width = Number(svg.getAttribute('width')) || box[2] || 0;
  const height = Number(svg.getAttribute('height')) || box[3] || 0;
  const rootStyle = resolve(svg, INITIAL);
  const markers = new Map<string, Node>();
  const sources = new Map([...svg.querySelectorAll('marker')].map((m) => [m.id, m]));

  const marker = (ref: string, user: Style): string | null => {
    const source = sources.get(/^url\(#(.+)\)$/.exec(ref)?.[1] ?? '');
    if (!source) return null;
    const key = `${source.id} ${user.stroke} ${user.fill}`;
    if (!markers.has(key)) {
      const node = convert(source, rootStyle, MARKER)!;
      node.attrs.unshift(['id', `ks-marker-${markers.size + 1}`]);
      contextPaint(node, user);
      markers.set(key, node);
    }
    return `url(#${markers.get(key)!.attrs[0]![1]})`;
  };

  function convert(el: Element, parent: Style, names = GEOMETRY): Node | null {
    if (SKIP_TAGS.has(el.localName) || SKIP_CLASSES.some((c) => el.classList.contains(c)))
      return null;
    const style = resolve(el, parent);
    if (style.display === 'none') return null;
    const kids: Node[] = [];
    for (const child of el.children) {
      const node = convert(child, style);
      if (node) kids.push(node);
    }
    const text = el.localName === 'text' ? (el.textContent ?? '') : '';
    // A hidden group still shows the children that are visible again; empty ones say nothing.
    const empty = el.localName === 'g' ? !kids.length : el.localName === 'text' && !text;
    if (empty || (style.visibility !== 'visible' && el.localName !== 'g')) return null;
    const attrs: [string, string][] = [];
    // The key's and the caption's groups keep their ids, so a reader (or a test) finds them.
    if (el.id.startsWith('ks-export-')) attrs.push(['id', el.id]);
    for (const a of names) {
      const v = el.getAttribute(a);
      if (v !== null) attrs.push([a, names === GEOMETRY ? round3(v) : v]);
    }
    attrs.push(...styleAttrs(style, parent));
    for (const a of MARKER_REFS) {
      const ref = el.getAttribute(a);
      const url = ref && marker(ref, style);
      if (url) attrs.push([a, url]);
    }
    return { name: el.localName, attrs, children: text ? [text] : kids };
  }

  const body: Node[] = [];
  for (const child of svg.children) {
    const node = convert(child, rootStyle);
    if (node) body.push(node);
  }
  // The key and caption: drawn into the live figure for the moment it takes to read their styles
  // (the same resolver and rules as the figure's marks), then taken out again, in one task.
  let total = height;
  if (options.legend) {
    const block = legendBlock(svg.ownerDocument, options.legend, width, options.caption);
    block.group.setAttribute('transform', `translate(0,${height})`);
    svg.append(block.group);
    try {
      const node = convert(block.group, rootStyle);
      if (node) body.push(node);
    } finally {
      block.group.remove();
    }
    total += block.height;
  }
  const n = nFromKnotCount(state.knots.length / 2, state.curve);
  const size: [string, string][] = [
    ['width', `${width}`],
    ['height', `${total}`],
  ];
  const root = node(
    'svg',
    [['xmlns', SVG_NS], ...size, ['viewBox', `0 0 ${width} ${total}`]],
    [
      node('title', [], [S.title(state, n)]),
      node('desc', [], [S.desc(formatLink(state))]),
      ...(markers.size ? [node('defs', [], [...markers.values()])] : []),
      node('rect', [...size, ['fill', PAPER], ['stroke', 'none']]),
      ...body,
    ],
  );
  root.attrs.push(...styleAttrs(rootStyle, INITIAL));
  return `<?xml version="1.0" encoding="UTF-8"?>\n${serialise(root)}\n`;
}

const node = (name: string, attrs: [string, string][], children: Node['children'] = []): Node => ({
  name,
  attrs,
  children,
});

/** The presentation attributes an element needs: what differs from its inherited or initial value. */
function styleAttrs(style: Style, parent: Style): [string, string][] {
  return PROPS.filter(
    (p) =>
      p !== 'visibility' &&
      p !== 'display' &&
      style[p] !== (p in INHERITED ? parent[p] : INITIAL[p]),
  ).map((p) => [p, style[p]!]);
}

/** Replaces context-stroke / context-fill (SVG 2, unknown to Inkscape 1.x) by the user's paint. */
function contextPaint(node: Node, user: Style): void {
  for (const a of node.attrs) {
    if (a[1] === 'context-stroke') a[1] = user.stroke!;
    else if (a[1] === 'context-fill') a[1] = user.fill!;
  }
  for (const c of node.children) if (typeof c !== 'string') contextPaint(c, user);
}

// Escaped, and without the code points XML forbids (a caption's U+0001 would make a file that
// does not open): the caption field and the CLI refuse them, this drops any that came otherwise.
const xml = (s: string) =>
  dropXmlForbidden(s)
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;');

/** XML text of a node tree, one element per line (reviewable diffs, like Plot's snapshots). */
function serialise(node: Node): string {
  const attrs = node.attrs.map(([k, v]) => ` ${k}="${xml(v)}"`).join('');
  if (!node.children.length) return `<${node.name}${attrs}/>`;
  const inner = node.children.map((c) => (typeof c === 'string' ? xml(c) : serialise(c)));
  const text = node.children.every((c) => typeof c === 'string');
  const body = text ? inner.join('') : `\n${inner.join('\n')}\n`;
  return `<${node.name}${attrs}>${body}</${node.name}>`;
}
