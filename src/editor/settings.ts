/**
 * The editor's settings that outlive a session (the autosave keeps them) and the one rule for
 * each: the inspector, the export panel and a restored autosave all go through `checkSetting`,
 * so a stored value the UI would refuse (a grid step of -1, 9999 digits, "yes" for a checkbox,
 * HTML for a format) is refused on the way in as well.
 */
import { EXPORT_TABS } from './state.js';
import type { ExportFormat } from './state.js';
import { isExportFormat } from '../export/formats.js';

/** The settings and their types. */
export interface Settings {
  exportFormat: ExportFormat;
  precision: number;
  gridStep: number;
  snap: boolean;
}

export type SettingName = keyof Settings;

/** The digits the export panel offers (the exporters take 0 to 20; more is not readable). */
export const MAX_PANEL_PRECISION = 10;

/** The grid steps allowed, in picture units (a finer grid cannot be snapped to in 4 decimals). */
export const MIN_GRID_STEP = 1e-4;
export const MAX_GRID_STEP = 1e6;

const RULES: { [K in SettingName]: { check: (v: unknown) => Settings[K] | null; says: string } } = {
  exportFormat: {
    check: (v) => (isExportFormat(v) ? v : null),
    says: `one of ${EXPORT_TABS.join(', ')}`,
  },
  precision: {
    check: (v) => {
      const n = typeof v === 'string' && v.trim() !== '' ? Number(v) : v;
      return typeof n === 'number' && Number.isInteger(n) && n >= 0 && n <= MAX_PANEL_PRECISION ? n : null;
    },
    says: `a whole number of digits from 0 to ${MAX_PANEL_PRECISION}`,
  },
  gridStep: {
    check: (v) => {
      const n = typeof v === 'string' && v.trim() !== '' ? Number(v) : v;
      return typeof n === 'number' && n >= MIN_GRID_STEP && n <= MAX_GRID_STEP ? n : null;
    },
    says: `a step from ${MIN_GRID_STEP} to ${MAX_GRID_STEP} picture units`,
  },
  snap: { check: (v) => (typeof v === 'boolean' ? v : null), says: 'true or false' },
};

/**
 * The value of a setting if `value` is one the UI accepts (numbers may come as the text of a
 * field), else null.
 *
 * @example checkSetting('precision', '3') === 3; checkSetting('gridStep', -1) === null
 */
export function checkSetting<K extends SettingName>(name: K, value: unknown): Settings[K] | null {
  return RULES[name].check(value);
}

/** What a setting must be, for messages: `a whole number of digits from 0 to 10`. */
export function settingRule(name: SettingName): string {
  return RULES[name].says;
}

/** The names of the settings, in the order the autosave keeps them. */
export const SETTING_NAMES: readonly SettingName[] = ['exportFormat', 'precision', 'gridStep', 'snap'];
