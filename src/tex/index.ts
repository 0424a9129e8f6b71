/** PSpicture TeX: the reader (`parse`) and the writer (`write`). */
export { parse, parseFirst, parseFigure } from './parser.js';
export type { ParseResult, ParseOptions } from './parser.js';
export { decodeTex, encodeTex } from './encoding.js';
export type { Encoding, Decoded } from './encoding.js';
export type { Diagnostic } from './diagnostics.js';
export { MAX_DIAGNOSTICS } from './diagnostics.js';
export { write, DEFAULT_MAX_SPLINE_POINTS } from './writer.js';
export type { WriteOptions } from './writer.js';
export { readPictures, replacePictures } from './replace-pictures.js';
export type { DocumentPicture, PictureEdit, ReplaceResult } from './replace-pictures.js';
