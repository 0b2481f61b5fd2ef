// Parameter importance of a tuning job: Spearman's rank correlation between
// each searched parameter and the objective over the job's feasible
// evaluations (ties get their average rank; rho = Pearson correlation of the
// ranks). |rho| says how strongly the objective rises or falls with the
// parameter; ranks make it independent of the parameter's scale (log or
// linear) and of the objective's outliers (a diverged candidate's 1e10
// penalty counts as "the worst", not as a huge number). It is a first cut: it
// sees monotone effects only, not interactions or a minimum inside the range.

/** Average ranks (1-based) of `values`, ties sharing the mean of their positions. */
export function ranks(values) {
  const order = values.map((v, i) => i).sort((a, b) => values[a] - values[b]);
  const r = new Float64Array(values.length);
  for (let i = 0; i < order.length;) {
    let j = i;
    while (j + 1 < order.length && values[order[j + 1]] === values[order[i]]) j++;
    const avg = (i + j) / 2 + 1;
    for (let k = i; k <= j; k++) r[order[k]] = avg;
    i = j + 1;
  }
  return r;
}

function pearson(a, b) {
  const n = a.length;
  let ma = 0; let mb = 0;
  for (let i = 0; i < n; i++) { ma += a[i]; mb += b[i]; }
  ma /= n; mb /= n;
  let sab = 0; let saa = 0; let sbb = 0;
  for (let i = 0; i < n; i++) {
    const da = a[i] - ma; const db = b[i] - mb;
    sab += da * db; saa += da * da; sbb += db * db;
  }
  return saa > 0 && sbb > 0 ? sab / Math.sqrt(saa * sbb) : 0;
}

/** Spearman's rho of two equal-length arrays (0 when either is constant). */
export function spearman(x, y) {
  return pearson(ranks(x), ranks(y));
}

/**
 * [{name, rho, importance}] sorted by importance = |rho|, over the evaluations
 * [{objective, params, feasible}] with a finite objective that were simulated.
 */
export function parameterImportance(evaluations, names) {
  const used = evaluations.filter((e) => Number.isFinite(e.objective) && e.feasible !== false);
  if (used.length < 3) return [];
  const y = used.map((e) => e.objective);
  return names
    .map((name) => {
      const rho = spearman(used.map((e) => e.params[name]), y);
      return { name, rho, importance: Math.abs(rho) };
    })
    .sort((a, b) => b.importance - a.importance);
}

export const IMPORTANCE_METHOD = 'Spearman rank correlation |ρ| between each parameter and the objective over the feasible evaluations';
