// The reviewer's page over the report's case sections: filter chips by
// status with counts, text search, sort by worst, j/k for the next and
// previous case, and a viewer for the current case (diff / actual /
// reference / side by side / slider / blink, FLIP, regions and mask maps),
// zoomed to the pixel (nearest neighbour, up to 32x) with both images' RGBA
// values and their difference under the cursor. Served by `gooch review`,
// it also accepts cases (the server's /api, which takes case names only).
// Each case's images and tables arrive in a template, shown (and their
// images loaded) once the case is selected.
// Nothing here uses the network beyond the report's own folder or server.
// Inside CDATA in the page: the one sequence it must never hold is the end
// of a CDATA section.
(function () {
  'use strict';
  var dataNode = document.getElementById('gooch-cases');
  var list = document.getElementById('cases');
  if (!dataNode || !list) return;
  var cases = JSON.parse(dataNode.textContent);
  var sections = Array.prototype.slice.call(list.querySelectorAll('section.case'));
  var byIndex = {};
  sections.forEach(function (s) { byIndex[s.getAttribute('data-index')] = s; });
  cases.forEach(function (c, i) { c.index = i; c.section = byIndex[String(i)]; c.accepted = null; });

  var STATUSES = ['error', 'missing-reference', 'fail', 'flaky', 'warn', 'skip', 'pass', 'unchanged'];
  var filter = { status: 'all', text: '' };
  var shown = cases.slice();
  var current = null;
  var served = location.protocol === 'http:' || location.protocol === 'https:';
  var params = new URLSearchParams(location.search);
  var token = params.get('token') || '';
  var acceptable = false;  // true once the server answered /api/state

  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // ---- Toolbar: chips, search, sort, accept all shown ----------------------
  var bar = el('div', { id: 'review-bar' });
  var chips = el('span', { id: 'chips' });
  var search = el('input', { id: 'search', type: 'search', placeholder: 'search cases (name, message)' });
  var sort = el('select', { id: 'sort' });
  [['report', 'report order (worst status first)'], ['flip_mean', 'worst FLIP mean'],
   ['flip_max', 'worst FLIP max'], ['max_error', 'worst max error'], ['rms', 'worst rms'], ['name', 'name']]
    .forEach(function (o) { sort.appendChild(el('option', { value: o[0] }, o[1])); });
  var acceptAll = el('button', { id: 'accept-all', type: 'button', disabled: 'disabled',
                                 title: 'accept every shown case that can be accepted' }, 'Accept all shown');
  var note = el('span', { id: 'review-note' });
  bar.appendChild(chips);
  bar.appendChild(search);
  bar.appendChild(sort);
  bar.appendChild(acceptAll);
  bar.appendChild(note);
  list.parentNode.insertBefore(bar, list);

  function counts() {
    var n = { all: cases.length };
    STATUSES.forEach(function (s) { n[s] = 0; });
    cases.forEach(function (c) { n[c.status] = (n[c.status] || 0) + 1; });
    return n;
  }
  function drawChips() {
    var n = counts();
    chips.textContent = '';
    ['all'].concat(STATUSES).forEach(function (s) {
      if (s !== 'all' && !n[s]) return;
      var b = el('button', { type: 'button', 'class': 'chip s-' + s + (filter.status === s ? ' on' : ''),
                             'data-status': s }, s + ' ' + n[s]);
      b.addEventListener('click', function () { filter.status = s; apply(); });
      chips.appendChild(b);
    });
  }

  function metric(c, key) {
    var v = c[key];
    return typeof v === 'number' ? v : -1;
  }
  function apply() {
    var text = filter.text.toLowerCase();
    var order = cases.slice();
    var key = sort.value;
    if (key === 'name') {
      order.sort(function (a, b) { return a.id < b.id ? -1 : a.id > b.id ? 1 : 0; });
    } else if (key !== 'report') {
      order.sort(function (a, b) { return metric(b, key) - metric(a, key) || a.index - b.index; });
    }
    shown = [];
    order.forEach(function (c) {
      var ok = (filter.status === 'all' || c.status === filter.status) &&
               (!text || c.id.toLowerCase().indexOf(text) >= 0 || c.message.toLowerCase().indexOf(text) >= 0);
      c.section.hidden = !ok;
      list.appendChild(c.section);  // in sort order
      if (ok) shown.push(c);
    });
    drawChips();
    note.textContent = shown.length + ' of ' + cases.length + ' shown';
    acceptAll.disabled = !acceptable || !shown.some(function (c) { return c.accept && !c.accepted; });
    if (!current || current.section.hidden) select(shown[0] || null);
  }
  search.addEventListener('input', function () { filter.text = search.value; apply(); });
  sort.addEventListener('change', apply);

  // ---- The viewer ------------------------------------------------------------
  var MODES = [['diff', 'diff'], ['actual', 'actual'], ['reference', 'reference'], ['side', 'side by side'],
               ['slider', 'slider'], ['blink', 'blink'], ['flip', 'FLIP'], ['regions', 'regions'], ['mask', 'mask']];
  var viewer = el('div', { id: 'viewer' });
  var modeBar = el('div', { 'class': 'modes' });
  var zoomOut = el('button', { type: 'button', id: 'zoom-out' }, '\u2212');
  var zoomLabel = el('span', { id: 'zoom' }, '1x');
  var zoomIn = el('button', { type: 'button', id: 'zoom-in' }, '+');
  var worst = el('button', { type: 'button', id: 'worst' }, 'jump to the worst pixel');
  var slider = el('input', { type: 'range', id: 'slider', min: '0', max: '100', value: '50' });
  var blinkLabel = el('span', { id: 'blink-label' });
  var stage = el('div', { 'class': 'stage' });
  var canvasA = el('canvas', { id: 'view' });
  var canvasB = el('canvas', { id: 'view-b' });
  var readout = el('pre', { id: 'readout' }, ' ');
  var actions = el('div', { 'class': 'actions' });
  var acceptOne = el('button', { type: 'button', id: 'accept' }, 'Accept');
  var undoOne = el('button', { type: 'button', id: 'undo' }, 'Undo');
  var acceptNote = el('span', { id: 'accept-note' });
  MODES.forEach(function (m) {
    var b = el('button', { type: 'button', 'data-mode': m[0] }, m[1]);
    b.addEventListener('click', function () { setMode(m[0]); });
    modeBar.appendChild(b);
  });
  [zoomOut, zoomLabel, zoomIn, worst, slider, blinkLabel].forEach(function (e) { modeBar.appendChild(e); });
  stage.appendChild(canvasA);
  stage.appendChild(canvasB);
  [acceptOne, undoOne, acceptNote].forEach(function (e) { actions.appendChild(e); });
  viewer.appendChild(modeBar);
  viewer.appendChild(stage);
  viewer.appendChild(readout);
  viewer.appendChild(actions);

  var VIEW = 384;  // the canvas's size in screen pixels
  var view = { mode: 'diff', zoom: 1, cx: 0, cy: 0, w: 0, h: 0, blinkOn: false, timer: null };
  var images = {};  // role -> {img, data (ImageData or null)}
  var pixelsReadable = true;

  function load(role, url) {
    var entry = { img: new Image(), data: null, ready: false };
    entry.img.decoding = 'async';
    entry.img.onload = function () {
      entry.ready = true;
      if (role === 'actual' || role === 'reference') {
        try {
          var c = document.createElement('canvas');
          c.width = entry.img.naturalWidth;
          c.height = entry.img.naturalHeight;
          var g = c.getContext('2d');
          g.drawImage(entry.img, 0, 0);
          entry.data = g.getImageData(0, 0, c.width, c.height);
        } catch (e) {
          pixelsReadable = false;  // a file:// page may show pixels but not read them
        }
      }
      if (!view.w) { view.w = entry.img.naturalWidth; view.h = entry.img.naturalHeight; center(view.w / 2, view.h / 2); }
      draw();
      // When the page first shows a case's image (tools/measure-review.py reads it).
      if (window.goochFirstCaseShownMs === undefined) window.goochFirstCaseShownMs = performance.now();
      viewer.setAttribute('data-loaded', Object.keys(images).filter(function (r) { return images[r].ready; }).join(' '));
    };
    entry.img.src = url;
    images[role] = entry;
  }

  function select(c) {
    if (current) current.section.classList.remove('current');
    current = c;
    stopBlink();
    images = {};
    view.w = 0;
    viewer.removeAttribute('data-loaded');
    if (!c) { if (viewer.parentNode) viewer.parentNode.removeChild(viewer); return; }
    c.section.classList.add('current');
    // The case's images and tables (html_report.cpp keeps them inert in a template).
    var details = c.section.querySelector('template.details');
    if (details) {
      c.section.appendChild(details.content.cloneNode(true));
      c.section.removeChild(details);
    }
    var h2 = c.section.querySelector('h2');
    c.section.insertBefore(viewer, h2 ? h2.nextSibling : c.section.firstChild);
    viewer.setAttribute('data-case', c.name);
    if (c.width) { view.w = c.width; view.h = c.height; }
    Object.keys(c.images).forEach(function (role) { load(role, c.images[role]); });
    var m = view.mode;
    if (!c.images[m === 'side' || m === 'slider' || m === 'blink' ? 'actual' : m]) {
      m = c.images.diff ? 'diff' : c.images.actual ? 'actual' : 'reference';
    }
    view.zoom = 1;
    center(view.w / 2, view.h / 2);
    setMode(m);
    drawActions();
  }

  function center(x, y) { view.cx = x; view.cy = y; }
  function side() { return Math.max(1, Math.floor(VIEW / view.zoom)); }  // image pixels across the view
  function origin() {
    var n = side();
    var sx = Math.floor(view.cx - n / 2), sy = Math.floor(view.cy - n / 2);
    sx = Math.max(0, Math.min(sx, Math.max(0, view.w - n)));
    sy = Math.max(0, Math.min(sy, Math.max(0, view.h - n)));
    return { x: sx, y: sy, n: n };
  }

  function setMode(m) {
    view.mode = m;
    Array.prototype.forEach.call(modeBar.querySelectorAll('[data-mode]'), function (b) {
      b.classList.toggle('on', b.getAttribute('data-mode') === m);
      var role = b.getAttribute('data-mode');
      var needs = role === 'side' || role === 'slider' || role === 'blink' ? ['actual', 'reference'] : [role];
      b.disabled = !current || needs.some(function (r) { return !current.images[r]; });
    });
    slider.hidden = m !== 'slider';
    blinkLabel.hidden = m !== 'blink';
    canvasB.hidden = m !== 'side';
    stopBlink();
    if (m === 'blink') {
      view.timer = setInterval(function () { view.blinkOn = !view.blinkOn; draw(); }, 500);
    }
    viewer.setAttribute('data-mode', m);
    draw();
  }
  function stopBlink() {
    if (view.timer) clearInterval(view.timer);
    view.timer = null;
    view.blinkOn = false;
  }

  function paint(canvas, role, clipFrom) {
    var o = origin();
    var z = view.zoom;
    var wpx = Math.min(view.w, o.n), hpx = Math.min(view.h, o.n);
    if (canvas.width !== wpx * z || canvas.height !== hpx * z) { canvas.width = wpx * z; canvas.height = hpx * z; }
    var g = canvas.getContext('2d');
    g.imageSmoothingEnabled = false;
    var e = images[role];
    if (clipFrom === undefined) g.clearRect(0, 0, canvas.width, canvas.height);
    if (!e || !e.ready) return;
    if (clipFrom !== undefined) {
      g.save();
      g.beginPath();
      g.rect(clipFrom, 0, canvas.width - clipFrom, canvas.height);
      g.clip();
    }
    g.drawImage(e.img, o.x, o.y, wpx, hpx, 0, 0, wpx * z, hpx * z);
    if (clipFrom !== undefined) {
      g.restore();
      g.fillStyle = '#ff0';
      g.fillRect(Math.min(clipFrom, canvas.width - 1), 0, 1, canvas.height);
    }
    canvas.setAttribute('data-x0', o.x);
    canvas.setAttribute('data-y0', o.y);
    canvas.setAttribute('data-zoom', z);
  }

  function draw() {
    zoomLabel.textContent = view.zoom + 'x';
    var m = view.mode;
    if (m === 'side') {
      paint(canvasA, 'reference');
      paint(canvasB, 'actual');
    } else if (m === 'slider') {
      paint(canvasA, 'reference');
      paint(canvasA, 'actual', Math.round(canvasA.width * slider.value / 100));
    } else if (m === 'blink') {
      var which = view.blinkOn ? 'actual' : 'reference';
      blinkLabel.textContent = which;
      canvasA.setAttribute('data-showing', which);
      paint(canvasA, which);
    } else {
      paint(canvasA, m);
    }
    if (m !== 'blink') canvasA.setAttribute('data-showing', m === 'side' ? 'reference' : m === 'slider' ? 'reference|actual' : m);
  }
  slider.addEventListener('input', draw);

  function setZoom(z, keepX, keepY) {
    view.zoom = Math.max(1, Math.min(32, z));
    if (keepX !== undefined) center(keepX, keepY);
    draw();
  }
  zoomIn.addEventListener('click', function () { setZoom(view.zoom * 2); });
  zoomOut.addEventListener('click', function () { setZoom(view.zoom / 2); });
  worst.addEventListener('click', function () {
    if (!current || current.max_x === undefined) return;
    setZoom(16, current.max_x + 0.5, current.max_y + 0.5);
    showPixel(current.max_x, current.max_y);
  });

  function rgba(e, x, y) {
    if (!e || !e.data || x < 0 || y < 0 || x >= e.data.width || y >= e.data.height) return null;
    var i = 4 * (y * e.data.width + x);
    return [e.data.data[i], e.data.data[i + 1], e.data.data[i + 2], e.data.data[i + 3]];
  }
  function pad(v) { return ('   ' + v).slice(-4); }
  function showPixel(x, y) {
    var a = rgba(images.actual, x, y), r = rgba(images.reference, x, y);
    readout.setAttribute('data-x', x);
    readout.setAttribute('data-y', y);
    readout.setAttribute('data-actual', a ? a.join(',') : '');
    readout.setAttribute('data-reference', r ? r.join(',') : '');
    var lines = ['pixel (' + x + ', ' + y + ')'];
    if (!pixelsReadable) {
      lines.push('pixel values: open the report with gooch review (a browser does not let a file:// page read them)');
    } else {
      lines.push('actual    ' + (a ? a.map(pad).join('') : '   (none)'));
      lines.push('reference ' + (r ? r.map(pad).join('') : '   (none)'));
      if (a && r) {
        var d = a.map(function (v, k) { return v - r[k]; });
        readout.setAttribute('data-difference', d.join(','));
        lines.push('actual - reference ' + d.map(pad).join(''));
      }
    }
    readout.textContent = lines.join('\n');
  }
  function pixelAt(canvas, ev) {
    var rect = canvas.getBoundingClientRect();
    var o = origin();
    var px = (ev.clientX - rect.left) * canvas.width / rect.width;
    var py = (ev.clientY - rect.top) * canvas.height / rect.height;
    return { x: o.x + Math.floor(px / view.zoom), y: o.y + Math.floor(py / view.zoom) };
  }
  var drag = null;
  [canvasA, canvasB].forEach(function (c) {
    c.addEventListener('mousemove', function (ev) {
      var p = pixelAt(c, ev);
      if (drag) {
        center(drag.cx - (ev.clientX - drag.x) / view.zoom, drag.cy - (ev.clientY - drag.y) / view.zoom);
        draw();
      }
      showPixel(p.x, p.y);
    });
    c.addEventListener('mousedown', function (ev) { drag = { x: ev.clientX, y: ev.clientY, cx: view.cx, cy: view.cy }; });
    c.addEventListener('wheel', function (ev) {
      ev.preventDefault();
      var p = pixelAt(c, ev);
      setZoom(ev.deltaY < 0 ? view.zoom * 2 : view.zoom / 2, p.x + 0.5, p.y + 0.5);
    }, { passive: false });
  });
  document.addEventListener('mouseup', function () { drag = null; });

  // ---- Keyboard: j / k ---------------------------------------------------------
  function step(d) {
    if (!shown.length) return;
    var i = shown.indexOf(current);
    var next = shown[Math.max(0, Math.min(shown.length - 1, i < 0 ? 0 : i + d))];
    if (next !== current) select(next);
    if (current) current.section.scrollIntoView({ block: 'start' });
  }
  document.addEventListener('keydown', function (ev) {
    if (ev.target === search || ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (ev.key === 'j') step(1);
    else if (ev.key === 'k') step(-1);
  });
  list.addEventListener('click', function (ev) {
    var s = ev.target.closest ? ev.target.closest('section.case') : null;
    if (!s || viewer.contains(ev.target)) return;
    var c = cases[Number(s.getAttribute('data-index'))];
    if (c && c !== current) select(c);
  });

  // ---- Accepting (served by gooch review only) ---------------------------------
  function api(path, body) {
    var init = { headers: { 'X-Gooch-Token': token }, credentials: 'same-origin' };
    if (body) { init.method = 'POST'; init.body = JSON.stringify(body); init.headers['Content-Type'] = 'application/json'; }
    return fetch(path + '?token=' + encodeURIComponent(token), init).then(function (r) {
      return r.json().then(function (j) { j.httpStatus = r.status; return j; });
    });
  }
  function takeState(state) {
    var accepted = (state && state.accepted) || {};
    cases.forEach(function (c) {
      c.accepted = accepted[c.name] || null;
      c.section.classList.toggle('accepted', !!c.accepted);
    });
    drawActions();
    apply();
  }
  function drawActions() {
    actions.hidden = !acceptable || !current || !current.accept;
    if (!current) return;
    acceptOne.disabled = !!current.accepted;
    undoOne.disabled = !current.accepted;
    acceptNote.textContent = current.accepted ? 'accepted as ' + current.accepted.baseline : '';
  }
  function act(path, names) {
    acceptNote.textContent = 'working...';
    return api(path, { cases: names }).then(function (j) {
      if (j.httpStatus !== 200) acceptNote.textContent = j.error || ('refused (' + j.httpStatus + ')');
      takeState(j.state);
      if (j.httpStatus !== 200) acceptNote.textContent = j.error || ('refused (' + j.httpStatus + ')');
    });
  }
  acceptOne.addEventListener('click', function () { if (current) act('api/accept', [current.name]); });
  undoOne.addEventListener('click', function () { if (current) act('api/undo', [current.name]); });
  acceptAll.addEventListener('click', function () {
    var names = shown.filter(function (c) { return c.accept && !c.accepted; }).map(function (c) { return c.name; });
    if (names.length) act('api/accept', names);
  });
  actions.hidden = true;
  if (served) {
    api('api/state').then(function (j) {
      if (j.httpStatus === 200) { acceptable = true; takeState(j); }
    }).catch(function () { acceptable = false; });
  }

  apply();
  window.goochReviewReadyMs = performance.now();
  document.body.setAttribute('data-review-ready', String(cases.length));
})();
