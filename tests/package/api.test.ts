// The public surface, name by name: what `pspictures` and `pspictures/spline` export. A name
// added to or dropped from either entry fails here, so a new export is a deliberate act (add it
// to the list below, document it, and list it in the README's "The public API").
import { describe, expect, it } from 'vitest';
import { join } from 'node:path';
import ts from 'typescript';
import { ROOT } from './tarball.js';
import * as root from '../../src/index.js';
import * as splineEntry from '../../src/spline/index.js';

const SPLINE_VALUES = [
  'KNOT_FLOOR',
  'MIN_POINTS',
  'SPLINE_COORDINATE_LIMIT',
  'checkCoordinates',
  'curveSpline',
  'derivativeAt',
  'nearestPoint',
  'pathBounds',
  'pathData',
  'pointAt',
  'secondDerivativeAt',
  'segmentBounds',
  'segmentCount',
  'solveClosed',
  'solveDirected',
  'solveNatural',
  'solveParabolic',
  'spline',
  'splineDataLength',
  'splitPath',
  'splitSegment',
  'tracePath',
];
const SPLINE_TYPES = [
  'BezierPath',
  'CurveContext',
  'CurveSplineOptions',
  'NearestPoint',
  'Parameterization',
  'PathBounds',
  'PathContext',
  'PathDataOptions',
  'PathPoint',
  'PointList',
  'SplineCurve',
  'SplineCurveFactory',
  'SplineKind',
  'SplineOptions',
  'XYPoint',
];
const ROOT_VALUES = [
  ...SPLINE_VALUES,
  // the Figure
  'FIGURE_VERSION',
  'MAX_COORDINATE',
  'assertFigure',
  'cloneFigure',
  'createFigure',
  'defaultStyle',
  'dimenToBp',
  'dimenToPt',
  'dimenToUnits',
  'figureFromJSON',
  'figureToJSON',
  'figuresEqual',
  'formatDimen',
  'isDimenUnit',
  'parseDimen',
  'validateFigure',
  // the Scene
  'VERB_ARITY',
  'Verb',
  'forEachSegment',
  'resolve',
  // TeX
  'parse',
  'parseFigure',
  'parseFirst',
  'write',
  'decodeTex',
  'encodeTex',
  'readPictures',
  'replacePictures',
  // figures from someone else
  'FIGURE_LIMITS',
  'SAFE_POSTSCRIPT',
  'UNSAFE_TEX',
  'drawnBounds',
  'figureWarnings',
  'findRawCode',
  'withoutRawCode',
  // labels
  'builtinCharacters',
  'builtinMetrics',
  'labelFrame',
  'labelOffset',
  'layoutLabel',
  'layoutScene',
  'typesetLabels',
  'TypesetError',
  // the back ends
  'EXPORT_FORMATS',
  'FORMATS',
  'exportFigure',
  'exportScene',
  'isExportFormat',
  'svgPathData',
  'toEPS',
  'toPostScript',
  'toSVG',
  'toTikZ',
];
const ROOT_TYPES = [
  ...SPLINE_TYPES,
  'ArcItem',
  'ArrowItem',
  'CircleItem',
  'Coords',
  'CreateFigureOptions',
  'Dimen',
  'DimenUnit',
  'Figure',
  'Item',
  'ItemType',
  'LabelItem',
  'LongpathItem',
  'MarkStyle',
  'MarksItem',
  'PolylineItem',
  'PostScriptItem',
  'Problem',
  'SplineItem',
  'Style',
  'Scene',
  'SceneArc',
  'SceneElement',
  'SceneFill',
  'SceneLabel',
  'ScenePath',
  'SceneRaw',
  'SceneStroke',
  'SceneWarning',
  'SegmentSink',
  'ParseResult',
  'ParseOptions',
  'Encoding',
  'Decoded',
  'Diagnostic',
  'WriteOptions',
  'DocumentPicture',
  'PictureEdit',
  'ReplaceResult',
  'ExportOptions',
  'SVGOptions',
  'ExportFormat',
  'FormatInfo',
  'RawCode',
  'FigureWarning',
  'Bounds',
  'FaceId',
  'LabelBox',
  'Glyph',
  'LabelLayout',
  'LabelMetrics',
  'LayoutOptions',
  'PlacedGlyph',
  'PlacedRule',
  'TypesetLabel',
  'TypesetLabels',
  'TypesetOptions',
];

const ENTRIES = ['src/index.ts', 'src/spline/index.ts'].map((entry) => join(ROOT, entry));
/** One program for both entries (a second would double the test's time). */
const program = ts.createProgram(ENTRIES, {
  module: ts.ModuleKind.NodeNext,
  moduleResolution: ts.ModuleResolutionKind.NodeNext,
  target: ts.ScriptTarget.ES2022,
  noEmit: true,
  skipLibCheck: true,
  types: [],
});

/** TypeScript's view of an entry: each exported name, as a value (something at run time) or a type only. */
function exportsOf(entry: string): { values: string[]; types: string[] } {
  const file = join(ROOT, entry);
  const checker = program.getTypeChecker();
  const values: string[] = [];
  const types: string[] = [];
  for (const s of checker.getExportsOfModule(checker.getSymbolAtLocation(program.getSourceFile(file)!)!)) {
    const target = s.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(s) : s;
    (target.flags & ts.SymbolFlags.Value ? values : types).push(s.name);
  }
  return { values: values.sort(), types: types.sort() };
}

const sorted = (names: string[]) => [...new Set(names)].sort();

describe('the public API', () => {
  it('pspictures/spline exports exactly its listed names', () => {
    expect(exportsOf('src/spline/index.ts')).toEqual({ values: sorted(SPLINE_VALUES), types: sorted(SPLINE_TYPES) });
    expect(Object.keys(splineEntry).sort()).toEqual(sorted(SPLINE_VALUES));
  });

  it('pspictures exports exactly its listed names: the spline entry, the figure, TeX and the back ends', () => {
    expect(exportsOf('src/index.ts')).toEqual({ values: sorted(ROOT_VALUES), types: sorted(ROOT_TYPES) });
    expect(Object.keys(root).sort()).toEqual(sorted(ROOT_VALUES));
  });

  it('exports none of the internals', () => {
    for (const internal of [
      'deepClone',
      'deepEqual',
      'TextBuffer',
      'escapeXml',
      'grayColor',
      'readSplineOptions',
      'formatNumber',
      'labelFontSize',
      'computeKnotIntervals',
    ]) {
      expect(internal in root, internal).toBe(false);
    }
  });

  it("the README's API list names exactly the public names", () => {
    const readme = ts.sys.readFile(join(ROOT, 'README.md'))!;
    const start = readme.indexOf('### The public API');
    expect(start).toBeGreaterThan(0);
    const part = readme.slice(start, readme.indexOf('\n## ', start));
    const listed = [...part.matchAll(/`([A-Za-z_][A-Za-z0-9_]*)`/g)].map((m) => m[1]);
    expect(sorted(listed)).toEqual(sorted([...ROOT_VALUES, ...ROOT_TYPES]));
  });
});
