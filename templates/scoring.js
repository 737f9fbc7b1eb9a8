// Live scores of the scoring section: the arithmetic of stickslip's scoring (methods.rs and
// score() in scoring/mod.rs) for the study's method.
// - weights: negative or non-finite count as 0, normalised to sum 1 (normalise_weights);
// - weighted sum: S_j = sum_i w_i s_ij;
// - weighted product: S_j = exp(sum over w_i > 0 of w_i ln s_ij), ln 0 = -inf, so a 0 score
//   on a weighted criterion gives 0;
// - TOPSIS: r_ij = s_ij / sqrt(sum_j s_ij^2) (criteria with norm 0 left out), ideal and
//   anti-ideal the best and worst r_ij of each criterion, D+ and D- the Euclidean distances of
//   the weighted r (sum_i w_i^2 (r+_i - r_ij)^2), closeness D- / (D+ + D-), 0.5 when both are 0;
// - ranking best first, ties (relative 1e-12) keep the file order and share the better rank.
// A URL fragment #weight=NAME:W,NAME:W moves the sliders on load (a link that shares weights).
// A name is matched as `stickslip score --weight` matches it: case-insensitive, exact or an
// unambiguous start; an unknown or ambiguous name, or a weight that is not a finite number
// >= 0, is listed as ignored, as the command would refuse it. Moving a slider writes the
// fragment back and shows the `stickslip score --weight` command with the same weights (the
// weights that differ from the report's).
(function () {
  var data = JSON.parse(document.getElementById("scoring-data").textContent);
  var sliders = Array.prototype.slice.call(document.querySelectorAll("input.weight"));
  if (sliders.length === 0) { return; }
  var display = sliders.map(function (s) { return s.getAttribute("data-criterion"); });
  var names = display.map(function (x) { return x.toLowerCase(); });
  var initial = sliders.map(function (s) { return s.value; });
  // the command and the ignored link entries, placed after the live ranking's table
  var anchor = document.getElementById("live-recommendation");
  var host = (anchor.closest && anchor.closest("table")) || anchor.parentNode;
  function place(id, tag, after) {
    var e = document.getElementById(id);
    if (e) { return e; }
    e = document.createElement(tag);
    e.id = id;
    after.parentNode.insertBefore(e, after.nextSibling);
    return e;
  }
  var command = place("live-command", "pre", host);
  var ignored = place("live-ignored", "p", command);
  ignored.hidden = true;
  var n = data.scores.length;
  var m = data.concepts.length;
  function tied(a, b) { return Math.abs(a - b) <= 1e-12 * Math.max(Math.abs(a), Math.abs(b), 1); }

  // TOPSIS: the weight-independent squared distances, as Scorer::new
  var plus = [], minus = [];
  for (var i = 0; i < n; i++) {
    var row = data.scores[i];
    var norm = Math.sqrt(row.reduce(function (a, s) { return a + s * s; }, 0));
    plus.push(null); minus.push(null);
    if (norm === 0) { continue; }
    var r = row.map(function (s) { return s / norm; });
    var best = Math.max.apply(null, r), worst = Math.min.apply(null, r);
    plus[i] = r.map(function (x) { return (best - x) * (best - x); });
    minus[i] = r.map(function (x) { return (x - worst) * (x - worst); });
  }

  function normalise(raw) {
    var sum = raw.reduce(function (a, w) { return (isFinite(w) && w > 0) ? a + w : a; }, 0);
    if (sum <= 0) { return null; }
    return raw.map(function (w) { return isFinite(w) ? Math.max(w, 0) / sum : 0; });
  }

  function scores(w) {
    var out = [];
    for (var j = 0; j < m; j++) {
      var t = 0, dp = 0, dm = 0;
      for (var i = 0; i < n; i++) {
        var s = data.scores[i][j];
        if (data.method === "weighted-sum") {
          t += w[i] * s;
        } else if (data.method === "weighted-product") {
          if (w[i] > 0) { t += w[i] * (s > 0 ? Math.log(s) : -Infinity); }
        } else if (plus[i] !== null) {
          dp += w[i] * w[i] * plus[i][j];
          dm += w[i] * w[i] * minus[i][j];
        }
      }
      if (data.method === "weighted-product") {
        t = Math.exp(t);
      } else if (data.method === "topsis") {
        dp = Math.sqrt(dp); dm = Math.sqrt(dm);
        t = dp + dm > 0 ? dm / (dp + dm) : 0.5;
      }
      out.push(t);
    }
    return out;
  }

  // the weights that differ from the report's, as `--weight "NAME=W"` and as the fragment
  function share() {
    var args = [], pairs = [];
    sliders.forEach(function (s, i) {
      if (s.value === initial[i]) { return; }
      args.push("--weight \"" + display[i] + "=" + s.value + "\"");
      pairs.push(encodeURIComponent(display[i]) + ":" + s.value);
    });
    command.textContent = ["stickslip score"].concat(args).join(" ");
    var fragment = pairs.length ? "#weight=" + pairs.join(",") : "";
    var url = window.location.href.split("#")[0] + fragment;
    if (url === window.location.href) { return; }
    try {
      window.history.replaceState(null, "", url);
    } catch (e) {
      window.location.replace(fragment || "#");
    }
  }

  // the index of the criterion `query` names (exact, else the one whose name starts with
  // it), or why it names none
  function lookup(query) {
    var i = names.indexOf(query);
    if (i >= 0) { return { index: i }; }
    var starts = [];
    names.forEach(function (x, k) { if (x.indexOf(query) === 0) { starts.push(k); } });
    if (starts.length === 1) { return { index: starts[0] }; }
    if (starts.length === 0) { return { why: "no such criterion" }; }
    return { why: "ambiguous: " + starts.map(function (k) { return display[k]; }).join(", ") };
  }

  function update() {
    share();
    var raw = sliders.map(function (s) { return parseFloat(s.value); });
    var w = normalise(raw);
    raw.forEach(function (v, i) {
      document.getElementById("w" + i).textContent = String(v);
      document.getElementById("nw" + i).textContent = w ? w[i].toFixed(3) : "-";
    });
    if (!w) {
      for (var k = 0; k < m; k++) {
        document.getElementById("live-score-" + k).textContent = "-";
        document.getElementById("live-rank-" + k).textContent = "-";
      }
      document.getElementById("live-ranking").textContent = "all weights are zero";
      document.getElementById("live-recommendation").textContent = "-";
      return;
    }
    var s = scores(w);
    var order = s.map(function (_, j) { return j; });
    order.sort(function (a, b) { return tied(s[a], s[b]) ? a - b : s[b] - s[a]; });
    var ranks = [];
    order.forEach(function (j, pos) {
      ranks[j] = (pos > 0 && tied(s[j], s[order[pos - 1]])) ? ranks[order[pos - 1]] : pos + 1;
    });
    for (var k = 0; k < m; k++) {
      document.getElementById("live-score-" + k).textContent = s[k].toFixed(data.decimals);
      document.getElementById("live-rank-" + k).textContent = String(ranks[k]);
    }
    var ranking = order.map(function (j) { return data.concepts[j]; });
    document.getElementById("live-ranking").textContent = ranking.join(" > ");
    document.getElementById("live-recommendation").textContent = ranking[0];
  }
  sliders.forEach(function (s) { s.addEventListener("input", update); });
  var hash = decodeURIComponent(window.location.hash || "");
  var match = hash.match(/^#weight=(.*)$/);
  if (match) {
    var skipped = [];
    match[1].split(",").forEach(function (pair) {
      if (pair.trim() === "") { return; }
      var colon = pair.lastIndexOf(":");
      var query = (colon < 0 ? pair : pair.slice(0, colon)).trim();
      var value = colon < 0 ? "" : pair.slice(colon + 1).trim();
      var found = lookup(query.toLowerCase());
      var w = Number(value);
      if (found.why) {
        skipped.push("\u201c" + query + "\u201d (" + found.why + ")");
      } else if (value === "" || !isFinite(w) || w < 0) {
        skipped.push("\u201c" + pair.trim() + "\u201d (the weight must be a number of 0 or more)");
      } else {
        sliders[found.index].value = value;
      }
    });
    if (skipped.length) {
      ignored.textContent = "Ignored in the link: " + skipped.join("; ") + ".";
      ignored.hidden = false;
    }
  }
  update();
})();
