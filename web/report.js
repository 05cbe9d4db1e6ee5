// SPDX-License-Identifier: MIT
// The figures of attcal's report.html, drawn with uPlot from the data the page embeds
// (<script id="attcal-data">, written by src/report/html_report.cpp, or reference_html.cpp for a
// comparison with another sensor: then the gnss_* series are the reference's, there is no GNSS
// precision, track or bins, and only the compared angles have a chart). The series arrive already
// reduced for display; the statistics they are set against come from summary.json (data.summary).
// Every chart drawn is listed in window.attcalCharts ({id, plot}) for the browser test.
(function () {
  'use strict';

  const data = JSON.parse(document.getElementById('attcal-data').textContent);
  const summary = data.summary;
  const charts = [];
  window.attcalCharts = charts;

  const colour = {
    gnss: '#1d4ed8', sensor: '#ea580c',
    heading: '#7c3aed', pitch: '#0f766e', roll: '#c2410c',
    mean: '#0f172a', band: 'rgba(29, 78, 216, 0.14)', bandEdge: 'rgba(29, 78, 216, 0.45)',
    bars: '#64748b', normal: '#dc2626', grid: '#e5e7eb', axis: '#475569', marker: '#dc2626',
  };
  const font = '12px system-ui, -apple-system, "Segoe UI", Roboto, Helvetica, Arial, sans-serif';
  const angles = ['heading', 'pitch', 'roll'];
  // What the sensor is compared with.
  const reference = summary.compared_with === 'reference';
  const other = reference ? 'reference' : 'GNSS';
  const differenceKey = reference ? 'sensor_minus_reference_arcsec' : 'sensor_minus_gnss_arcsec';

  const fixed = (d) => (u, v) => (v == null || !isFinite(v) ? '\u2013' : v.toFixed(d));
  const mod360 = (v) => ((v % 360) + 360) % 360;
  const gpstDate = (ts) => uPlot.tzDate(new Date(ts * 1e3), 'Etc/UTC');
  const arcsecAt = (path) => path.reduce((o, k) => (o == null ? o : o[k]), summary);

  function axis(label, extra) {
    return Object.assign({
      label, font, labelFont: font, stroke: colour.axis, size: 56, labelSize: 20,
      grid: { stroke: colour.grid, width: 1 }, ticks: { stroke: colour.grid, width: 1 },
    }, extra || {});
  }

  function container(id) {
    return document.getElementById('chart-' + id);
  }

  function make(id, opts, chartData, height) {
    const el = container(id);
    if (!el) return null;
    const width = Math.max(320, el.clientWidth);
    const plot = new uPlot(Object.assign({ width, height: height || 260 }, opts), chartData, el);
    charts.push({ id, plot });
    return plot;
  }

  // Time charts share the cursor and the zoom in time.
  const timeCharts = [];
  let syncing = false;
  function syncZoom(u, key) {
    if (key !== 'x' || syncing) return;
    syncing = true;
    for (const other of timeCharts) {
      if (other !== u) other.setScale('x', { min: u.scales.x.min, max: u.scales.x.max });
    }
    syncing = false;
  }

  // Clock time on the GPST calendar, 24 hours; tenths of a second when zoomed below a second.
  const two = (v) => String(v).padStart(2, '0');
  function clockTicks(u, splits, axisIdx, space, incr) {
    return splits.map((ts) => {
      const d = gpstDate(ts);
      const hm = two(d.getHours()) + ':' + two(d.getMinutes());
      if (incr >= 60) return hm;
      const s = d.getSeconds() + (incr < 1 ? d.getMilliseconds() / 1000 : 0);
      return hm + ':' + (incr < 1 ? s.toFixed(1).padStart(4, '0') : two(s));
    });
  }

  function timeOptions(yLabel, yAxis) {
    return {
      tzDate: gpstDate,
      cursor: { sync: { key: 'attcal-time' }, drag: { x: true, y: false } },
      scales: { x: { time: true } },
      axes: [axis('GPST', { values: clockTicks, size: 36, labelSize: 18 }), axis(yLabel, yAxis)],
      hooks: { setScale: [syncZoom] },
      legend: { live: true },
    };
  }

  function timeChart(id, yLabel, series, columns, yAxis, height) {
    const opts = timeOptions(yLabel, yAxis);
    opts.series = [{ label: 'GPST', value: '{YYYY}-{MM}-{DD} {HH}:{mm}:{ss}' }].concat(series);
    const plot = make(id, opts, columns, height);
    if (plot) timeCharts.push(plot);
    return plot;
  }

  function line(label, stroke, extra) {
    return Object.assign({ label, stroke, width: 1.5, spanGaps: false, points: { show: false } }, extra || {});
  }

  // Figures 5-7: GNSS (computed) and sensor (observed) attitude.
  function attitudeCharts() {
    const a = data.attitude;
    const heading = { values: (u, vals) => vals.map((v) => mod360(v).toFixed(1) + '\u00b0') };
    const degrees = { values: (u, vals) => vals.map((v) => v.toFixed(2) + '\u00b0') };
    const headingValue = (u, v) => (v == null ? '\u2013' : mod360(v).toFixed(4) + '\u00b0');
    const degreeValue = (u, v) => (v == null ? '\u2013' : v.toFixed(4) + '\u00b0');
    timeChart('attitude-heading', 'heading', [
      line(other + ' heading', colour.gnss, { value: headingValue }),
      line('sensor heading', colour.sensor, { value: headingValue, dash: [6, 3] }),
    ], [a.x, a.gnss_heading, a.sensor_heading], heading);
    for (const angle of ['pitch', 'roll']) {
      timeChart('attitude-' + angle, angle, [
        line(other + ' ' + angle, colour.gnss, { value: degreeValue }),
        line('sensor ' + angle, colour.sensor, { value: degreeValue, dash: [6, 3] }),
      ], [a.x, a['gnss_' + angle], a['sensor_' + angle]], degrees);
    }
  }

  // Sensor - GNSS with the mean difference +-1 sigma of the GNSS attitude; sensor - reference with
  // its mean (the reference gives no sigma).
  function differenceCharts() {
    const d = data.differences;
    for (const angle of angles) {
      const mean = arcsecAt([differenceKey, angle, 'mean']);
      const m = mean == null ? null : mean;
      const sigma = d['sigma_' + angle];
      if (!sigma) {
        const centre = d.x.map((x, i) => (d[angle][i] == null || m == null ? null : m));
        const opts = timeOptions('sensor \u2212 ' + other + ', arc seconds', { values: (u, vals) => vals.map((v) => v.toFixed(0) + '"') });
        opts.series = [
          { label: 'GPST', value: '{YYYY}-{MM}-{DD} {HH}:{mm}:{ss}' },
          line(angle + ' difference', colour[angle], { value: fixed(1) }),
          line('mean', colour.mean, { width: 2, dash: [6, 4], value: fixed(1) }),
        ];
        const plot = make('difference-' + angle, opts, [d.x, d[angle], centre]);
        if (plot) timeCharts.push(plot);
        continue;
      }
      const upper = sigma.map((s) => (s == null || m == null ? null : m + s));
      const lower = sigma.map((s) => (s == null || m == null ? null : m - s));
      const centre = d.x.map((x, i) => (d[angle][i] == null || m == null ? null : m));
      const arcsec = { values: (u, vals) => vals.map((v) => v.toFixed(0) + '"') };
      const opts = timeOptions('sensor \u2212 GNSS, arc seconds', arcsec);
      // Drawn in this order: the band beneath the differences, the mean on top.
      opts.series = [
        { label: 'GPST', value: '{YYYY}-{MM}-{DD} {HH}:{mm}:{ss}' },
        line('mean + 1\u03c3 GNSS', colour.bandEdge, { width: 0.75, value: fixed(1) }),
        line('mean \u2212 1\u03c3 GNSS', colour.bandEdge, { width: 0.75, value: fixed(1) }),
        line(angle + ' difference', colour[angle], { value: fixed(1) }),
        line('mean', colour.mean, { width: 2, dash: [6, 4], value: fixed(1) }),
      ];
      opts.bands = [{ series: [1, 2], fill: colour.band }];
      const plot = make('difference-' + angle, opts, [d.x, upper, lower, d[angle], centre]);
      if (plot) timeCharts.push(plot);
    }
  }

  function normalDensity(x, mean, sd) {
    const z = (x - mean) / sd;
    return Math.exp(-0.5 * z * z) / (sd * Math.sqrt(2 * Math.PI));
  }

  function histogramCharts() {
    for (const angle of angles) {
      const h = data.histograms[angle];
      if (!h || !h.edges || h.edges.length < 2) continue;
      const centres = h.counts.map((c, k) => 0.5 * (h.edges[k] + h.edges[k + 1]));
      const width = h.edges[1] - h.edges[0];
      const stats = summary[differenceKey][angle];
      const normal = centres.map((c) => (stats.std > 0 ? stats.n * width * normalDensity(c, stats.mean, stats.std) : null));
      make('histogram-' + angle, {
        scales: { x: { time: false, range: () => [h.edges[0], h.edges[h.edges.length - 1]] }, y: { range: (u, lo, hi) => [0, hi * 1.08] } },
        axes: [axis('sensor \u2212 ' + other + ', arc seconds', { values: (u, vals) => vals.map((v) => v.toFixed(0)), size: 36, labelSize: 18 }),
          axis('epochs')],
        cursor: { drag: { x: false, y: false } },
        legend: { show: false },
        series: [
          { label: 'difference', value: fixed(1) },
          { label: 'epochs', stroke: colour.bars, fill: 'rgba(100, 116, 139, 0.55)', width: 1,
            paths: uPlot.paths.bars({ size: [1, Infinity], gap: 1, align: 0 }), points: { show: false }, value: fixed(0) },
          line('normal density', colour.normal, { width: 2, value: fixed(1), paths: uPlot.paths.spline() }),
        ],
      }, [centres, h.counts, normal], 240);
    }
  }

  function precisionChart() {
    const p = data.precision;
    if (!p) return;
    timeChart('precision', 'standard deviation, arc seconds', angles.map((a) => line('\u03c3 ' + a, colour[a], { value: fixed(2) })),
      [p.x, p.heading, p.pitch, p.roll], { values: (u, vals) => vals.map((v) => v.toFixed(0) + '"') });
  }

  // Diverging colours (ColorBrewer RdBu, 5 classes) about the mean heading difference.
  const diverging = ['#2166ac', '#67a9cf', '#f7f7f7', '#ef8a62', '#b2182b'].map((h) => [1, 3, 5].map((i) => parseInt(h.substr(i, 2), 16)));
  function divergingColour(t) {
    const f = Math.min(1, Math.max(0, t)) * (diverging.length - 1);
    const k = Math.min(diverging.length - 2, Math.floor(f));
    const w = f - k;
    const c = diverging[k].map((v, i) => Math.round(v + w * (diverging[k + 1][i] - v)));
    return 'rgb(' + c.join(',') + ')';
  }

  function trackChart() {
    const t = data.track;
    if (!t) return;
    const keep = t.x.map((x, i) => i).filter((i) => t.lat[i] != null && t.lon[i] != null);
    if (keep.length === 0) return;
    const lon = keep.map((i) => t.lon[i]);
    const lat = keep.map((i) => t.lat[i]);
    const dh = keep.map((i) => t.heading_difference[i]);
    const stats = summary.sensor_minus_gnss_arcsec.heading;
    const centre = stats.mean == null ? 0 : stats.mean;
    const half = Math.max(1, 2.5 * (stats.std || 0));
    const classes = 64;
    const classOf = (v) => (v == null ? -1 : Math.min(classes - 1, Math.max(0, Math.floor(((v - centre) / half + 1) / 2 * classes))));
    const el = container('track');
    if (!el) return;
    const width = Math.max(320, el.clientWidth);
    const height = Math.min(560, Math.max(320, Math.round(width * 0.55)));
    // Equal scales in metres: a degree of longitude is cos(latitude) degrees of latitude.
    const lat0 = lat.reduce((s, v) => s + v, 0) / lat.length;
    const k = Math.cos(lat0 * Math.PI / 180);
    const lonMin = Math.min(...lon), lonMax = Math.max(...lon), latMin = Math.min(...lat), latMax = Math.max(...lat);
    const plotW = width - 90, plotH = height - 70;
    let spanLat = Math.max(latMax - latMin, 1e-6), spanLon = Math.max(lonMax - lonMin, 1e-6);
    if (spanLon * k / plotW > spanLat / plotH) spanLat = spanLon * k * plotH / plotW; else spanLon = spanLat / k * plotW / plotH;
    spanLat *= 1.08;
    spanLon *= 1.08;
    const lonC = 0.5 * (lonMin + lonMax), latC = 0.5 * (latMin + latMax);
    let drawn = 0;
    const drawPoints = (u, seriesIdx) => {
      uPlot.orient(u, seriesIdx, (series, dataX, dataY, scaleX, scaleY, valToPosX, valToPosY, xOff, yOff, xDim, yDim, moveTo, lineTo, rect, arc) => {
        const d = u.data[seriesIdx];
        const size = 3.2 * devicePixelRatio;
        const paths = new Map();
        for (let i = 0; i < d[0].length; i++) {
          const x = d[0][i], y = d[1][i];
          if (x < scaleX.min || x > scaleX.max || y < scaleY.min || y > scaleY.max) continue;
          const c = classOf(dh[i]);
          if (!paths.has(c)) paths.set(c, new Path2D());
          const p = paths.get(c);
          const cx = valToPosX(x, scaleX, xDim, xOff), cy = valToPosY(y, scaleY, yDim, yOff);
          p.moveTo(cx + size, cy);
          arc(p, cx, cy, size, 0, 2 * Math.PI);
          drawn++;
        }
        u.ctx.save();
        u.ctx.strokeStyle = 'rgba(15, 23, 42, 0.35)';
        u.ctx.lineWidth = 0.5 * devicePixelRatio;
        for (const [c, p] of paths) {
          u.ctx.fillStyle = c < 0 ? '#cbd5e1' : divergingColour((c + 0.5) / classes);
          u.ctx.fill(p);
          u.ctx.stroke(p);
        }
        u.ctx.restore();
      });
      return null;
    };
    // As many decimals as the tick spacing needs.
    const degrees = (u, vals, axisIdx, space, incr) =>
      vals.map((v) => v.toFixed(Math.max(0, Math.min(7, Math.ceil(-Math.log10(incr) - 1e-9)))) + '\u00b0');
    const plot = new uPlot({
      mode: 2, width, height,
      legend: { show: false },
      cursor: { drag: { x: true, y: true, uni: 30 }, points: { show: false } },
      scales: {
        x: { time: false, range: () => [lonC - spanLon / 2, lonC + spanLon / 2] },
        y: { range: () => [latC - spanLat / 2, latC + spanLat / 2] },
      },
      axes: [axis('longitude', { values: degrees, size: 36, labelSize: 18, space: 80 }),
        axis('latitude', { values: degrees, size: 78, space: 40 })],
      series: [{}, { label: 'antenna 1', stroke: colour.gnss, paths: drawPoints, points: { show: false } }],
      hooks: { drawClear: [() => { drawn = 0; }] },
    }, [null, [lon, lat]], el);
    charts.push({ id: 'track', plot, drawnPoints: () => drawn });
    const bar = document.createElement('div');
    bar.className = 'colour-bar';
    bar.innerHTML = '<span>' + (centre - half).toFixed(0) + '"</span><div class="ramp"></div><span>' + (centre + half).toFixed(0) +
      '"</span><em>heading difference sensor \u2212 GNSS (mean ' + centre.toFixed(1) + '", \u00b12.5 std)</em>';
    bar.querySelector('.ramp').style.background = 'linear-gradient(to right, ' + [0, 0.25, 0.5, 0.75, 1].map(divergingColour).join(', ') + ')';
    el.appendChild(bar);
  }

  // A vertical marker at x = value, on the plotting area.
  function marker(value, stroke) {
    return (u) => {
      if (value == null || !isFinite(value)) return;
      const x = Math.round(u.valToPos(value, 'x', true));
      const ctx = u.ctx;
      ctx.save();
      ctx.strokeStyle = stroke;
      ctx.setLineDash([5, 4]);
      ctx.lineWidth = 1.5 * devicePixelRatio;
      ctx.beginPath();
      ctx.moveTo(x, u.bbox.top);
      ctx.lineTo(x, u.bbox.top + u.bbox.height);
      ctx.stroke();
      ctx.restore();
    };
  }

  function crossCorrelationChart() {
    const curve = summary.diagnostics.latency.cross_correlation || [];
    if (!curve.some((p) => p.correlation != null)) return;
    make('cross-correlation', {
      scales: { x: { time: false } },
      axes: [axis('shift beyond the configured latency, s', { values: (u, vals) => vals.map((v) => v.toFixed(2)), size: 36, labelSize: 18 }),
        axis('correlation', { values: (u, vals) => vals.map((v) => v.toFixed(3)) })],
      series: [{ label: 'shift, s', value: fixed(3) },
        line('correlation', colour.gnss, { width: 2, value: fixed(6), points: { show: true, size: 5 } })],
      hooks: { draw: [marker(summary.latency_s.estimate, colour.marker)] },
    }, [curve.map((p) => p.lag_s), curve.map((p) => p.correlation)], 240);
  }

  // Mean +- standard error of each angle's difference per bin.
  function binCharts() {
    const bins = summary.diagnostics.bins;
    if (!bins) return;
    const titles = { heading: 'GNSS heading', turn_rate: '|turn rate|', speed: 'speed over ground', roll: '|roll|', pitch: '|pitch|' };
    for (const key of ['heading', 'turn_rate', 'speed', 'roll', 'pitch']) {
      const list = bins[key] || [];
      if (list.length === 0) continue;
      const x = list.map((b) => b.centre);
      const mean = (a) => list.map((b) => (b[a].n > 0 ? b[a].mean_arcsec : null));
      const whiskers = (u) => {
        const ctx = u.ctx;
        ctx.save();
        ctx.lineWidth = 1.5 * devicePixelRatio;
        angles.forEach((a, s) => {
          if (!u.series[s + 1].show) return;
          ctx.strokeStyle = colour[a];
          list.forEach((b, i) => {
            const m = b[a].mean_arcsec, se = b[a].se_arcsec;
            if (b[a].n === 0 || m == null || se == null) return;
            const offset = (s - 1) * 5 * devicePixelRatio;
            const px = u.valToPos(x[i], 'x', true) + offset;
            const y0 = u.valToPos(m - se, 'y', true), y1 = u.valToPos(m + se, 'y', true);
            ctx.beginPath();
            ctx.moveTo(px, y0);
            ctx.lineTo(px, y1);
            ctx.moveTo(px - 3 * devicePixelRatio, y0);
            ctx.lineTo(px + 3 * devicePixelRatio, y0);
            ctx.moveTo(px - 3 * devicePixelRatio, y1);
            ctx.lineTo(px + 3 * devicePixelRatio, y1);
            ctx.stroke();
          });
        });
        ctx.restore();
      };
      const unit = bins.unit[key];
      const pad = list.length > 1 ? 0.5 * bins.width[key] : bins.width[key];
      make('bins-' + key, {
        scales: {
          x: { time: false, range: () => [x[0] - pad, x[x.length - 1] + pad] },
          y: { range: (u, lo, hi) => {
            let a = Infinity, b = -Infinity;
            for (const ang of angles) for (const bin of list) {
              if (bin[ang].n === 0 || bin[ang].mean_arcsec == null) continue;
              const se = bin[ang].se_arcsec || 0;
              a = Math.min(a, bin[ang].mean_arcsec - se);
              b = Math.max(b, bin[ang].mean_arcsec + se);
            }
            if (!isFinite(a)) return [lo, hi];
            const m = 0.08 * Math.max(b - a, 1);
            return [a - m, b + m];
          } },
        },
        axes: [axis(titles[key] + ', ' + unit, { values: (u, vals) => vals.map((v) => +v.toFixed(2)), size: 36, labelSize: 18 }),
          axis('mean \u00b1 se, arc seconds', { values: (u, vals) => vals.map((v) => v.toFixed(0)) })],
        cursor: { drag: { x: false, y: false } },
        legend: { show: false },
        series: [{ label: unit, value: fixed(2) }].concat(angles.map((a) =>
          line(a, colour[a], { width: 1.5, value: fixed(1), points: { show: true, size: 7, fill: colour[a] } }))),
        hooks: { draw: [whiskers] },
      }, [x, mean('heading'), mean('pitch'), mean('roll')], 240);
    }
  }

  function resize() {
    for (const { id, plot } of charts) {
      const el = container(id);
      if (el && Math.abs(el.clientWidth - plot.width) > 2) plot.setSize({ width: Math.max(320, el.clientWidth), height: plot.height });
    }
  }

  attitudeCharts();
  differenceCharts();
  histogramCharts();
  precisionChart();
  trackChart();
  crossCorrelationChart();
  binCharts();
  let pending = null;
  window.addEventListener('resize', () => {
    clearTimeout(pending);
    pending = setTimeout(resize, 150);
  });
  document.documentElement.dataset.chartsReady = String(charts.length);
})();
