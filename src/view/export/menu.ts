import { MAX_STATE_TEXT } from '../../formats/stateFile.ts';
import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import { windowOf } from '../dom.ts';
import { MAX_CAPTION } from './legendSvg.ts';
import { dropXmlForbidden, xmlForbidden } from './xmlText.ts';

/** What the export menu asks of the page; each returns the file's content, built on demand. */
export interface ExportHandlers {
  /** The figure with its key and `caption` under it. */
  svg(caption?: string): string;
  /** The same at PNG_SCALE times its size. */
  png(caption?: string): Promise<Blob>;
  csv(): string;
  json(): string;
  /** Loads a state file's text; false when it was rejected (the page shows why). */
  load(text: string): boolean;
  /** Shows a failure the menu met itself (a PNG the browser could not draw, an unreadable file). */
  error?(message: string): void;
  /** Shows a remark that is not a failure (a download a sandboxed frame may have blocked). */
  status?(message: string): void;
}

/**
 * Whether the browser may refuse downloads here: a frame sandboxed without `allow-downloads`.
 * Chromium and Firefox refuse them silently (a console line), so this is all a page can know. A
 * same-origin frame's sandbox attribute is read; an opaque origin ('null', a sandbox without
 * allow-same-origin) hides it, so there downloads only may be blocked.
 */
export function downloadsMayBeBlocked(win: Window): boolean {
  try {
    const frame = win.frameElement as HTMLIFrameElement | null;
    if (frame) return frame.hasAttribute('sandbox') && !frame.sandbox.contains('allow-downloads');
  } catch {
    // A cross-origin parent: fall through to the origin.
  }
  return win.origin === 'null';
}

/** The names of the downloaded files (not translated: they are the files' identity). */
export const FILENAMES = {
  svg: 'knotshift-figure.svg',
  png: 'knotshift-figure.png',
  csv: 'knotshift-tables.csv',
  json: 'knotshift-state.json',
} as const;

/** The longest file read, in bytes: a larger one is cut, and the parser rejects it as too long. */
export const MAX_FILE_BYTES = MAX_STATE_TEXT + 1;

/**
 * The bytes read from a chosen file per task: the browser hands a file over in the task that
 * reads it, and a 9.6 MB file read at once was one task of 140–210 ms of CPU in Chromium (before
 * a byte of it was parsed); read 1 MB at a time, each piece is a task of its own.
 */
export const READ_CHUNK = 1024 * 1024;

/** The first `max` bytes of `file` as UTF-8 text (as Blob.text() reads it), READ_CHUNK at a time. */
export async function readText(file: Blob, max: number): Promise<string> {
  const decoder = new TextDecoder();
  const end = Math.min(file.size, max);
  let text = '';
  for (let at = 0; at < end; at += READ_CHUNK) {
    const bytes = await file.slice(at, Math.min(at + READ_CHUNK, end)).arrayBuffer();
    // stream: a character cut at the end of one piece is completed by the next.
    text += decoder.decode(bytes, { stream: true });
  }
  return text + decoder.decode();
}

/** How long a download's blob: URL lives; some browsers fetch it after the click returns. */
const REVOKE_AFTER_MS = 10_000;

/** The menu's root element, and its file input (for tests and for focus). */
export interface ExportMenu {
  element: HTMLElement;
  input: HTMLInputElement;
  /** The caption field: its text goes under the saved SVG's and PNG's key. */
  caption: HTMLTextAreaElement;
  /** Removes the menu (its listeners go with its elements). */
  destroy(): void;
}

/** Saves a Blob as a file through a temporary <a download>, then frees its URL. */
export function download(doc: Document, blob: Blob, filename: string): void {
  const win = windowOf(doc);
  const url = win.URL.createObjectURL(blob);
  const a = doc.createElement('a');
  a.href = url;
  a.download = filename;
  a.hidden = true;
  doc.body.append(a);
  a.click();
  a.remove();
  win.setTimeout(() => win.URL.revokeObjectURL(url), REVOKE_AFTER_MS);
}

/**
 * Builds the export group into `container` (Save SVG, PNG, tables, state; Load state through a
 * hidden file input), styled by the toolbar's button rules, which make it 44 px tall.
 */
export function createExportMenu(
  container: HTMLElement,
  handlers: ExportHandlers | (() => Promise<ExportHandlers>),
  strings: PartMessages['exportMenu'] = enParts.exportMenu,
): ExportMenu {
  const doc = container.ownerDocument;
  // The handlers, or their code fetched on the first click (the menu shows before it is needed).
  let ready: ExportHandlers | null = typeof handlers === 'function' ? null : handlers;
  const get = async (): Promise<ExportHandlers> => {
    ready ??= await (handlers as () => Promise<ExportHandlers>)();
    return ready;
  };
  const element = doc.createElement('div');
  element.className = 'ks-group ks-group-export';
  element.setAttribute('role', 'group');
  element.setAttribute('aria-label', strings.group);
  const fail = (message: string) => ready?.error?.(message);
  const saved = () => {
    if (downloadsMayBeBlocked(windowOf(doc))) ready?.status?.(strings.maybeNotSaved);
  };
  const save = (text: string, type: string, name: string) => {
    download(doc, new (windowOf(doc).Blob)([text], { type }), name);
    saved();
  };

  const button = (id: string, text: string, help: string, onClick: () => unknown) => {
    const b = doc.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.title = help;
    b.setAttribute('data-testid', id);
    // A click whose code could not be fetched has been said (the loader's alert): nothing else.
    b.addEventListener('click', () => void Promise.resolve(onClick()).catch(() => {}));
    element.append(b);
    return b;
  };
  // An optional caption for the saved figure (a worksheet's "Figure 1: …"): empty by default.
  const captionLabel = doc.createElement('label');
  captionLabel.className = 'ks-caption';
  const captionWord = doc.createElement('span');
  captionWord.textContent = strings.caption;
  const caption = doc.createElement('textarea');
  caption.rows = 1;
  caption.maxLength = MAX_CAPTION;
  caption.title = strings.captionHelp;
  caption.setAttribute('data-testid', 'export-caption');
  captionLabel.append(captionWord, caption);
  element.append(captionLabel);
  // A control character (typed, pasted) would make an SVG that does not open: refused where it
  // is entered, with one sentence; the rest of the text stays, and so does the caret.
  caption.addEventListener('input', () => {
    const code = xmlForbidden(caption.value);
    if (code === null) return;
    const end = caption.selectionEnd ?? caption.value.length;
    const before = dropXmlForbidden(caption.value.slice(0, end));
    caption.value = before + dropXmlForbidden(caption.value.slice(end));
    caption.setSelectionRange(before.length, before.length);
    // Handlers that could not be fetched have been said (the loader's alert): nothing else.
    get().then(
      (h) => h.error?.(strings.captionRefused(code)),
      () => {},
    );
  });
  button('export-svg', strings.svg, strings.svgHelp, async () =>
    save((await get()).svg(caption.value), 'image/svg+xml', FILENAMES.svg),
  );
  const png = button('export-png', strings.png, strings.pngHelp, async () => {
    png.disabled = true; // one PNG at a time: drawing a large figure takes a moment
    png.setAttribute('aria-busy', 'true');
    try {
      download(doc, await (await get()).png(caption.value), FILENAMES.png);
      saved();
    } catch (e) {
      fail(strings.pngFailed((e as Error).message));
    } finally {
      png.disabled = false;
      png.removeAttribute('aria-busy');
    }
  });
  button('export-csv', strings.csv, strings.csvHelp, async () =>
    save((await get()).csv(), 'text/csv', FILENAMES.csv),
  );
  button('export-json', strings.json, strings.jsonHelp, async () =>
    save((await get()).json(), 'application/json', FILENAMES.json),
  );

  const input = doc.createElement('input');
  input.type = 'file';
  input.accept = '.json,application/json';
  input.hidden = true;
  input.setAttribute('data-testid', 'import-json-file');
  input.addEventListener('change', async () => {
    const file = input.files?.[0];
    input.value = ''; // choosing the same file again must fire change again
    if (!file) return;
    let text: string;
    try {
      text = await readText(file, MAX_FILE_BYTES);
    } catch {
      fail(strings.readFailed);
      return;
    }
    (await get()).load(text);
  });
  button('import-json', strings.load, strings.loadHelp, () => input.click());
  element.append(input);
  container.append(element);
  return { element, input, caption, destroy: () => element.remove() };
}
