// The baseline of npm run bench:drag: a JSXGraph board with n draggable points joined by its
// interpolating spline (the same job as knotshift's figure), n from the query string.
import JXG from 'jsxgraph';

const n = Number(new URLSearchParams(location.search).get('n') ?? 100);
const board = JXG.JSXGraph.initBoard('board', {
  boundingbox: [-2, 80, 102, 20],
  axis: false,
  showNavigation: false,
  showCopyright: false,
});
const points = [];
for (let j = 0; j < n; j++) {
  const x = (100 * j) / (n - 1);
  points.push(
    board.create('point', [x, 50 + 18 * Math.sin(x / 8)], { name: '', size: 2, withLabel: false }),
  );
}
board.create('spline', points, { strokeWidth: 2 });
const mid = points[n >> 1]!;
const [, sx, sy] = mid.coords.scrCoords as number[];
const rect = document.getElementById('board')!.getBoundingClientRect();
(window as unknown as { benchTarget: [number, number] }).benchTarget = [
  rect.left + sx!,
  rect.top + sy!,
];
