#include "results/sequence_view_script.hpp"

namespace motbench {

std::string_view sequence_view_error_trap() {
  // Capturing listener: it also sees a failed <img>/<script> load, which does not bubble.
  return R"JS(
window.motbenchErrors = [];
window.addEventListener('error', function (e) {
  var t = e.target, url = t && t !== window && (t.src || t.href);
  window.motbenchErrors.push(url ? 'failed resource: ' + url : 'error: ' + e.message);
}, true);
window.addEventListener('unhandledrejection', function (e) {
  window.motbenchErrors.push('unhandled rejection: ' + e.reason);
});
)JS";
}

std::string_view sequence_view_style() {
  return R"CSS(
body { font: 13px/1.4 sans-serif; margin: 8px 12px; color: #222; }
header h1 { font-size: 17px; margin: 0 0 2px; }
header code { font-size: 11px; color: #555; }
#controls { display: flex; gap: 10px; align-items: center; margin: 6px 0; }
#slider { flex: 1; }
#frame-label { min-width: 130px; font-variant-numeric: tabular-nums; }
#timeline { width: 100%; height: 44px; background: #f4f4f4; cursor: pointer; display: block; }
#timeline .lane { font-size: 10px; }
#panels { display: flex; gap: 10px; margin-top: 6px; }
.panel { flex: 1; min-width: 0; display: flex; gap: 6px; }
.panel .view { flex: 1; min-width: 0; }
.panel h2 { font-size: 14px; margin: 2px 0; }
svg.bev { width: 100%; height: 72vh; background: #fbfbf8; border: 1px solid #ccc; }
.side { width: 230px; max-height: 76vh; overflow-y: auto; font-size: 12px; }
.side ul { list-style: none; padding: 0; margin: 0; }
.side li { padding: 1px 0; border-bottom: 1px solid #eee; }
.side li b { display: inline-block; width: 88px; }
.bev * { vector-effect: non-scaling-stroke; }
.ring { fill: none; stroke: #ccc; stroke-width: 1px; }
.ringlabel { fill: #999; }
.ego { fill: #333; }
.det { fill: #4575b4; stroke: #4575b4; stroke-width: 0.5px; }
.gt { fill: none; stroke-width: 1.6px; }
.gt.v-tp { stroke: #1a9850; }
.gt.v-fn { stroke: #d73027; stroke-dasharray: 4 2; stroke-width: 2.4px; }
.gt.v-idsw { stroke: #c51b7d; stroke-width: 2.4px; }
.gt.v-ign { stroke: #999; stroke-dasharray: 1 2; }
.trk { fill-opacity: 0.3; stroke-width: 1.4px; }
.trk.v-ign { stroke-dasharray: 1 2; }
.trail { fill: none; stroke-width: 1.4px; stroke-opacity: 0.8; }
.tid { fill: #111; }
.mk-tp { fill: #1a9850; }
.mk-fn { fill: none; stroke: #d73027; stroke-width: 2px; }
.mk-fp { fill: none; stroke: #f46d43; stroke-width: 2.4px; }
.mk-idsw { fill: #c51b7d; fill-opacity: 0.6; stroke: #c51b7d; stroke-width: 1.5px; }
.rp { fill: #7b3294; fill-opacity: 0.7; }
.dop { stroke: #7b3294; stroke-width: 1px; }
.bar-fp { fill: #f46d43; } .bar-fn { fill: #d73027; } .bar-idsw { fill: #c51b7d; }
.cursor { fill: #000; fill-opacity: 0.35; }
.legend { font-size: 12px; color: #444; margin-top: 4px; }
.legend span { margin-right: 14px; }
.sw { display: inline-block; width: 12px; height: 8px; margin-right: 3px; border: 2px solid; }
)CSS";
}

std::string_view sequence_view_body() {
  return R"HTML(<div id="controls"><button id="play">Play</button>
<input type="range" id="slider" min="0" max="0" value="0"><span id="frame-label"></span>
<span class="hint">&#8592; &#8594; step, space play / pause, wheel zoom, double-click reset</span></div>
<svg id="timeline" preserveAspectRatio="none"></svg>
<div class="legend"><span><i class="sw" style="border-color:#1a9850"></i>true positive</span>
<span><i class="sw" style="border-color:#d73027;border-style:dashed"></i>missed ground truth</span>
<span><i class="sw" style="border-color:#f46d43"></i>false positive (&#215;)</span>
<span><i class="sw" style="border-color:#c51b7d"></i>ID switch (&#9670;)</span>
<span><i class="sw" style="border-color:#999;border-style:dotted"></i>ignored by the protocol</span>
<span><i class="sw" style="border-color:#4575b4;background:#4575b4"></i>detection (opacity: score)</span>
<span>filled: track, with id and trail; timeline: FP / FN / IDSW per frame</span></div>
<div id="panels"></div>
<pre id="selftest"></pre>
)HTML";
}

std::string_view sequence_view_script() {
  return R"JS(
(function () {
  'use strict';
  var D = JSON.parse(document.getElementById('data').textContent);
  var N = D.frames.length, K = D.trackers.length;
  var GS = 7, DS = 7, TS = 8, RS = 3, TRAIL = 10;
  var VNAME = ['tp', 'fn', 'fp', 'idsw', 'ign'];
  var R = D.range;  // x min, x max, y min, y max in metres; on screen x is up, y is left
  var home = [-R[3], -R[1], R[3] - R[2], R[1] - R[0]], vb = home.slice();
  // Markers and labels scale with the area shown (metres), so they read alike on a 25 m radar
  // clip and an 80 m lidar sequence.
  var FAR = Math.max(-R[0], R[1], -R[2], R[3]), U = Math.min(1.5, Math.max(0.4, FAR / 70));
  var cur = 0, timer = null, panels = [];
  var slider = document.getElementById('slider'), label = document.getElementById('frame-label');
  var playButton = document.getElementById('play');

  function sx(y) { return (-y / 100).toFixed(2); }
  function sy(x) { return (-x / 100).toFixed(2); }
  function corners(a, i) {
    var x = a[i], y = a[i + 1], l = a[i + 2] / 2, w = a[i + 3] / 2, yaw = a[i + 4] / 1000;
    var c = Math.cos(yaw), s = Math.sin(yaw), p = [];
    [[l, w], [l, -w], [-l, -w], [-l, w]].forEach(function (q) {
      p.push(sx(y + q[0] * s + q[1] * c) + ',' + sy(x + q[0] * c - q[1] * s));
    });
    return p.join(' ');
  }
  function hue(id) { return 'hsl(' + Math.round(id * 137.508 % 360) + ',70%,45%)'; }
  function className(c) { return c >= 0 ? D.classes[c] : 'other'; }

  // Per tracker and frame: track id -> centre, for the trails.
  var centres = [];
  for (var k = 0; k < K; k++) {
    centres.push([]);
    for (var f = 0; f < N; f++) {
      var t = D.frames[f].k[k].t, m = {};
      for (var i = 0; i < t.length; i += TS) m[t[i + 5]] = [t[i], t[i + 1]];
      centres[k].push(m);
    }
  }
  // Per tracker and frame: the timeline's FP, FN and IDSW counts.
  function frameCounts(k, f) {
    var F = D.frames[f].k[k], n = { tp: 0, fn: 0, fp: 0, idsw: 0 };
    for (var i = 0; i < F.v.length; i++) {
      if (F.v[i] === 0) n.tp++; else if (F.v[i] === 1) n.fn++; else if (F.v[i] === 3) n.idsw++;
    }
    for (var j = 0; j < F.t.length; j += TS) if (F.t[j + 7] === 2) n.fp++;
    return n;
  }
  var counts = [];
  for (var k2 = 0; k2 < K; k2++) {
    counts.push([]);
    for (var f2 = 0; f2 < N; f2++) counts[k2].push(frameCounts(k2, f2));
  }

  function staticLayer() {
    var h = [], step = FAR > 60 ? 20 : 10;
    for (var r = step; r <= FAR * 1.42; r += step) {
      h.push('<circle class="ring" cx="0" cy="0" r="' + r + '"/>');
      h.push('<text class="ringlabel" font-size="' + (1.6 * U).toFixed(2) + '" x="0.4" y="' +
             (-r - 0.3) + '">' + r + ' m</text>');
    }
    h.push('<rect class="ego" x="-0.9" y="-2.2" width="1.8" height="4.4" rx="0.4"/>');
    h.push('<path class="ego" d="M0,-3.6 L0.9,-2.4 L-0.9,-2.4 Z"/>');
    return h.join('');
  }

  function makePanel(k) {
    var div = document.createElement('div');
    div.className = 'panel';
    div.innerHTML = '<div class="view"><h2></h2><svg class="bev" xmlns="http://www.w3.org/2000/svg">' +
      '<g class="static">' + staticLayer() + '</g><g class="dyn"></g></svg></div>' +
      '<div class="side"><div class="summary"></div><ul></ul></div>';
    document.getElementById('panels').appendChild(div);
    var p = { k: k, svg: div.querySelector('svg'), dyn: div.querySelector('.dyn'),
              head: div.querySelector('h2'), summary: div.querySelector('.summary'),
              list: div.querySelector('ul') };
    p.svg.addEventListener('wheel', zoom, { passive: false });
    p.svg.addEventListener('dblclick', function () { vb = home.slice(); applyView(); });
    return p;
  }

  function applyView() {
    panels.forEach(function (p) { p.svg.setAttribute('viewBox', vb.join(' ')); });
  }
  function zoom(e) {
    e.preventDefault();
    var r = e.currentTarget.getBoundingClientRect(), s = e.deltaY > 0 ? 1.2 : 1 / 1.2;
    var fx = (e.clientX - r.left) / r.width, fy = (e.clientY - r.top) / r.height;
    var px = vb[0] + fx * vb[2], py = vb[1] + fy * vb[3];
    vb = [px - fx * vb[2] * s, py - fy * vb[3] * s, vb[2] * s, vb[3] * s];
    applyView();
  }

  // The id of the track a ground-truth id was matched to last before frame f.
  function previousMatch(k, f, id) {
    for (var b = f - 1; b >= 0; b--) {
      var F = D.frames[b], g = F.g;
      for (var i = 0; i < g.length; i += GS)
        if (g[i + 5] === id && F.k[k].m[i / GS] >= 0) return F.k[k].m[i / GS];
    }
    return -1;
  }

  function radar(F, h) {
    if (!F.r) return;
    for (var i = 0; i < F.r.length; i += RS) {
      var x = F.r[i], y = F.r[i + 1], v = F.r[i + 2], n = Math.hypot(x, y) || 1;
      h.push('<circle class="rp" cx="' + sx(y) + '" cy="' + sy(x) + '" r="' +
             (0.25 * U).toFixed(2) + '"/>');
      // Doppler: the radial velocity drawn as the distance moved in 1 s along the ray.
      h.push('<line class="dop" x1="' + sx(y) + '" y1="' + sy(x) + '" x2="' + sx(y + y / n * v) +
             '" y2="' + sy(x + x / n * v) + '"/>');
    }
  }

  function trail(k, f, id, colour) {
    var pts = [];
    for (var b = 0; b <= TRAIL && f - b >= 0; b++) {
      var c = centres[k][f - b][id];
      if (c) pts.push(sx(c[1]) + ',' + sy(c[0]));
    }
    return pts.length < 2 ? '' :
      '<polyline class="trail" stroke="' + colour + '" points="' + pts.join(' ') + '"/>';
  }

  function marker(kind, a, i) {
    var x = sx(a[i + 1]), y = sy(a[i]), at = ' transform="translate(' + x + ',' + y + ') scale(' +
      U.toFixed(2) + ')"';
    if (kind === 'tp') return '<circle class="mk mk-tp"' + at + ' r="0.45"/>';
    if (kind === 'fn') return '<circle class="mk mk-fn"' + at + ' r="1.8"/>';
    if (kind === 'idsw') return '<path class="mk mk-idsw"' + at + ' d="M0,-1.6 L1.6,0 L0,1.6 L-1.6,0 Z"/>';
    return '<path class="mk mk-fp"' + at + ' d="M-1.2,-1.2 L1.2,1.2 M-1.2,1.2 L1.2,-1.2"/>';
  }

  function drawPanel(p, f) {
    var F = D.frames[f], T = F.k[p.k], h = [], items = [], g = F.g, d = F.d, t = T.t;
    radar(F, h);
    for (var i = 0; i < d.length; i += DS)
      h.push('<polygon class="det" fill-opacity="' + (0.08 + 0.62 * d[i + 6] / 100).toFixed(2) +
             '" points="' + corners(d, i) + '"><title>detection ' + className(d[i + 5]) +
             '</title></polygon>');
    for (var j = 0; j < g.length; j += GS) {
      var v = VNAME[T.v[j / GS]], id = g[j + 5], cls = className(g[j + 6]);
      h.push('<polygon class="gt v-' + v + '" points="' + corners(g, j) + '"><title>gt ' + id +
             ' ' + cls + ': ' + v + '</title></polygon>');
      if (v !== 'ign') h.push(marker(v, g, j));
      if (v === 'fn') items.push(['fn', 'missed', cls + ' gt ' + id]);
      if (v === 'idsw')
        items.push(['idsw', 'ID switch', cls + ' gt ' + id + ': track ' +
                    previousMatch(p.k, f, id) + ' \u2192 ' + T.m[j / GS]]);
    }
    for (var n = 0; n < t.length; n += TS) {
      var tid = t[n + 5], colour = hue(tid), tv = VNAME[t[n + 7]];
      h.push(trail(p.k, f, tid, colour));
      h.push('<polygon class="trk v-' + tv + '" fill="' + colour + '" stroke="' + colour +
             '" points="' + corners(t, n) + '"><title>track ' + tid + ' ' + className(t[n + 6]) +
             ': ' + tv + '</title></polygon>');
      h.push('<text class="tid" font-size="' + (1.5 * U).toFixed(2) + '" x="' +
             (+sx(t[n + 1]) + 1.2 * U).toFixed(2) + '" y="' + sy(t[n]) + '">' + tid + '</text>');
      if (tv === 'fp') {
        h.push(marker('fp', t, n));
        items.push(['fp', 'false positive', className(t[n + 6]) + ' track ' + tid]);
      }
    }
    p.dyn.innerHTML = h.join('');
    var c = counts[p.k][f];
    p.head.textContent = D.trackers[p.k];
    p.summary.textContent = 'frame ' + f + ': TP ' + (c.tp + c.idsw) + ', FP ' + c.fp + ', FN ' +
      c.fn + ', IDSW ' + c.idsw;
    p.list.innerHTML = items.map(function (it) {
      return '<li class="item-' + it[0] + '"><b>' + it[1] + '</b>' + it[2] + '</li>';
    }).join('');
  }

  function timeline() {
    var svg = document.getElementById('timeline'), h = [], lane = 10, top = 2;
    var max = 1;
    counts.forEach(function (cs) { cs.forEach(function (c) { max = Math.max(max, c.fp + c.fn + c.idsw); }); });
    svg.setAttribute('viewBox', '0 0 ' + N + ' ' + (K * (lane + 2) + top));
    for (var k = 0; k < K; k++) {
      var base = top + (k + 1) * (lane + 2) - 2;
      for (var f = 0; f < N; f++) {
        var c = counts[k][f], y = base;
        [['fp', c.fp], ['fn', c.fn], ['idsw', c.idsw]].forEach(function (b) {
          if (!b[1]) return;
          var hgt = b[1] / max * lane;
          y -= hgt;
          h.push('<rect class="bar bar-' + b[0] + '" x="' + f + '" y="' + y.toFixed(2) +
                 '" width="1" height="' + hgt.toFixed(2) + '"/>');
        });
      }
    }
    h.push('<rect class="cursor" x="0" y="0" width="' + Math.max(1, N / 400) + '" height="' +
           (K * (lane + 2) + top) + '"/>');
    svg.innerHTML = h.join('');
    svg.addEventListener('click', function (e) {
      var r = svg.getBoundingClientRect();
      show(Math.floor((e.clientX - r.left) / r.width * N));
    });
  }

  function show(f) {
    cur = Math.max(0, Math.min(N - 1, f | 0));
    slider.value = cur;
    label.textContent = 'frame ' + cur + ' / ' + (N - 1);
    panels.forEach(function (p) { drawPanel(p, cur); });
    document.querySelector('#timeline .cursor').setAttribute('x', cur);
  }
  function play() {
    if (timer) { clearInterval(timer); timer = null; playButton.textContent = 'Play'; return; }
    if (cur >= N - 1) show(0);
    playButton.textContent = 'Pause';
    timer = setInterval(function () { if (cur >= N - 1) play(); else show(cur + 1); }, 100);
  }

  slider.max = N - 1;
  for (var k3 = 0; k3 < K; k3++) panels.push(makePanel(k3));
  applyView();
  timeline();
  slider.addEventListener('input', function () { show(+slider.value); });
  playButton.addEventListener('click', play);
  document.addEventListener('keydown', function (e) {
    if (e.key === 'ArrowRight') show(cur + 1);
    else if (e.key === 'ArrowLeft') show(cur - 1);
    else if (e.key === 'Home') show(0);
    else if (e.key === 'End') show(N - 1);
    else if (e.key === ' ') play();
    else return;
    e.preventDefault();
  });
  show(0);

  // Self-check for the browser test: step the slider to the frame, press the arrow keys, play
  // for a while, then count what is drawn on the frame.
  var wanted = /selftest=(\d+)/.exec(location.hash);
  if (!wanted) return;
  var target = Math.min(+wanted[1], N - 1), out = {};
  for (var s = 0; s <= target; s++) { slider.value = s; slider.dispatchEvent(new Event('input')); }
  out.slider = cur;
  document.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight' }));
  out.arrow_right = cur;
  document.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft' }));
  out.arrow_left = cur;
  playButton.click();
  setTimeout(function () {
    playButton.click();
    out.played = cur - target;
    show(target);
    out.frame = cur;
    out.frames = N;
    out.bars = document.querySelectorAll('#timeline rect.bar').length;
    out.panels = panels.map(function (p) {
      var q = function (sel) { return p.svg.querySelectorAll(sel).length; };
      return { tracker: D.trackers[p.k], gt: q('polygon.gt'), det: q('polygon.det'),
               tracks: q('polygon.trk'), trails: q('polyline.trail'), tp: q('.mk-tp'),
               fn: q('.mk-fn'), fp: q('.mk-fp'), idsw: q('.mk-idsw'), radar: q('circle.rp'),
               doppler: q('line.dop'), listed: p.list.children.length,
               rings: q('circle.ring'), ego: q('.ego') };
    });
    out.errors = window.motbenchErrors;
    document.getElementById('selftest').textContent = JSON.stringify(out);
  }, 550);
})();
)JS";
}

}  // namespace motbench
