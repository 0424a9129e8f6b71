/**
 * The canvas view: stacked high-DPI canvases (the figure; the overlay of handles and selection;
 * under them the paper and grid, repainted only when the view changes), each repainted at most
 * once per animation frame and only when it changed, and
 * the Pointer Events wiring (mouse, pen and touch alike) into the editor.
 */
import type { Editor } from '../editor.js';
import type { Dirty } from '../state.js';
import { backgroundKey, DARK, LIGHT, paintBackground, paintFigure } from './paint-figure.js';
import { OVERLAY_COLORS, paintOverlay } from './paint-overlay.js';

/** Frame timing the benchmark reads: milliseconds spent painting each layer in the last frame. */
export interface FrameStats {
  frames: number;
  figureMs: number;
  overlayMs: number;
  lastFrameMs: number;
}

export class CanvasView {
  readonly figureCanvas: HTMLCanvasElement;
  readonly overlayCanvas: HTMLCanvasElement;
  private fctx: CanvasRenderingContext2D;
  private octx: CanvasRenderingContext2D;
  private dirtyFigure = true;
  private dirtyOverlay = true;
  private raf = 0;
  private dpr = 1;
  private w = 0;
  private h = 0;
  private dark: MediaQueryList;
  private bctx: CanvasRenderingContext2D;
  private backgroundFor = '';
  readonly backgroundCanvas: HTMLCanvasElement;
  readonly stats: FrameStats = { frames: 0, figureMs: 0, overlayMs: 0, lastFrameMs: 0 };
  /** Called after each painted frame (the page uses it for the points table). */
  onFrame: (() => void) | null = null;

  constructor(
    private host: HTMLElement,
    private ed: Editor,
  ) {
    this.backgroundCanvas = document.createElement('canvas');
    this.backgroundCanvas.className = 'layer background-layer';
    this.backgroundCanvas.setAttribute('aria-hidden', 'true');
    this.figureCanvas = document.createElement('canvas');
    this.overlayCanvas = document.createElement('canvas');
    this.figureCanvas.className = 'layer figure-layer';
    this.overlayCanvas.className = 'layer overlay-layer';
    this.figureCanvas.setAttribute('aria-hidden', 'true');
    host.append(this.backgroundCanvas, this.figureCanvas, this.overlayCanvas);
    this.bctx = this.backgroundCanvas.getContext('2d', { alpha: false })!;
    this.fctx = this.figureCanvas.getContext('2d')!;
    this.octx = this.overlayCanvas.getContext('2d')!;
    this.dark = matchMedia('(prefers-color-scheme: dark)');
    this.dark.addEventListener('change', () => this.schedule({ figure: true }));
    new ResizeObserver(() => this.resize()).observe(host);
    // A window moved to a screen of another pixel density: resize the backing stores.
    const watchDpr = () => {
      matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`).addEventListener(
        'change',
        () => {
          this.resize();
          watchDpr();
        },
        { once: true },
      );
    };
    watchDpr();
    this.resize();
    ed.subscribe((d) => this.schedule(d));
    this.wire();
  }

  schedule(d: Dirty): void {
    if (d.figure) this.dirtyFigure = true;
    if (d.overlay) this.dirtyOverlay = true;
    if ((this.dirtyFigure || this.dirtyOverlay) && !this.raf) this.raf = requestAnimationFrame(() => this.frame());
  }

  /** Paints the layers that changed, now. */
  frame(): void {
    this.raf = 0;
    const t0 = performance.now();
    const ed = this.ed;
    if (this.dirtyFigure) {
      this.dirtyFigure = false;
      const pal = this.dark.matches ? DARK : LIGHT;
      const scene = ed.scene,
        cam = ed.ui.camera;
      // The background (paper, grid, box) only when the view changed, never during a drag.
      const background = { scene, cam, w: this.w, h: this.h, dpr: this.dpr, grid: ed.ui.grid, pal };
      const key = backgroundKey(background);
      if (key !== this.backgroundFor) {
        this.backgroundFor = key;
        paintBackground(this.bctx, background);
      }
      paintFigure(this.fctx, scene, cam, this.w, this.h, this.dpr, ed.labelEm, ed.labels);
    }
    const t1 = performance.now();
    if (this.dirtyOverlay) {
      this.dirtyOverlay = false;
      paintOverlay(
        this.octx,
        ed.figure,
        ed.scene,
        ed.ui,
        ed.tool.overlay?.() ?? null,
        this.w,
        this.h,
        this.dpr,
        OVERLAY_COLORS,
        ed.labelEm,
        ed.store.inTransaction,
        ed.labels,
      );
    }
    const t2 = performance.now();
    this.stats.frames++;
    this.stats.figureMs = t1 - t0;
    this.stats.overlayMs = t2 - t1;
    this.stats.lastFrameMs = t2 - t0;
    this.onFrame?.();
  }

  private resize(): void {
    const r = this.host.getBoundingClientRect();
    this.dpr = Math.max(1, window.devicePixelRatio || 1);
    this.w = Math.max(1, Math.round(r.width));
    this.h = Math.max(1, Math.round(r.height));
    this.backgroundFor = '';
    for (const c of [this.backgroundCanvas, this.figureCanvas, this.overlayCanvas]) {
      c.width = Math.round(this.w * this.dpr);
      c.height = Math.round(this.h * this.dpr);
      c.style.width = `${this.w}px`;
      c.style.height = `${this.h}px`;
    }
    this.ed.setViewport(this.w, this.h);
    this.schedule({ figure: true, overlay: true });
  }

  private wire(): void {
    const el = this.overlayCanvas;
    const ed = this.ed;
    const pos = (e: PointerEvent | MouseEvent | WheelEvent) => {
      const r = el.getBoundingClientRect();
      return { x: e.clientX - r.left, y: e.clientY - r.top };
    };
    const input = (e: PointerEvent) => ({
      ...pos(e),
      button: e.button,
      shiftKey: e.shiftKey,
      altKey: e.altKey,
      ctrlKey: e.ctrlKey,
      metaKey: e.metaKey,
      pointerId: e.pointerId,
      pointerType: e.pointerType,
    });
    el.addEventListener('pointerdown', (e) => {
      el.focus({ preventScroll: true });
      try {
        el.setPointerCapture(e.pointerId);
      } catch {
        /* a synthetic or already released pointer */
      }
      if (e.button === 1) e.preventDefault();
      ed.pointerDown(input(e));
      this.cursor();
    });
    el.addEventListener('pointermove', (e) => {
      // Coalesced events would only add work: the drag recomputes from its start anyway.
      ed.pointerMove(input(e));
    });
    el.addEventListener('pointerup', (e) => {
      ed.pointerUp(input(e));
      this.cursor();
    });
    el.addEventListener('pointercancel', (e) => {
      ed.tool.cancel(ed);
      ed.pointerUp(input(e));
    });
    el.addEventListener('pointerleave', () => ed.pointerLeave());
    el.addEventListener('dblclick', (e) =>
      ed.doubleClick({ ...pos(e), button: 0, shiftKey: e.shiftKey, altKey: e.altKey }),
    );
    el.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        const k = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
        ed.wheel({ ...pos(e), deltaY: e.deltaY * k, deltaX: e.deltaX * k, ctrlKey: e.ctrlKey });
      },
      { passive: false },
    );
    // Safari's trackpad pinch arrives as gesture events, not as wheel events with Ctrl.
    let gestureScale = 1;
    el.addEventListener('gesturestart', (e) => {
      e.preventDefault();
      gestureScale = 1;
    });
    el.addEventListener('gesturechange', (e) => {
      e.preventDefault();
      const g = e as unknown as { scale: number; clientX: number; clientY: number };
      const r = el.getBoundingClientRect();
      ed.zoomBy(g.scale / gestureScale, { x: g.clientX - r.left, y: g.clientY - r.top } as never);
      gestureScale = g.scale;
    });
    el.addEventListener('contextmenu', (e) => e.preventDefault());
    el.addEventListener('auxclick', (e) => e.preventDefault());
    ed.subscribe((d) => {
      if (d.chrome) this.cursor();
    });
  }

  private cursor(): void {
    const ed = this.ed;
    const c = ed.ui.spaceDown ? 'grab' : ed.ui.tool === 'select' && ed.ui.hover ? 'move' : ed.tool.cursor;
    if (this.overlayCanvas.style.cursor !== c) this.overlayCanvas.style.cursor = c;
  }
}
