// A SCORM 1.2 package of one SCO whose launch page runs an exercise set in the built embed.html:
// the manifest, the launch page and the zip, shared by the build (scripts/scorm.ts, npm run scorm)
// and the share dialog's authoring view (built in the browser). No file system, no DOM: the caller
// gives embed.html's bytes and the runtime script (scripts/scorm/runtime.ts as a classic script).
import { strToU8, zipSync } from 'fflate';
import { enScorm, type ScormMessages } from '../i18n/scorm/en.ts';
import { jaScorm } from '../i18n/scorm/ja.ts';
import { enTeach } from '../i18n/teach/en.ts';
import { jaTeach } from '../i18n/teach/ja.ts';
import { EXERCISE_SET_IDS } from '../model/exerciseIds.ts';
import { encodeSetLink, readExerciseSet } from './exerciseSet.ts';

/** What the package runs and says. */
export interface ScormOptions {
  /** A built-in set's id, or a teacher's set file's text. */
  set: { id: string } | { text: string };
  mastery: number | null;
  lang: 'en' | 'ja';
}

const SCORM: Record<'en' | 'ja', ScormMessages> = { en: enScorm, ja: jaScorm };
const TEACH = { en: enTeach, ja: jaTeach };

const xml = (s: string) =>
  s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The SCO's manifest: one organization, one item, one resource with every file of the package. */
export function manifest(title: string, mastery: number | null, files: string[]): string {
  const score =
    mastery === null ? '' : `\n        <adlcp:masteryscore>${mastery}</adlcp:masteryscore>`;
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="knotshift-scorm" version="1.2"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="knotshift-org">
    <organization identifier="knotshift-org">
      <title>${xml(title)}</title>
      <item identifier="knotshift-item" identifierref="knotshift-sco">
        <title>${xml(title)}</title>${score}
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="knotshift-sco" type="webcontent" adlcp:scormtype="sco" href="index.html">
${files.map((f) => `      <file href="${xml(f)}"/>`).join('\n')}
    </resource>
  </resources>
</manifest>
`;
}

/** The launch page: a status line and embed.html running the set in a sandboxed frame. */
export function launchPage(
  title: string,
  query: string,
  options: ScormOptions,
  runtime: string,
): string {
  const S = SCORM[options.lang];
  const config = { mastery: options.mastery, words: S };
  const json = JSON.stringify({ ...config, words: { ...S, title: undefined } }).replace(
    /</g,
    '\\u003c',
  );
  return `<!doctype html>
<html lang="${options.lang}">
  <head>
    <meta charset="utf-8" />
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <title>${xml(title)}</title>
    <style>
      body { margin: 0; font: 16px/1.5 system-ui, sans-serif; color: #1a1a1a; background: #fff; }
      main { max-width: 1200px; margin: 0 auto; padding: 8px 12px; }
      h1 { font-size: 20px; margin: 4px 0; }
      p { margin: 4px 0 8px; }
      iframe { display: block; width: 100%; height: 900px; border: 0; }
    </style>
  </head>
  <body>
    <main>
      <h1>${xml(title)}</h1>
      <p id="knotshift-status" role="status" data-testid="scorm-status"></p>
      <iframe id="knotshift-frame" title="${xml(title)}" sandbox="allow-scripts" src="embed.html?${xml(query)}"></iframe>
    </main>
    <script type="application/json" id="knotshift-scorm">${json}</script>
    <script>
${runtime}
    </script>
  </body>
</html>
`;
}

/**
 * The package's files and zip: manifest, launch page and the built embed.html (`embed`, its
 * bytes), with `runtime` the launch page's script. A teacher's set is read first: a bad one throws
 * its one sentence (in the package's language) and no package is made.
 */
export function scormPackage(
  embed: Uint8Array,
  options: ScormOptions,
  runtime: string,
): { zip: Uint8Array; files: Record<string, Uint8Array>; warnings: string[] } {
  let title: string;
  let query = `panels=figure,exercise&lang=${options.lang}`;
  let mastery = options.mastery;
  const warnings: string[] = [];
  if ('id' in options.set) {
    if (!EXERCISE_SET_IDS.includes(options.set.id))
      throw new Error(
        `There is no exercise set "${options.set.id}"; the sets are: ${EXERCISE_SET_IDS.join(', ')}.`,
      );
    title = SCORM[options.lang].title(
      TEACH[options.lang].exercise.sets[options.set.id] ?? options.set.id,
    );
    query += `&exercise=${options.set.id}`;
  } else {
    const r = readExerciseSet(options.set.text, TEACH[options.lang].exercise.file);
    if (!r.ok) throw new Error(r.error);
    warnings.push(...r.warnings);
    title = SCORM[options.lang].title(r.file.title);
    query += `&exercise-set=${encodeSetLink(r.file)}`;
    mastery ??= r.file.mastery ?? null;
  }
  const opts = { ...options, mastery };
  const files: Record<string, Uint8Array> = {
    'index.html': strToU8(launchPage(title, query, opts, runtime)),
    'embed.html': embed,
  };
  files['imsmanifest.xml'] = strToU8(manifest(title, mastery, Object.keys(files)));
  // A fixed date: the same inputs give the same package, byte for byte.
  const mtime = new Date('2026-01-01T00:00:00Z');
  const zip = zipSync(
    Object.fromEntries(Object.entries(files).map(([n, d]) => [n, [d, { mtime }]])),
    { level: 9 },
  );
  return { zip, files, warnings };
}
