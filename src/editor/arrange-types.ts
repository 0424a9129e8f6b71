/**
 * The types of the arranging commands (their actions: actions/arrange.ts; their work:
 * arrange-ops.ts), apart from arrange.ts's loaders so that the action list can name them
 * without an import cycle.
 */
import type { Figure } from '../figure/types.js';

/** A move in the stacking order: one place up or down, or all the way. */
export type OrderMove = 'forward' | 'backward' | 'front' | 'back';

/** Which edges or centres to line up. */
export type AlignEdge = 'left' | 'center' | 'right' | 'top' | 'middle' | 'bottom';

/** The axis to spread items along. */
export type Axis = 'horizontal' | 'vertical';

/** What an arrangement did: the new figure, or why nothing was done. */
export type Arranged = { figure: Figure; moved: number } | { problem: string };

/** The names of the arranging commands (their actions: actions/arrange.ts). */
export type ArrangeName = `order.${OrderMove}` | `align.${AlignEdge}` | `distribute.${Axis}`;
