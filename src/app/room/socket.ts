import type { ClientMessage, ServerMessage } from '../../formats/classroom.ts';

/** What a room socket tells its owner. */
export interface RoomSocketHandlers {
  /** Connected (again): the owner joins the room now. */
  open(): void;
  message(m: ServerMessage): void;
  /** The connection dropped; it is tried again by itself. */
  down(): void;
}

/** The longest wait between two tries (ms), before the jitter. */
export const MAX_BACKOFF = 5000;
/** The first wait (ms). */
export const FIRST_BACKOFF = 300;

/**
 * The wait before try `n` (0 first): doubling from FIRST_BACKOFF up to MAX_BACKOFF, times a jitter
 * in [0.5, 1.5) so that a class whose server restarts does not come back in one burst.
 */
export function backoff(n: number, random: () => number): number {
  return Math.min(MAX_BACKOFF, FIRST_BACKOFF * 2 ** n) * (0.5 + random());
}

/**
 * The page's one WebSocket to the classroom server (`/ws` on the page's own host), reconnecting
 * by itself after a drop or a server restart (backoff with jitter), and at once when the browser
 * says it is online again.
 */
export class RoomSocket {
  private ws: WebSocket | null = null;
  private tries = 0;
  private timer: number | null = null;
  private closed = false;
  private readonly online = () => {
    if (!this.ws && this.timer !== null) {
      this.win.clearTimeout(this.timer);
      this.timer = null;
      this.connect();
    }
  };

  constructor(
    private readonly win: Window,
    private readonly handlers: RoomSocketHandlers,
  ) {
    win.addEventListener('online', this.online);
    this.connect();
  }

  /** Whether frames can go now. */
  get up(): boolean {
    return this.ws?.readyState === WebSocket.OPEN;
  }

  /** Sends a frame; false when not connected (the owner keeps it for the rejoin). */
  send(m: ClientMessage): boolean {
    if (!this.ws || this.ws.readyState !== WebSocket.OPEN) return false;
    this.ws.send(JSON.stringify(m));
    return true;
  }

  close(): void {
    this.closed = true;
    this.win.removeEventListener('online', this.online);
    if (this.timer !== null) this.win.clearTimeout(this.timer);
    this.ws?.close();
    this.ws = null;
  }

  private connect(): void {
    if (this.closed) return;
    const loc = this.win.location;
    const url = `${loc.protocol === 'https:' ? 'wss' : 'ws'}://${loc.host}/ws`;
    let ws: WebSocket;
    try {
      ws = new (this.win as Window & typeof globalThis).WebSocket(url);
    } catch {
      this.retry();
      return;
    }
    this.ws = ws;
    ws.addEventListener('open', () => {
      this.tries = 0;
      this.handlers.open();
    });
    ws.addEventListener('message', (e) => {
      let m: ServerMessage;
      try {
        m = JSON.parse(String(e.data));
      } catch {
        return;
      }
      this.handlers.message(m);
    });
    ws.addEventListener('close', () => {
      if (this.ws !== ws) return;
      this.ws = null;
      if (this.closed) return;
      this.handlers.down();
      this.retry();
    });
  }

  private retry(): void {
    if (this.closed) return;
    const wait = backoff(this.tries++, Math.random);
    this.timer = this.win.setTimeout(() => {
      this.timer = null;
      this.connect();
    }, wait);
  }
}
