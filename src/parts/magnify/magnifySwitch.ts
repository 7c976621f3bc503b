import type { TeachMessages } from '../../i18n/index.ts';
import { MAGNIFY_FACTORS, type MagnifyFactor } from '../../model/magnify.ts';
import { uniqueId } from '../../view/marks.ts';

/** The magnifier's radio group and the sentence under it. */
export interface MagnifySwitch {
  element: HTMLElement;
  /** Shows factor m as chosen (a lesson step), without calling onChange. */
  show(m: MagnifyFactor): void;
  /** The factor shown first: `factor`, or one the person chose on the drawn switch before. */
  factor: MagnifyFactor;
}

/**
 * "Magnify the change ×1 / ×10 / ×100": a fieldset of real radio buttons (arrow keys move
 * between them, as in every radio group), in `doc`, and a live sentence that says what the
 * figure shows at the factor chosen. `onChange` hears the person's choice.
 */
export function magnifySwitch(
  doc: Document,
  strings: TeachMessages['decay'],
  factor: MagnifyFactor,
  onChange: (factor: MagnifyFactor) => void,
  /** The switch the toolbar drew on the figure's bar (controls.ts): wired, not drawn again. */
  drawn: HTMLFieldSetElement | null = null,
): MagnifySwitch {
  const element = doc.createElement('div');
  element.className = 'ks-magnify';
  const note = doc.createElement('p');
  note.className = 'ks-magnify-note';
  note.setAttribute('aria-live', 'polite');
  note.setAttribute('data-testid', 'magnify-note');
  let inputs: HTMLInputElement[];
  if (drawn) inputs = [...drawn.querySelectorAll('input')];
  else {
    const set = doc.createElement('fieldset');
    set.className = 'ks-magnify-switch';
    set.setAttribute('data-testid', 'magnify');
    const legend = doc.createElement('legend');
    legend.textContent = strings.magnify;
    set.append(legend);
    const name = uniqueId('ks-magnify');
    inputs = MAGNIFY_FACTORS.map((m) => {
      const label = doc.createElement('label');
      const input = doc.createElement('input');
      input.type = 'radio';
      input.name = name;
      input.value = String(m);
      input.setAttribute('data-testid', `magnify-${m}`);
      label.append(input, doc.createTextNode(strings.factor(m)));
      set.append(label);
      return input;
    });
    element.append(set);
  }
  inputs.forEach((input, j) => {
    const m = MAGNIFY_FACTORS[j]!;
    input.addEventListener('change', () => {
      if (!input.checked) return;
      show(m);
      onChange(m);
    });
  });
  const show = (m: MagnifyFactor) => {
    inputs.forEach((input, j) => {
      input.checked = MAGNIFY_FACTORS[j] === m;
    });
    note.textContent = strings.note(m);
  };
  // A choice made on the drawn switch before its part came (a quick tap) is the one kept.
  const early = drawn ? MAGNIFY_FACTORS[inputs.findIndex((i) => i.checked)] : undefined;
  const first = early !== undefined && early !== 1 ? early : factor;
  show(first);
  element.append(note);
  return { element, show, factor: first };
}
