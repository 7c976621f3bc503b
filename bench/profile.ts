// npm run bench:profile [-- n]: where a drag's time goes. Headless Chromium drags knot n/2 of an
// n-knot curve (default 1,000) with 300 pointermoves, and prints the browser's own time split
// (script, style, layout, the rest: paint and raster) and the JavaScript functions with the most
// self time, from a V8 CPU profile. A program, not a test: read it before optimising the drag.
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { CHROMIUM_ARGS, chromiumPath } from '../playwright.config.ts';
import { cdpMouse } from './input.ts';

const arg = process.argv[2];
const n = arg === undefined ? 1000 : Number(arg);
if (!Number.isInteger(n) || n < 4 || n > 100_000) {
  console.error(`bench:profile: the knot count must be an integer from 4 to 100000 (got ${arg})`);
  process.exit(2);
}
const MOVES = 300;

interface ProfileNode {
  id: number;
  callFrame: { functionName: string; url: string; lineNumber: number };
}
interface Profile {
  nodes: ProfileNode[];
  samples: number[];
  timeDeltas: number[];
}

const server = await createServer({
  server: { host: '127.0.0.1', port: 0, hmr: false },
  optimizeDeps: { include: ['d3-selection', 'd3-drag', 'd3-shape', 'd3-scale', 'd3-axis'] },
  logLevel: 'error',
});
await server.listen();
const { port } = server.httpServer!.address() as { port: number };
const browser = await chromium.launch({
  executablePath: chromiumPath(),
  args: [...CHROMIUM_ARGS, '--disable-frame-rate-limit', '--disable-gpu-vsync'],
});
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
const pts: string[] = [];
for (let j = 0; j < n; j++) {
  const x = (100 * j) / (n - 1);
  pts.push(`${x.toFixed(4)},${(50 + 18 * Math.sin(x / 8)).toFixed(4)}`);
}
const url = `http://127.0.0.1:${port}/?n=${n}#curve=open&knots=${pts.join(';')}&k=${n >> 1}`;
await page.goto(url);
await page.waitForTimeout(2000); // Vite may optimise dependencies and reload once
await page.goto(`${url}&again`);
const dot = page.getByTestId(`knot-${n >> 1}`).locator('.ks-knot-dot');
await dot.waitFor();
const box = (await dot.boundingBox())!;
const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];

const cdp = await page.context().newCDPSession(page);
await cdp.send('Performance.enable');
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
const metrics = async () =>
  Object.fromEntries(
    (await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]),
  ) as Record<string, number>;
// The moves as the browser's own input, as bench:drag sends them (input.ts).
const mouse = await cdpMouse(page);
await mouse.down(x, y);
const before = await metrics();
await cdp.send('Profiler.start');
for (let s = 1; s <= MOVES; s++) await mouse.move(x + (s % 60) * 0.5, y - s * 0.3);
const { profile } = (await cdp.send('Profiler.stop')) as { profile: Profile };
const after = await metrics();
await mouse.up(x, y);

const d = (k: string) => ((after[k] ?? 0) - (before[k] ?? 0)) * 1000;
const task = d('TaskDuration');
const script = d('ScriptDuration');
const style = d('RecalcStyleDuration');
const layout = d('LayoutDuration');
console.log(`${n} knots, ${MOVES} pointermoves: main-thread task time ${task.toFixed(0)} ms`);
for (const [what, ms] of [
  ['script', script],
  ['style', style],
  ['layout', layout],
  ['the rest (paint, raster, input)', task - script - style - layout],
] as const)
  console.log(
    `  ${what.padEnd(32)} ${ms.toFixed(0).padStart(6)} ms  ${((100 * ms) / task).toFixed(0).padStart(3)}%`,
  );

const self = new Map<string, number>();
const byId = new Map(profile.nodes.map((node) => [node.id, node]));
profile.samples.forEach((id, i) => {
  const f = byId.get(id)!.callFrame;
  const file = f.url.replace(/^.*\/(node_modules\/\.vite\/deps\/|src\/)/, '').replace(/\?.*$/, '');
  const key = `${f.functionName || '(anonymous)'}  ${file}:${f.lineNumber + 1}`;
  self.set(key, (self.get(key) ?? 0) + (profile.timeDeltas[i] ?? 0) / 1000);
});
console.log('JavaScript self time (top 15):');
for (const [key, ms] of [...self].sort((a, b) => b[1] - a[1]).slice(0, 15))
  console.log(`  ${ms.toFixed(1).padStart(8)} ms  ${key}`);
await browser.close();
await server.close();
