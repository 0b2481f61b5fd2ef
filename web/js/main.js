// Router (hash based: #/run, #/compare, #/runs, #/tuning, #/scenarios, each with a query),
// status line (GET /api/health every 15 s) and the token setting.
import * as api from './api.js';
import * as comparePage from './pages/compare.js';
import * as runPage from './pages/run.js';
import * as runsPage from './pages/runs.js';
import * as tuningPage from './pages/tuning.js';
import { clearErrors, showError } from './ui.js';

// Every page: name -> module with mount(main, query).
// The Scenarios page (and its schema form) loads when first opened: the other
// pages' first paint does not wait for modules it does not use.
const PAGES = { run: runPage, compare: comparePage, runs: runsPage, tuning: tuningPage, scenarios: () => import('./pages/scenarios.js') };

/** The view for an address that names no page: says so and links to the pages. */
const notFound = {
  mount(main, query, name) {
    const section = document.createElement('section');
    section.className = 'page page-not-found';
    section.innerHTML = '<h2>Page not found</h2><p>There is no page <code></code>. The pages are:</p><ul></ul>';
    section.querySelector('code').textContent = `#/${name}`;
    section.querySelector('ul').replaceChildren(...Object.keys(PAGES).map((p) => {
      const li = document.createElement('li');
      li.innerHTML = `<a href="#/${p}">${p[0].toUpperCase()}${p.slice(1)}</a>`;
      return li;
    }));
    main.replaceChildren(section);
    return null;
  },
};
let unmount = null;
let routed = 0;

async function route() {
  const mine = ++routed;
  const hash = location.hash.replace(/^#\/?/, '');
  const [name, queryString] = hash.split('?');
  // An empty address opens the Run page; an unknown one the not-found view.
  const page = name === '' ? 'run' : name;
  let view = PAGES[page] ?? notFound;
  if (typeof view === 'function') {
    try { view = await view(); } catch (e) { showError(e, `${page} page`); return; }
    if (mine !== routed) return;  // another address was opened meanwhile
  }
  if (unmount) unmount();
  unmount = null;
  // "plots drawn" marks belong to the page that made them (read by the browser test).
  performance.clearMarks();
  delete document.body.dataset.plotsDrawn;
  clearErrors();
  for (const a of document.querySelectorAll('nav a')) {
    if (a.dataset.page === page) a.setAttribute('aria-current', 'page');
    else a.removeAttribute('aria-current');
  }
  document.title = `vesseltune · ${PAGES[page] ? page : 'not found'}`;
  const main = document.getElementById('main');
  try {
    unmount = view.mount(main, new URLSearchParams(queryString || ''), page) || null;
  } catch (e) {
    showError(e, `${page} page`);
  }
}

async function health() {
  const pill = document.getElementById('status-health');
  try {
    const h = await api.health();
    pill.textContent = `server: ${h.status}`;
    pill.className = `pill ${h.status === 'ok' ? 'ok' : 'bad'}`;
    document.getElementById('status-version').textContent = `version ${h.version}`;
    document.getElementById('status-db').textContent = `database: ${h.db}`;
  } catch (e) {
    pill.textContent = `server: ${e.status === 0 ? 'unreachable' : e.describe()}`;
    pill.className = 'pill bad';
  }
}

const tokenInput = document.getElementById('token');
tokenInput.value = api.token();
tokenInput.addEventListener('change', () => api.setToken(tokenInput.value.trim()));

window.addEventListener('hashchange', route);
window.addEventListener('unhandledrejection', (e) => { showError(e.reason); e.preventDefault(); });
route();
health();
setInterval(health, 15000);
