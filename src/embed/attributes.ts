/**
 * The element's attributes as properties: each attribute `<knot-shift-demo>` reads (its
 * observedAttributes) is also a property that reflects it, named in camelCase (`exercise-set` →
 * `exerciseSet`). A flag (`readonly`, `present`) is a boolean property: true sets the attribute,
 * false or null removes it; every other is a string or null (null removes it). `lang` is
 * HTMLElement's own. A new attribute joins by adding its name to observedAttributes.
 */

/** The attributes whose presence is the value. */
export const FLAGS = ['readonly', 'present'] as const;

/** `exercise-set` → `exerciseSet`, for types. */
export type Camel<S extends string> = S extends `${infer A}-${infer B}`
  ? `${A}${Capitalize<Camel<B>>}`
  : S;

/** The properties that reflect `Names` (a list of attribute names, minus HTMLElement's `lang`). */
export type Reflected<Names extends string> = {
  -readonly [N in Exclude<Names, (typeof FLAGS)[number] | 'lang'> as Camel<N>]: string | null;
} & { -readonly [N in Extract<Names, (typeof FLAGS)[number]>]: boolean };

/** `exercise-set` → `exerciseSet`. */
const camel = (name: string) => name.replace(/-(\w)/g, (_, c: string) => c.toUpperCase());

/** Defines a reflecting property on `proto` for each of `names` but `lang`. */
export function reflectAttributes(proto: HTMLElement, names: readonly string[]): void {
  for (const name of names) {
    if (name === 'lang') continue;
    const flag = (FLAGS as readonly string[]).includes(name);
    Object.defineProperty(proto, camel(name), {
      configurable: true,
      enumerable: true,
      get(this: HTMLElement) {
        return flag ? this.hasAttribute(name) : this.getAttribute(name);
      },
      // A flag set to "" (React writes readonly="" so) is on, as the attribute would be.
      set(this: HTMLElement, v: unknown) {
        if (v === null || v === undefined || (flag && v === false)) this.removeAttribute(name);
        else this.setAttribute(name, flag ? '' : String(v));
      },
    });
  }
}
