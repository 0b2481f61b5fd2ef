// Groups a controller's parameters into the blocks of its structure for the
// Run form. The schema (GET /api/controllers/{name}) lists parameters in block
// order with no block field, so the block is read from the name: the tlc
// names follow the paper's symbols (omega_1j kinematic loop, omega_2j kinetic
// loop, r1/h1 the NTD, beta1 the ESO, gamma1/kappa the NN, gamma2/gamma the
// robust term, k_zeta/k_s/sigma the auxiliary system); the baselines' gains
// are numbered by axis and grouped by loop (pid's by axis in one block).
const TLC_BLOCKS = [
  ['Kinematic loop', /^(omega_1|xi_1)\d$/],
  ['Kinetic loop', /^(omega_2|xi_2)\d$/],
  ['NTD / reference filter', /^(ntd|ntd_closed_form|r1|h1|t_m|sold_form|ref_bypass|lag_comp)$/],
  ['ESO', /^(eso|beta1|k_pd)$/],
  ['NN', /^(nn|gamma1|kappa|nn_nodes|nn_span|nn_width|q2)$/],
  ['Robust term', /^(robust|gamma2|gamma|robust_eps)$/],
  ['Auxiliary system', /^(aux|k_zeta|k_s|sigma|aux_ball)$/],
];
const PID_BLOCKS = [['PID gains', /^(kp|ki|kd)_\d$/]];
const LOOP_BLOCKS = [
  ['Kinematic loop', /^(k1|ki|kp|kd)_\d$/],
  ['Kinetic loop', /^(k2|gamma|k0|kmax|phi)_\d$/],
];
export const OPTIONS_BLOCK = 'Options';

/** The block a parameter of `controller` belongs to ("Options" when none matches). */
export function blockOf(controller, name) {
  const table = { tlc: TLC_BLOCKS, pid: PID_BLOCKS }[controller] ?? LOOP_BLOCKS;
  for (const [block, re] of table) if (re.test(name)) return block;
  return OPTIONS_BLOCK;
}

/** A 0/1 parameter the tuner never searches: shown as a checkbox. */
export function isSwitch(p) {
  return !p.tunable && p.min === 0 && p.max === 1 && (p.default === 0 || p.default === 1);
}

/** [[block, [param, ...]], ...] in first-seen order, Options last. */
export function groupByBlock(controller, params) {
  const groups = new Map();
  for (const p of params) {
    const b = blockOf(controller, p.name);
    if (!groups.has(b)) groups.set(b, []);
    groups.get(b).push(p);
  }
  const out = [...groups].filter(([b]) => b !== OPTIONS_BLOCK);
  if (groups.has(OPTIONS_BLOCK)) out.push([OPTIONS_BLOCK, groups.get(OPTIONS_BLOCK)]);
  return out;
}
