// The pages find their own elements by selector in markup they wrote
// themselves; tsc is here to hold the API model (api-schema.d.ts) to the
// server, not to re-derive each element's tag from a selector string. So a
// selector lookup answers `any`, as it would in plain JS (the lib's typed
// overloads for tag names, like querySelector('canvas'), still apply first).
interface ParentNode {
  querySelector(selectors: string): any;
  querySelectorAll(selectors: string): NodeListOf<any>;
}
interface Document {
  getElementById(elementId: string): any;
}
interface Element {
  closest(selectors: string): any;
}
interface Window {
  uPlot: any;
}
