/** The actions that change how the figure is seen and drawn on: the tools, zoom, grid, overlays. */
import { TOOL_NAMES } from '../state.js';
import type { ToolName } from '../state.js';
import { checkSetting } from '../settings.js';
import { mod, plain } from './action.js';
import { actualZoom } from '../zoom-level.js';
import type { Action, AnyAction } from './action.js';

const TOOLS: Record<ToolName, { key: string; label: string }> = {
  select: { key: 'v', label: 'Select' },
  spline: { key: 's', label: 'Spline' },
  polyline: { key: 'l', label: 'Polyline' },
  polygon: { key: 'p', label: 'Polygon' },
  circle: { key: 'o', label: 'Circle' },
  arc: { key: 'a', label: 'Arc' },
  arrow: { key: 'r', label: 'Arrow' },
  label: { key: 't', label: 'Label' },
  marks: { key: 'm', label: 'Marks' },
};

const toolAction = (t: ToolName): Action<`tool.${ToolName}`> => ({
  name: `tool.${t}`,
  label: TOOLS[t].label,
  keys: TOOLS[t].key.toUpperCase(),
  group: 'Tools',
  perform: (ed) => ed.setTool(t),
  keyTest: (k) => plain(k, TOOLS[t].key) && !k.shiftKey,
  checked: (ed) => ed.ui.tool === t,
});

/** A view toggle of the overlay. */
const overlayToggle = (
  name: 'controlPolygon' | 'comb',
  label: string,
  key: string,
  field: 'showControlPolygon' | 'showComb',
): Action<'controlPolygon' | 'comb'> => ({
  name,
  label,
  keys: key.toUpperCase(),
  group: 'View',
  perform: (ed) => ed.set({ [field]: !ed.ui[field] }),
  keyTest: (k) => plain(k, key) && !k.shiftKey,
  checked: (ed) => ed.ui[field],
});

/** The tools, then the view actions. */
export const VIEW_ACTIONS: readonly AnyAction[] = [
  ...TOOL_NAMES.map(toolAction),
  {
    name: 'zoomFit',
    label: 'Fit',
    keys: 'F',
    altKeys: ['Shift+1'],
    group: 'View',
    perform: (ed) => ed.fit(),
    // F, or Shift+1 as in the well-known drawing tools (the key reads '!' on most layouts)
    keyTest: (k) => plain(k, 'f') || (!mod(k) && !k.altKey && !!k.shiftKey && k.code === 'Digit1'),
  },
  {
    name: 'zoomIn',
    label: 'Zoom in',
    keys: '+',
    altKeys: ['Ctrl+='],
    group: 'View',
    perform: (ed) => ed.zoomBy(1.25),
    // with or without Ctrl: over the figure Ctrl+= zooms the figure, not the page
    keyTest: (k) => !k.altKey && (k.key === '+' || k.key === '='),
  },
  {
    name: 'zoomOut',
    label: 'Zoom out',
    keys: '-',
    altKeys: ['Ctrl+-'],
    group: 'View',
    perform: (ed) => ed.zoomBy(0.8),
    keyTest: (k) => !k.altKey && k.key === '-',
  },
  {
    name: 'zoomActual',
    label: 'Actual size (100%)',
    keys: '0',
    altKeys: ['Ctrl+0'],
    group: 'View',
    perform: (ed) => ed.zoomBy(actualZoom(ed.scene) / ed.ui.camera.zoom),
    keyTest: (k) => !k.altKey && k.key === '0',
  },
  {
    name: 'grid',
    label: 'Show grid',
    keys: 'G',
    group: 'View',
    perform: (ed) => ed.set({ grid: { ...ed.ui.grid, show: !ed.ui.grid.show } }),
    keyTest: (k) => plain(k, 'g') && !k.shiftKey,
    checked: (ed) => ed.ui.grid.show,
  },
  {
    name: 'snap',
    label: 'Snap to grid (Alt bypasses)',
    keys: 'Shift+G',
    group: 'View',
    perform: (ed) => ed.set({ grid: { ...ed.ui.grid, snap: !ed.ui.grid.snap } }),
    keyTest: (k) => plain(k, 'g') && !!k.shiftKey,
    checked: (ed) => ed.ui.grid.snap,
  },
  {
    name: 'gridStep',
    label: 'Grid step',
    group: 'View',
    perform: (ed, s) => {
      const step = checkSetting('gridStep', s);
      if (step !== null) ed.set({ grid: { ...ed.ui.grid, step } });
    },
  },
  overlayToggle('controlPolygon', 'Control polygon', 'h', 'showControlPolygon'),
  overlayToggle('comb', 'Curvature comb', 'k', 'showComb'),
];
