import { en, type Messages } from '../../i18n/index.ts';

/** The class on the widget's root in presentation mode (app.css sizes everything from it). */
export const PRESENT_CLASS = 'ks-present';

/**
 * The presentation-mode switch: a toggle button (aria-pressed) at the end of the toolbar's view
 * group. It only reports clicks; the widget decides and calls `set`.
 */
export class PresentButton {
  private readonly button: HTMLButtonElement;

  constructor(
    parent: HTMLElement,
    onToggle: () => void,
    private readonly strings: Messages['present'] = en.present,
  ) {
    const b = parent.ownerDocument.createElement('button');
    b.type = 'button';
    b.className = 'ks-present-button';
    b.dataset.testid = 'present';
    b.addEventListener('click', onToggle);
    parent.append(b);
    this.button = b;
    this.set(false);
  }

  /** Shows whether presentation mode is on. */
  set(on: boolean): void {
    this.button.setAttribute('aria-pressed', String(on));
    // A toggle keeps its name (aria-pressed says the state); the tooltip says how to leave.
    this.button.textContent = this.strings.button;
    this.button.title = on ? this.strings.exit : this.strings.help;
  }

  /** Removes the button. */
  destroy(): void {
    this.button.remove();
  }
}
