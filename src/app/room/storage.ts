/** Local storage where the browser allows it, else memory for this page's life. */
export function stored(win: Window): {
  get(key: string): string | null;
  set(key: string, value: string): void;
  remove(key: string): void;
} {
  const memory = new Map<string, string>();
  const ls = (() => {
    try {
      return win.localStorage;
    } catch {
      return null;
    }
  })();
  return {
    get: (key) => {
      try {
        return ls?.getItem(key) ?? memory.get(key) ?? null;
      } catch {
        return memory.get(key) ?? null;
      }
    },
    set: (key, value) => {
      memory.set(key, value);
      try {
        ls?.setItem(key, value);
      } catch {
        // refused (a private window, a full storage): memory keeps it for this page
      }
    },
    remove: (key) => {
      memory.delete(key);
      try {
        ls?.removeItem(key);
      } catch {
        // as above
      }
    },
  };
}

/** 128 random bits as 32 hex digits (a student's id in a room). */
export function randomId(win: Window): string {
  const b = new Uint8Array(16);
  win.crypto.getRandomValues(b);
  return [...b].map((x) => x.toString(16).padStart(2, '0')).join('');
}
