// One colour per controller on every page and every plot, so tlc is always
// blue and pid always orange whichever runs a comparison holds. A controller
// seen twice in one view (two pid runs) gets its colour, then darker shades.
const CONTROLLER_COLORS = {
  tlc: '#1f77b4',
  backstepping: '#2ca02c',
  adsmc: '#9467bd',
  pid: '#ff7f0e',
  open_loop: '#8c564b',
};
// Controllers registered later (not listed above) take these, by name.
const SPARE = ['#e377c2', '#17becf', '#bcbd22', '#7f7f7f'];

function hashOf(name) {
  let h = 0;
  for (const c of name) h = (h * 31 + c.charCodeAt(0)) >>> 0;
  return h;
}

/** The colour of a controller (stable across pages and reloads). */
export function controllerColor(name) {
  return CONTROLLER_COLORS[name] ?? SPARE[hashOf(String(name)) % SPARE.length];
}

/** `#rrggbb` darkened by `f` in [0, 1]. */
function darker(hex, f) {
  const n = parseInt(hex.slice(1), 16);
  const ch = (shift) => Math.round(((n >> shift) & 255) * (1 - f));
  return `#${[16, 8, 0].map((s) => ch(s).toString(16).padStart(2, '0')).join('')}`;
}

/** Colours for a list of controller names: each its own, repeats darkened. */
export function colorsFor(controllers) {
  const seen = new Map();
  return controllers.map((c) => {
    const n = seen.get(c) ?? 0;
    seen.set(c, n + 1);
    return n === 0 ? controllerColor(c) : darker(controllerColor(c), Math.min(0.6, 0.25 * n));
  });
}
