import type { TeachMessages } from '../../i18n/index.ts';
import { MAGNIFY_FACTORS, type MagnifyFactor } from '../../model/magnify.ts';
import { uniqueId } from '../../view/marks.ts';

/** The magnifier's radio group and the sentence under it. */
export interface MagnifySwitch {
  element: HTMLElement;
  /** Shows factor m as chosen (a lesson step), without calling onChange. */
  show(m: MagnifyFactor): void;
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
): MagnifySwitch {
  const element = doc.createElement('div');
  element.className = 'ks-magnify';
  const set = doc.createElement('fieldset');
  set.className = 'ks-magnify-switch';
  set.setAttribute('data-testid', 'magnify');
  const legend = doc.createElement('legend');
  legend.textContent = strings.magnify;
  set.append(legend);
  const name = uniqueId('ks-magnify');
  const note = doc.createElement('p');
  note.className = 'ks-magnify-note';
  note.setAttribute('aria-live', 'polite');
  note.setAttribute('data-testid', 'magnify-note');
  const inputs = MAGNIFY_FACTORS.map((m) => {
    const label = doc.createElement('label');
    const input = doc.createElement('input');
    input.type = 'radio';
    input.name = name;
    input.value = String(m);
    input.setAttribute('data-testid', `magnify-${m}`);
    input.addEventListener('change', () => {
      if (!input.checked) return;
      show(m);
      onChange(m);
    });
    label.append(input, doc.createTextNode(strings.factor(m)));
    set.append(label);
    return input;
  });
  const show = (m: MagnifyFactor) => {
    inputs.forEach((input, j) => {
      input.checked = MAGNIFY_FACTORS[j] === m;
    });
    note.textContent = strings.note(m);
  };
  show(factor);
  element.append(set, note);
  return { element, show };
}
