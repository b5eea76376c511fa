// brepscope report: the part's faces and edges in three.js, coloured by one finding at a time,
// with the analysis in a side panel whose rows select and frame their entities.
(function () {
  'use strict';
  const t0 = performance.now();
  const data = JSON.parse(document.getElementById('brepscope-data').textContent);
  const G = data.geometry;
  const A = data.analysis;
  const BACKGROUND = 0xf4f5f7;

  // ---- geometry -------------------------------------------------------------------------
  function bytes(s) {
    const bin = atob(s);
    const u = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) u[i] = bin.charCodeAt(i);
    return u.buffer;
  }
  // Positions are quantised to 16 bits over the model's box (G.origin, G.size).
  function positions(s) {
    const q = new Uint16Array(bytes(s));
    const out = new Float32Array(q.length);
    for (let i = 0; i < q.length; i += 3)
      for (let k = 0; k < 3; k++) out[i + k] = G.origin[k] + (q[i + k] / 65535) * G.size[k];
    return out;
  }

  // Faces and edges come as columns, their points and triangles as one blob each.
  const faceGeometry = new Map();  // file face id -> BufferGeometry
  const faceInfo = new Map();
  {
    const F = G.faces;
    const pos = positions(F.p);
    const idx = F.wide ? new Uint32Array(bytes(F.i)) : new Uint16Array(bytes(F.i));
    let v = 0, t = 0;
    F.id.forEach((id, k) => {
      const nv = F.vertices[k], nt = F.triangles[k];
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos.subarray(3 * v, 3 * (v + nv)), 3));
      g.setIndex(new THREE.BufferAttribute(idx.subarray(3 * t, 3 * (t + nt)), 1));
      g.computeVertexNormals();  // smooth within the face, creased at its edges
      g.computeBoundingBox();
      faceGeometry.set(id, g);
      faceInfo.set(id, { id, step_id: F.step_id[k], surface: F.surface_kinds[F.surface[k]], area: F.area[k] });
      v += nv;
      t += nt;
    });
  }
  const edgeGeometry = new Map();
  const edgeInfo = new Map();
  {
    const E = G.edges;
    const pos = positions(E.p);
    let n = 0;
    E.id.forEach((id, k) => {
      const np = E.points[k];
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos.subarray(3 * n, 3 * (n + np)), 3));
      g.computeBoundingBox();
      edgeGeometry.set(id, g);
      edgeInfo.set(id, { id, step_id: E.step_id[k], curve: E.curve_kinds[E.curve[k]], length: E.length[k] });
      n += np;
    });
  }
  // Analysis entities are the maximal view's; the view's face k is the file faces G.view.faces[k].
  // (a number where one file entity stands for the view's, a list where several do).
  const origins = (column, ids) =>
    [].concat(...(ids || []).map((k) => (column[k] === undefined ? [] : [].concat(column[k]))));
  const viewFaces = (ids) => origins(G.view.faces, ids);
  const viewEdges = (ids) => origins(G.view.edges, ids);
  // A solid's faces and edges come as runs [first, last].
  const expand = (runs) => [].concat(...runs.map(([a, b]) => Array.from({ length: b - a + 1 }, (_, k) => a + k)));

  // ---- scene ----------------------------------------------------------------------------
  const canvas = document.getElementById('canvas');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(BACKGROUND, 1);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1e7);
  camera.up.set(0, 0, 1);  // CAD parts stand on z
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const key = new THREE.DirectionalLight(0xffffff, 0.6);
  key.position.set(0.3, 0.5, 1);
  camera.add(key);
  scene.add(camera);
  const controls = new THREE.OrbitControls(camera, canvas);
  controls.addEventListener('change', render);
  const overlay = new THREE.Group();  // highlights, markers and cut planes of the mode
  scene.add(overlay);

  const BASE = 0xb8c0cc, EDGE = 0x333844;
  // Placed solids, then free shells (drawn, with no analysis of their own).
  const solids = G.solids.concat(G.free_shells || []).map((s) => {
    const group = new THREE.Group();
    group.matrixAutoUpdate = false;
    group.matrix.fromArray(s.matrix);
    const faces = new Map(), edges = new Map();
    for (const f of expand(s.faces)) {
      const g = faceGeometry.get(f);
      if (!g) continue;
      const m = new THREE.Mesh(g, new THREE.MeshLambertMaterial({
        color: BASE, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1,
        polygonOffsetUnits: 1 }));
      m.userData = { solid: s.index, face: f };
      group.add(m);
      faces.set(f, m);
    }
    for (const e of expand(s.edges)) {
      const g = edgeGeometry.get(e);
      if (!g) continue;
      const l = new THREE.Line(g, new THREE.LineBasicMaterial({ color: EDGE }));
      l.userData = { solid: s.index, edge: e };
      group.add(l);
      edges.set(e, l);
    }
    scene.add(group);
    group.updateMatrixWorld(true);
    return { info: s, group, faces, edges };
  });

  // The sector `brepscope sector` cuts: trimmed faces, then the cut faces from cut_from.
  const S = G.sector || {};
  const sectorGeometry = (() => {
    if (!S.p) return null;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions(S.p), 3));
    g.setIndex(new THREE.BufferAttribute(new Uint32Array(bytes(S.i)), 1));
    g.computeVertexNormals();
    g.addGroup(0, 3 * S.cut_from, 0);
    g.addGroup(3 * S.cut_from, g.index.count - 3 * S.cut_from, 1);
    return g;
  })();

  const worldBox = new THREE.Box3();
  for (const s of solids) worldBox.expandByObject(s.group);
  const diagonal = worldBox.isEmpty() ? 1 : worldBox.getSize(new THREE.Vector3()).length();

  function frame(box) {
    if (box.isEmpty()) box = worldBox;
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, diagonal * 0.02);
    const dir = camera.position.clone().sub(controls.target);
    if (dir.lengthSq() === 0) dir.set(1, -1.4, 0.9);
    dir.normalize();
    const dist = radius / Math.sin((camera.fov * Math.PI) / 360);
    controls.target.copy(centre);
    camera.position.copy(centre).addScaledVector(dir, dist * 1.15);
    camera.near = dist / 1000;
    camera.far = dist * 100;
    camera.updateProjectionMatrix();
    controls.update();
    render();
  }

  function resize() {
    const w = canvas.clientWidth || 800, h = canvas.clientHeight || 600;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  }

  let firstFrameMs = null;
  function render() {
    renderer.render(scene, camera);
    if (firstFrameMs === null) firstFrameMs = performance.now() - t0;
  }

  // ---- colours --------------------------------------------------------------------------
  const PALETTE = [0xe6194b, 0x3cb44b, 0x4363d8, 0xf58231, 0x911eb4, 0x42d4f4, 0xf032e6,
                   0xbfef45, 0x469990, 0x9a6324, 0x800000, 0xaaffc3, 0x808000, 0x000075,
                   0xfabed4, 0xdcbeff];
  const colourOf = (k) => PALETTE[k % PALETTE.length];
  const CLASS_COLOURS = { axisymmetric: 0x4c8bd6, pseudo_axisymmetric: 0x8fc46a,
                          cyclic: 0xf0a030, non_axisymmetric: 0xd94f4f };
  const HIGHLIGHT = 0xe05a1a, SELECTED = 0xffd000;
  const SURFACE_COLOURS = { plane: 0xc7ccd6, cylinder: 0x7fa7d9, cone: 0x9fd08a, sphere: 0xe3a86b,
                            torus: 0xc58fd6, bspline: 0xe07a7a, revolution: 0x6fc9c0,
                            extrusion: 0xd6c36f };

  const complexityOf = (i) => ((A.complexity || {}).solids || []).find((s) => s.index === i);
  const symmetryOf = (i) => ((A.symmetry || {}).solids || []).find((s) => s.index === i);

  const ITEM_KINDS = [
    ['small_edges', 'small edges'], ['small_faces', 'small faces'], ['close_loops', 'close loops'],
    ['bad_angles', 'bad angles'], ['bad_definitions', 'bad definitions'],
    ['blend_groups', 'blend groups'], ['tangential_intersections', 'tangential intersections']];
  const MODES = [['surface', 'surface kind'], ['class', 'face class'], ['cyclic', 'cyclic groups'],
                 ['sector', 'sector'], ...ITEM_KINDS, ['sweep', 'sweep']];

  let mode = 'class';
  let selected = null;  // {solid, kind, index, faces, edges, at}
  let patternChoice = new Map();  // solid -> pattern index shown in 'cyclic'
  let legend = [];

  function clearOverlay() {
    while (overlay.children.length) {
      const o = overlay.children.pop();
      if (o.geometry && !(o.userData && o.userData.keep)) o.geometry.dispose();
    }
  }

  // A highlighted edge: a tube along its polyline, thick enough to see at any zoom.
  function tube(solid, fileEdge, colour) {
    const g = edgeGeometry.get(fileEdge);
    if (!g) return;
    const p = g.attributes.position.array;
    const path = new THREE.CurvePath();
    for (let i = 3; i < p.length; i += 3)
      path.add(new THREE.LineCurve3(new THREE.Vector3(p[i - 3], p[i - 2], p[i - 1]),
                                    new THREE.Vector3(p[i], p[i + 1], p[i + 2])));
    if (!path.curves.length) return;
    const segments = Math.min(256, Math.max(4, path.curves.length * 2));
    const m = new THREE.Mesh(new THREE.TubeBufferGeometry(path, segments, diagonal * 0.004, 6, false),
                             new THREE.MeshLambertMaterial({ color: colour }));
    m.matrixAutoUpdate = false;
    m.matrix.copy(solids[solid].group.matrix);
    m.userData = { solid, edge: fileEdge };
    overlay.add(m);
  }
  function marker(at, colour) {
    const m = new THREE.Mesh(new THREE.SphereBufferGeometry(diagonal * 0.008, 12, 8),
                             new THREE.MeshLambertMaterial({ color: colour }));
    m.position.set(at[0], at[1], at[2]);
    overlay.add(m);
  }
  // A cut half-plane through the axis at angle deg from the axis frame's reference.
  function halfPlane(axis, deg, colour) {
    const o = new THREE.Vector3(...axis.origin), d = new THREE.Vector3(...axis.direction).normalize();
    const x = new THREE.Vector3(...axis.angle_reference).normalize();
    const y = d.clone().cross(x);
    const a = (deg * Math.PI) / 180;
    const u = x.clone().multiplyScalar(Math.cos(a)).addScaledVector(y, Math.sin(a));
    let lo = Infinity, hi = -Infinity, reach = 0;
    const c = new THREE.Vector3();
    for (const i of [0, 1]) for (const j of [0, 1]) for (const k of [0, 1]) {
      c.set(i ? worldBox.max.x : worldBox.min.x, j ? worldBox.max.y : worldBox.min.y,
            k ? worldBox.max.z : worldBox.min.z).sub(o);
      const t = c.dot(d);
      lo = Math.min(lo, t); hi = Math.max(hi, t);
      reach = Math.max(reach, c.clone().addScaledVector(d, -t).length());
    }
    const pad = 0.05 * (hi - lo + reach);
    lo -= pad; hi += pad; reach += pad;
    const p = (t, r) => o.clone().addScaledVector(d, t).addScaledVector(u, r);
    const g = new THREE.BufferGeometry().setFromPoints([p(lo, 0), p(hi, 0), p(hi, reach),
                                                        p(lo, 0), p(hi, reach), p(lo, reach)]);
    overlay.add(new THREE.Mesh(g, new THREE.MeshBasicMaterial({
      color: colour, transparent: true, opacity: 0.28, side: THREE.DoubleSide, depthWrite: false })));
    const edge = new THREE.BufferGeometry().setFromPoints([p(lo, 0), p(hi, 0), p(hi, reach),
                                                           p(lo, reach), p(lo, 0)]);
    overlay.add(new THREE.Line(edge, new THREE.LineBasicMaterial({ color: colour })));
  }

  // The cut half-planes around a pattern's first instance: the last cut before the
  // instance's start angle and the next one.
  function instanceCuts(p) {
    const cuts = p.cut_angles_deg.slice().sort((a, b) => a - b);
    if (cuts.length < 2) return cuts;
    const start = ((p.start_deg % 360) + 360) % 360;
    let k = cuts.length - 1;
    cuts.forEach((c, i) => { if (c <= start) k = i; });
    // A partial arc's cuts lie between its instances only: the first has the next one.
    if (!p.full_circle) return [cuts[(k + 1) % cuts.length]];
    return [cuts[k], cuts[(k + 1) % cuts.length]];
  }

  function paint() {
    clearOverlay();
    legend = [];
    const addLegend = (label, colour) => {
      if (!legend.some((l) => l[0] === label)) legend.push([label, colour]);
    };
    // The sector mode shows the sector solid in place of the part's faces, the edges kept.
    const sectorShown = mode === 'sector' && sectorGeometry !== null;
    for (const s of solids) for (const m of s.faces.values()) m.visible = !sectorShown;
    if (mode === 'sector') {
      if (sectorGeometry) {
        const m = new THREE.Mesh(sectorGeometry, [
          new THREE.MeshLambertMaterial({ color: SELECTED, side: THREE.DoubleSide }),
          new THREE.MeshLambertMaterial({ color: 0x2d5fa0, side: THREE.DoubleSide })]);
        m.matrixAutoUpdate = false;
        m.matrix.copy(solids[S.solid].group.matrix);
        m.userData = { keep: true };
        overlay.add(m);
        addLegend(`the sector, 1 of ${S.order} (${fmt(S.span_deg)}°)` +
                  (S.repeats ? '' : ': the part does not repeat it'), SELECTED);
        addLegend('its cut faces', 0x2d5fa0);
        if (A.symmetry && A.symmetry.axis) {
          halfPlane(A.symmetry.axis, S.start_deg, 0x2d5fa0);
          halfPlane(A.symmetry.axis, S.start_deg + S.span_deg, 0x2d5fa0);
        }
      } else {
        addLegend('no sector: ' + (S.problem || 'not analysed'), BASE);
      }
    }
    for (const s of solids) {
      for (const m of s.faces.values()) m.material.color.setHex(BASE);
      const i = s.info.index;
      const paintFaces = (viewIds, colour) => {
        for (const f of viewFaces(viewIds)) {
          const m = s.faces.get(f);
          if (m) m.material.color.setHex(colour);
        }
      };
      if (mode === 'surface') {
        for (const [f, m] of s.faces) {
          const kind = faceInfo.get(f).surface;
          const colour = SURFACE_COLOURS[kind] !== undefined ? SURFACE_COLOURS[kind] : 0x999999;
          m.material.color.setHex(colour);
          addLegend(kind, colour);
        }
      } else if (mode === 'class' || mode === 'cyclic') {
        const sym = symmetryOf(i);
        if (!sym) continue;
        if (mode === 'class') {
          for (const f of sym.faces) {
            paintFaces([f.id], CLASS_COLOURS[f.class] || BASE);
            addLegend(f.class.replace(/_/g, ' '), CLASS_COLOURS[f.class] || BASE);
          }
        } else {
          (sym.groups || []).forEach((g, k) => {
            paintFaces(g.faces, colourOf(k));
            addLegend(`group ${k + 1}: n = ${g.n}`, colourOf(k));
          });
          const patterns = sym.patterns || [];
          const p = patterns[patternChoice.get(i) || 0];
          if (p) {
            for (const f of (p.instances[0] || [])) paintFaces([f], SELECTED);
            addLegend('the pattern instance cut out', SELECTED);
            for (const deg of instanceCuts(p)) halfPlane(A.symmetry.axis, deg, 0x2d5fa0);
            if (p.cut_angles_deg.length) addLegend('cut half-planes of that instance', 0x2d5fa0);
          }
        }
      } else if (mode === 'sector') {
        continue;  // drawn above, once for the part
      } else if (mode === 'sweep') {
        const c = complexityOf(i);
        if (!c || !c.sweep) continue;
        paintFaces(c.sweep.source_faces, 0x3cb44b);
        paintFaces(c.sweep.target_faces, 0xe6194b);
        (c.sweep.chains || []).forEach((ch) => paintFaces(ch, 0x4363d8));
        addLegend('source', 0x3cb44b);
        addLegend('target', 0xe6194b);
        addLegend('linking faces', 0x4363d8);
      } else {
        const c = complexityOf(i);
        const items = (c && c.items && c.items[mode]) || [];
        items.forEach((it, k) => {
          const colour = mode === 'blend_groups' ? colourOf(k) : HIGHLIGHT;
          paintFaces(it.faces, colour);
          for (const e of viewEdges(it.edges)) tube(i, e, colour);
          if (it.at && !(it.faces && it.faces.length)) marker(it.at, colour);
        });
        addLegend(mode === 'blend_groups' ? 'each blend group its colour' : MODES.find((m) => m[0] === mode)[1],
                  HIGHLIGHT);
      }
    }
    if (selected) {
      const s = solids[selected.solid];
      for (const f of selected.faces) {
        const m = s && s.faces.get(f);
        if (m) m.material.color.setHex(SELECTED);
      }
      for (const e of selected.edges) tube(selected.solid, e, SELECTED);
      if (selected.at) marker(selected.at, SELECTED);
      addLegend('selected', SELECTED);
    }
    document.getElementById('legend').innerHTML = legend.map(([label, c]) =>
      `<div><i style="background:#${c.toString(16).padStart(6, '0')}"></i>${label}</div>`).join('');
    for (const b of document.querySelectorAll('#modes button'))
      b.classList.toggle('on', b.dataset.mode === mode);
    render();
  }

  function setMode(m) {
    if (!MODES.some((x) => x[0] === m)) throw new Error('unknown mode ' + m);
    mode = m;
    paint();
  }

  // ---- selection ------------------------------------------------------------------------
  function entityBox(solid, faces, edges, at) {
    const box = new THREE.Box3();
    const s = solids[solid];
    for (const f of faces) {
      const m = s && s.faces.get(f);
      if (m) box.expandByObject(m);
    }
    for (const e of edges) {
      const l = s && s.edges.get(e);
      if (l) box.expandByObject(l);
    }
    if (at) box.expandByPoint(new THREE.Vector3(...at));
    return box;
  }

  // kind: an item kind, 'group', 'pattern', 'source', 'target', or 'face'.
  function select(solid, kind, index) {
    let faces = [], edges = [], at = null, showMode = mode;
    if (ITEM_KINDS.some((k) => k[0] === kind)) {
      const it = complexityOf(solid).items[kind][index];
      faces = viewFaces(it.faces);
      edges = viewEdges(it.edges);
      at = it.at || null;
      showMode = kind;
    } else if (kind === 'group') {
      faces = viewFaces(symmetryOf(solid).groups[index].faces);
      showMode = 'cyclic';
    } else if (kind === 'pattern') {
      patternChoice.set(solid, index);
      faces = viewFaces(symmetryOf(solid).patterns[index].instances[0]);
      showMode = 'cyclic';
    } else if (kind === 'source' || kind === 'target') {
      faces = viewFaces(complexityOf(solid).sweep[kind + '_faces']);
      showMode = 'sweep';
    } else if (kind === 'face') {
      faces = [index];
    } else if (kind === 'interaction') {
      faces = viewFaces(symmetryOf(solid).interactions[index].faces);
      showMode = 'cyclic';
    } else if (kind === 'solid') {
      faces = [...solids[solid].faces.keys()];
    } else {
      throw new Error('unknown kind ' + kind);
    }
    selected = { solid, kind, index, faces: [...new Set(faces)].sort((a, b) => a - b),
                 edges: [...new Set(edges)].sort((a, b) => a - b), at };
    mode = showMode;
    for (const r of document.querySelectorAll('.row'))
      r.classList.toggle('selected', +r.dataset.solid === solid && r.dataset.kind === kind &&
                                     +r.dataset.index === index);
    paint();
    frame(entityBox(solid, selected.faces, selected.edges, at));
  }

  // ---- picking --------------------------------------------------------------------------
  const raycaster = new THREE.Raycaster();
  const pointer = new THREE.Vector2();
  function pick(ev) {
    const r = canvas.getBoundingClientRect();
    pointer.set(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(pointer, camera);
    raycaster.params.Line.threshold = diagonal * 0.003;
    const targets = [];
    for (const s of solids) { targets.push(...s.faces.values(), ...s.edges.values()); }
    const hits = raycaster.intersectObjects(targets, false);
    const box = document.getElementById('pick');
    if (!hits.length) { box.classList.add('hidden'); return null; }
    // An edge within reach wins over the face behind it.
    const hit = hits.find((h) => h.object.userData.edge !== undefined &&
                                 h.distance <= hits[0].distance * 1.01) || hits[0];
    const u = hit.object.userData;
    let text;
    if (u.edge !== undefined) {
      const e = edgeInfo.get(u.edge);
      text = `solid ${u.solid}  edge ${u.edge}${e.step_id !== null ? '  #' + e.step_id : ''}\n${e.curve}, length ${fmt(e.length)}`;
    } else {
      const f = faceInfo.get(u.face);
      text = `solid ${u.solid}  face ${u.face}${f.step_id !== null ? '  #' + f.step_id : ''}\n${f.surface}, area ${fmt(f.area)}`;
    }
    box.textContent = text;
    box.classList.remove('hidden');
    return u;
  }
  canvas.addEventListener('pointermove', pick);
  canvas.addEventListener('dblclick', (ev) => {
    const u = pick(ev);
    if (u && u.face !== undefined) select(u.solid, 'face', u.face);
  });

  // ---- panel ----------------------------------------------------------------------------
  function fmt(v) {
    if (v === null || v === undefined) return 'unknown';
    if (typeof v !== 'number') return String(v);
    if (v !== 0 && (Math.abs(v) >= 1e6 || Math.abs(v) < 1e-3)) return v.toExponential(3);
    return String(+v.toPrecision(6));
  }
  const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
  function row(solid, kind, index, text) {
    return `<div class="row" data-solid="${solid}" data-kind="${kind}" data-index="${index}">${text}</div>`;
  }

  function panel() {
    const info = A.info || {};
    let h = `<h1>${esc(info.file || data.title)}</h1>`;
    h += `<table><tr><td>schema</td><td>${esc(info.schema || '')}</td></tr>
      <tr><td>length unit</td><td>${esc(info.length_unit || '')}</td></tr>
      <tr><td>tolerance</td><td>${fmt(info.tolerance)}${info.tolerance_from_file ? '' : ' (default)'}</td></tr>
      <tr><td>element size</td><td>${fmt((A.complexity || {}).element_size)}</td></tr>
      <tr><td>symmetry axis</td><td>${esc(JSON.stringify((A.symmetry || {}).axis ? A.symmetry.axis.direction : ''))} through ${esc(JSON.stringify((A.symmetry || {}).axis ? A.symmetry.axis.origin : ''))} (${esc(((A.symmetry || {}).axis || {}).source || '')})</td></tr>
      <tr><td>diagnostics</td><td>${(info.diagnostics || []).length}${info.errors ? ` <span class="warn">(${info.errors} errors)</span>` : ''}</td></tr></table>`;
    const axis = (A.symmetry || {}).axis || {};
    if (axis.dominant === false) h += `<div class="warn">${esc(axis.no_dominant_axis)}</div>`;
    for (const d of (info.diagnostics || []).slice(0, 20))
      h += `<div class="${d.severity === 'error' ? 'warn' : 'muted'}">${d.line ? 'line ' + d.line + ' ' : ''}${d.step_id !== null ? '#' + d.step_id + ' ' : ''}${esc(d.kind)}: ${esc(d.message)}</div>`;
    if ((G.failed_faces || []).length)
      h += `<div class="warn">${G.failed_faces.length} faces not triangulated (not shown)</div>`;
    const all = G.solids.concat(G.free_shells || []);
    if (all.length > 1) {
      h += `<h2>${G.solids.length} solids${(G.free_shells || []).length ? ', ' + G.free_shells.length + ' free shells' : ''}</h2>`;
      for (const s of all) {
        const c = complexityOf(s.index) || {};
        h += row(s.index, 'solid', 0, `solid ${s.index}${s.name ? ': ' + esc(s.name) : ''} <span class="muted">${c.C !== undefined ? 'C ' + fmt(c.C) + ', ' + esc(c.verdict) : ''}</span>`);
      }
    }
    for (const s of G.solids) {
      const i = s.index, c = complexityOf(i) || {}, y = symmetryOf(i) || {};
      const is = ((info.solids || []).find((x) => x.index === i)) || {};
      h += `<h2 data-solid-heading="${i}">solid ${i}${s.name ? ': ' + esc(s.name) : ''}</h2>`;
      h += `<table><tr><td>faces / edges / vertices</td><td class="n">${is.faces} / ${is.edges} / ${is.vertices}</td></tr>
        <tr><td>area</td><td class="n">${fmt(is.area)}</td></tr>
        <tr><td>volume</td><td class="n">${is.volume === null ? 'unknown' + (is.volume_unknown ? ': ' + esc(is.volume_unknown) : '') : fmt(is.volume)}</td></tr>`;
      if (c.C !== undefined)
        h += `<tr><td>C</td><td class="n" data-c="${i}">${fmt(c.C)}</td></tr>
          <tr><td>log10 C</td><td class="n">${fmt(c.log10_C)}</td></tr>
          <tr><td>verdict</td><td class="verdict" data-verdict="${i}">${esc(c.verdict)}</td></tr>`;
      else if (c.error)
        h += `<tr><td>C</td><td class="warn">${esc(c.error)}</td></tr>`;
      if (c.complete === false) h += `<tr><td colspan="2" class="warn">incomplete: some item could not be measured</td></tr>`;
      h += '</table>';
      if (c.base) {
        h += '<h3>base metrics (weight)</h3><table>';
        for (const [k, v] of Object.entries(c.base))
          if (k !== 'weights')
            h += `<tr><td>${esc(k.replace(/_/g, ' '))}</td><td class="n">${fmt(v)}</td><td class="n muted">${c.base.weights && c.base.weights[k] !== undefined ? fmt(c.base.weights[k]) : ''}</td></tr>`;
        h += '</table>';
      }
      if (c.sweep) {
        h += `<h3>sweep: ${esc(c.sweep.reason)}</h3>`;
        if ((c.sweep.source_faces || []).length) h += row(i, 'source', 0, `source faces ${esc(c.sweep.source_faces.join(', '))}`);
        if ((c.sweep.target_faces || []).length) h += row(i, 'target', 0, `target faces ${esc(c.sweep.target_faces.join(', '))}`);
      }
      if (c.negative) {
        h += `<h3>negative metrics (sum ${fmt(c.negative_sum)})</h3>`;
        for (const [k, label] of ITEM_KINDS) {
          const items = (c.items && c.items[k]) || [];
          h += `<div><b>${label}</b> <span class="n" data-count="${i}:${k}">${c.negative[k] !== undefined ? c.negative[k] : items.length}</span></div>`;
          items.forEach((it, n) => {
            const ids = (it.step_ids || []).map((x) => '#' + x).join(' ');
            const what = it.kind ? esc(it.kind) + ' ' : '';
            h += row(i, k, n, `${n + 1}. ${what}${it.value !== null ? fmt(it.value) : ''} <span class="muted">${esc(ids)}</span>`);
          });
        }
      }
      if (y.area_fraction) {
        h += '<h3>area fractions</h3><table>';
        for (const [k, v] of Object.entries(y.area_fraction))
          h += `<tr><td>${esc(k.replace(/_/g, ' '))}</td><td class="n">${v === null ? 'unknown' : (100 * v).toFixed(1) + ' %'}</td></tr>`;
        h += '</table>';
      }
      if ((y.groups || []).length) {
        h += '<h3>cyclic groups</h3>';
        y.groups.forEach((g, n) => { h += row(i, 'group', n, `group ${n + 1}: n = ${g.n}, step ${fmt(g.step_deg)}°, ${g.faces.length} faces`); });
      }
      (y.interactions || []).forEach((it, n) => {
        if (it.kind === 'non_axisymmetric_feature')
          h += row(i, 'interaction', n, `feature: ${it.faces.length} faces over ${fmt(it.span_deg)}° from ${fmt(it.start_deg)}°${(it.whole_sectors || []).map((w) => `; ${w.count} of ${w.n} sectors whole outside it`).join('')}`);
        else if (it.kind === 'mixed_orders')
          h += `<div>mixed orders ${esc(it.orders.join(', '))}: ${it.common_sector ? `common sector ${fmt(it.common_sector.step_deg)}° (${it.common_sector.order} copies${it.common_sector.covers_all_groups ? '' : ', full-circle groups only'})` : esc(it.common_sector_none)}</div>`;
        else
          h += row(i, 'interaction', n, `${esc(it.kind.replace(/_/g, ' '))}: groups ${esc(it.groups.map((g) => g + 1).join(', '))}, ${it.faces.length} faces`);
      });
      if ((y.patterns || []).length) {
        h += '<h3>patterns</h3>';
        y.patterns.forEach((p, n) => { h += row(i, 'pattern', n, `pattern ${n + 1}: n = ${p.n}, first instance cut at ${instanceCuts(p).map((a) => fmt(a) + '°').join(' and ')}`); });
      }
    }
    const el = document.getElementById('panel');
    el.innerHTML = h;
    el.addEventListener('click', (ev) => {
      const r = ev.target.closest('.row');
      if (r) select(+r.dataset.solid, r.dataset.kind, +r.dataset.index);
    });
    document.getElementById('modes').innerHTML =
      MODES.map(([m, label]) => `<button data-mode="${m}">${label}</button>`).join('') +
      '<button data-fit="1">fit</button>';
    document.getElementById('modes').addEventListener('click', (ev) => {
      const b = ev.target.closest('button');
      if (!b) return;
      if (b.dataset.fit) frame(worldBox); else setMode(b.dataset.mode);
    });
  }

  // ---- start, and the hook the browser tests read ---------------------------------------
  panel();
  window.addEventListener('resize', resize);
  resize();
  frame(worldBox);
  paint();

  function pixels() {
    render();
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  }
  window.brepscope = {
    ready: true,
    firstFrameMs: () => firstFrameMs,
    modes: () => MODES.map((m) => m[0]),
    mode: () => mode,
    setMode,
    select,
    selected: () => (selected ? JSON.parse(JSON.stringify(selected)) : null),
    // Pixels not of the background colour: a blank canvas has none.
    paintedPixels() {
      const px = pixels();
      const br = (BACKGROUND >> 16) & 255, bg = (BACKGROUND >> 8) & 255, bb = BACKGROUND & 255;
      let n = 0;
      for (let i = 0; i < px.length; i += 4)
        if (Math.abs(px[i] - br) > 8 || Math.abs(px[i + 1] - bg) > 8 || Math.abs(px[i + 2] - bb) > 8) n++;
      return n;
    },
    // A checksum of the picture, to see that a mode or a selection changed it.
    pictureHash() {
      const px = pixels();
      let h = 2166136261;
      for (let i = 0; i < px.length; i += 4) { h ^= px[i] * 65599 + px[i + 1] * 257 + px[i + 2]; h = Math.imul(h, 16777619); }
      return h >>> 0;
    },
    // A placed solid's box in the world, [min x, y, z, max x, y, z].
    solidBox(solid) {
      const b = new THREE.Box3().expandByObject(solids[solid].group);
      return [b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z];
    },
    // What the sector mode draws: its solid, order, angles and whether the part repeats it
    // (or why there is none), without the geometry.
    sector() {
      const { p, i, ...rest } = S;
      return Object.assign(rest, { triangles: sectorGeometry ? sectorGeometry.index.count / 3 : 0 });
    },
    faceColour(solid, face) {
      const m = solids[solid] && solids[solid].faces.get(face);
      return m ? m.material.color.getHex() : null;
    },
  };
})();
