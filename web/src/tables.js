// HTML tables from {columns: [...], rows: [[...], ...]} blocks of the data.
import { fmt } from './data.js';

export function renderTable(holderId, table, emptyMessage) {
  const holder = document.getElementById(holderId);
  if (!holder) return;
  holder.innerHTML = '';
  if (!table || !table.rows || table.rows.length === 0) {
    holder.className = 'missing';
    holder.textContent = emptyMessage;
    return;
  }
  const t = document.createElement('table');
  const head = t.createTHead().insertRow();
  for (const c of table.columns) {
    const th = document.createElement('th');
    th.textContent = c;
    head.appendChild(th);
  }
  const body = t.createTBody();
  for (const row of table.rows) {
    const tr = body.insertRow();
    for (const v of row) tr.insertCell().textContent = fmt(v, 5);
  }
  // A table wider than the page scrolls inside its own box, never the page.
  const scroll = document.createElement('div');
  scroll.className = 'table-scroll';
  scroll.appendChild(t);
  holder.appendChild(scroll);
}
