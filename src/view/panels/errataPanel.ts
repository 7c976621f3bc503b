import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import { type Erratum, type ErratumCheck, errata } from '../../spline/index.ts';
import { el } from '../dom.ts';
import { scientific } from '../format.ts';
import { mathNode } from '../math.ts';

/** The errata panel; its checks run the first time it is shown (or on `runChecks`). */
export interface ErrataPanel {
  /** The panel's root element, inside the container. */
  readonly element: HTMLElement;
  /** Runs every erratum's `check()` and shows the results; later calls do nothing. */
  runChecks(): void;
  /** Removes the panel and the observer and listener that wait to run its checks. */
  destroy(): void;
}

// Below this the corrected form agrees with the exact solve to rounding; above it what is left is
// the paper's own approximation (it treats the eliminated diagonal as 2 + √3).
const ROUNDING = 1e-9;
/** An error size as `4.3e−1` (one decimal, scientific), `0` for none. */
export function formatError(x: number): string {
  return x === 0 ? '0' : scientific(x, 1);
}

/** The check result in words: "printed off by 4.3e−1, corrected off by 1.7e−4 (the paper's own approximation)". */
export function describeCheck(
  check: ErratumCheck,
  strings: PartMessages['errataPanel'] = enParts.errataPanel,
): string {
  const text = strings.result
    .replace('{printed}', formatError(check.printedError))
    .replace('{corrected}', formatError(check.correctedError));
  return text + (check.correctedError < ROUNDING ? strings.exact : strings.approximate);
}

function renderErratum(
  doc: Document,
  erratum: Erratum,
  S: PartMessages['errataPanel'],
): HTMLElement {
  const li = el(doc, 'li', `ks-erratum ks-erratum--${erratum.kind}`);
  li.id = `erratum-${erratum.id}`;
  li.dataset.testid = `erratum-${erratum.id}`;
  const head = el(doc, 'p', 'ks-erratum-head');
  head.append(
    el(doc, 'span', 'ks-erratum-where', S.where(erratum)),
    ' ',
    el(doc, 'span', `ks-erratum-kind ks-erratum-kind--${erratum.kind}`, S.kind[erratum.kind]),
  );
  if (erratum.severity === 'minor')
    head.append(' ', el(doc, 'span', 'ks-erratum-kind ks-erratum-kind--minor', S.minor));
  const forms = el(doc, 'dl', 'ks-erratum-forms');
  for (const [label, tex, cls] of [
    [S.printed, S.printedTex(erratum), 'ks-erratum-printed'],
    [S.corrected, S.correctedTex(erratum), 'ks-erratum-corrected'],
  ] as const) {
    const dd = el(doc, 'dd', `ks-math ${cls}`);
    // A long formula scrolls sideways on a phone (panels.css): a keyboard reaches the scroll too.
    dd.tabIndex = 0;
    dd.append(mathNode(tex, { doc }));
    forms.append(el(doc, 'dt', cls, label), dd);
  }
  const check = el(doc, 'p', 'ks-erratum-check ks-erratum-check--pending', S.pending);
  li.append(head, forms, el(doc, 'p', 'ks-erratum-note', S.note(erratum)), check);
  return li;
}

function showCheck(li: HTMLElement, erratum: Erratum, S: PartMessages['errataPanel']): void {
  const out = li.querySelector<HTMLElement>('.ks-erratum-check')!;
  out.classList.remove('ks-erratum-check--pending');
  try {
    const result = erratum.check();
    out.textContent = S.checkLine(S.measure(erratum, result.measure), describeCheck(result, S));
    li.dataset.printedError = String(result.printedError);
    li.dataset.correctedError = String(result.correctedError);
  } catch (error) {
    // One broken check should not hide the others' results.
    out.textContent = S.failed.replace('{message}', String(error));
    out.classList.add('ks-erratum-check--failed');
  }
}

/** Builds the errata panel in `container`: every erratum with its printed and corrected form, worded by `strings`. */
export function createErrataPanel(
  container: Element,
  strings: PartMessages['errataPanel'] = enParts.errataPanel,
): ErrataPanel {
  const doc = container.ownerDocument;
  const element = el(doc, 'section', 'ks-panel ks-errata');
  element.dataset.testid = 'errata-panel';
  const list = el(doc, 'ol', 'ks-errata-list');
  const items = errata.map((erratum) => [renderErratum(doc, erratum, strings), erratum] as const);
  for (const [li] of items) list.append(li);
  // The list starts collapsed (on a phone it is 4,300 px long): the heading and the intro say
  // what it is, one click opens it; print and a link to an erratum open it.
  const more = el(doc, 'details', 'ks-errata-more');
  more.dataset.testid = 'errata-more';
  more.append(el(doc, 'summary', 'ks-errata-summary', strings.show(items.length)), list);
  element.append(
    el(doc, 'h2', 'ks-panel-heading', strings.heading),
    el(doc, 'p', 'ks-errata-intro', strings.intro),
    more,
  );
  container.append(element);

  let done = false;
  const view = doc.defaultView;
  // Print media without a beforeprint event (a headless PDF, print emulation, some print previews)
  // switches this query, synchronously before the layout that is printed.
  const print = view?.matchMedia?.('print') ?? null;
  const onPrint = () => {
    if (print?.matches) runChecks();
  };
  const stopWaiting = () => {
    observer?.disconnect();
    view?.removeEventListener('beforeprint', runChecks);
    print?.removeEventListener('change', onPrint);
  };
  // Paper shows every erratum: the list opens for a print (and stays open after it).
  const openForPrint = () => {
    more.open = true;
  };
  const onPrintOpen = () => {
    if (print?.matches) openForPrint();
  };
  view?.addEventListener('beforeprint', openForPrint);
  print?.addEventListener('change', onPrintOpen);
  onPrintOpen();
  const runChecks = () => {
    if (done) return;
    done = true;
    stopWaiting();
    for (const [li, erratum] of items) showCheck(li, erratum, strings);
  };
  // The checks take ~100 ms together, so they wait until the panel scrolls into view or the page
  // is printed (beforeprint, or the print media query); without IntersectionObserver they run at once.
  const observer = view?.IntersectionObserver
    ? new view.IntersectionObserver((entries) => {
        if (entries.some((entry) => entry.isIntersecting)) runChecks();
      })
    : null;
  if (observer && !print?.matches) {
    observer.observe(element);
    view?.addEventListener('beforeprint', runChecks);
    print?.addEventListener('change', onPrint);
  } else runChecks();
  return {
    element,
    runChecks,
    destroy() {
      stopWaiting();
      view?.removeEventListener('beforeprint', openForPrint);
      print?.removeEventListener('change', onPrintOpen);
      element.remove();
    },
  };
}
