import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import { windowOf } from '../dom.ts';

/** The scale of the exported PNG: twice the figure's size, sharp on dense screens and slides. */
export const PNG_SCALE = 2;

/** How long a failed image waits for the CSP's violation event before blaming the SVG. */
const VIOLATION_WAIT_MS = 50;

/** The width and height (px) of an SVG document's root element, from its attributes. */
export function svgSize(
  svgText: string,
  strings: PartMessages['exportPng'] = enParts.exportPng,
): { width: number; height: number } {
  const tag = /<svg\b[^>]*>/.exec(svgText)?.[0] ?? '';
  const read = (name: string) => Number(new RegExp(`\\s${name}="([\\d.]+)`).exec(tag)?.[1]);
  const width = read('width');
  const height = read('height');
  if (!(width > 0 && height > 0)) throw new Error(strings.noSize);
  return { width, height };
}

/**
 * Rasterises a standalone SVG (exportSvg's) to a PNG Blob at `scale` times its size; a failure's
 * message is one of `strings`, in the widget's language.
 */
export async function exportPng(
  svgText: string,
  doc: Document,
  strings: PartMessages['exportPng'] = enParts.exportPng,
  scale = PNG_SCALE,
): Promise<Blob> {
  const { width, height } = svgSize(svgText, strings);
  const w = Math.round(width * scale);
  const h = Math.round(height * scale);
  // Enlarge the SVG's own width and height (the viewBox keeps the drawing), so the browser draws
  // vectors at full size instead of scaling up a small bitmap. A blob: URL: no network, no eval
  // (a strict CSP needs `img-src blob:` for it).
  const big = svgText.replace(/<svg\b[^>]*>/, (tag) =>
    tag.replace(/\swidth="[^"]*"/, ` width="${w}"`).replace(/\sheight="[^"]*"/, ` height="${h}"`),
  );
  const win = windowOf(doc);
  const url = win.URL.createObjectURL(new win.Blob([big], { type: 'image/svg+xml' }));
  try {
    const image = new win.Image(w, h);
    // A page whose CSP lacks `img-src blob:` refuses the image with the same error event as a
    // broken SVG; its securitypolicyviolation event (queued as a task of its own, before or after
    // the error) tells the two apart, so the person reads the real reason.
    let blocked = false;
    const onViolation = (e: Event) => {
      const v = e as SecurityPolicyViolationEvent;
      if (v.blockedURI.startsWith('blob') || v.effectiveDirective === 'img-src') blocked = true;
    };
    doc.addEventListener('securitypolicyviolation', onViolation);
    try {
      await new Promise<void>((resolve, reject) => {
        image.onload = () => resolve();
        image.onerror = () =>
          win.setTimeout(
            () => reject(new Error(blocked ? strings.blockedByCsp : strings.cannotDraw)),
            VIOLATION_WAIT_MS,
          );
        image.src = url;
      });
    } finally {
      doc.removeEventListener('securitypolicyviolation', onViolation);
    }
    const canvas = doc.createElement('canvas');
    canvas.width = w;
    canvas.height = h;
    const context = canvas.getContext('2d');
    if (!context) throw new Error(strings.noCanvas);
    context.drawImage(image, 0, 0, w, h);
    return await new Promise<Blob>((resolve, reject) =>
      canvas.toBlob(
        (blob) => (blob ? resolve(blob) : reject(new Error(strings.noPng))),
        'image/png',
      ),
    );
  } finally {
    win.URL.revokeObjectURL(url);
  }
}
