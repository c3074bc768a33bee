// A small typed store: the state panels share, and who to tell when a part of it changes.
// Panels own their DOM and their own state; what another panel needs to see goes through here,
// so a new panel or page subscribes to what it needs and touches no other panel's file.

export type Listener<S> = (state: S, changed: ReadonlySet<keyof S>) => void | Promise<void>;

export class Store<S extends object> {
  private listeners: { keys: Set<keyof S>; fn: Listener<S> }[] = [];

  constructor(private state: S) {}

  get(): Readonly<S> {
    return this.state;
  }

  /** change some keys; resolves once every listener that returned a promise has finished */
  set(patch: Partial<S>): Promise<void> {
    const changed = new Set<keyof S>();
    for (const k of Object.keys(patch) as (keyof S)[]) {
      if (this.state[k] !== patch[k]) changed.add(k);
    }
    if (!changed.size) return Promise.resolve();
    this.state = { ...this.state, ...patch };
    const pending: Promise<void>[] = [];
    for (const l of this.listeners.slice()) {
      if ([...l.keys].some((k) => changed.has(k))) {
        const r = l.fn(this.state, changed);
        if (r) pending.push(r);
      }
    }
    return Promise.all(pending).then(() => undefined);
  }

  /** call `fn` whenever one of `keys` changes; returns the unsubscribe */
  on(keys: (keyof S)[], fn: Listener<S>): () => void {
    const entry = { keys: new Set(keys), fn };
    this.listeners.push(entry);
    return () => {
      this.listeners = this.listeners.filter((l) => l !== entry);
    };
  }
}
