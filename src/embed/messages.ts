/**
 * The postMessage protocol of embed.html, read from untrusted data: what the embedding page asks
 * for, or one sentence on what is wrong with its message. Messages of other protocols (anything
 * but an object whose `type` starts with "knotshift:") are not ours and are ignored (null): a
 * host page's other scripts may post to every frame.
 */
export type FrameRequest = { set: unknown } | { error: string } | null;

/** The message types embed.html accepts. */
export const ACCEPTED = ['knotshift:set'] as const;

/** Reads one message from the parent page. */
export function readMessage(data: unknown): FrameRequest {
  if (typeof data !== 'object' || data === null || !Object.hasOwn(data, 'type')) return null;
  const { type } = data as { type?: unknown };
  if (typeof type !== 'string' || !type.startsWith('knotshift:')) return null;
  if (!(ACCEPTED as readonly string[]).includes(type)) {
    const shown = type.length > 40 ? `${type.slice(0, 40)}…` : type;
    return { error: `Unknown message type "${shown}" (accepted: ${ACCEPTED.join(', ')}).` };
  }
  if (!Object.hasOwn(data, 'state'))
    return { error: 'A knotshift:set message needs a state: {type: "knotshift:set", state}.' };
  return { set: (data as { state: unknown }).state };
}

/**
 * Whether embed.html posts a new height: when it grows, or shrinks by more than 1 px. A 1 px shrink is
 * ignored: a host that sizes the frame to the height can toggle the frame's scrollbar, which
 * changes the width and so the rounded height by 1 px, and back (Firefox posted 689/690 some 50
 * times a second forever; issue 15, defect 4). Keeping the larger height still fits the content.
 * embed.css's scrollbar-gutter: stable keeps the width from changing in the first place.
 */
export function shouldPostHeight(height: number, last: number): boolean {
  return last < 0 || height > last || height < last - 1;
}
