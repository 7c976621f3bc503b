// The SCORM launch page's script (scripts/scorm/runtime.ts) as the text the package inlines: for
// the build (scripts/scorm.ts) and, as the virtual module below, for the authoring view's package.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import type { Plugin } from 'vite';

/** scripts/scorm/runtime.ts as a classic script (TypeScript's own transpiler; no module syntax). */
export function runtimeScript(): string {
  const source = readFileSync(
    fileURLToPath(new URL('./scorm/runtime.ts', import.meta.url)),
    'utf8',
  );
  const js = ts.transpileModule(source, {
    compilerOptions: { target: ts.ScriptTarget.ES2020, module: ts.ModuleKind.ESNext },
  }).outputText;
  return `(() => {\n${js.replace(/^export /gm, '').replace(/^export \{\};?$/gm, '')}\nstartScorm(window, document.getElementById('knotshift-frame'), document.getElementById('knotshift-status'));\n})();`;
}

/** The id the authoring view imports the launch page's script from (the same text as the build's). */
export const SCORM_RUNTIME_ID = 'virtual:knotshift-scorm-runtime';
const RESOLVED_ID = `\0${SCORM_RUNTIME_ID}`;

/** Serves `virtual:knotshift-scorm-runtime`: `export default` the runtime script's text. */
export function scormRuntime(): Plugin {
  return {
    name: 'knotshift-scorm-runtime',
    resolveId: (id) => (id === SCORM_RUNTIME_ID ? RESOLVED_ID : null),
    load: (id) =>
      id === RESOLVED_ID ? `export default ${JSON.stringify(runtimeScript())};` : null,
  };
}
