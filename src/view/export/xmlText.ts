// XML 1.0 (§2.2, production [2] Char) allows #x9, #xA, #xD, #x20–#xD7FF, #xE000–#xFFFD and
// #x10000–#x10FFFF; a document with any other code point is not well-formed, so an SVG file with
// one does not open (a browser shows a parse error, and cannot draw it as an image for Save PNG).
// In a JavaScript string those others are the C0 controls but tab, line feed and carriage
// return, U+FFFE, U+FFFF, and a surrogate without its pair.

/** The index of the first code unit of `text` from `from` on that XML 1.0 forbids, or -1. */
function forbiddenIndex(text: string, from = 0): number {
  for (let i = from; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x20) {
      if (c !== 0x9 && c !== 0xa && c !== 0xd) return i;
    } else if (c >= 0xd800 && c <= 0xdbff) {
      // A high surrogate is allowed with its low one (a code point from U+10000 on).
      const next = text.charCodeAt(i + 1);
      if (next >= 0xdc00 && next <= 0xdfff) i++;
      else return i;
    } else if ((c >= 0xdc00 && c <= 0xdfff) || c === 0xfffe || c === 0xffff) return i;
  }
  return -1;
}

/** The first code point of `text` that XML 1.0 forbids, as "U+0001", or null when there is none. */
export function xmlForbidden(text: string): string | null {
  const i = forbiddenIndex(text);
  if (i < 0) return null;
  return `U+${text.charCodeAt(i).toString(16).toUpperCase().padStart(4, '0')}`;
}

/** `text` without the code points XML 1.0 forbids, the rest as it was. */
export function dropXmlForbidden(text: string): string {
  let i = forbiddenIndex(text);
  if (i < 0) return text;
  let out = '';
  let from = 0;
  while (i >= 0) {
    out += text.slice(from, i);
    from = i + 1;
    i = forbiddenIndex(text, from);
  }
  return out + text.slice(from);
}
