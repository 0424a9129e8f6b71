/** Every action of the editor, in the order the shortcut list shows them. */
import type { AnyAction } from './action.js';
import { CLIPBOARD_ACTIONS } from './clipboard.js';
import { ARRANGE_ACTIONS } from './arrange.js';
import { EDIT_ACTIONS } from './edit.js';
import { FILE_ACTIONS } from './file.js';
import { STEP_SELECT_ACTIONS } from './step-select.js';
import { VIEW_ACTIONS } from './view.js';

export const ACTIONS: readonly AnyAction[] = [
  ...VIEW_ACTIONS,
  ...EDIT_ACTIONS,
  ...CLIPBOARD_ACTIONS,
  ...STEP_SELECT_ACTIONS,
  ...ARRANGE_ACTIONS,
  ...FILE_ACTIONS,
];
