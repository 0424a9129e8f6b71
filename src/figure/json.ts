/**
 * Figures as JSON files: written with their version, read back with the version checked
 * and the content validated.
 */
import { FIGURE_VERSION } from './types.js';
import type { Figure } from './types.js';
import { assertFigure } from './validate.js';

/**
 * The JSON text of a figure (validated first, so what is written can be read back).
 *
 * @param space indentation as for `JSON.stringify` (default none)
 * @throws TypeError/RangeError if `figure` is not a valid Figure
 */
export function figureToJSON(figure: Figure, space?: number | string): string {
  assertFigure(figure);
  return JSON.stringify(figure, null, space);
}

/**
 * Reads a figure from JSON text (or an already parsed value).
 *
 * @throws SyntaxError for text that is not JSON; RangeError for a figure of a later format
 *   version (written by a newer pspictures) or a missing version; TypeError/RangeError (from
 *   `assertFigure`) listing every problem of an invalid figure
 * @example figureFromJSON(figureToJSON(f))  // deep-equals f
 */
export function figureFromJSON(json: string | unknown): Figure {
  let data: unknown = json;
  if (typeof json === 'string') {
    try {
      data = JSON.parse(json);
    } catch (e) {
      throw new SyntaxError(`figureFromJSON: not JSON: ${(e as Error).message}`, { cause: e });
    }
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data)) {
    throw new TypeError('figureFromJSON: the JSON must be an object (a Figure)');
  }
  const v = (data as { version?: unknown }).version;
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 1) {
    throw new RangeError(
      `figureFromJSON: missing or bad "version" (expected ${FIGURE_VERSION}, got ${JSON.stringify(v)})`,
    );
  }
  if (v > FIGURE_VERSION) {
    throw new RangeError(
      `figureFromJSON: the figure has format version ${v}, newer than this pspictures reads (${FIGURE_VERSION}); update pspictures`,
    );
  }
  assertFigure(data);
  return data;
}
