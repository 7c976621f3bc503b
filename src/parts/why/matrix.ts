import { subscript } from '../../i18n/en.ts';
import { eliminationStage, type WhyNumbers } from '../../model/why.ts';
import { fixed } from '../../view/format.ts';
import type { WhyKit } from './kit.ts';

/** Milliseconds between two elimination steps while playing. */
const PLAY_MS = 900;

/** The pivot a′ᵢᵢ as text, with a comma once i has two digits (a′₃₃, a′₁₀,₁₀). */
export function pivotName(i: number): string {
  const d = subscript(i);
  return `a′${d}${i >= 10 ? ',' : ''}${d}`;
}

/**
 * Step 2's forward elimination on the matrix, one stage at a time (back, on, play/pause). The stage
 * lives here, not in the table, so that it survives renders of one n and k.
 */
export class WhyMatrix {
  private stage = 0;
  private stageKey = '';
  private timer: number | null = null;
  /**
   * Redraws the elimination's current stage on the table now on the page (set by each draw(); a
   * no-op before). The play timer calls this, not a closure of the table it started on, so that a
   * render while playing (which builds a new table) does not leave it stepping a detached one.
   */
  private redrawStage: () => void = () => {};
  /** The last stage of the table now on the page (n − 2). */
  private last = 0;

  constructor(
    private readonly kit: WhyKit,
    private readonly reducedMotion: () => boolean,
  ) {}

  /** Starts over at stage 0 when the curve's n or k changed since the last render. */
  follow(w: WhyNumbers): void {
    const key = `${w.n}:${w.elimination?.k}`;
    if (key !== this.stageKey) {
      this.stageKey = key;
      this.stage = 0;
      this.stop();
    }
  }

  /** The elimination on the matrix, with its controls, appended to `box`. */
  draw(box: Element, n: number, k: number): void {
    const kit = this.kit;
    const s = kit.s;
    const last = n - 2;
    const wrap = kit.add(box, 'div', 'ks-why-elim');
    const controls = kit.add(wrap, 'div', 'ks-why-elim-controls');
    const back = kit.add(controls, 'button', 'ks-why-stage-back', `◀ ${s.stepBack}`);
    const on = kit.add(controls, 'button', 'ks-why-stage-on', `${s.stepOn} ▶`);
    back.type = on.type = 'button';
    back.setAttribute('data-testid', 'why-stage-back');
    on.setAttribute('data-testid', 'why-stage-on');
    let play: HTMLButtonElement | null = null;
    if (this.reducedMotion()) kit.add(controls, 'p', 'ks-why-note', s.reduced);
    else {
      play = kit.add(controls, 'button', 'ks-why-play', s.play);
      play.type = 'button';
      play.setAttribute('data-testid', 'why-play');
      play.setAttribute('aria-pressed', 'false');
    }
    const label = kit.add(wrap, 'p', 'ks-why-stage');
    label.setAttribute('aria-live', 'polite');
    label.setAttribute('data-testid', 'why-stage');
    const scroller = kit.add(wrap, 'div', 'ks-why-matrix-box');
    scroller.tabIndex = 0;
    const caption = s.matrixCaption(n, k);
    scroller.setAttribute('role', 'region');
    scroller.setAttribute('aria-label', caption);
    const t = kit.add(scroller, 'table', 'ks-why-matrix');
    kit.add(t, 'caption', undefined, caption);
    const size = n - 1;
    const hr = kit.add(kit.add(t, 'thead'), 'tr');
    kit.add(hr, 'td');
    for (let c = 1; c <= size; c++)
      kit.add(hr, 'th', undefined, `Q${subscript(c)}`).setAttribute('scope', 'col');
    kit.add(hr, 'th', 'ks-why-rhs', '6ΔP').setAttribute('scope', 'col');
    const body = kit.add(t, 'tbody');
    const cells: HTMLElement[][] = [];
    const rows: HTMLElement[] = [];
    for (let r = 0; r < size; r++) {
      const tr = kit.add(body, 'tr');
      tr.setAttribute('data-testid', `why-row-${r + 1}`);
      kit.add(tr, 'th', undefined, String(r + 1)).setAttribute('scope', 'row');
      rows.push(tr);
      cells.push(
        Array.from({ length: size + 1 }, (_, c) =>
          kit.add(tr, 'td', c === size ? 'ks-why-rhs' : undefined),
        ),
      );
    }
    const draw = () => {
      const m = eliminationStage(n, k, this.stage);
      m.forEach((row, r) => {
        row.forEach((v, c) => {
          const cell = cells[r]![c]!;
          cell.textContent = v === 0 ? '0' : Number.isInteger(v) ? String(v) : fixed(v, 4);
          cell.classList.toggle('ks-why-zero', v === 0);
          cell.classList.toggle('ks-why-diag', c === r && r < this.stage + 1);
          if (c === r) cell.setAttribute('data-value', String(v));
        });
      });
      rows.forEach((tr, r) => {
        tr.classList.toggle('ks-why-pivot-row', this.stage > 0 && r === this.stage - 1);
        tr.classList.toggle('ks-why-target-row', this.stage > 0 && r === this.stage);
      });
      label.textContent = s.stage(this.stage, last, pivotName(this.stage));
      label.setAttribute('data-value', String(this.stage));
      back.disabled = this.stage === 0;
      on.disabled = this.stage === last;
      if (play) {
        const playing = this.timer !== null;
        play.textContent = playing ? s.pause : s.play;
        play.setAttribute('aria-pressed', String(playing));
      }
    };
    back.addEventListener('click', () => {
      this.stop();
      this.stage = Math.max(0, this.stage - 1);
      draw();
    });
    on.addEventListener('click', () => {
      this.stop();
      this.stage = Math.min(last, this.stage + 1);
      draw();
    });
    play?.addEventListener('click', () => {
      if (this.timer !== null) {
        this.stop();
        return draw();
      }
      if (this.stage === last) this.stage = 0;
      const win = kit.doc.defaultView!;
      this.timer = win.setInterval(() => this.tick(), PLAY_MS);
      draw();
    });
    this.redrawStage = draw;
    this.last = last;
    draw();
  }

  /** One step of the animation, on the current table. */
  private tick(): void {
    if (this.stage >= this.last || this.reducedMotion()) this.stop();
    else this.stage += 1;
    if (this.stage >= this.last) this.stop();
    this.redrawStage();
  }

  /** Stops playing (if it was) and shows the play button again. */
  stop(): void {
    if (this.timer === null) return;
    this.kit.doc.defaultView?.clearInterval(this.timer);
    this.timer = null;
    this.redrawStage();
  }
}
