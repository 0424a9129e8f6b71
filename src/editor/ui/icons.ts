/** Tool and command icons: stroke-only path data on a 20 x 20 grid. */
export const ICONS: Record<string, string> = {
  select: 'M5 3 L5 15 L8.2 12 L10.6 17 L12.6 16 L10.3 11.2 L14.5 11 Z',
  spline: 'M3 15 C6 3, 10 3, 11 10 S15 17, 17 5',
  polyline: 'M3 15 L7 6 L12 13 L17 4',
  polygon: 'M4 15 L6 5 L14 4 L17 12 L10 16 Z',
  circle: 'M10 3 A7 7 0 1 1 9.99 3 Z',
  arc: 'M4 14 A7 7 0 0 1 16 9',
  arrow: 'M3 16 L16 4 M10 4 L16 4 L16 10',
  label: 'M5 5 L15 5 M10 5 L10 16 M7.5 16 L12.5 16',
  marks:
    'M5 6 m-1.6 0 a1.6 1.6 0 1 0 3.2 0 a1.6 1.6 0 1 0 -3.2 0 M14 8 m-1.6 0 a1.6 1.6 0 1 0 3.2 0 a1.6 1.6 0 1 0 -3.2 0 M8 14 m-1.6 0 a1.6 1.6 0 1 0 3.2 0 a1.6 1.6 0 1 0 -3.2 0',
  undo: 'M7 5 L3 9 L7 13 M3 9 L12 9 C15 9 17 11 17 13.5 C17 15.5 15.5 16 14 16',
  redo: 'M13 5 L17 9 L13 13 M17 9 L8 9 C5 9 3 11 3 13.5 C3 15.5 4.5 16 6 16',
  fit: 'M3 7 L3 3 L7 3 M13 3 L17 3 L17 7 M17 13 L17 17 L13 17 M7 17 L3 17 L3 13',
  grid: 'M3 7 L17 7 M3 13 L17 13 M7 3 L7 17 M13 3 L13 17',
  snap: 'M6 4 L6 10 C6 13 14 13 14 10 L14 4 M6 7 L9 7 M11 7 L14 7',
  snapObjects: 'M10 6 A4 4 0 1 1 9.99 6 Z M10 2 L10 7 M10 13 L10 18 M2 10 L7 10 M13 10 L18 10',
  control: 'M3 15 L6 4 L14 4 L17 15',
  comb: 'M3 14 C7 8 13 8 17 14 M5 11.5 L4 8 M8 9.7 L7.5 5 M12 9.7 L12.5 5 M15 11.5 L16 8',
  help: 'M7.5 7.5 C7.5 4 12.5 4 12.5 7.5 C12.5 10 10 10 10 12.5 M10 15 L10 16',
  new: 'M5 3 L12 3 L15 6 L15 17 L5 17 Z M12 3 L12 6 L15 6',
  share: 'M8 12 L12 8 M9 6 L11 4 C13 2 16 5 14 7 L12 9 M11 14 L9 16 C7 18 4 15 6 13 L8 11',
};
