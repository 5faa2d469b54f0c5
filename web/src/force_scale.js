// The force scale of the 3D view: what a cylinder's width means in newtons at the present zoom
// (sample lines as wide as the cylinders of F_max, F_max/2 and the thinnest drawn), and what the
// colours mean.
import { fmt } from './data.js';
import { CLUSTER_COLOURS } from './network_view.js';

export function drawForceScale(holder, view) {
  const meta = view.meta;
  if (!holder || !meta) return;
  const perUnit = view.pixelsPerUnit(); // CSS pixels per scene unit at the view's centre
  const row = (fraction, text) => {
    const width = Math.max(1, 2 * view.cylinderRadius(fraction * meta.f_max_n) * perUnit);
    return `<div class="scale-row"><span class="scale-line" style="height:${width.toFixed(1)}px;`
      + `background:${CLUSTER_COLOURS[0]}"></span>${text}</div>`;
  };
  holder.innerHTML = '<div><b>width follows F</b> (at this zoom)</div>'
    + row(1, `F_max = ${fmt(meta.f_max_n, 3)} N`)
    + row(0.5, `F_max/2 = ${fmt(0.5 * meta.f_max_n, 3)} N`)
    + row(view.minWidthFraction, `F ≤ ${fmt(view.minWidthFraction * meta.f_max_n, 3)} N (thinnest)`)
    + '<div>colour: spanning cluster (list at top left);<br>grey, faint: in no spanning cluster</div>';
}
