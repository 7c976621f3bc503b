import { controlFromKnots } from '../spline/index.ts';
import { splinePath } from '../view/staticFigure.ts';
import { fig2 } from './presets.ts';

// Until the teaching page lands: the Fig. 2 example as a static SVG, before and after the move.
const before = controlFromKnots(fig2.knots, fig2.curve);
const moved = fig2.knots.slice();
moved[2 * (fig2.k - 1)] = moved[2 * (fig2.k - 1)]! + fig2.d[0];
moved[2 * (fig2.k - 1) + 1] = moved[2 * (fig2.k - 1) + 1]! + fig2.d[1];
const after = controlFromKnots(moved, fig2.curve);

const NS = 'http://www.w3.org/2000/svg';
const svg = document.createElementNS(NS, 'svg');
svg.setAttribute('viewBox', '0 0 100 100');
svg.setAttribute('role', 'img');
svg.setAttribute('aria-label', fig2.label);
svg.setAttribute('data-testid', 'figure');
svg.style.maxWidth = '640px';
svg.style.width = '100%';
for (const [q, id, dash] of [
  [before, 'curve-before', ''],
  [after, 'curve-after', '2 1.5'],
] as const) {
  const path = document.createElementNS(NS, 'path');
  path.setAttribute('d', splinePath(q, fig2.curve));
  path.setAttribute('fill', 'none');
  path.setAttribute('stroke', 'currentColor');
  path.setAttribute('stroke-width', '0.5');
  if (dash) path.setAttribute('stroke-dasharray', dash);
  path.setAttribute('data-testid', id);
  svg.append(path);
}
for (let j = 0; j < moved.length / 2; j++) {
  const c = document.createElementNS(NS, 'circle');
  c.setAttribute('cx', String(moved[2 * j]));
  c.setAttribute('cy', String(moved[2 * j + 1]));
  c.setAttribute('r', '1.2');
  c.setAttribute('data-testid', `knot-${j + 1}`);
  svg.append(c);
}
const h1 = document.createElement('h1');
h1.textContent = 'knotshift — Fig. 2 (open, n = 12, k = 6)';
document.getElementById('app')!.append(h1, svg);
