// The package's `knotshift` command (package.json "bin", built to dist/cli/knotshift.js with
// everything it needs inside, so it runs after `npm ci --omit=dev`): main.ts's run() on the
// process's arguments (`npm run knotshift` runs this file with tsx).
import { run } from './main.ts';

process.exitCode = run(
  process.argv.slice(2),
  (s) => process.stdout.write(s),
  (s) => process.stderr.write(s),
);
