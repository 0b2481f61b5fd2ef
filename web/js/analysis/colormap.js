// A perceptually ordered colour map (five stops of viridis, linearly
// interpolated) for "objective" colours: dark blue = low (good), yellow = high.
const STOPS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];

/** rgb() string for t in [0, 1] (clamped; NaN gives grey). */
export function viridis(t) {
  if (!Number.isFinite(t)) return 'rgb(160,160,160)';
  const x = Math.min(1, Math.max(0, t)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - i;
  const c = STOPS[i].map((v, k) => Math.round(v + f * (STOPS[i + 1][k] - v)));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

/** A function value -> [0, 1] over the finite values given, in log10 when `log`. */
export function normaliser(values, log) {
  const f = log ? (v) => (v > 0 ? Math.log10(v) : NaN) : (v) => v;
  let lo = Infinity; let hi = -Infinity;
  for (const v of values) {
    const x = f(v);
    if (Number.isFinite(x)) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
  }
  const span = hi > lo ? hi - lo : 1;
  return { map: (v) => (f(v) - lo) / span, lo: log ? 10 ** lo : lo, hi: log ? 10 ** hi : hi };
}
