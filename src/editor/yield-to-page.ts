/**
 * Long work in slices: the page paints and takes input between them.
 */

/** Milliseconds of work between two yields to the page. */
export const SLICE_MS = 12;

/**
 * Lets the page paint and take input: a message to itself, a task of its own (a chain of
 * `setTimeout(0)` is held to 4 ms a step); a timer where there is no window (Node).
 */
export function yieldToPage(): Promise<void> {
  if (typeof window === 'undefined' || typeof MessageChannel !== 'function')
    return new Promise((r) => setTimeout(r, 0));
  return new Promise((r) => {
    const c = new MessageChannel();
    c.port1.onmessage = () => {
      c.port1.close();
      r();
    };
    c.port2.postMessage(0);
  });
}
