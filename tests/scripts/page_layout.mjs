// Layout checks of a report page, for both browser tests: tick labels that say their tick's
// value, no horizontal scroll of the page at its 1400 px width, roses whose labels are off the
// data, a 3D view that the network fills, its axis triad and the box's drawn size. Each reads what
// the browser drew (rendered text, scroll sizes, pixels).

// Every rendered tick label of every figure, read back as a number, against the value its tick
// stands at (plotly's tick object bound to the label).
// Numbers are compared to 1e-6 relative: a label must be the tick's value, not a rounding of an
// odd value (0.2409 for 0.24087...) nor one digit of it ("2" for 20 on a log axis). Returns
// {checked: labels read, bad: the mismatches as text}.
export function tickLabelMismatches(page) {
  return page.evaluate(() => {
    const SI = { k: 1e3, M: 1e6, G: 1e9, B: 1e9, T: 1e12, m: 1e-3, 'µ': 1e-6, 'μ': 1e-6, n: 1e-9, p: 1e-12 };
    // A label's text with superscripts (tspans raised by a negative dy) written as ^(...).
    const textOf = (node) => {
      let out = '';
      for (const c of node.childNodes) {
        if (c.nodeType === 3) out += c.textContent;
        else if (c.nodeType === 1) {
          const raised = parseFloat(c.getAttribute('dy') || '0') < 0 || /super/.test(c.getAttribute('style') || '');
          out += raised ? `^(${textOf(c)})` : textOf(c);
        }
      }
      return out;
    };
    const number = (label) => {
      const t = label.replace(/[\u2212\u2013]/g, '-').replace(/[°\s,\u200b]/g, '');
      let m = t.match(/^(?:([-\d.]+)[x×])?10\^\(([-\d.]+)\)$/);
      if (m) return (m[1] === undefined ? 1 : +m[1]) * 10 ** +m[2];
      if (t === '10') return 10;
      m = t.match(/^([-\d.]+(?:e[-+]?\d+)?)([kMGBTmµμnp]?)$/i);
      if (m) return +m[1] * (m[2] ? SI[m[2]] : 1);
      return NaN;
    };
    const bad = [];
    let checked = 0;
    for (const [id, gd] of Object.entries(window.gougeReport.figures)) {
      const fl = gd._fullLayout;
      const axes = [];
      for (const key of Object.keys(fl)) {
        if (/^[xy]axis\d*$/.test(key)) axes.push([fl[key], gd.querySelectorAll(`.cartesianlayer g.${fl[key]._id}tick > text`)]);
        if (/^polar\d*$/.test(key)) {
          const sub = fl[key]._subplot;
          axes.push([sub.radialAxis, gd.querySelectorAll(`.${key} .radial-axis g.xtick > text`)]);
          axes.push([sub.angularAxis, gd.querySelectorAll(`.${key} .angular-axis g.angularaxistick > text`)]);
        }
      }
      for (const [ax, labels] of axes) {
        if (!ax || !ax.visible || !ax.showticklabels || ax.type === 'category') continue;
        for (const el of labels) {
          const tick = el.__data__;
          if (!tick || typeof tick.x !== 'number') continue;
          const value = ax.type === 'log' ? 10 ** tick.x : tick.x;
          const label = textOf(el);
          if (label === '') continue; // no label at this tick
          const shown = number(label);
          checked++;
          const tolerance = 1e-6 * Math.max(Math.abs(value), Math.abs(shown)) + 1e-12 * (Math.abs(ax.dtick) || 1);
          if (!(Math.abs(shown - value) <= tolerance)) bad.push(`${id} ${ax._name || ax._id}: "${label}" at ${value}`);
        }
      }
    }
    return { checked, bad };
  });
}

// How far the page scrolls sideways at the viewport's width (0: not at all), and that width.
export function horizontalOverflow(page) {
  return page.evaluate(() => {
    const doc = document.scrollingElement;
    return { page: doc.scrollWidth - doc.clientWidth, viewport: window.innerWidth };
  });
}

// Canvas pixels that differ from the 3D view's background by more than a little, as a mask.
function litMask() {
  const view = window.gougeReport.view;
  view.render();
  const src = view.canvas;
  const c = document.createElement('canvas');
  c.width = src.width; c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const px = ctx.getImageData(0, 0, c.width, c.height).data;
  const mask = new Uint8Array(c.width * c.height);
  for (let k = 0; k < mask.length; k++) {
    mask[k] = Math.abs(px[4 * k] - 0x11) + Math.abs(px[4 * k + 1] - 0x15) + Math.abs(px[4 * k + 2] - 0x1a) > 30 ? 1 : 0;
  }
  return { mask, width: c.width, height: c.height, px };
}

// litMask() with no contact drawn (the threshold above F_max), the threshold restored after.
function litMaskWithoutContacts(litMaskFn) {
  const g = window.gougeReport;
  g.setThreshold(2 * g.view.meta.f_max_n, 'all');
  const m = litMaskFn();
  g.setThresholdRel(0, 'all');
  return m;
}

// How many pixels of the 3D view's canvas are lit (differ from the background).
export function litPixelCount(page) {
  return page.evaluate((lit) => {
    const { mask } = new Function(`return (${lit})`)()();
    let n = 0;
    for (const v of mask) n += v;
    return n;
  }, litMask.toString());
}

// In view `which`, the fraction of the canvas width and height that the pixels lit by the whole
// embedded network span (lit with it, dark without it: the box's edges and the axis triad are
// left out), and the camera's kind.
export function networkFill(page, which) {
  return page.evaluate(([w, lit]) => {
    const litMaskFn = new Function(`return (${lit})`)();
    const g = window.gougeReport;
    g.setView(w);
    g.setThresholdRel(0, 'all');
    const on = litMaskFn();
    g.setThreshold(2 * g.view.meta.f_max_n, 'all');
    const off = litMaskFn();
    g.setThresholdRel(0, 'all');
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let y = 0; y < on.height; y++) {
      for (let x = 0; x < on.width; x++) {
        const k = y * on.width + x;
        if (on.mask[k] && !off.mask[k]) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
      }
    }
    return { width: (x1 - x0 + 1) / on.width, height: (y1 - y0 + 1) / on.height,
      orthographic: !!g.view.camera.isOrthographicCamera };
  }, [which, litMask.toString()]);
}

// With no contact drawn, the white pixels of the lower left corner (size x size canvas pixels):
// the axis triad's arrows and labels (the box's edges are grey, the clusters coloured).
export function triadPixels(page, size) {
  return page.evaluate(([s, lit, empty]) => {
    const { px, width, height } = new Function(`return (${empty})`)()(new Function(`return (${lit})`)());
    let white = 0;
    for (let y = height - s; y < height; y++) {
      for (let x = 0; x < s; x++) {
        const k = 4 * (y * width + x);
        if (px[k] > 225 && px[k + 1] > 225 && px[k + 2] > 225) white++;
      }
    }
    return white;
  }, [size, litMask.toString(), litMaskWithoutContacts.toString()]);
}

// For polar figures: the radial tick labels that an outline of the data passes through. Points
// along every drawn trace line, in page coordinates, against each label's box shrunk by a pixel.
export function polarLabelsOnData(page, ids) {
  return page.evaluate((figureIds) => {
    const hits = [];
    for (const id of figureIds) {
      const gd = document.getElementById(id);
      const boxes = [...gd.querySelectorAll('.polarlayer .radial-axis text')]
        .map((el) => ({ text: el.textContent, r: el.getBoundingClientRect() })).filter((b) => b.r.width > 0);
      for (const path of gd.querySelectorAll('.polarlayer .scatterlayer path.js-line')) {
        const m = path.getScreenCTM(), length = path.getTotalLength();
        for (let t = 0; t <= length; t += 1) {
          const p = path.getPointAtLength(t);
          const x = m.a * p.x + m.c * p.y + m.e, y = m.b * p.x + m.d * p.y + m.f;
          for (const b of boxes) {
            if (!b.hit && x > b.r.left + 1 && x < b.r.right - 1 && y > b.r.top + 1 && y < b.r.bottom - 1) {
              hits.push(`${id}: "${b.text}"`); b.hit = true;
            }
          }
        }
      }
    }
    return hits;
  }, ids);
}

// With no contact drawn, the horizontal extent in canvas pixels of the box's grey edges (the
// lower left corner of size x size pixels, the triad's, left out), and the canvas' width in
// canvas and in CSS pixels.
export function boxEdgesExtent(page, size) {
  return page.evaluate(([s, lit, empty]) => {
    const g = window.gougeReport;
    const { px, width, height } = new Function(`return (${empty})`)()(new Function(`return (${lit})`)());
    let x0 = Infinity, x1 = -Infinity;
    for (let y = 0; y < height; y++) {
      for (let x = y < height - s ? 0 : s; x < width; x++) {
        const k = 4 * (y * width + x);
        if (Math.abs(px[k] - 0x8a) + Math.abs(px[k + 1] - 0x96) + Math.abs(px[k + 2] - 0xa3) < 60) {
          x0 = Math.min(x0, x); x1 = Math.max(x1, x);
        }
      }
    }
    return { span: x1 - x0 + 1, canvasWidth: width, cssWidth: g.view.canvas.clientWidth };
  }, [size, litMask.toString(), litMaskWithoutContacts.toString()]);
}
