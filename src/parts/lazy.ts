/**
 * A value fetched once: `get()` returns it synchronously once it has come (so a second widget, or
 * a remount in another language, builds at once), else the one promise of it. A failed fetch is
 * forgotten, so a later call tries again.
 */
export function lazy<T>(fetch: () => Promise<T>): () => T | Promise<T> {
  let done = false;
  let value: T | undefined;
  let pending: Promise<T> | null = null;
  return () => {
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
}

/** `f(a)` when `a` is here, else once it comes. */
export function andThen<A, B>(a: A | Promise<A>, f: (a: A) => B | Promise<B>): B | Promise<B> {
  return a instanceof Promise ? a.then(f) : f(a);
}
