/**
 * A value fetched once: `get()` returns it synchronously once it has come (so a second widget, or
 * a remount in another language, builds at once), else the one promise of it. A failed fetch is
 * forgotten, so a later call tries again.
 */
export function lazy<T>(fetch: () => Promise<T>): Lazy<T> {
  let done = false;
  let value: T | undefined;
  let pending: Promise<T> | null = null;
  const get = () => {
    if (done) return value as T;
    pending ??= fetch().then(
      (v) => {
        value = v;
        done = true;
        return v;
      },
      (e: unknown) => {
        pending = null;
        throw e;
      },
    );
    return pending;
  };
  return Object.assign(get, { here: () => done });
}

/** A value fetched once (lazy): `here()` says, fetching nothing, whether a call returns it at once. */
export type Lazy<T> = (() => T | Promise<T>) & { here(): boolean };

/** `f(a)` when `a` is here, else once it comes. */
export function andThen<A, B>(a: A | Promise<A>, f: (a: A) => B | Promise<B>): B | Promise<B> {
  return a instanceof Promise ? a.then(f) : f(a);
}
