import type { LegendData } from '../panels/legendEntries.ts';
import { appendShapes, CELL, classCell, SWATCH } from '../panels/legendEntries.ts';
import { TOKENS } from './figureStyle.ts';

const NS = 'http://www.w3.org/2000/svg';
const PAD = 8;
const GAP = 16;
const LABEL_SIZE = 13;
const CAPTION_SIZE = 14;
/** The longest caption kept, in characters (a caption is a sentence or two, not an essay). */
export const MAX_CAPTION = 1000;

// A wide character (CJK, kana, full-width forms) is about 1 em wide; anything else about 0.58 em.
const WIDE_CHARS =
  '\\u1100-\\u115f\\u2e80-\\ua4cf\\uac00-\\ud7a3\\uf900-\\ufaff\\ufe30-\\ufe4f\\uff00-\\uff60\\uffe0-\\uffe6';
const WIDE = new RegExp(`[${WIDE_CHARS}]`);
const CLOSING =
  /^[、。，．・：；！？」』）］｝〉》】ー々ぁぃぅぇぉっゃゅょゎァィゥェォッャュョヮヵヶ]$/;
/** A wide character, a run of other non-spaces, or a run of spaces. */
const TOKEN = new RegExp(`[${WIDE_CHARS}]|[^\\s${WIDE_CHARS}]+|\\s+`, 'g');

/**
 * A text's width at `size` px, estimated from its characters: the same in the browser and in the
 * CLI (happy-dom measures nothing), so both export the same file. Generous, so nothing is clipped.
 */
export function textWidth(text: string, size: number): number {
  let em = 0;
  for (const c of text) em += WIDE.test(c) ? 1 : 0.58;
  return em * size;
}

/**
 * Breaks text into lines no wider than `max` px at `size` px: at spaces, and between any two wide
 * characters (Japanese has no spaces); a newline always breaks; a word longer than a line is cut.
 */
export function wrapText(text: string, max: number, size: number): string[] {
  const lines: string[] = [];
  for (const paragraph of text.split(/\r\n|\r|\n/)) {
    const tokens = paragraph.match(TOKEN) ?? [];
    let line = '';
    const push = () => {
      lines.push(line.trimEnd());
      line = '';
    };
    for (let token of tokens) {
      if (/^\s+$/.test(token)) {
        if (line) line += ' ';
        continue;
      }
      // A closing mark (、。」…) never starts a line: it stays with the word before it.
      if (line && !CLOSING.test(token) && textWidth(line + token, size) > max) push();
      while (textWidth(token, size) > max && token.length > 1) {
        let cut = token.length - 1;
        while (cut > 1 && textWidth(token.slice(0, cut), size) > max) cut--;
        line = token.slice(0, cut);
        push();
        token = token.slice(cut);
      }
      line += token;
    }
    push();
  }
  return lines;
}

/** The exported figure's key and caption: a group to draw under the figure, and its height. */
export interface LegendBlock {
  group: SVGGElement;
  height: number;
}

/**
 * The key (legendEntries: the same swatches, words and ramp colours as the legend panel) and the
 * caption, laid out for a figure `width` px wide, as SVG elements of `doc` with the figure's own
 * classes, so the export styles them as it styles the figure. The group starts at y = 0.
 */
export function legendBlock(
  doc: Document,
  data: LegendData,
  width: number,
  caption = '',
): LegendBlock {
  const group = doc.createElementNS(NS, 'g') as SVGGElement;
  group.setAttribute('id', 'ks-export-legend');
  const add = (parent: Element, tag: string, attrs: Record<string, string | number>) => {
    const el = doc.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
    parent.append(el);
    return el;
  };
  const text = (
    parent: Element,
    x: number,
    y: number,
    words: string,
    size: number,
    fill: string,
  ) => {
    add(parent, 'text', { x, y, 'font-size': size, fill }).textContent = words;
  };
  const muted = TOKENS['--ks-muted']!;
  const right = width - PAD;
  let x = PAD;
  let y = PAD;
  const ROW = 22;
  for (const entry of data.swatches) {
    const w = SWATCH.width + 6 + textWidth(entry.label, LABEL_SIZE);
    if (x > PAD && x + w > right) {
      x = PAD;
      y += ROW;
    }
    const g = add(group, 'g', { transform: `translate(${x},${y})` });
    appendShapes(doc, g, entry.shapes);
    text(g, SWATCH.width + 6, 13, entry.label, LABEL_SIZE, muted);
    x += w + GAP;
  }
  y += ROW + 4;
  // The encoding's classes as the legend panel draws them: each one's + and (above the first)
  // its band with the band's core of paper, its range under them; what they mean beside them
  // (below when narrow).
  const ramp = add(group, 'g', { transform: `translate(${PAD},${y})` });
  data.classes.classes.forEach((c, j) => {
    appendShapes(doc, add(ramp, 'g', { transform: `translate(${j * CELL},0)` }), classCell(c));
  });
  const rampWidth = data.classes.classes.length * CELL;
  const beside = right - PAD - rampWidth - 12 >= 200;
  const lx = beside ? rampWidth + 12 : 0;
  const lines = wrapText(data.classes.label, beside ? right - PAD - lx : right - PAD, LABEL_SIZE);
  const top = beside ? 14 : 64;
  lines.forEach((line, j) => {
    text(ramp, lx, top + j * 17, line, LABEL_SIZE, muted);
  });
  y += Math.max(52, top + (lines.length - 1) * 17 + 6);
  const captionLines = caption.trim()
    ? wrapText(caption.trim().slice(0, MAX_CAPTION), right - PAD, CAPTION_SIZE)
    : [];
  if (captionLines.length) {
    const g = add(group, 'g', { id: 'ks-export-caption', transform: `translate(${PAD},${y + 8})` });
    captionLines.forEach((line, j) => {
      if (line) text(g, 0, 14 + j * 19, line, CAPTION_SIZE, TOKENS['--ks-ink']!);
    });
    y += 8 + captionLines.length * 19;
  }
  return { group, height: Math.ceil(y + PAD) };
}
