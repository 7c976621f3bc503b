import { sentenceGap } from '../../i18n/lang.ts';
import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import { type Finding, findings } from '../../model/findings.ts';
import { FORMULAS } from '../../model/formulas.ts';
import type { Curve, End } from '../../spline/index.ts';
import { fixed, scientific, significant } from '../format.ts';
import { mathNode } from '../math.ts';

/** The findings panel: call `update` whenever the curve, n or the moved knot changes. */
export interface FindingsPanel {
  /** The panel's root element, inside the container. */
  readonly element: HTMLElement;
  /** Shows the findings for moving knot k (paper indexing), or the prompt when k is null. */
  /**
   * `control`: control mode's words about the move of Q_k, shown first; the paper's
   * findings below are then those of the knot move of P_k it is compared with.
   */
  /**
   * `end`: the open curve's end condition; the paper's findings are for its own ends, so under
   * another the panel says so instead of numbers that would not be this figure's.
   */
  /**
   * `restated`: beyond the paper's uniform cubic (issue 27), the findings restated at the curve's
   * degree and spacing (degreeFindings.ts), shown under their own heading instead of the paper's.
   */
  update(
    curve: Curve,
    n: number,
    k: number | null,
    control?: string | null,
    end?: End,
    restated?: Restated | null,
  ): void;
  /** Removes the panel. */
  destroy(): void;
}

/** The findings at another degree or spacing, with the heading that says so. */
export interface Restated {
  heading: string;
  findings: readonly Finding[];
}

/** A number for people: 4 significant digits, scientific below 0.001 and from 10⁴. */
export function formatNumber(x: number): string {
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a < 1e-3 || a >= 1e4 ? scientific(x, 2) : significant(x, 4);
}

// `{name}` is a number; `_{…}` a subscript that may hold `{name}`s (see findings.ts enParts.findingsPanel).
const TOKEN = /_\{((?:[^{}]|\{\w+\})*)\}|\{(\w+)\}/g;

/** The centre finding's multipliers, shown to 7 significant digits. */
const PRECISE = new Set(['mk', 'printed', 'limit', 'sqrt3']);

/** How the panel shows placeholder `name` of a finding: the exact text of its number span. */
export function valueText(
  finding: Finding,
  name: string,
  S: PartMessages['findingsPanel'] = enParts.findingsPanel,
): string {
  if (name in finding.indices) return String(finding.indices[name]);
  const v = finding.values[name];
  if (v === undefined) throw new Error(`finding ${finding.id}: no number for {${name}}`);
  // A number stated with the decimals of its source (the paper's "≈ 1.73"), not more.
  const decimals = finding.decimals[name];
  if (typeof v === 'number' && decimals !== undefined) return fixed(v, decimals);
  // The end cases differ from the print in the 4th decimal (90/71 = 1.267606 against 3 − √3 =
  // 1.267949): four significant digits would show them equal, hiding the very point.
  if (typeof v === 'number' && finding.id === 'centre' && PRECISE.has(name))
    return significant(v, 7);
  if (typeof v === 'number') return formatNumber(v);
  return v.length ? v.map(formatNumber).join(S.listSeparator) : S.emptyList;
}

/** Appends a filled-in sentence template to `parent`: text, number spans and subscripts. */
function fill(
  parent: Element,
  template: string,
  finding: Finding,
  S: PartMessages['findingsPanel'],
): void {
  const doc = parent.ownerDocument;
  let last = 0;
  for (const match of template.matchAll(TOKEN)) {
    parent.append(template.slice(last, match.index));
    last = match.index + match[0].length;
    if (match[2] !== undefined) {
      const span = doc.createElement('span');
      span.className = 'ks-value';
      span.textContent = valueText(finding, match[2], S);
      parent.append(span);
    } else {
      const sub = doc.createElement('sub');
      sub.textContent = match[1]!.replace(/\{(\w+)\}/g, (_, name: string) =>
        valueText(finding, name, S),
      );
      parent.append(sub);
    }
  }
  parent.append(template.slice(last));
}

/** A full-precision attribute value: lists joined by commas. */
function raw(v: number | readonly number[]): string {
  return typeof v === 'number' ? String(v) : v.join(',');
}

/** `belowLeft` → `below-left`, for data attribute names. */
function kebab(name: string): string {
  return name.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);
}

function renderItem(li: HTMLElement, finding: Finding, S: PartMessages['findingsPanel']): void {
  const doc = li.ownerDocument;
  li.className = finding.applies ? 'ks-finding' : 'ks-finding ks-finding--na';
  // Test hooks: data-value is the main number, data-value-<name> every number, data-<flag> yes/no.
  for (const attr of li.getAttributeNames()) {
    if (attr.startsWith('data-') && attr !== 'data-testid') li.removeAttribute(attr);
  }
  const main = finding.main.map((name) => finding.values[name]!).find((v) => raw(v) !== '');
  if (main !== undefined) li.dataset.value = String(typeof main === 'number' ? main : main[0]);
  for (const [name, v] of Object.entries(finding.values)) {
    li.setAttribute(`data-value-${kebab(name)}`, raw(v));
  }
  for (const [name, on] of Object.entries(finding.flags))
    li.setAttribute(`data-${kebab(name)}`, String(on));

  const text = doc.createElement('p');
  text.className = 'ks-finding-text';
  for (const sentence of finding.sentences) {
    if (text.childNodes.length) text.append(sentenceGap(text.textContent ?? ''));
    fill(text, sentence, finding, S);
  }
  if (finding.erratum) {
    const a = doc.createElement('a');
    a.className = 'ks-erratum-link';
    a.href = `#erratum-${finding.erratum}`;
    a.textContent = S.erratumLink;
    // The page's URL hash holds the figure's state, and a shadow root's errata are out of reach of
    // a document fragment: so the link scrolls to the erratum itself and leaves the hash alone.
    a.addEventListener('click', (event) => {
      const root = a.getRootNode() as Document | ShadowRoot;
      const target = root.getElementById?.(`erratum-${finding.erratum}`);
      if (!target) return;
      event.preventDefault();
      // The errata's list starts collapsed: the link opens it.
      const list = target.closest('details');
      if (list) list.open = true;
      target.tabIndex = -1;
      target.scrollIntoView?.({ block: 'start' });
      target.focus({ preventScroll: true });
    });
    text.append(sentenceGap(text.textContent ?? ''), a);
  }
  // Formulas change only with the kind of case (end or interior knot), not on every drag step.
  const key = finding.formulas.join(' ');
  let formulas = li.querySelector<HTMLElement>(':scope > .ks-finding-formulas');
  if (!formulas || formulas.dataset.formulas !== key) {
    formulas?.remove();
    formulas = doc.createElement('div');
    formulas.className = 'ks-finding-formulas';
    formulas.dataset.formulas = key;
    for (const name of finding.formulas) {
      const span = doc.createElement('span');
      span.className = 'ks-math';
      span.append(mathNode(FORMULAS[name], { doc }));
      formulas.append(span);
    }
  }
  li.querySelector(':scope > .ks-finding-text')?.remove();
  li.prepend(text);
  li.append(formulas);
}

/**
 * Builds the findings panel in `container` (its four findings as a list, or a prompt), worded by
 * `strings` and the findings' sentence templates `sentences` (English by default).
 */
export function createFindingsPanel(
  container: Element,
  strings: PartMessages['findingsPanel'] = enParts.findingsPanel,
  sentences: PartMessages['findings'] = enParts.findings,
): FindingsPanel {
  const doc = container.ownerDocument;
  const element = doc.createElement('section');
  element.className = 'ks-panel ks-findings';
  element.dataset.testid = 'findings-panel';
  const heading = doc.createElement('h2');
  heading.className = 'ks-panel-heading';
  heading.textContent = strings.heading;
  const prompt = doc.createElement('p');
  prompt.className = 'ks-findings-prompt';
  prompt.textContent = strings.prompt;
  const list = doc.createElement('ol');
  list.className = 'ks-findings-list';
  element.append(heading, prompt, list);
  container.append(element);

  const items = new Map<string, HTMLElement>();
  return {
    element,
    destroy: () => element.remove(),
    update(curve, n, k, control = null, end = 'paper', restated = null) {
      const title = restated?.heading ?? strings.heading;
      if (heading.textContent !== title) heading.textContent = title;
      // The items shown are the paper's four or the restated ones: the others go.
      const shown = (found: readonly Finding[]) => {
        const ids = new Set<string>(found.map((f) => f.id));
        for (const [id, li] of items)
          if (id !== 'control' && !ids.has(id)) {
            li.remove();
            items.delete(id);
          }
        for (const finding of found) {
          let li = items.get(finding.id);
          if (!li) {
            li = doc.createElement('li');
            li.dataset.testid = `finding-${finding.id}`;
            items.set(finding.id, li);
            list.append(li);
          }
          renderItem(li, finding, strings);
        }
      };
      if (restated) {
        prompt.textContent = strings.prompt;
        prompt.hidden = k !== null;
        list.hidden = k === null;
        items.get('control')?.remove();
        items.delete('control');
        if (k !== null) shown(restated.findings);
        return;
      }
      const other = curve === 'open' && end !== 'paper';
      prompt.textContent = other ? strings.otherEnd : strings.prompt;
      prompt.hidden = k !== null && !other;
      list.hidden = k === null || other;
      if (other) return;
      let first = items.get('control');
      if (control !== null && k !== null) {
        if (!first) {
          first = doc.createElement('li');
          first.dataset.testid = 'finding-control';
          items.set('control', first);
        }
        list.prepend(first);
        first.textContent = control;
      } else first?.remove();
      if (k === null) return;
      shown(findings(curve, n, k, sentences));
    },
  };
}
