/** PSpicture TeX: the reader (`parse`) and the writer (`write`). */
export { parse, parseFirst, parseFigure } from './parser.js';
export type { ParseResult } from './parser.js';
export type { Diagnostic } from './diagnostics.js';
export { MAX_DIAGNOSTICS } from './diagnostics.js';
export { write, DEFAULT_MAX_SPLINE_POINTS } from './writer.js';
export type { WriteOptions } from './writer.js';
export { readPictures, replacePictures, pictureSource } from './replace-pictures.js';
export type { DocumentPicture, PictureEdit, ReplaceResult } from './replace-pictures.js';
export { decodeDocument, encodeDocument } from './document-bytes.js';
export type { DocumentEncoding } from './document-bytes.js';
