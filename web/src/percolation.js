// The percolation sweep (docs/analysis.md) on the embedded network: contacts come sorted
// by F, descending; adding them to a union-find one F-group at a time gives the clusters at any
// threshold, which of them span top to bottom, and in which order they began to span.

export const ROLE_GOUGE = 0, ROLE_TOP = 1, ROLE_BOTTOM = 2;
export const WALL_BOTTOM = -1, WALL_TOP = -2;
const TOP = 1, BOTTOM = 2, BOTH = 3;

// One sweep down the sorted contacts. addDownTo(ft) adds every contact with F >= ft that is not
// in yet, so a sequence of falling thresholds costs one pass in all.
class Sweep {
  constructor(net) {
    this.net = net;
    const n = net.role.length;
    this.parent = new Int32Array(n);
    this.size = new Int32Array(n);
    this.mask = new Uint8Array(n);
    this.birth = new Int32Array(n).fill(-1);
    for (let a = 0; a < n; a++) { this.parent[a] = a; this.size[a] = net.role[a] === ROLE_GOUGE ? 1 : 0; }
    this.k = 0; // contacts added so far
    this.births = 0; this.largest = 0; this.fcForce = null;
    this.spanning = 0; // roots that touch both plates
  }

  find(a) {
    const parent = this.parent;
    while (parent[a] !== a) { parent[a] = parent[parent[a]]; a = parent[a]; }
    return a;
  }

  unite(a, b) {
    let ra = this.find(a), rb = this.find(b);
    if (ra === rb) return ra;
    const { size, mask, birth, parent } = this;
    if (size[ra] < size[rb]) [ra, rb] = [rb, ra];
    const wasSpanning = (mask[ra] === BOTH) + (mask[rb] === BOTH);
    parent[rb] = ra;
    size[ra] += size[rb];
    mask[ra] |= mask[rb];
    this.spanning += (mask[ra] === BOTH) - wasSpanning;
    // The merged cluster keeps the older spanning identity.
    if (birth[rb] >= 0 && (birth[ra] < 0 || birth[rb] < birth[ra])) birth[ra] = birth[rb];
    if (size[ra] > this.largest) this.largest = size[ra];
    return ra;
  }

  flag(a, bit) {
    const r = this.find(a);
    const before = this.mask[r];
    this.mask[r] |= bit;
    if (before !== BOTH && this.mask[r] === BOTH) this.spanning++;
    return r;
  }

  addDownTo(ft) {
    const { role, i: ci, j: cj, force } = this.net;
    const { size, mask, birth } = this;
    const count = force.length;
    const pending = []; // roots whose mask changed within the current F-group
    let k = this.k;
    while (k < count && force[k] >= ft) {
      const groupForce = force[k];
      pending.length = 0;
      for (; k < count && force[k] === groupForce; k++) {
        const a = ci[k], b = cj[k];
        if (role[a] !== ROLE_GOUGE) continue; // the writer puts the gouge particle first
        if (b < 0) {
          if (b === WALL_TOP || b === WALL_BOTTOM) pending.push(this.flag(a, b === WALL_TOP ? TOP : BOTTOM));
          continue;
        }
        const rb = role[b];
        if (rb === ROLE_GOUGE) pending.push(this.unite(a, b));
        else pending.push(this.flag(a, rb === ROLE_TOP ? TOP : BOTTOM));
        const ra = this.find(a);
        if (size[ra] > this.largest) this.largest = size[ra];
      }
      // Test after the whole F-group: F >= F_t includes every contact of equal F.
      const fresh = [];
      for (const r0 of pending) {
        const r = this.find(r0);
        if (mask[r] === BOTH && birth[r] < 0 && !fresh.includes(r)) fresh.push(r);
      }
      fresh.sort((x, y) => size[y] - size[x]);
      if (fresh.length && this.fcForce === null) this.fcForce = groupForce;
      for (const r of fresh) birth[r] = this.births++;
    }
    this.k = k;
  }

  // The clusters now: root per particle, spanning roots ranked by the order in which they began
  // to span, their sizes, and the largest cluster.
  clusters() {
    const n = this.parent.length;
    const { size, mask, birth } = this;
    const rootOf = new Int32Array(n);
    for (let a = 0; a < n; a++) rootOf[a] = this.find(a);
    const spanning = [];
    for (let a = 0; a < n; a++) if (rootOf[a] === a && mask[a] === BOTH && size[a] > 0) spanning.push(a);
    spanning.sort((x, y) => birth[x] - birth[y]);
    const rank = new Map(spanning.map((r, idx) => [r, idx]));
    return { rootOf, rank, spanningSizes: spanning.map((r) => size[r]), largest: this.largest,
      contactsAtOrAbove: this.k, fcForce: this.fcForce };
  }
}

// The clusters at threshold ft (newtons): see Sweep.clusters.
export function clustersAt(net, ft) {
  const sweep = new Sweep(net);
  sweep.addDownTo(ft);
  return sweep.clusters();
}

// Number of spanning clusters and the largest cluster at each threshold in ftList (newtons),
// in one sweep from the highest threshold down.
export function percolationCurve(net, ftList) {
  const order = ftList.map((_, q) => q).sort((x, y) => ftList[y] - ftList[x]);
  const out = new Array(ftList.length);
  const sweep = new Sweep(net);
  for (const q of order) {
    sweep.addDownTo(ftList[q]);
    out[q] = { spanning: sweep.spanning, largest: sweep.largest };
  }
  return out;
}
