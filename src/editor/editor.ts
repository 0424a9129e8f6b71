/**
 * The headless editor: document store, UI state, tools and actions, fed with synthetic or real
 * pointer and key events. No DOM here: the browser page (main.ts) and the tests drive it alike.
 */
import type { Figure } from '../figure/types.js';
import { labelFontSize } from '../figure/scene.js';
import type { Scene } from '../figure/scene.js';
import { dimenToBp } from '../figure/dimen.js';
import { fitCamera, screenPoint, snapTo, toDoc, toScreen, zoomAbout, docPoint } from './coords.js';
import type { Camera, DocPoint, ScreenPoint } from './coords.js';
import { DocStore } from './store.js';
import { PointerRouting } from './gestures.js';
import { hitHandle, hitItem } from './hit.js';
import { newFigure } from './lib.js';
import { DOCUMENT_REPAINT, EMPTY_SELECTION, REPAINTS, initialUiState } from './state.js';
import type { Dirty, ExportFormat, HandleRef, Selection, ToolName, UiState } from './state.js';
import { ACTIONS } from './actions/index.js';
import type { Action, ActionArgList, ActionArgs, ActionContext, ActionName, AnyAction } from './actions/action.js';
import { createTools } from './tools/index.js';
import type { KeyInput, PointerInput, Tool, ToolEvent } from './tools/tool.js';
import { exportText, importTeX } from './io.js';
import type { ImportResult } from './io.js';
import type { EditorHost } from './host.js';
import type { LabelEngine } from './labels.js';
import { headlessHost } from './host.js';
import { SceneCache } from './scene-cache.js';
import { handleCount } from './items.js';
import { placed } from './rounding.js';
import { defaultGridStep } from './coords.js';
import { ViewMemory } from './view-memory.js';
import type { ViewState } from './view-memory.js';
import { snapping } from './arrange.js';
import type { ObjectSnap } from './snapping.js';
import { selectedItems } from './ops.js';

/** Options of `new Editor()`: the figure to open, the page's host, the viewport size. */
export interface EditorOptions {
  figure?: Figure;
  host?: EditorHost;
  viewport?: { width: number; height: number };
}

/** Called with what changed, for the view to repaint only that. */
export type EditorListener = (dirty: Dirty) => void;

/**
 * The editor: `store` holds the document and its history; `ui` the state outside undo (changed
 * through `set()`, which repaints what the change shows on); events go to the current tool;
 * `dispatch(name, arg)` runs an action. Tools and actions see it through `ToolContext` and
 * `ActionContext`.
 *
 * @example const ed = new Editor({ figure }); ed.pointerDown({ x, y }); ed.pointerMove(...); ed.pointerUp(...); ed.dispatch('undo')
 */
export class Editor implements ActionContext {
  readonly store: DocStore;
  readonly tools: Record<ToolName, Tool>;
  readonly actions: readonly AnyAction[] = ACTIONS;
  host: EditorHost;
  private state: UiState;
  lastLabelText = '$x$';
  private listeners = new Set<EditorListener>();
  private scenes = new SceneCache();
  private pointers = new PointerRouting(
    () => this.ui.camera,
    (c) => this.setCamera(c),
    () => this.ui.spaceDown,
  );

  constructor(opts: EditorOptions = {}) {
    const figure = opts.figure ?? newFigure();
    this.store = new DocStore(figure);
    this.host = opts.host ?? headlessHost();
    this.tools = createTools();
    this.state = initialUiState(figure, opts.viewport ?? { width: 800, height: 600 });
    let shown = this.store.figure;
    this.store.subscribe((change) => {
      if (!change.figure) return this.emit({ chrome: true }); // what Undo and Redo can do
      // after Undo or Redo across a whole-figure replacement, the view the arriving figure had
      const v = this.views.recall(shown, this.store.figure);
      if (v) this.set({ grid: v.grid, camera: v.camera });
      shown = this.store.figure;
      this.validateSelection();
      this.emit(DOCUMENT_REPAINT);
    });
    this.fit();
  }

  // ---- document -------------------------------------------------------------------------

  get figure(): Figure {
    return this.store.figure;
  }

  /** The Scene of the current figure (scene-cache.ts: resolved once per figure, patched during a drag). */
  get scene(): Scene {
    return this.scenes.sceneOf(this.store.figure, this.store.inTransaction);
  }

  setFigure(f: Figure): void {
    this.store.set(f);
  }
  /** Start a drag's transaction (a patch belongs to one drag: see `scene`). */
  mark(): void {
    this.endPatch();
    this.store.mark();
  }
  commit(): boolean {
    const c = this.store.commit();
    this.endPatch();
    return c;
  }
  cancelTransaction(): void {
    this.store.cancel();
    this.endPatch();
  }
  /** A drag's transaction starts or ends: its Scene patch and its snapping index go. */
  private endPatch(): void {
    this.scenes.endDrag();
    this.snapper?.reset();
    this.set({ snapTarget: null });
  }

  /** The view each side of a whole-figure replacement had (see view-memory.ts). */
  private views = new ViewMemory();

  /** Replace the whole figure as one undo step (New, Import, a shared link) and fit the view. */
  replaceFigure(f: Figure): void {
    this.host.replacing?.(this.store.figure);
    this.tool.cancel(this);
    this.set({ selection: EMPTY_SELECTION });
    const before = this.store.figure,
      view = this.viewState();
    this.store.set(f);
    this.set({ grid: { ...this.ui.grid, step: defaultGridStep(dimenToBp(f.unit)) } });
    this.fit();
    if (before === f) return;
    this.views.remember(f, before, view);
    this.views.remember(before, f, this.viewState());
  }

  private viewState(): ViewState {
    return { grid: this.ui.grid, camera: this.ui.camera };
  }

  // ---- UI state -------------------------------------------------------------------------

  /** The UI state (read-only: change it with `set()` and the setters below). */
  get ui(): Readonly<UiState> {
    return this.state;
  }

  get tool(): Tool {
    return this.tools[this.ui.tool];
  }

  setTool(name: ToolName): void {
    if (name === this.ui.tool) return;
    this.tool.exit?.(this);
    this.set({ tool: name });
    if (this.tool.hint) this.setMessage(this.tool.hint);
    this.tool.enter?.(this);
  }

  select(sel: Selection): void {
    this.set({ selection: sel });
  }

  setMessage(message: string): void {
    this.set({ message });
  }

  setCamera(camera: Camera): void {
    this.set({ camera });
  }

  setViewport(width: number, height: number): void {
    const first = this.ui.viewport.width === 0;
    this.set({ viewport: { width, height } });
    if (first) this.fit();
  }

  /** Show the picture box (and anything drawn outside it) in the viewport. */
  fit(): void {
    const b = this.scene.box;
    this.setCamera(fitCamera(b, this.ui.viewport, 48));
  }

  zoomBy(factor: number, about?: ScreenPoint): void {
    const c = about ?? screenPoint(this.ui.viewport.width / 2, this.ui.viewport.height / 2);
    this.setCamera(zoomAbout(this.ui.camera, c, factor));
  }

  /** Change the UI state; what the changed fields show on is repainted (see `REPAINTS`). */
  set(patch: Partial<UiState>): void {
    const dirty: Dirty = {};
    let changed = false;
    for (const key of Object.keys(patch) as (keyof UiState)[]) {
      if (patch[key] === this.state[key]) continue;
      Object.assign(dirty, REPAINTS[key]);
      changed = true;
    }
    Object.assign(this.state, patch);
    if (changed) this.emit(dirty);
  }

  /** The current tool's overlay (its draft or marquee) changed. */
  overlayChanged(): void {
    this.emit({ overlay: true });
  }

  subscribe(fn: EditorListener): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private emit(d: Dirty): void {
    for (const fn of this.listeners) fn(d);
  }

  /** Drop what a change (an Undo) took away: items, and points beyond an item's count or guides it lost. */
  private validateSelection(): void {
    const items = this.figure.items,
      n = items.length;
    const s = this.ui.selection;
    const has = (r: HandleRef) => {
      const it = items[r.item];
      if (!it) return false;
      const g = it.type === 'spline' && it.kind === 'directed' && it.guides ? 2 : 0;
      return r.h < 0 ? g > 0 : r.h < handleCount(it) - g;
    };
    if (s.items.every((i) => i < n) && s.handles.every(has)) return;
    this.state.selection = { items: s.items.filter((i) => i < n), handles: s.handles.filter(has) };
  }

  // ---- geometry helpers for tools --------------------------------------------------------

  toDoc(p: ScreenPoint): DocPoint {
    return toDoc(this.ui.camera, p);
  }
  docToScreen(x: number, y: number): ScreenPoint {
    return toScreen(this.ui.camera, docPoint(x, y));
  }

  /** Hit tolerance in document units (fingers get more room than a mouse). */
  tolerance(e?: PointerInput, px = 7): number {
    return (e?.pointerType === 'touch' ? px * 2 : px) / this.ui.camera.zoom;
  }

  /**
   * The labels' layout (box, glyphs, rules), for the canvas, hit testing and the selection
   * outline; null until the page has loaded the label layout (after its first paint).
   */
  labels: LabelEngine | null = null;

  /** Sets the label engine (the page: the built-in table's, then the measured faces'). */
  setLabels(labels: LabelEngine | null): void {
    this.labels = labels;
    this.emit({ figure: true, overlay: true });
  }

  /** The label font size in document units. */
  get labelEm(): number {
    return labelFontSize(this.scene);
  }

  private snapper: ObjectSnap | null = null;

  /**
   * A point snapped to another item's point, end or centre within a few pixels (the select tool
   * leaves out the items it moves), else to the grid; neither with Alt held or snapping off.
   */
  snapXY(x: number, y: number, e?: PointerInput): [number, number] {
    const g = this.ui.grid;
    const skip = new Set(this.ui.tool === 'select' ? selectedItems(this.ui.selection) : []);
    const m = g.objects && !e?.altKey ? snapping.get() : null;
    const snap = m ? (this.snapper ??= new m.ObjectSnap()) : null;
    const t = snap?.find(this.figure, skip, x, y, this.tolerance(e, m!.SNAP_PX), this.store.inTransaction) ?? null;
    this.set({ snapTarget: t });
    if (t) return [t.x, t.y];
    if (!g.snap || e?.altKey) return [placed(x), placed(y)];
    return [snapTo(x, g.step), snapTo(y, g.step)];
  }

  hitHandle(p: ScreenPoint, e?: PointerInput): HandleRef | null {
    const d = this.toDoc(p);
    return hitHandle(this.figure, this.ui.selection, d.x, d.y, this.tolerance(e));
  }

  hitItem(p: ScreenPoint, e?: PointerInput): number {
    const d = this.toDoc(p);
    return hitItem(this.scene, d.x, d.y, this.tolerance(e, 5), this.labelEm, this.labels);
  }

  /** Update the hover handle and the coordinate readout. */
  hover(e: ToolEvent): void {
    const h = this.ui.tool === 'select' ? this.hitHandle(e.screen, e) : null;
    const old = this.ui.hover;
    const same = (old?.item ?? -1) === (h?.item ?? -1) && (old?.h ?? 0) === (h?.h ?? 0);
    this.set({ pointer: e.doc, hover: same ? old : h });
  }

  // ---- events ---------------------------------------------------------------------------

  private event(e: PointerInput): ToolEvent {
    const screen = screenPoint(e.x, e.y);
    return { ...e, screen, doc: this.toDoc(screen) };
  }

  pointerDown(e: PointerInput): void {
    const to = this.pointers.down(e);
    if (to === 'pinch')
      this.tool.cancel(this); // a second finger: pinch instead
    else if (to === 'menu') this.host.contextMenu?.(this.event(e).screen);
    else if (to === 'tool') this.tool.down(this, this.event(e));
  }

  pointerMove(e: PointerInput): void {
    if (this.pointers.move(e)) this.tool.move(this, this.event(e));
  }

  pointerUp(e: PointerInput): void {
    if (this.pointers.up(e)) this.tool.up(this, this.event(e));
  }

  /** The pointer left the canvas: drop the readout and hover. */
  pointerLeave(): void {
    this.set({ pointer: null, hover: null, snapTarget: null });
  }

  doubleClick(e: PointerInput): void {
    this.tool.doubleClick?.(this, this.event(e));
  }

  /** Zoom with the wheel (and trackpad pinch, which arrives as a wheel with Ctrl). */
  wheel(e: { x: number; y: number; deltaY: number; deltaX?: number; ctrlKey?: boolean; shiftKey?: boolean }): void {
    const k = e.ctrlKey ? 0.01 : 0.0015;
    this.setCamera(zoomAbout(this.ui.camera, screenPoint(e.x, e.y), Math.exp(-e.deltaY * k)));
  }

  /** Returns true when the key did something (the page then prevents its default). */
  keyDown(k: KeyInput): boolean {
    if ((k.key === ' ' || k.code === 'Space') && !this.tool.typing) {
      this.set({ spaceDown: true });
      return true;
    }
    if (k.key === 'Escape') {
      if (this.tool.cancel(this)) return true;
    }
    if (this.tool.key?.(this, k)) return true;
    for (const a of this.actions) {
      if (a.keyTest?.(k, this) && this.enabled(a)) {
        this.performKey(a, k);
        return true;
      }
    }
    return false;
  }

  keyUp(k: KeyInput): void {
    if (k.key === ' ' || k.code === 'Space') this.set({ spaceDown: false });
  }

  /**
   * Run an action by name with its argument (buttons, menus and the inspector call this).
   * @throws RangeError for a name that is no action
   * @example ed.dispatch('precision', 3); ed.dispatch('undo')
   */
  dispatch<K extends ActionName>(name: K, ...arg: ActionArgList<K>): void {
    const a = this.action(name);
    if (!a) throw new RangeError(`dispatch: no action named ${JSON.stringify(name)}`);
    // an action without an argument gets undefined, which it ignores
    if (this.enabled(a)) a.perform(this, arg[0] as ActionArgs[K]);
  }

  /** The action of a name, or undefined. */
  action<K extends ActionName>(name: K): Action<K> | undefined;
  action(name: string): Action | undefined;
  action(name: string): Action | undefined {
    // ACTIONS holds one action per name (tests/editor/actions.test.ts), so the one named K is an Action<K>
    return this.actions.find((x) => x.name === name);
  }

  private enabled(a: Action): boolean {
    return a.enabled?.(this) ?? true;
  }

  /** A shortcut's action, with the argument its key gives (the actions without one take none). */
  private performKey<K extends ActionName>(a: Action<K>, k: KeyInput): void {
    a.perform(this, (a.keyArg ? a.keyArg(k) : undefined) as ActionArgs[K]);
  }

  // ---- import and export ----------------------------------------------------------------

  /** Import PSpicture TeX; on any error the figure stays as it is. */
  importTeX(source: string, picture = 0): ImportResult {
    const r = importTeX(source, picture);
    if (r.figure) {
      this.replaceFigure(r.figure);
      this.setMessage(r.count > 1 ? `Imported picture ${picture + 1} of ${r.count}` : 'Imported');
    } else {
      // the failure is the first error; a warning before it is not why the import failed
      const d = r.diagnostics.find((x) => x.severity === 'error') ?? r.diagnostics[0];
      this.setMessage(d ? `Import failed: line ${d.line}: ${d.message}` : 'Import failed');
    }
    return r;
  }

  /** The export text in a format (default: the panel's), at the panel's precision. */
  exportText(format: ExportFormat = this.ui.exportFormat, precision = this.ui.precision): string {
    return exportText(this.figure, this.scene, format, precision);
  }
}
