/**
 * A module of the figure in a chunk of its own, fetched once when first asked for: `here` is the
 * module once it came (null before), `load()` fetches it or gives the fetch already under way. A
 * fetch that fails is forgotten, so the next ask tries again.
 */
export interface Chunk<M> {
  readonly here: M | null;
  load(): Promise<M>;
}

export function chunk<M>(fetch: () => Promise<M>): Chunk<M> {
  let here: M | null = null;
  let coming: Promise<M> | null = null;
  return {
    get here() {
      return here;
    },
    load() {
      coming ??= fetch().then(
        (m) => (here = m),
        (e: unknown) => {
          coming = null;
          throw e;
        },
      );
      return coming;
    },
  };
}
