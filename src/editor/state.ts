/**
 * The editor's UI state: everything that is not the document and so is not undone
 * (tool, selection, camera, view options, export settings, the style for new items).
 */
import type { Camera, DocPoint } from './coords.js';
import { defaultGridStep } from './coords.js';
import type { Figure, Parameterization, SplineKind, Style } from '../figure/types.js';
import { defaultStyle } from '../figure/style.js';
import { dimenToBp } from '../figure/dimen.js';
import type { ExportFormat } from '../export/formats.js';

export type { ExportFormat };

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

/** The export panel's tabs, in order (the formats' labels, extensions and MIME types: export/formats.ts). */
export const EXPORT_TABS: readonly ExportFormat[] = ['tex', 'ps', 'eps', 'svg', 'tikz'];

/** The grid: shown, snapped to, and its step; and whether other items are snapped to. */
export interface GridState {
  show: boolean;
  snap: boolean;
  /** Whether points snap to other items' points, ends and centres (before the grid). */
  objects: boolean;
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
  /** The point of another item the pointer snapped to, and what it is, for the overlay's marker. */
  snapTarget: SnapTarget | null;
}

/** A point of another item that a dragged or placed point snapped to. */
export interface SnapTarget {
  readonly x: number;
  readonly y: number;
  /** What it is: `end of spline 2`, `centre of circle 1`. */
  readonly what: string;
}

/** Which parts of the page a change affects; the view repaints only those. */
export interface Dirty {
  /** The figure layer (document, camera, grid). */
  figure?: boolean;
  /** The overlay layer (selection, handles, drafts, hover). */
  overlay?: boolean;
  /** The chrome: toolbar states, inspector, status line. */
  chrome?: boolean;
  /** The document or the export settings changed (export text, autosave). */
  doc?: boolean;
}

/**
 * What each part of the UI state shows on, so a change repaints what it changed and nothing
 * else (the editor's `set()` reads this; nobody names repaint flags by hand).
 */
export const REPAINTS: { readonly [K in keyof UiState]: Readonly<Dirty> } = {
  tool: { overlay: true, chrome: true },
  selection: { overlay: true, chrome: true },
  camera: { figure: true, overlay: true, chrome: true },
  viewport: { figure: true, overlay: true },
  grid: { figure: true, chrome: true },
  showControlPolygon: { overlay: true, chrome: true },
  showComb: { overlay: true, chrome: true },
  exportFormat: { chrome: true, doc: true },
  precision: { chrome: true, doc: true },
  style: { chrome: true },
  kind: { chrome: true },
  parameterization: { chrome: true },
  hover: { overlay: true, chrome: true },
  pointer: { chrome: true },
  message: { chrome: true },
  spaceDown: { chrome: true },
  snapTarget: { overlay: true },
};

/** What a change of the document repaints: everything, and the export text and autosave follow. */
export const DOCUMENT_REPAINT: Readonly<Dirty> = { figure: true, overlay: true, chrome: true, doc: true };

/** The UI state a new editor starts with, for `figure` in a viewport of `viewport` CSS pixels. */
export function initialUiState(figure: Figure, viewport: { width: number; height: number }): UiState {
  return {
    tool: 'select',
    selection: EMPTY_SELECTION,
    camera: { x: 0, y: 0, zoom: 1 },
    viewport,
    grid: { show: true, snap: true, objects: true, step: defaultGridStep(dimenToBp(figure.unit)) },
    showControlPolygon: true,
    showComb: false,
    exportFormat: 'tex',
    precision: 5,
    style: defaultStyle(),
    kind: 'natural',
    parameterization: 'uniform',
    hover: null,
    pointer: null,
    message: '',
    spaceDown: false,
    snapTarget: null,
  };
}
