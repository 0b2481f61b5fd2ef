// Router (hash based: #/run, #/compare, #/runs, #/tuning, each with a query),
// status line (GET /api/health every 15 s) and the token setting.
import * as api from './api.js';
import * as comparePage from './pages/compare.js';
import * as runPage from './pages/run.js';
import * as runsPage from './pages/runs.js';
import * as tuningPage from './pages/tuning.js';
import { clearErrors, showError } from './ui.js';

const PAGES = { run: runPage, compare: comparePage, runs: runsPage, tuning: tuningPage };
let unmount = null;

function route() {
  const hash = location.hash.replace(/^#\/?/, '');
  const [name, queryString] = hash.split('?');
  const page = PAGES[name] ? name : 'run';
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
  document.title = `vesseltune · ${page}`;
  const main = document.getElementById('main');
  try {
    unmount = PAGES[page].mount(main, new URLSearchParams(queryString || '')) || null;
  } catch (e) {
    showError(e, `${page} page`);
  }
}

async function health() {
  const pill = document.getElementById('status-health');
  try {
    const h = await api.get('/api/health');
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
