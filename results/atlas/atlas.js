// hexnode atlas: sort the index by n or by signature. Click a column head
// (again to reverse); "#sort=signature" or "#sort=-n" in the address sorts
// on load.
(function () {
  var table = document.getElementById('types');
  if (!table) return;
  var body = table.tBodies[0];
  var rows = Array.prototype.slice.call(body.rows);
  var keys = {
    n: function (r) { return [Number(r.dataset.n), r.dataset.signature, Number(r.dataset.order)]; },
    signature: function (r) { return [r.dataset.signature, Number(r.dataset.n), Number(r.dataset.order)]; }
  };
  function cmp(a, b) {
    for (var i = 0; i < a.length; ++i) { if (a[i] < b[i]) return -1; if (a[i] > b[i]) return 1; }
    return 0;
  }
  function sort(by, desc) {
    var key = keys[by];
    rows.sort(function (x, y) { return cmp(key(x), key(y)) * (desc ? -1 : 1); });
    rows.forEach(function (r) { body.appendChild(r); });
    table.querySelectorAll('th[data-sort]').forEach(function (th) {
      if (th.dataset.sort === by) th.setAttribute('aria-sort', desc ? 'descending' : 'ascending');
      else th.removeAttribute('aria-sort');
    });
    table.dataset.sortedBy = (desc ? '-' : '') + by;
  }
  table.querySelectorAll('th[data-sort] button').forEach(function (b) {
    b.addEventListener('click', function () {
      var by = b.parentNode.dataset.sort, desc = table.dataset.sortedBy === by;
      sort(by, desc);
      history.replaceState(null, '', '#sort=' + (desc ? '-' : '') + by);
    });
  });
  var m = /^#sort=(-?)(n|signature)$/.exec(location.hash);
  if (m) sort(m[2], m[1] === '-');
})();
