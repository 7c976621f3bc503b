/** Served by the Vite plugin in `scripts/vite-katex.ts`: TeX source → KaTeX-rendered MathML `<math>`. */
declare module 'virtual:knotshift-math' {
  /** The MathML of every TeX string in `TEX_SOURCES` (src/model/texSources.ts), keyed by the TeX. */
  export const mathml: Readonly<Record<string, string>>;
  /** The same table as `mathml`. */
  const table: Readonly<Record<string, string>>;
  export default table;
}

/** Vite's `?inline` CSS imports: the stylesheet as text (adopted as a constructable stylesheet). */
declare module '*.css?inline' {
  const css: string;
  export default css;
}

/** Vite replaces `import.meta.env.PROD` when it builds: true in a build, false on the dev server. */
interface ImportMeta {
  readonly env: { readonly PROD: boolean };
}

/** Served by `scripts/vite-scorm.ts`: the SCORM launch page's script, as the build inlines it. */
declare module 'virtual:knotshift-scorm-runtime' {
  const runtime: string;
  export default runtime;
}
