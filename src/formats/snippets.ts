import type { Lang } from '../i18n/index.ts';
import type { AppState } from '../model/state.ts';
import { formatLink } from './link.ts';
import type { Panel } from './panels.ts';
import type { TeachLink } from './teachLink.ts';
import type { Toolbar } from './toolbar.ts';

/** What a teacher chooses in the share dialog for the element and iframe snippets. */
export interface ShareChoices {
  /** The panels chosen, in the part list's order. */
  panels: ReadonlySet<Panel>;
  /** What the element shows with no `panels=` (left out when the choice is that). */
  defaults: readonly Panel[];
  /** Every panel id in the part list's order (the order `panels=` is written in). */
  all: readonly Panel[];
  /** The why section's step and the exercise set, written where their part is chosen. */
  params: TeachLink;
  toolbar: Toolbar;
  readonly: boolean;
  lang: Lang;
  /** The iframe's accessible name (its `title`). */
  title: string;
  /** Opens in presentation mode (`present`), where a clicker steps through the lesson. */
  present?: boolean;
  /** The lesson's steps kept (`lesson-steps=`, in the lesson's order); absent or null: all. */
  lessonSteps?: readonly string[] | null;
}

/** Text made safe inside an HTML attribute value in double quotes, or inside an element. */
export function escapeHtml(text: string): string {
  return text
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&#39;');
}

/**
 * The element's attributes (embed.html's query keys) for a state and the choices, in order; a
 * null value is a boolean attribute. The state is written as formatLink writes it (every number
 * in full, shortest round-trip precision), so it reproduces the same control points exactly.
 * Defaults are left out: the default panels, the toolbar a panel choice implies, no toolbar when read-only.
 */
export function shareAttributes(state: AppState, c: ShareChoices): [string, string | null][] {
  const out: [string, string | null][] = [];
  for (const part of formatLink(state).split('&')) {
    const eq = part.indexOf('=');
    out.push([part.slice(0, eq), part.slice(eq + 1)]);
  }
  const panels = c.all.filter((p) => c.panels.has(p));
  const isDefault = panels.length === c.defaults.length && c.defaults.every((p) => c.panels.has(p));
  if (!isDefault) out.push(['panels', panels.join(',')]);
  if (c.params.step !== null && c.panels.has('why')) out.push(['step', String(c.params.step)]);
  if (c.params.exercise !== null && c.panels.has('exercise'))
    out.push(['exercise', c.params.exercise]);
  // A teacher's set (the link's base64url, which the element's attribute reads too) and the lock.
  if (c.params.set && c.panels.has('exercise')) out.push(['exercise-set', c.params.set]);
  if (c.params.lock && !c.readonly) out.push(['lock', c.params.lock]);
  if (c.present) out.push(['present', null]);
  if (c.lessonSteps) out.push(['lesson-steps', c.lessonSteps.join(',')]);
  const onlyFigure = panels.length === 1 && panels[0] === 'figure';
  if (c.readonly) out.push(['readonly', null]);
  else if (c.toolbar !== (onlyFigure ? 'minimal' : 'full')) out.push(['toolbar', c.toolbar]);
  out.push(['lang', c.lang]);
  return out;
}

/** A query value %-encoded, keeping the knots' ',' and ';' readable (URLSearchParams reads both). */
const queryValue = (v: string) => encodeURIComponent(v).replace(/%2C/gi, ',').replace(/%3B/gi, ';');

/** A Subresource Integrity value as the build writes it: `sha384-` and 64 base64 characters. */
const SRI = /^sha384-[A-Za-z0-9+/]{64}$/;

/**
 * The `<script>` and `<knot-shift-demo>` lines for a page beside `base` + knotshift-embed.js. The
 * script is fetched with CORS (`crossorigin`: a module from another origin always is, and the host
 * must send Access-Control-Allow-Origin); `integrity` (the built file's sha384, absent in
 * development) makes the browser refuse any other file at that URL.
 */
export function elementSnippet(
  base: string,
  state: AppState,
  c: ShareChoices,
  integrity: string | null = null,
): string {
  if (integrity !== null && !SRI.test(integrity))
    throw new Error(
      `elementSnippet: integrity must be sha384-<64 base64 characters> (got ${integrity})`,
    );
  const attrs = shareAttributes(state, c)
    .map(([k, v]) => (v === null ? ` ${k}` : ` ${k}="${escapeHtml(v)}"`))
    .join('');
  const script = escapeHtml(new URL('knotshift-embed.js', base).href);
  const sri = integrity === null ? '' : ` integrity="${integrity}"`;
  return `<script type="module" src="${script}" crossorigin${sri}></script>\n<knot-shift-demo${attrs}></knot-shift-demo>`;
}

/** embed.html's URL (next to `base`) for a state and the choices. */
export function iframeSrc(base: string, state: AppState, c: ShareChoices): string {
  const query = shareAttributes(state, c)
    .map(([k, v]) => (v === null ? k : `${k}=${queryValue(v)}`))
    .join('&');
  return `${new URL('embed.html', base).href}?${query}`;
}

/** What the share dialog starts with: the figure and Table 1, the minimal toolbar (issue 22). */
export const SNIPPET_PANELS: readonly Panel[] = ['figure', 'table1'];
export const SNIPPET_TOOLBAR: Toolbar = 'minimal';

/** FNV-1a of `text` as 8 hex digits: a name for one snippet's frame, the same for the same src. */
function frameName(text: string): string {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193);
  return `ks-${(h >>> 0).toString(16).padStart(8, '0')}`;
}

/**
 * An `<iframe>` of embed.html for hosts that allow only iframes: sandboxed (scripts, and downloads
 * for the Save buttons), no border, the column's width, and a few lines of script that give it
 * the height its page reports (`knotshift:resize`, from that frame only: the frame is named by
 * a hash of its src, so two snippets on a page each size their own). Where a host strips the
 * script, the frame keeps its estimated height and scrolls inside.
 */
export function iframeSnippet(base: string, state: AppState, c: ShareChoices): string {
  const src = iframeSrc(base, state, c);
  const height = c.panels.size === 1 ? 620 : 1200;
  const name = frameName(src);
  const script =
    `(function(){var f=document.querySelector('iframe[data-knotshift-frame="${name}"]');` +
    `if(f)addEventListener('message',function(e){var d=e.data;` +
    `if(e.source===f.contentWindow&&d&&d.type==='knotshift:resize'&&isFinite(d.height))` +
    `f.style.height=Math.ceil(d.height)+'px'})})()`;
  return (
    `<iframe title="${escapeHtml(c.title)}" sandbox="allow-scripts allow-downloads" ` +
    `data-knotshift-frame="${name}" width="100%" height="${height}" ` +
    `style="border:0;display:block;max-width:100%" src="${escapeHtml(src)}"></iframe>\n` +
    `<script>${script}</script>`
  );
}

/**
 * The teaching page's link to a state: `page` (its URL) with `lang` in its query and the state
 * in its hash, exactly as the page writes its own address; `teach` is the page's teaching keys
 * (`&step=…&exercise=…`, formatTeachLink), so a teacher's link opens at the same step.
 */
export function shareLink(
  page: string,
  state: AppState,
  lang: Lang,
  teach = '',
  present = false,
): string {
  const url = new URL(page);
  url.hash = '';
  url.searchParams.set('lang', lang);
  // The page's own view state is not the figure's: a shared link opens as a page does, in
  // presentation mode only when the teacher asks for it.
  if (present) url.searchParams.set('present', '');
  else url.searchParams.delete('present');
  return `${url.href}#${formatLink(state)}${teach}`;
}
