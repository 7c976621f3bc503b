import { encode } from 'uqr';

const SVG = 'http://www.w3.org/2000/svg';
/** Modules of empty border around the code (the standard's quiet zone). */
export const QUIET = 4;

/** The QR code of `text` (error correction M) as its module matrix: rows of dark (true) or light. */
export function qrModules(text: string): boolean[][] {
  return encode(text, { ecc: 'M', border: 0 }).data;
}

/**
 * The QR code of `text` as an `<svg>` drawn into `doc`: one path of its dark modules on white,
 * with the quiet zone, scaled by CSS (classroom.css makes it large enough to scan from the back
 * of a room). `label` is its accessible name.
 */
export function qrSvg(doc: Document, text: string, label: string): SVGSVGElement {
  const m = qrModules(text);
  const n = m.length;
  const size = n + 2 * QUIET;
  const svg = doc.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', `0 0 ${size} ${size}`);
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', label);
  svg.setAttribute('shape-rendering', 'crispEdges');
  svg.setAttribute('data-testid', 'room-qr');
  svg.setAttribute('data-modules', String(n));
  svg.setAttribute('data-text', text);
  const bg = doc.createElementNS(SVG, 'rect');
  bg.setAttribute('width', String(size));
  bg.setAttribute('height', String(size));
  bg.setAttribute('fill', '#fff');
  let d = '';
  for (let r = 0; r < n; r++)
    for (let c = 0; c < n; c++) if (m[r]![c]) d += `M${c + QUIET},${r + QUIET}h1v1h-1z`;
  const path = doc.createElementNS(SVG, 'path');
  path.setAttribute('d', d);
  path.setAttribute('fill', '#000');
  svg.append(bg, path);
  return svg;
}
