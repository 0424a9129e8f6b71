/**
 * Keyboard completeness in Chromium: every action of the actions list has a shortcut or a
 * named control that Tab reaches; the `?` list shows every shortcut (with its other keys); and
 * every control of the page, in each state a user brings it to (nothing, a curve, a label
 * selected; each dialog open), has an accessible name in the browser's accessibility tree.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { CDPSession, Page } from 'playwright-core';
import { browserAvailable, openEditor } from './browser.js';
import type { EditorSession } from './browser.js';
import { ACTIONS } from '../../src/editor/actions/index.js';
import type { ActionName } from '../../src/editor/actions/action.js';

const run = browserAvailable();
const SPLINE = 2,
  LABEL = 3;

type Role = 'button' | 'combobox' | 'spinbutton' | 'textbox' | 'tab';
/** The state of the page a control shows in. */
type State = 'nothing' | 'curve' | 'label';

/** The control that runs each action without a shortcut, and when it shows. */
const CONTROLS: Partial<Record<ActionName, { role: Role; name: string; state: State }>> = {
  new: { role: 'button', name: 'New', state: 'nothing' },
  example: { role: 'combobox', name: 'Examples', state: 'nothing' },
  share: { role: 'button', name: 'Share link', state: 'nothing' },
  history: { role: 'button', name: 'Recent figures', state: 'nothing' },
  style: { role: 'spinbutton', name: 'Line width', state: 'nothing' },
  parameterization: { role: 'combobox', name: 'Parameterization', state: 'curve' },
  'point.set': { role: 'spinbutton', name: 'Point 1 x', state: 'curve' },
  'item.set': { role: 'textbox', name: 'TeX', state: 'label' },
  picture: { role: 'spinbutton', name: 'Width', state: 'nothing' },
  gridStep: { role: 'spinbutton', name: 'Step', state: 'nothing' },
  format: { role: 'tab', name: 'PSpicture TeX', state: 'nothing' },
  precision: { role: 'spinbutton', name: 'Digits', state: 'nothing' },
};

/** The roles of controls, which must have a name. */
const CONTROL_ROLES = new Set([
  'button',
  'checkbox',
  'combobox',
  'link',
  'listbox',
  'menuitem',
  'radio',
  'searchbox',
  'slider',
  'spinbutton',
  'switch',
  'tab',
  'textbox',
]);

async function bringTo(page: Page, state: State): Promise<void> {
  const items = state === 'curve' ? [SPLINE] : state === 'label' ? [LABEL] : [];
  await page.evaluate((items) => window.pspictures!.editor.set({ selection: { items, handles: [] } }), items);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/**
 * Presses Tab from the top of the page until the focus comes round again, marking each
 * element it reaches (`data-tabbed`); returns how many it reached.
 */
async function tabRound(page: Page): Promise<number> {
  await page.evaluate(() => {
    for (const el of document.querySelectorAll('[data-tabbed]')) el.removeAttribute('data-tabbed');
    (document.activeElement as HTMLElement | null)?.blur();
  });
  let reached = 0;
  for (let i = 0; i < 400; i++) {
    await page.keyboard.press('Tab');
    const again = await page.evaluate(() => {
      const el = document.activeElement as HTMLElement | null;
      if (!el || el === document.body) return false;
      if (el.dataset.tabbed) return true;
      el.dataset.tabbed = 'yes';
      return false;
    });
    if (again) return reached;
    reached++;
  }
  throw new Error('Tab never came round');
}

/** The controls in the accessibility tree with no name: "role (the HTML that makes it)". */
async function unnamed(cdp: CDPSession): Promise<string[]> {
  const { nodes } = (await cdp.send('Accessibility.getFullAXTree')) as {
    nodes: { ignored: boolean; role?: { value: string }; name?: { value: string }; backendDOMNodeId?: number }[];
  };
  const out: string[] = [];
  for (const n of nodes) {
    if (n.ignored || !CONTROL_ROLES.has(n.role?.value ?? '')) continue;
    if ((n.name?.value ?? '').trim()) continue;
    const html = n.backendDOMNodeId
      ? ((await cdp.send('DOM.getOuterHTML', { backendNodeId: n.backendDOMNodeId })) as { outerHTML: string }).outerHTML
      : '?';
    out.push(`${n.role!.value} (${html.slice(0, 120)})`);
  }
  return out;
}

describe.skipIf(!run)('keyboard completeness (Chromium)', () => {
  let s: EditorSession;
  let page: Page;
  let cdp: CDPSession;

  beforeAll(async () => {
    s = await openEditor();
    page = s.page;
    cdp = await s.browser.context.newCDPSession(page);
  }, 120_000);

  afterAll(async () => {
    await s?.browser.close();
  });

  it('gives every action a shortcut or a named control that Tab reaches', async () => {
    const missing = ACTIONS.filter((a) => !a.keys && !CONTROLS[a.name]).map((a) => a.name);
    expect(missing).toEqual([]);
    for (const state of ['nothing', 'curve', 'label'] as const) {
      await bringTo(page, state);
      expect(await tabRound(page)).toBeGreaterThan(30);
      for (const a of ACTIONS) {
        const c = CONTROLS[a.name];
        if (!c || c.state !== state) continue;
        const el = page.getByRole(c.role, { name: c.name, exact: true });
        expect(await el.count(), `${a.name}: ${c.role} "${c.name}"`).toBe(1);
        expect(await el.getAttribute('data-tabbed'), `${a.name}: Tab reaches ${c.role} "${c.name}"`).toBe('yes');
      }
    }
    // the canvas, the zoom control and the kind badge are in the round too
    await bringTo(page, 'curve');
    await tabRound(page);
    for (const [role, name] of [
      ['img', 'Figure'],
      ['button', 'Zoom in'],
      ['button', 'Zoom out'],
      ['button', 'Fit the figure'],
      ['button', 'Natural spline: switch to Closed'],
      ['button', 'Select point 1'], // the points table's row buttons say what they do
    ] as const) {
      expect(await page.getByRole(role, { name, exact: true }).getAttribute('data-tabbed'), name).toBe('yes');
    }
  });

  it('lists every shortcut in ?, with the keys that also do it', async () => {
    await bringTo(page, 'nothing');
    await page.locator('canvas.overlay-layer').focus();
    await page.keyboard.press('?');
    const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
    await help.waitFor();
    const rows = await help
      .locator('dl.keys dt')
      .evaluateAll((dts) =>
        dts.map((dt) => ({ keys: dt.textContent ?? '', label: dt.nextElementSibling?.textContent ?? '' })),
      );
    const withKeys = ACTIONS.filter((a) => a.keys);
    for (const a of withKeys) {
      const shown = [a.keys!, ...(a.altKeys ?? [])].map((k) => k.split(/\+(?=.)/).join('')).join(' or ');
      expect(
        rows.filter((r) => r.label === a.label),
        a.name,
      ).toEqual([{ keys: shown, label: a.label }]);
    }
    // and nothing else but the pointer's gestures
    expect(rows.length).toBe(withKeys.length + 7);
    await page.keyboard.press('Escape');
    await expect.poll(() => help.isVisible()).toBe(false);
  });

  it('names every control of the page, in each state and with each dialog open', async () => {
    // the check sees a control without a name (one put in for the purpose, then taken out)
    await page.evaluate(() => document.body.append(Object.assign(document.createElement('button'), { id: 'probe' })));
    expect(await unnamed(cdp)).toEqual(['button (<button id="probe"></button>)']);
    await page.evaluate(() => document.getElementById('probe')!.remove());
    for (const state of ['nothing', 'curve', 'label'] as const) {
      await bringTo(page, state);
      expect(await unnamed(cdp), state).toEqual([]);
    }
    await bringTo(page, 'nothing');
    for (const [button, dialog] of [
      ['Keyboard shortcuts', 'Keyboard shortcuts'],
      ['Import', 'Import PSpicture TeX'],
      ['Recent figures', /Recent/],
      ['New', 'Are you sure?'],
    ] as const) {
      await page.getByRole('button', { name: button, exact: true }).click();
      const d = page.locator('dialog[open]');
      await d.waitFor();
      expect(await d.getAttribute('aria-label').then((l) => l ?? '')).toMatch(dialog);
      expect(await unnamed(cdp), button).toEqual([]);
      await page.keyboard.press('Escape');
      await expect.poll(() => page.locator('dialog[open]').count()).toBe(0);
    }
  });

  it('had no page errors and no CSP violations', async () => {
    expect(s.errors).toEqual([]);
    expect(await s.violations()).toEqual([]);
  });
});
