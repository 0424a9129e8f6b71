/** The Figure model: types, defaults, dimensions, validation, JSON, copies, label text. */
export * from './types.js';
export { defaultStyle, createFigure, stylesEqual } from './style.js';
export type { CreateFigureOptions } from './style.js';
export {
  UNIT_RATIOS,
  isDimenUnit,
  parseDimen,
  formatDimen,
  dimenToSp,
  dimenToPt,
  dimenToBp,
  dimenToUnits,
  dimenEqual,
} from './dimen.js';
export { validateFigure, assertFigure, bracesBalanced, controlCharacter, MAX_COORDINATE } from './validate.js';
export type { Problem } from './validate.js';
export { figureToJSON, figureFromJSON } from './json.js';
export { deepClone, deepEqual, cloneFigure, cloneItem, figuresEqual } from './equal.js';
export { texToText } from './label-text.js';
export { formatNumber } from './number.js';
