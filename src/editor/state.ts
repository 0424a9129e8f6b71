/**
 * The editor's UI state: everything that is not the document and so is not undone
 * (tool, selection, camera, view options, export settings, the style for new items).
 */
import type { Camera, DocPoint } from './coords.js';
import type { Parameterization, SplineKind, Style } from '../figure/types.js';

/** The tools, by name. */
export type ToolName = 'select' | 'spline' | 'polyline' | 'polygon' | 'circle' | 'arc' | 'arrow' | 'label' | 'marks';

/** The tools in toolbar order. */
export const TOOL_NAMES: readonly ToolName[] = [
  'select',
  'spline',
  'polyline',
  'polygon',
  'circle',
  'arc',
  'arrow',
  'label',
  'marks',
];

/** One draggable handle: item index and handle number (see items.ts). */
export interface HandleRef {
  readonly item: number;
  readonly h: number;
}

/** Selected items, and selected handles (points) within them. */
export interface Selection {
  readonly items: readonly number[];
  readonly handles: readonly HandleRef[];
}

/** Nothing selected. */
export const EMPTY_SELECTION: Selection = { items: [], handles: [] };

/** The export panel's formats. */
export type ExportFormat = 'tex' | 'ps' | 'eps' | 'svg' | 'tikz';

/** The export tabs: id, tab name, file extension and MIME type. */
export const EXPORT_FORMATS: readonly { id: ExportFormat; label: string; ext: string; mime: string }[] = [
  { id: 'tex', label: 'PSpicture TeX', ext: 'tex', mime: 'application/x-tex' },
  { id: 'ps', label: 'PostScript', ext: 'ps', mime: 'application/postscript' },
  { id: 'eps', label: 'EPS', ext: 'eps', mime: 'application/postscript' },
  { id: 'svg', label: 'SVG', ext: 'svg', mime: 'image/svg+xml' },
  { id: 'tikz', label: 'TikZ', ext: 'tex', mime: 'application/x-tex' },
];

/** The grid: shown, snapped to, and its step. */
export interface GridState {
  show: boolean;
  snap: boolean;
  /** Grid step in picture units. */
  step: number;
}

/** Everything the editor knows that is not the document. */
export interface UiState {
  tool: ToolName;
  selection: Selection;
  camera: Camera;
  viewport: { width: number; height: number };
  grid: GridState;
  showControlPolygon: boolean;
  showComb: boolean;
  exportFormat: ExportFormat;
  precision: number;
  /** The style new items get; the style controls edit it when nothing is selected. */
  style: Style;
  kind: SplineKind;
  parameterization: Parameterization;
  /** The handle under the pointer, for highlighting. */
  hover: HandleRef | null;
  /** The pointer in document coordinates (the readout), or null when it is off the canvas. */
  pointer: DocPoint | null;
  /** The status line message. */
  message: string;
  /** Whether the space bar is held (space-drag pans). */
  spaceDown: boolean;
}

/** Which parts of the page a change affects; the view repaints only those. */
export interface Dirty {
  /** The figure layer (document, camera, grid). */
  figure?: boolean;
  /** The overlay layer (selection, handles, drafts, hover). */
  overlay?: boolean;
  /** The chrome: toolbar states, inspector, status line. */
  chrome?: boolean;
  /** The document changed (export text, autosave). */
  doc?: boolean;
}
