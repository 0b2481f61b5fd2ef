// A form generated from a JSON Schema (the subset GET /api/schemas/scenario.json
// uses): objects as fieldsets, numbers with their unit (`x-unit`), bounds
// (minimum/maximum, exclusiveMinimum/Maximum) and default, strings, booleans,
// `enum` as a select, `const` as a fixed value, fixed-length number arrays as
// one row of inputs, other arrays as editable rows (add/remove within
// minItems/maxItems), `oneOf` discriminated by a `kind` const as a kind picker,
// other `oneOf`/`anyOf` as a choice of alternative (an object, a named preset,
// none), `$ref` into the same document, and an `if: {required: [...]}` /
// `then` / `else` at any object. Optional objects absent from the value are
// off until switched on. Every field checks itself while typing; `read()`
// gives the value and whether it is valid; the server's 422 `field` path
// ("scenario.reference.waypoints[2].x") is shown beside the field it names.
import { numberField } from './form.js';

let uid = 0;
const nextId = (p) => `sf${++uid}-${p.replace(/[^a-zA-Z0-9_-]/g, '_')}`;

/** `a.b[2].c` for the child `key` (a property name or an index) of `path`. */
function childPath(path, key) {
  if (typeof key === 'number') return `${path}[${key}]`;
  return path ? `${path}.${key}` : key;
}

function typeOf(schema) {
  const t = schema.type;
  if (Array.isArray(t)) return t.find((x) => x !== 'null') ?? 'null';
  if (t) return t;
  if (schema.properties) return 'object';
  if (schema.items) return 'array';
  if (schema.enum) return typeof schema.enum[0];
  return undefined;
}

function isObject(v) { return v !== null && typeof v === 'object' && !Array.isArray(v); }

export class SchemaForm {
  /**
   * @param {HTMLElement} container
   * @param {any} schema the root schema (its `$defs`/`definitions` resolve `$ref`s)
   * @param {any} value the initial value
   * @param {{omit?: string[], onChange?: () => void}} [options] top-level properties left out of the form
   */
  constructor(container, schema, value, { omit = [], onChange = () => {} } = {}) {
    this.root = schema;
    this.omit = new Set(omit);
    this.onChange = onChange;
    /** @type {Map<string, {setError: (m: string) => void, focus: () => void}>} path -> field */
    this.fields = new Map();
    this.container = container;
    this.editor = this.build(schema, value, '', true);
    container.replaceChildren(this.editor.el);
    // Every edit anywhere in the form (inputs bubble) is one change.
    container.addEventListener('input', () => this.onChange());
    container.addEventListener('change', () => this.onChange());
  }

  /** {value, ok}: the value the form holds; every invalid field is marked. */
  read() {
    const errors = [];
    const value = this.editor.get(errors);
    return { value, ok: errors.length === 0, errors };
  }

  clearErrors() { for (const f of this.fields.values()) f.setError(''); }

  /** Marks the field a server error names (after `prefix`); its nearest known ancestor when that field is not shown. */
  showServerError(field, message, prefix = 'scenario') {
    if (!field) return false;
    let path = field.startsWith(`${prefix}.`) ? field.slice(prefix.length + 1) : field;
    while (path) {
      const f = this.fields.get(path);
      if (f) { f.setError(message); f.focus(); return true; }
      const cut = Math.max(path.lastIndexOf('.'), path.lastIndexOf('['));
      path = cut > 0 ? path.slice(0, cut) : '';
    }
    return false;
  }

  resolve(schema) {
    let s = schema;
    for (let guard = 0; s && s.$ref && guard < 32; guard++) {
      const parts = s.$ref.replace(/^#\/?/, '').split('/').filter(Boolean).map((p) => p.replace(/~1/g, '/').replace(/~0/g, '~'));
      let target = this.root;
      for (const p of parts) target = target?.[p];
      if (!target) throw new Error(`the schema has no ${s.$ref}`);
      const { $ref, ...rest } = s;
      s = { ...target, ...rest };
    }
    return s || {};
  }

  /** The object schema with its if/then/else branch merged in, for this value. */
  effective(schema, value) {
    const s = this.resolve(schema);
    if (!s.if || !(s.then || s.else)) return s;
    const needed = s.if.required || [];
    const holds = isObject(value) && needed.every((k) => k in value);
    const branch = holds ? s.then : s.else;
    if (!branch) return s;
    return {
      ...s,
      properties: { ...s.properties, ...branch.properties },
      required: [...new Set([...(s.required || []), ...(branch.required || [])])],
    };
  }

  /** A value to start a new item or an optional object with: defaults, examples, required parts. */
  initial(schema) {
    const s = this.resolve(schema);
    if ('const' in s) return s.const;
    if ('default' in s) return structuredClone(s.default);
    if (s.examples?.length) return structuredClone(s.examples[0]);
    const alternatives = s.oneOf || s.anyOf;
    if (alternatives) return this.initial(alternatives.find((b) => this.resolve(b).type !== 'null') ?? alternatives[0]);
    if (s.enum) return s.enum[0];
    switch (typeOf(s)) {
      case 'object': {
        const e = this.effective(s, {});
        const out = {};
        for (const k of e.required || []) if (e.properties?.[k]) out[k] = this.initial(e.properties[k]);
        return out;
      }
      case 'array': return Array.from({ length: s.minItems || 0 }, () => this.initial(s.items || {}));
      case 'number': case 'integer': return s.minimum ?? (s.exclusiveMinimum !== undefined ? s.exclusiveMinimum + 1 : 0);
      case 'boolean': return false;
      case 'string': return '';
      default: return null;
    }
  }

  /** An editor {el, get(errors)} for `schema` holding `value` at `path`. */
  build(schema, value, path, required, label) {
    const s = this.resolve(schema);
    const title = label ?? s.title ?? path.split('.').pop() ?? '';
    if ('const' in s) return { el: document.createTextNode(''), get: () => s.const };
    if (s.oneOf || s.anyOf) return this.choice(s, value, path, required, title);
    if (s.enum) return this.enumField(s, value, path, required, title);
    switch (typeOf(s)) {
      case 'object': return this.object(s, value, path, title);
      case 'array': return this.array(s, value, path, required, title);
      case 'number': case 'integer': return this.number(s, value, path, required, title);
      case 'boolean': return this.boolean(s, value, path, title);
      case 'null': return { el: document.createTextNode(''), get: () => null };
      default: return this.text(s, value, path, required, title);
    }
  }

  register(path, setError, focus) { this.fields.set(path, { setError, focus }); }

  number(s, value, path, required, title) {
    const min = s.minimum ?? s.exclusiveMinimum;
    const max = s.maximum ?? s.exclusiveMaximum;
    const f = numberField({
      name: path, label: title, value: value ?? undefined, min, max, unit: s['x-unit'], doc: s.description,
      step: s.type === 'integer' ? 1 : 'any', placeholder: s.default !== undefined ? String(s.default) : undefined,
      required, showDoc: false,
    });
    // The exact value (numberField shows 12 digits): an unedited field must give back what it got.
    if (typeof value === 'number') f.input.value = String(value);
    const inclusive = f.value;
    // numberField checks inclusive bounds; the schema may say exclusive, or integer.
    f.value = () => {
      const v = inclusive();
      if (v === undefined) return v;
      if (s.type === 'integer' && !Number.isInteger(v)) throw new Error('must be an integer');
      if (s.exclusiveMinimum !== undefined && v <= s.exclusiveMinimum) throw new Error(`must be > ${s.exclusiveMinimum}`);
      if (s.exclusiveMaximum !== undefined && v >= s.exclusiveMaximum) throw new Error(`must be < ${s.exclusiveMaximum}`);
      return v;
    };
    f.wrap.dataset.path = path;
    if (s.default !== undefined) f.input.title += `\ndefault: ${s.default}`;
    this.register(path, (m) => f.setError(m), () => f.input.focus());
    return {
      el: f.wrap,
      get(errors) {
        if (!f.check()) { errors.push(path); return undefined; }
        return f.value();
      },
    };
  }

  text(s, value, path, required, title) {
    const id = nextId(path);
    const wrap = document.createElement('div');
    wrap.className = 'field';
    wrap.dataset.path = path;
    wrap.innerHTML = `<label for="${id}"></label><input id="${id}" type="text" autocomplete="off"><span class="field-error" aria-live="polite"></span>`;
    wrap.querySelector('label').textContent = title;
    const input = wrap.querySelector('input');
    input.value = value ?? '';
    if (s.default !== undefined) input.placeholder = String(s.default);
    if (s.description) input.title = s.description;
    if (s.maxLength) input.maxLength = s.maxLength;
    const setError = (m) => {
      wrap.classList.toggle('invalid', Boolean(m));
      input.setAttribute('aria-invalid', m ? 'true' : 'false');
      wrap.querySelector('.field-error').textContent = m || '';
    };
    const check = () => {
      const v = input.value;
      if (v === '' && !required) return '';
      if ((s.minLength ?? (required ? 1 : 0)) > v.length) return required && v === '' ? 'required' : `at least ${s.minLength} characters`;
      if (s.pattern && !new RegExp(s.pattern, 'u').test(v)) return `must match ${s.pattern}`;
      return '';
    };
    input.addEventListener('input', () => setError(check()));
    this.register(path, setError, () => input.focus());
    return {
      el: wrap,
      get(errors) {
        const m = check();
        setError(m);
        if (m) { errors.push(path); return undefined; }
        return input.value === '' && !required ? undefined : input.value;
      },
    };
  }

  boolean(s, value, path, title) {
    const wrap = document.createElement('div');
    wrap.className = 'field switch';
    wrap.dataset.path = path;
    wrap.innerHTML = '<label class="check"><input type="checkbox"> <span></span></label>';
    wrap.querySelector('span').textContent = title;
    const input = wrap.querySelector('input');
    input.checked = Boolean(value ?? s.default);
    if (s.description) wrap.title = s.description;
    return { el: wrap, get: () => input.checked };
  }

  enumField(s, value, path, required, title) {
    const id = nextId(path);
    const wrap = document.createElement('div');
    wrap.className = 'field';
    wrap.dataset.path = path;
    wrap.innerHTML = `<label for="${id}"></label><select id="${id}"></select><span class="field-error" aria-live="polite"></span>`;
    wrap.querySelector('label').textContent = title;
    const select = wrap.querySelector('select');
    const options = required ? s.enum : [undefined, ...s.enum];
    select.replaceChildren(...options.map((v, i) => {
      const o = document.createElement('option');
      o.value = String(i);
      o.textContent = v === undefined ? `(default${s.default !== undefined ? `: ${s.default}` : ''})` : String(v);
      return o;
    }));
    const at = options.findIndex((v) => v === (value ?? (required ? s.default ?? s.enum[0] : undefined)));
    select.value = String(Math.max(0, at));
    if (s.description) select.title = s.description;
    const setError = (m) => { wrap.classList.toggle('invalid', Boolean(m)); wrap.querySelector('.field-error').textContent = m || ''; };
    this.register(path, setError, () => select.focus());
    return { el: wrap, get: () => options[Number(select.value)] };
  }

  object(schema, value, path, title) {
    const v = isObject(value) ? value : {};
    const s = this.effective(schema, v);
    const box = document.createElement('fieldset');
    box.className = 'sf-object';
    box.dataset.path = path;
    box.innerHTML = '<legend></legend><p class="hint sf-doc" hidden></p><span class="field-error sf-group-error" aria-live="polite"></span><div class="grid sf-scalars"></div><div class="sf-groups"></div>';
    box.querySelector('legend').textContent = title;
    if (s.description) { const d = box.querySelector('.sf-doc'); d.textContent = s.description; d.hidden = false; }
    const scalars = box.querySelector('.sf-scalars');
    const groups = box.querySelector('.sf-groups');
    const groupError = box.querySelector('.sf-group-error');
    this.register(path, (m) => { groupError.textContent = m || ''; }, () => box.scrollIntoView({ block: 'nearest' }));
    const required = new Set(s.required || []);
    /** @type {[string, {get: (errors: string[]) => any}][]} */
    const children = [];
    for (const [key, prop] of Object.entries(s.properties || {})) {
      if (!path && this.omit.has(key)) continue;
      const p = this.resolve(prop);
      if (p.readOnly) continue;
      const kp = childPath(path, key);
      const isGroup = typeOf(p) === 'object' || (typeOf(p) === 'array' && !this.isRow(p)) || p.oneOf || p.anyOf;
      let editor;
      if (isGroup && !required.has(key) && !(key in v) && typeOf(p) === 'object' && !p.oneOf && !p.anyOf) {
        editor = this.optional(p, kp, p.title ?? key);
      } else {
        editor = this.build(p, v[key], kp, required.has(key), p.title ?? key);
      }
      (isGroup ? groups : scalars).appendChild(editor.el);
      children.push([key, editor]);
    }
    if (!scalars.children.length) scalars.remove();
    return {
      el: box,
      get(errors) {
        const out = {};
        for (const [key, e] of children) {
          const x = e.get(errors);
          if (x !== undefined) out[key] = x;
        }
        return out;
      },
    };
  }

  /** An optional object the value does not have: off (left out) until switched on. */
  optional(s, path, title) {
    const wrap = document.createElement('div');
    wrap.className = 'sf-optional';
    wrap.dataset.path = path;
    wrap.innerHTML = '<label class="check"><input type="checkbox"> <span></span></label><div class="sf-optional-body"></div>';
    wrap.querySelector('span').textContent = `${title} (off)`;
    const box = wrap.querySelector('input');
    box.dataset.optional = path;
    const body = wrap.querySelector('.sf-optional-body');
    let editor = null;
    box.addEventListener('change', () => {
      wrap.querySelector('span').textContent = `${title}${box.checked ? '' : ' (off)'}`;
      if (box.checked) {
        editor = this.build(s, this.initial(s), path, true, title);
        body.replaceChildren(editor.el);
      } else {
        editor = null;
        body.replaceChildren();
      }
    });
    return { el: wrap, get: (errors) => (editor ? editor.get(errors) : undefined) };
  }

  /** A fixed-length array of numbers (a 3-vector): one row of inputs. */
  isRow(s) {
    const items = this.resolve(s.items || {});
    return s.minItems !== undefined && s.minItems === s.maxItems && s.maxItems <= 6
      && ['number', 'integer'].includes(typeOf(items));
  }

  array(s, value, path, required, title) {
    const present = Array.isArray(value);
    const list = present ? value : (required ? this.initial(s) : []);
    if (this.isRow(s)) return this.vector(s, list, path, title);
    const box = document.createElement('fieldset');
    box.className = 'sf-array';
    box.dataset.path = path;
    box.innerHTML = '<legend></legend><p class="hint sf-doc" hidden></p><span class="field-error sf-group-error" aria-live="polite"></span><ol class="sf-rows"></ol><button type="button" class="sf-add"></button>';
    box.querySelector('legend').textContent = title;
    if (s.description) { const d = box.querySelector('.sf-doc'); d.textContent = s.description; d.hidden = false; }
    const rows = box.querySelector('.sf-rows');
    const add = box.querySelector('.sf-add');
    add.textContent = `Add ${this.resolve(s.items || {}).title?.toLowerCase() ?? 'row'}`;
    const groupError = box.querySelector('.sf-group-error');
    this.register(path, (m) => { groupError.textContent = m || ''; }, () => add.focus());
    /** @type {{li: HTMLElement, editor: {get: (errors: string[]) => any}}[]} */
    let items = [];
    const min = s.minItems ?? 0;
    const max = s.maxItems ?? Infinity;
    const refresh = () => {
      add.disabled = items.length >= max;
      items.forEach((it, i) => {
        it.li.querySelector('.sf-remove').disabled = items.length <= min;
        it.li.querySelector('.sf-index').textContent = String(i + 1);
      });
    };
    const values = () => items.map((it) => it.editor.get([]));
    // Rows are rebuilt on add/remove so each row's path is its index.
    const render = (vals) => {
      for (const key of [...this.fields.keys()]) if (key.startsWith(`${path}[`)) this.fields.delete(key);
      items = vals.map((item, i) => {
        const li = document.createElement('li');
        li.className = 'sf-row';
        li.innerHTML = '<span class="sf-index"></span><div class="sf-row-body"></div><button type="button" class="sf-remove link" title="Remove this row">remove</button>';
        const editor = this.build(s.items || {}, item, childPath(path, i), true, `${i + 1}`);
        li.querySelector('.sf-row-body').appendChild(editor.el);
        li.querySelector('.sf-remove').addEventListener('click', () => {
          const now = values();
          now.splice(i, 1);
          render(now);
          this.onChange();
        });
        return { li, editor };
      });
      rows.replaceChildren(...items.map((it) => it.li));
      refresh();
    };
    add.addEventListener('click', () => {
      const now = values();
      // A new row starts where the last one is (a path's next waypoint), else at the item's defaults.
      now.push(now.length ? structuredClone(now[now.length - 1]) : this.initial(s.items || {}));
      render(now);
      items[items.length - 1].li.querySelector('input, select')?.focus();
      this.onChange();
    });
    render(list);
    return {
      el: box,
      get: (errors) => {
        const out = items.map((it) => it.editor.get(errors));
        if (out.length < min || out.length > max) {
          groupError.textContent = `needs ${min} to ${max} rows`;
          errors.push(path);
        } else groupError.textContent = '';
        return out.length || required || present ? out : undefined;
      },
    };
  }

  vector(s, list, path, title) {
    const box = document.createElement('div');
    box.className = 'field sf-vector';
    box.dataset.path = path;
    box.innerHTML = '<span class="sf-vector-label"></span><span class="sf-vector-inputs"></span><span class="field-error sf-group-error" aria-live="polite"></span>';
    box.querySelector('.sf-vector-label').textContent = title;
    if (s.description) box.title = s.description;
    const items = this.resolve(s.items || {});
    const names = s.maxItems === 3 ? ['x', 'y', 'ψ'] : null;
    const editors = [];
    for (let i = 0; i < s.maxItems; i++) {
      // The unit and the default are the array's (one per axis).
      // "m, m, rad": one unit per axis.
      const units = String(items['x-unit'] ?? s['x-unit'] ?? '').split(/,\s*/);
      const unit = units.length === s.maxItems ? units[i] : units[0];
      const item = { ...items, 'x-unit': unit || undefined, default: items.default ?? s.default?.[i] };
      const e = this.number(item, list[i], childPath(path, i), true, names ? names[i] : `[${i}]`);
      box.querySelector('.sf-vector-inputs').appendChild(e.el);
      editors.push(e);
    }
    const groupError = box.querySelector('.sf-group-error');
    this.register(path, (m) => { groupError.textContent = m || ''; }, () => box.querySelector('input')?.focus());
    return { el: box, get: (errors) => editors.map((e) => e.get(errors)) };
  }

  /** oneOf/anyOf: the alternative the value matches, and a picker to change it. */
  choice(s, value, path, required, title) {
    const branches = (s.oneOf || s.anyOf).map((b) => this.resolve(b));
    const kindOf = (b) => b.properties?.kind && this.resolve(b.properties.kind).const;
    const byKind = branches.every((b) => kindOf(b) !== undefined);
    const label = (b, i) => {
      if (byKind) return kindOf(b);
      if (typeOf(b) === 'null') return 'none';
      if (b.enum) return b.title ?? 'preset';
      return b.title ?? typeOf(b) ?? `option ${i + 1}`;
    };
    const matches = (b, v) => {
      if (byKind) return isObject(v) && v.kind === kindOf(b);
      if (v === null || v === undefined) return typeOf(b) === 'null';
      if (b.enum) return b.enum.includes(v);
      if (typeOf(b) === 'object') return isObject(v);
      return typeof v === typeOf(b);
    };
    // Absent and optional: left out (not "none", which is a value of its own).
    let at = value === undefined && !required ? -1 : branches.findIndex((b) => matches(b, value));
    if (at < 0 && (value !== undefined || required)) at = 0;
    const box = document.createElement('fieldset');
    box.className = 'sf-choice';
    box.dataset.path = path;
    const id = nextId(`${path}-choice`);
    box.innerHTML = `<legend></legend><p class="hint sf-doc" hidden></p><label class="sf-picker" for="${id}"><span></span><select id="${id}"></select></label><div class="sf-branch-doc hint"></div><div class="sf-branch"></div>`;
    box.querySelector('legend').textContent = title;
    if (s.description) { const d = box.querySelector('.sf-doc'); d.textContent = s.description; d.hidden = false; }
    box.querySelector('.sf-picker span').textContent = byKind ? 'kind' : 'as';
    const select = box.querySelector('select');
    select.dataset.choice = path;
    const opts = branches.map((b, i) => ({ value: String(i), text: label(b, i) }));
    if (!required) opts.unshift({ value: '-1', text: '(not set)' });
    select.replaceChildren(...opts.map((o) => {
      const el = document.createElement('option');
      el.value = o.value;
      el.textContent = o.text;
      return el;
    }));
    select.value = String(at);
    const slot = box.querySelector('.sf-branch');
    let editor = null;
    const show = (i, v) => {
      for (const key of [...this.fields.keys()]) if (key.startsWith(`${path}.`) || key.startsWith(`${path}[`)) this.fields.delete(key);
      const b = branches[i];
      // An object shows its own description; other alternatives (a preset name) theirs here.
      box.querySelector('.sf-branch-doc').textContent = b && typeOf(b) !== 'object' ? b.description ?? '' : '';
      if (!b) { editor = null; slot.replaceChildren(); return; }
      editor = this.build(b, v, path, true, byKind ? `${title}: ${kindOf(b)}` : label(b, i));
      // A branch object shows its fields directly under the picker.
      if (editor.el instanceof HTMLFieldSetElement) editor.el.classList.add('sf-flat');
      slot.replaceChildren(editor.el);
    };
    show(at, value ?? (at >= 0 ? this.initial(branches[at]) : undefined));
    select.addEventListener('change', () => {
      const i = Number(select.value);
      const b = branches[i];
      let start;
      if (b && typeOf(b) === 'object') {
        // Carry over the fields the new kind shares with the old (x0, y0, speed ...).
        const old = editor ? editor.get([]) : {};
        const fresh = this.initial(b);
        start = isObject(old) ? { ...fresh } : fresh;
        if (isObject(old) && isObject(fresh)) {
          for (const k of Object.keys(this.effective(b, fresh).properties || {})) if (k !== 'kind' && old[k] !== undefined) start[k] = old[k];
        }
      } else if (b) start = this.initial(b);
      show(i, start);
    });
    this.register(path, (m) => { box.querySelector('.sf-branch-doc').textContent = m || ''; }, () => select.focus());
    return { el: box, get: (errors) => (editor ? editor.get(errors) : undefined) };
  }
}
