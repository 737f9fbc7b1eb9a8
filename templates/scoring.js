// Live weighted sum of the scoring section: the same arithmetic as stickslip's
// scoring::score for the weighted-sum method: weights normalised to sum 1, score of a
// concept = sum of w_i * s_ij, ranking best first with ties (relative 1e-12) keeping the
// file order and sharing the better rank. A URL fragment #weight=NAME:W,NAME:W moves the
// sliders on load (a link that shares weights; names as in the table, case-insensitive,
// or their start).
(function () {
  var data = JSON.parse(document.getElementById("scoring-data").textContent);
  var sliders = Array.prototype.slice.call(document.querySelectorAll("input.weight"));
  var names = sliders.map(function (s) { return s.getAttribute("aria-label").replace(/^weight of /, "").toLowerCase(); });
  function tied(a, b) { return Math.abs(a - b) <= 1e-12 * Math.max(Math.abs(a), Math.abs(b), 1); }
  function update() {
    var w = sliders.map(function (s) { return parseFloat(s.value); });
    var sum = w.reduce(function (a, b) { return a + b; }, 0);
    var m = data.concepts.length;
    var scores = [];
    for (var j = 0; j < m; j++) {
      var t = 0;
      for (var i = 0; i < w.length; i++) { t += (sum > 0 ? w[i] / sum : 0) * data.scores[i][j]; }
      scores.push(t);
    }
    var order = scores.map(function (_, j) { return j; });
    order.sort(function (a, b) { return tied(scores[a], scores[b]) ? a - b : scores[b] - scores[a]; });
    var ranks = [];
    order.forEach(function (j, pos) {
      ranks[j] = (pos > 0 && tied(scores[j], scores[order[pos - 1]])) ? ranks[order[pos - 1]] : pos + 1;
    });
    w.forEach(function (v, i) {
      document.getElementById("w" + i).textContent = String(v);
      document.getElementById("nw" + i).textContent = sum > 0 ? (v / sum).toFixed(3) : "-";
    });
    for (var k = 0; k < m; k++) {
      document.getElementById("live-score-" + k).textContent = scores[k].toFixed(3);
      document.getElementById("live-rank-" + k).textContent = String(ranks[k]);
    }
    var ranking = order.map(function (j) { return data.concepts[j]; });
    document.getElementById("live-ranking").textContent = sum > 0 ? ranking.join(" > ") : "all weights are zero";
    document.getElementById("live-recommendation").textContent = sum > 0 ? ranking[0] : "-";
  }
  sliders.forEach(function (s) { s.addEventListener("input", update); });
  var hash = decodeURIComponent(window.location.hash || "");
  var match = hash.match(/^#weight=(.*)$/);
  if (match) {
    match[1].split(",").forEach(function (pair) {
      var kv = pair.split(":");
      var query = kv[0].trim().toLowerCase();
      var i = names.indexOf(query);
      if (i < 0) { i = names.findIndex(function (n) { return n.indexOf(query) === 0; }); }
      if (i >= 0) { sliders[i].value = kv[1]; sliders[i].dispatchEvent(new Event("input")); }
    });
  }
  update();
})();
