// Globals the page exposes for the console and the browser tests (type-checking only).
interface Window {
  padsState: typeof import('./state.js').state;
  padsCharts: { svg(name: string): Promise<string | null>; charts: Map<string, import('./charts.js').ChartView> };
  padsEngine: { call(method: string, ...args: unknown[]): Promise<any>; timed(method: string, ...args: unknown[]): Promise<{ ok: any; ms: number }> };
  padsApi: Record<string, (...args: any[]) => Promise<any>>;
  padsEncoderState: typeof import('./encoder.js').encoderState;
  padsLoad: Record<string, number>;
  padsLongTasks: { start: number; duration: number }[];
  padsPins: typeof import('./pins.js').pins;
  padsHistory: typeof import('./history.js').history;
  padsSections: { loadAll(): Promise<unknown>; loaded(name: string): boolean };
  padsTrade: Record<string, any>;
  padsMount: Record<string, any>;
  padsInteractive: Map<string, any>;
  padsCalibration: Record<string, any>;
  padsGuide: { step: string; comparison: import('./pkg/pads_web.js').GuideComparison };
}
