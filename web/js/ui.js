// Small DOM helpers shared by the pages: readable error banners, busy state.
import { ApiError } from './api.js';

/** Shows an error as one readable line in the banner (never a blank page). */
export function showError(err, context) {
  const box = document.getElementById('errors');
  const line = document.createElement('p');
  const text = err instanceof ApiError ? err.describe() : (err && err.message) || String(err);
  line.textContent = context ? `${context}: ${text}` : text;
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'close';
  close.textContent = '×';
  close.setAttribute('aria-label', 'Dismiss');
  close.addEventListener('click', () => line.remove());
  line.appendChild(close);
  box.appendChild(line);
  while (box.children.length > 4) box.firstChild.remove();
}

export function clearErrors() { document.getElementById('errors').replaceChildren(); }

/** Element from an HTML string (the string holds no user data). */
/** @param {string} markup @returns {any} the element (pages set its dataset, value, ...) */
export function html(markup) {
  const t = document.createElement('template');
  t.innerHTML = markup.trim();
  return t.content.firstElementChild;
}

/** Runs `work` with `button` disabled and a busy note; errors go to the banner. */
export async function busy(button, label, work) {
  const old = button.textContent;
  button.disabled = true;
  button.textContent = label;
  document.body.classList.add('busy');
  try {
    return await work();
  } finally {
    button.disabled = false;
    button.textContent = old;
    document.body.classList.remove('busy');
  }
}

export function formatTime(value) {
  if (!value) return '';
  const d = typeof value === 'number' ? new Date(value * (value < 1e12 ? 1000 : 1)) : new Date(value);
  return Number.isNaN(d.getTime()) ? String(value) : d.toLocaleString();
}

/** ITAE [x, y, psi] of a run (eq. 65, against eta_d). @param {import('./api.js').Run} run */
export function runItae(run) {
  return run.itae;
}

/** `table` inside a horizontally scrolling box, so wide tables never widen the page. */
export function scrollable(table) {
  const wrap = document.createElement('div');
  wrap.className = 'table-wrap';
  wrap.appendChild(table);
  return wrap;
}
