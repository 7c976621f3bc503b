import { work } from './work.ts';

/**
 * A d3-path context that writes exactly the string d3-shape's own `line()` writes (3 decimals,
 * d3-shape's default `line.digits`), into a byte buffer instead of string appends: d3-path's
 * template appends format each coordinate as a double and cost ~200 ms for a 100,000-knot curve;
 * this writes the same characters in about an eighth of that (`npm run bench:paths`). d3-shape
 * still computes every point (`line().context(writer)`); only the writing is ours. Tested
 * character for character against d3's own output.
 */
export class PathWriter {
  private buf: Uint8Array;
  private length = 0;
  /** Whether a subpath is open: d3-path writes Z only then. */
  private open = false;

  constructor(capacity = 1024) {
    this.buf = new Uint8Array(capacity);
  }

  /** This writer as the context d3-shape's types ask for (it calls moveTo, lineTo, bezierCurveTo, closePath). */
  context(): CanvasRenderingContext2D {
    return this as unknown as CanvasRenderingContext2D;
  }

  /** The path data written so far. */
  toString(): string {
    return DECODER.decode(this.buf.subarray(0, this.length));
  }

  moveTo(x: number, y: number): void {
    this.command(77, x, y); // M
    this.open = true;
  }

  lineTo(x: number, y: number): void {
    this.command(76, x, y); // L
    this.open = true;
  }

  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void {
    work.points++;
    this.reserve(6 * MAX_NUMBER + 6);
    this.buf[this.length++] = 67; // C
    this.number(x1);
    this.buf[this.length++] = 44;
    this.number(y1);
    this.buf[this.length++] = 44;
    this.number(x2);
    this.buf[this.length++] = 44;
    this.number(y2);
    this.buf[this.length++] = 44;
    this.number(x);
    this.buf[this.length++] = 44;
    this.number(y);
    this.open = true;
  }

  closePath(): void {
    if (!this.open) return;
    this.reserve(1);
    this.buf[this.length++] = 90; // Z
  }

  /** Appends raw path text (ASCII), e.g. a mark's relative commands. */
  raw(text: string): void {
    this.reserve(text.length);
    for (let i = 0; i < text.length; i++) this.buf[this.length++] = text.charCodeAt(i);
  }

  /** Appends a command letter and one point, `Lx,y`. */
  command(letter: number, x: number, y: number): void {
    work.points++;
    this.reserve(2 * MAX_NUMBER + 2);
    this.buf[this.length++] = letter;
    this.number(x);
    this.buf[this.length++] = 44;
    this.number(y);
  }

  private reserve(extra: number): void {
    if (this.length + extra <= this.buf.length) return;
    let size = this.buf.length * 2;
    while (size < this.length + extra) size *= 2;
    const next = new Uint8Array(size);
    next.set(this.buf.subarray(0, this.length));
    this.buf = next;
  }

  /** Writes `Math.round(v * 1000) / 1000` as JavaScript prints it (d3-path's `appendRound(3)`). */
  number(v: number): void {
    let t = Math.round(v * 1000);
    if (!(t > -LARGE && t < LARGE)) {
      // Huge, or not a number: JavaScript's own printing (exponents, NaN), as d3-path does.
      this.raw(String(t / 1000));
      // Longer than MAX_NUMBER: keep the room the rest of the command reserved.
      this.reserve(6 * MAX_NUMBER + 6);
      return;
    }
    const b = this.buf;
    if (t < 0) {
      b[this.length++] = 45; // -
      t = -t;
    }
    const frac = t % 1000;
    let int = (t - frac) / 1000;
    const start = this.length;
    do {
      b[this.length++] = 48 + (int % 10);
      int = Math.floor(int / 10);
    } while (int > 0);
    for (let i = start, j = this.length - 1; i < j; i++, j--) {
      const c = b[i]!;
      b[i] = b[j]!;
      b[j] = c;
    }
    if (frac === 0) return;
    b[this.length++] = 46; // .
    const d1 = Math.floor(frac / 100);
    const d2 = Math.floor(frac / 10) % 10;
    const d3 = frac % 10;
    b[this.length++] = 48 + d1;
    if (d2 === 0 && d3 === 0) return;
    b[this.length++] = 48 + d2;
    if (d3 !== 0) b[this.length++] = 48 + d3;
  }
}

const DECODER = new TextDecoder('latin1');
/** Below this many thousandths a coordinate has at most 15 significant digits, so the digits
 * written are exactly the ones JavaScript prints for t / 1000 (above it, String() is used). */
const LARGE = 1e15;
/** The most characters `number` writes in its fast branch: sign, 12 integer digits, point, 3. */
const MAX_NUMBER = 17;
