// Form fields generated from a parameter schema (GET /api/controllers/{name}:
// name, default, min, max, unit, doc, tunable), checked while typing so that
// invalid input is marked before anything is sent; the server's 422 `field`
// is shown beside the field it names.

import { groupByBlock, isSwitch } from './blocks.js';

let uid = 0;

/**
 * A labelled number input with unit, tooltip, its one-line doc (`showDoc`) and an error slot.
 * @param {{name: string, label?: string, value?: number | string, min?: number, max?: number, unit?: string,
 *   doc?: string, step?: number | string, placeholder?: string, required?: boolean, showDoc?: boolean}} field
 */
export function numberField({ name, label, value, min, max, unit, doc, step = 'any', placeholder, required = true, showDoc = false }) {
  const id = `f${++uid}-${name.replace(/[^a-zA-Z0-9_-]/g, '_')}`;
  const wrap = document.createElement('div');
  wrap.className = 'field';
  wrap.dataset.field = name;
  const bounds = min !== undefined && max !== undefined ? `[${min}, ${max}]` : '';
  wrap.innerHTML = `<label for="${id}"></label>
    <span class="input-row"><input id="${id}" name="${name}" type="number" inputmode="decimal">
    <span class="unit"></span></span>
    <span class="field-error" id="${id}-err" aria-live="polite"></span>`;
  const labelEl = wrap.querySelector('label');
  labelEl.textContent = label ?? name;
  const input = wrap.querySelector('input');
  input.step = step;
  if (min !== undefined) input.min = min;
  if (max !== undefined) input.max = max;
  // 12 significant digits hide binary noise (37.980000000000004) without losing a typed value.
  if (value !== undefined && value !== null && value !== '') input.value = String(Number(Number(value).toPrecision(12)));
  if (placeholder !== undefined) input.placeholder = placeholder;
  input.required = required;
  input.setAttribute('aria-describedby', `${id}-err`);
  const tip = [doc, unit ? `unit: ${unit}` : '', bounds ? `bounds: ${bounds}` : ''].filter(Boolean).join('\n');
  if (tip) { input.title = tip; labelEl.title = tip; }
  wrap.querySelector('.unit').textContent = unit || '';
  if (showDoc && doc) wrap.querySelector('.input-row').after(docLine(doc));
  const field = {
    name, wrap, input, min, max, required,
    /** The value, or throws a message naming what is wrong. */
    value() {
      const raw = input.value.trim();
      if (raw === '') {
        if (required) throw new Error('required');
        return undefined;
      }
      const v = Number(raw);
      if (!Number.isFinite(v) || input.validity.badInput) throw new Error('must be a finite number');
      if (min !== undefined && v < min) throw new Error(`must be ≥ ${min}`);
      if (max !== undefined && v > max) throw new Error(`must be ≤ ${max}`);
      return v;
    },
    setError(message) {
      wrap.classList.toggle('invalid', Boolean(message));
      input.setAttribute('aria-invalid', message ? 'true' : 'false');
      wrap.querySelector('.field-error').textContent = message || '';
    },
    check() {
      try { field.value(); field.setError(''); return true; } catch (e) { field.setError(e.message); return false; }
    },
  };
  input.addEventListener('input', () => field.check());
  return field;
}

function docLine(text) {
  const p = document.createElement('span');
  p.className = 'field-doc';
  p.textContent = text;
  return p;
}

/** A 0/1 switch as a checkbox, with the same interface as a number field. */
export function switchField({ name, value, doc }) {
  const id = `f${++uid}-${name.replace(/[^a-zA-Z0-9_-]/g, '_')}`;
  const wrap = document.createElement('div');
  wrap.className = 'field switch';
  wrap.dataset.field = name;
  wrap.innerHTML = `<label class="check" for="${id}"><input id="${id}" name="${name}" type="checkbox"> <span></span></label>
    <span class="field-error" id="${id}-err" aria-live="polite"></span>`;
  wrap.querySelector('label span').textContent = name;
  const input = wrap.querySelector('input');
  input.checked = Number(value) === 1;
  input.setAttribute('aria-describedby', `${id}-err`);
  if (doc) wrap.querySelector('label').after(docLine(doc));
  const field = {
    name, wrap, input,
    value() { return input.checked ? 1 : 0; },
    setError(message) {
      wrap.classList.toggle('invalid', Boolean(message));
      wrap.querySelector('.field-error').textContent = message || '';
    },
    check() { field.setError(''); return true; },
  };
  return field;
}

/** A group of fields with one submit-time check and server-error mapping. */
export class FieldSet {
  constructor() { this.fields = new Map(); }

  add(field, ...aliases) {
    this.fields.set(field.name, field);
    for (const a of aliases) this.fields.set(a, field);
    return field;
  }

  /** {values: {name: number}, ok}; marks every invalid field. @param {string[]} [names] */
  read(names) {
    /** @type {Record<string, number>} */
    const values = {};
    let ok = true;
    for (const [key, f] of this.fields) {
      if (key !== f.name || (names && !names.includes(key))) continue;
      if (!f.check()) { ok = false; continue; }
      const v = f.value();
      if (v !== undefined) values[key] = v;
    }
    return { values, ok };
  }

  clearErrors() { for (const f of this.fields.values()) f.setError(''); }

  firstInvalid() {
    for (const f of this.fields.values()) if (f.wrap.classList.contains('invalid')) return f;
    return null;
  }

  /**
   * Shows a server error beside the field it names ("params.kp_1", "overrides.T",
   * "scenario.T"...): the longest known suffix wins. Returns false when no field matches.
   */
  showServerError(field, message) {
    if (!field) return false;
    const parts = field.split('.');
    for (let i = 0; i < parts.length; i++) {
      const key = parts.slice(i).join('.');
      const f = this.fields.get(key);
      if (f) {
        f.setError(message);
        f.input.focus();
        return true;
      }
    }
    return false;
  }
}

/**
 * Fields for every parameter of a controller schema inside `container`, one
 * fieldset per block of the controller (blocks.js), switches as checkboxes,
 * each with its unit and its one-line doc visible.
 * @param {HTMLElement} container @param {import('./api.js').Controller} schema
 * @param {Record<string, number>} [values]
 */
export function schemaFields(container, schema, values = {}) {
  const set = new FieldSet();
  container.replaceChildren();
  for (const [block, params] of groupByBlock(schema.name, schema.params)) {
    const group = document.createElement('fieldset');
    group.className = 'param-block';
    group.dataset.block = block;
    group.innerHTML = '<legend></legend><div class="grid"></div>';
    group.querySelector('legend').textContent = block;
    const grid = group.querySelector('.grid');
    for (const p of params) {
      const value = values[p.name] ?? p.default;
      const f = isSwitch(p)
        ? switchField({ name: p.name, value, doc: p.doc })
        : numberField({
          name: p.name,
          label: p.name,
          value,
          min: p.min,
          max: p.max,
          unit: p.unit,
          doc: p.doc,
          showDoc: true,
        });
      f.wrap.dataset.tunable = p.tunable ? '1' : '0';
      if (!isSwitch(p)) f.input.title = `${p.doc || ''}${p.tunable ? ' (tunable)' : ''}\ndefault: ${p.default}; bounds [${p.min}, ${p.max}]`;
      grid.appendChild(f.wrap);
      set.add(f, `params.${p.name}`);
    }
    container.appendChild(group);
  }
  return set;
}

/** A <select> filled with `options` [{value, label}]. */
export function fillSelect(select, options, selected) {
  select.replaceChildren(...options.map((o) => {
    const opt = document.createElement('option');
    opt.value = o.value;
    opt.textContent = o.label ?? o.value;
    if (o.title) opt.title = o.title;
    return opt;
  }));
  if (selected !== undefined && options.some((o) => o.value === selected)) select.value = selected;
}
