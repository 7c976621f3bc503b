import { defineConfig } from 'vite';
import { knotshiftMath } from './scripts/vite-katex.ts';

export default defineConfig({
  // TeX → MathML at build time (virtual:knotshift-math), so KaTeX never reaches the browser.
  plugins: [knotshiftMath()],
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1', port: 4173 },
  build: { target: 'es2022' },
});
