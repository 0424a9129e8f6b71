/** One instance of each tool, by name. */
import type { ToolName } from '../state.js';
import { PointsTool } from './points.js';
import { SelectTool } from './select.js';
import { DragShapeTool, LabelTool, MarksTool } from './shapes.js';
import type { Tool } from './tool.js';

/** A fresh instance of every tool. */
export function createTools(): Record<ToolName, Tool> {
  return {
    select: new SelectTool(),
    spline: new PointsTool('spline'),
    polyline: new PointsTool('polyline'),
    polygon: new PointsTool('polygon'),
    circle: new DragShapeTool('circle'),
    arc: new DragShapeTool('arc'),
    arrow: new DragShapeTool('arrow'),
    label: new LabelTool(),
    marks: new MarksTool(),
  };
}
