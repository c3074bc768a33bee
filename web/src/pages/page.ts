// What the shell needs of a page: its tools for the top bar, its body, a start, where the skip
// link goes, and the probes tests and benchmarks read.

export interface Page {
  readonly tools: HTMLElement;
  readonly el: HTMLElement;
  /** false when the server is away */
  start(): Promise<boolean>;
  /** focus the page's main action (the skip link's target) */
  skipTarget(): void;
  probe(): Record<string, unknown>;
}
